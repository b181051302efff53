// png_diff A.png B.png: how far two frames of the same size are apart - the mean absolute
// difference per channel (0-255) and the share of pixels that differ by more than 16 in any
// channel. Exit 0, or 2 for unreadable files or different sizes.
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>

#include "view/png_file.h"

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) == "--help") {
    std::fprintf(argc == 3 ? stdout : stderr, "usage: png_diff A.png B.png\n");
    return argc == 3 ? 0 : 2;
  }
  try {
    int wa, ha, wb, hb;
    const auto a = davil::read_png(argv[1], &wa, &ha), b = davil::read_png(argv[2], &wb, &hb);
    if (wa != wb || ha != hb) {
      std::fprintf(stderr, "png_diff: %dx%d against %dx%d\n", wa, ha, wb, hb);
      return 2;
    }
    double sum = 0;
    long differing = 0;
    for (size_t p = 0; p < a.size(); p += 3) {
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(int(a[p + c]) - int(b[p + c]));
        sum += d;
        worst = std::max(worst, d);
      }
      differing += worst > 16;
    }
    std::printf("mean abs difference %.3f, differing pixels %.3f %%\n", sum / double(a.size()), 100.0 * double(differing) / double(wa * ha));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "png_diff: %s\n", e.what());
    return 2;
  }
  return 0;
}
