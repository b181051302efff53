// run_process: the common frame of every process main. Installs SIGINT/SIGTERM handlers that
// set the stop flag the node loops watch, runs `body`, and turns an exception (bad flag value,
// missing model file, unknown object...) into "<name>: <message>" on stderr and exit code 2.
#pragma once
#include <atomic>
#include <functional>

namespace davil {

int run_process(const char* name, const std::function<int(const std::atomic<bool>& stop)>& body);

}  // namespace davil
