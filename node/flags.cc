#include "node/flags.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace davil {
namespace {

// The spellings a boolean flag accepts; false for anything else.
bool bool_value(const std::string& v, bool* out) {
  if (v == "true" || v == "1" || v == "yes") return *out = true, true;
  if (v == "false" || v == "0" || v == "no") return *out = false, true;
  return false;
}

}  // namespace

Flags::Flags(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {
  add_bool("help", "show this help and exit");
}

void Flags::add(const std::string& name, const std::string& def, const std::string& help) {
  flags_[name] = Flag{def, def, help, false};
  order_.push_back(name);
}

void Flags::add_bool(const std::string& name, const std::string& help) {
  flags_[name] = Flag{"false", "false", help, true};
  order_.push_back(name);
}

std::string Flags::usage() const {
  std::ostringstream os;
  os << "usage: " << program_ << " [flags]\n" << summary_ << "\n\nflags:\n";
  for (const auto& n : order_) {
    const Flag& f = flags_.at(n);
    os << "  --" << n;
    if (!f.is_bool) os << " <" << (f.def.empty() ? "value" : f.def) << ">";
    os << "\n      " << f.help << "\n";
  }
  return os.str();
}

bool Flags::parse(int argc, char** argv, int* exit_code) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) {
      std::fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", program_.c_str(), a.c_str());
      *exit_code = 2;
      return false;
    }
    std::string name = a.substr(2), value;
    bool has_value = false;
    size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    auto it = flags_.find(name);
    if (it == flags_.end()) {
      std::fprintf(stderr, "%s: unknown flag --%s (see --help)\n", program_.c_str(), name.c_str());
      *exit_code = 2;
      return false;
    }
    if (it->second.is_bool) {
      bool ignored;
      if (has_value && !bool_value(value, &ignored)) {
        std::fprintf(stderr, "%s: flag --%s takes no value or one of true, false, 1, 0, yes, no; got '%s'\n",
                     program_.c_str(), name.c_str(), value.c_str());
        *exit_code = 2;
        return false;
      }
      it->second.value = has_value ? value : "true";
      continue;
    }
    if (!has_value) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: flag --%s needs a value\n", program_.c_str(), name.c_str());
        *exit_code = 2;
        return false;
      }
      value = argv[++i];
    }
    it->second.value = value;
  }
  if (on("help")) {
    std::printf("%s", usage().c_str());
    *exit_code = 0;
    return false;
  }
  return true;
}

std::string Flags::str(const std::string& name) const { return flags_.at(name).value; }

double Flags::num(const std::string& name) const {
  const std::string& v = str(name);
  size_t pos = 0;
  double d = 0;
  try {
    d = std::stod(v, &pos);
  } catch (...) {
    pos = 0;
  }
  if (pos != v.size() || v.empty() || !std::isfinite(d))
    throw std::invalid_argument("flag --" + name + ": '" + v + "' is not a finite number");
  return d;
}

int64_t Flags::integer(const std::string& name) const {
  const std::string& v = str(name);
  size_t pos = 0;
  long long d = 0;
  try {
    d = std::stoll(v, &pos);
  } catch (...) {
    pos = 0;
  }
  if (pos != v.size() || v.empty()) throw std::invalid_argument("flag --" + name + ": '" + v + "' is not an integer");
  return d;
}

double Flags::num(const std::string& name, double lo, double hi) const {
  double d = num(name);
  if (d < lo || d > hi) {
    std::ostringstream os;
    os << "flag --" << name << ": " << d << " is outside " << lo << ".." << hi;
    throw std::invalid_argument(os.str());
  }
  return d;
}

int64_t Flags::integer(const std::string& name, int64_t lo, int64_t hi) const {
  int64_t d = integer(name);
  if (d < lo || d > hi)
    throw std::invalid_argument("flag --" + name + ": " + std::to_string(d) + " is outside " + std::to_string(lo) +
                                ".." + std::to_string(hi));
  return d;
}

bool Flags::on(const std::string& name) const {
  bool v = false;
  bool_value(str(name), &v);  // parse() lets no other value through
  return v;
}

bool Flags::on_off(const std::string& name) const {
  const std::string v = str(name);
  if (v == "on") return true;
  if (v == "off") return false;
  throw std::invalid_argument("--" + name + " '" + v + "': choose on or off");
}

}  // namespace davil
