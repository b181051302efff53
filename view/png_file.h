// PNG frames through libpng (8-bit RGB, top row first): the renders, the viewer and the pixel
// comparison of the two.
#pragma once
#include <string>
#include <vector>

namespace davil {

// rgb: width*height*3 bytes. Returns false if the file cannot be written.
bool write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);
// Any PNG, converted to 8-bit RGB. Throws std::runtime_error naming the file if it is not one.
std::vector<unsigned char> read_png(const std::string& path, int* width, int* height);

}  // namespace davil
