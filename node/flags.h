// Command-line flags for the process mains: "--name value" or "--name=value", boolean flags
// without a value, "--help" prints every flag with its default. Unknown flags and malformed
// numbers are errors that name the flag.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace davil {

class Flags {
 public:
  Flags(std::string program, std::string summary);
  void add(const std::string& name, const std::string& def, const std::string& help);
  void add_bool(const std::string& name, const std::string& help);
  // Returns false if the program should exit (help shown: code 0, or an error: code 2).
  bool parse(int argc, char** argv, int* exit_code);

  std::string str(const std::string& name) const;
  double num(const std::string& name) const;   // throws std::invalid_argument naming the flag
  double num(const std::string& name, double lo, double hi) const;  // and within [lo, hi]
  int64_t integer(const std::string& name) const;
  int64_t integer(const std::string& name, int64_t lo, int64_t hi) const;  // and within [lo, hi]
  bool on(const std::string& name) const;
  // A switch written out, "on" or "off"; throws std::invalid_argument naming the flag and value.
  bool on_off(const std::string& name) const;
  std::string usage() const;

 private:
  struct Flag {
    std::string value, def, help;
    bool is_bool = false;
  };
  std::string program_, summary_;
  std::map<std::string, Flag> flags_;
  std::vector<std::string> order_;
};

}  // namespace davil
