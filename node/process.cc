#include "node/process.h"

#include <csignal>
#include <cstdio>
#include <exception>

namespace davil {

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int run_process(const char* name, const std::function<int(const std::atomic<bool>&)>& body) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return body(g_stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 2;
  }
}

}  // namespace davil
