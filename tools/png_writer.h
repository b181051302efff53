// Minimal PNG writer (8-bit RGB, stored deflate blocks: no compression, no zlib), so the render
// tool needs nothing beyond what the simulator already brings.
#pragma once
#include <string>
#include <vector>

namespace davil {

// rgb: width*height*3 bytes, top row first. Returns false if the file cannot be written.
bool write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace davil
