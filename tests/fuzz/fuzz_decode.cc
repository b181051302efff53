// libFuzzer target: our decode entry point for one message type (FUZZ_TYPE, set per binary by
// CMakeLists). Whatever the bytes, safe_decode returns without throwing, reading past the
// buffer or over-allocating (AddressSanitizer watches), and what it accepts re-encodes to
// exactly the bytes it came from.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "node/safe_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1 << 16)) return 0;  // LCM's fragment limit: nothing larger reaches a handler
  davil::FUZZ_TYPE m;
  if (!davil::safe_decode(data, int(size), &m)) return 0;
  std::vector<uint8_t> back(size_t(m.getEncodedSize()));
  if (back.size() != size || m.encode(back.data(), 0, int(back.size())) != int(size) ||
      std::memcmp(back.data(), data, size) != 0)
    std::abort();  // accepted bytes that are not exactly one message
  return 0;
}
