// Group identity: every process group has a run id (random 64-bit, chosen by the launcher and
// given to each process with --run-id, or by a sim_server started alone) that every message of
// the group carries. A consumer accepts only its run: the one it was given, else the first run
// it hears (the sim it serves). Messages of any other run - a second group on the same URL, a
// replayed log, a stray publisher - are rejected and counted, and the count goes on HEALTH.
#pragma once
#include <cstdint>
#include <string>

namespace davil {

class Flags;

// A random non-zero run id (from std::random_device).
int64_t random_run_id();

class RunFilter {
 public:
  explicit RunFilter(int64_t run_id = 0) : id_(run_id) {}
  // True for a message of this run (locking onto `id` if no run is set yet); false, counted,
  // for any other run, and for run id 0 (a publisher that names no run).
  bool accept(int64_t id) {
    if (id != 0 && id_ == 0) id_ = id;
    if (id != 0 && id == id_) return true;
    ++rejected_;
    return false;
  }
  // The same, and a line on stderr naming `process` at the first rejection and every 10000th.
  bool accept(int64_t id, const char* process);
  int64_t id() const { return id_; }
  int64_t rejected() const { return rejected_; }

 private:
  int64_t id_;
  int64_t rejected_ = 0;
};

// --run-id: "0" (the default) = lock onto the first run heard; "random" = a fresh one.
void add_run_id_flag(Flags& flags);
int64_t run_id_from_flags(const Flags& flags);  // throws std::invalid_argument naming the text
std::string run_id_text(int64_t id);             // 16 hex digits, as the launcher prints it

}  // namespace davil
