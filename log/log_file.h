// Opening an lcm-logger file for the log tools (log_info, log2csv, replay_check), with errors
// that name it: a file that cannot be opened, and bytes that are not a log. LCM's reader stops
// quietly at the first bad sync word, so a random file otherwise reads as an empty log.
#pragma once
#include <lcm/lcm-cpp.hpp>

#include <memory>
#include <string>

namespace davil {

std::unique_ptr<lcm::LogFile> open_log(const std::string& path);
// Call after reading: throws when the file is not empty and yet gave no event.
void require_events(const std::string& path, long long events);

}  // namespace davil
