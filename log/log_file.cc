#include "log/log_file.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace davil {

std::unique_ptr<lcm::LogFile> open_log(const std::string& path) {
  auto log = std::make_unique<lcm::LogFile>(path, "r");
  if (!log->good()) throw std::runtime_error("cannot open LCM log '" + path + "'");
  return log;
}

void require_events(const std::string& path, long long events) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (events == 0 && !ec && size > 0)
    throw std::runtime_error("'" + path + "' holds no LCM log event: not an lcm-logger file");
}

}  // namespace davil
