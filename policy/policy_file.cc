#include "policy/policy_file.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace davil::rl {

uint64_t fnv1a(const void* data, size_t n, uint64_t h) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex64(uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)v);
  return b;
}

namespace {

constexpr const char* kMagic = "davil-policy 1";

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += " " + std::to_string(x);
  return s;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// Parameters in file order, with the normaliser (and the optimiser for a checkpoint).
std::vector<std::pair<double*, Eigen::Index>> blocks(PolicyFile& f) {
  std::vector<std::pair<double*, Eigen::Index>> b;
  b.push_back({f.norm.mean.data(), f.norm.mean.size()});
  b.push_back({f.norm.var.data(), f.norm.var.size()});
  b.push_back({&f.norm.count, 1});
  for (const ParamRef& p : f.net.params()) b.push_back({p.value, p.size});
  if (f.kind == "checkpoint") {
    b.push_back({reinterpret_cast<double*>(&f.adam.t), 1});  // int64 stored bit for bit
    b.push_back({f.adam.m.data(), f.adam.m.size()});
    b.push_back({f.adam.v.data(), f.adam.v.size()});
  }
  return b;
}

[[noreturn]] void bad(const std::string& path, const std::string& why) {
  throw std::runtime_error("policy file '" + path + "': " + why);
}

std::vector<int> ints(std::istringstream& in) {
  std::vector<int> v;
  int x;
  while (in >> x) v.push_back(x);
  return v;
}

}  // namespace

void save_policy_file(const std::string& path, PolicyFile& f) {
  if (f.kind == "checkpoint" && f.adam.m.size() != f.net.num_params()) {
    f.adam.m = Eigen::VectorXd::Zero(f.net.num_params());
    f.adam.v = Eigen::VectorXd::Zero(f.net.num_params());
  }
  std::ostringstream h;
  h << kMagic << "\n";
  h << "kind " << f.kind << "\n";
  h << "obs_dim " << f.shape.obs_dim << "\n";
  h << "extractor" << join(f.shape.extractor) << "\n";
  h << "head" << join(f.shape.head) << "\n";
  h << "bins" << join(f.shape.bins) << "\n";
  for (size_t a = 0; a < f.bin_values.size(); ++a) {
    h << "bin_values " << a;
    for (double v : f.bin_values[a]) h << " " << num(v);
    h << "\n";
  }
  h << "rate_hz " << num(f.rate_hz) << "\n";
  h << "config_hash " << hex64(fnv1a(f.config_text.data(), f.config_text.size())) << "\n";
  int lines = 0;
  for (char c : f.config_text) lines += c == '\n';
  if (!f.config_text.empty() && f.config_text.back() != '\n') f.config_text += '\n', ++lines;
  h << "config " << lines << "\n" << f.config_text;
  for (const auto& [k, v] : f.meta) {
    if (k.find_first_of(" \n") != std::string::npos || v.find('\n') != std::string::npos)
      throw std::runtime_error("policy file meta '" + k + "' must be one word and one line");
    h << "meta " << k << " " << v << "\n";
  }
  auto b = blocks(f);
  Eigen::Index n = 0;
  for (auto& [p, s] : b) n += s;
  h << "data " << n << "\n";
  std::string bytes = h.str();
  for (auto& [p, s] : b) bytes.append(reinterpret_cast<const char*>(p), size_t(s) * sizeof(double));
  uint64_t sum = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write policy file '" + tmp + "'");
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) throw std::runtime_error("writing policy file '" + tmp + "' failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
}

PolicyFile load_policy_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad(path, "cannot open it");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (all.compare(0, std::strlen(kMagic), kMagic) != 0 || all.size() <= std::strlen(kMagic) || all[std::strlen(kMagic)] != '\n')
    bad(path, "not a DA-VIL policy file of format 1 (it does not start with '" + std::string(kMagic) + "')");
  PolicyFile f;
  size_t pos = std::strlen(kMagic) + 1;
  auto next_line = [&](std::string* line) {
    size_t e = all.find('\n', pos);
    if (e == std::string::npos) bad(path, "truncated header");
    *line = all.substr(pos, e - pos);
    pos = e + 1;
  };
  std::string line, hash;
  long long data_n = -1;
  bool have_rate = false;
  while (data_n < 0) {
    next_line(&line);
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "kind") {
      ls >> f.kind;
      if (f.kind != "policy" && f.kind != "checkpoint") bad(path, "unknown kind '" + f.kind + "'");
    } else if (key == "obs_dim") {
      ls >> f.shape.obs_dim;
    } else if (key == "extractor") {
      f.shape.extractor = ints(ls);
    } else if (key == "head") {
      f.shape.head = ints(ls);
    } else if (key == "bins") {
      f.shape.bins = ints(ls);
    } else if (key == "bin_values") {
      size_t a;
      ls >> a;
      if (a != f.bin_values.size()) bad(path, "bin_values lines out of order");
      std::vector<double> v;
      double x;
      while (ls >> x) v.push_back(x);
      f.bin_values.push_back(v);
    } else if (key == "rate_hz") {
      have_rate = bool(ls >> f.rate_hz);
    } else if (key == "config_hash") {
      ls >> hash;
    } else if (key == "config") {
      int n = -1;
      ls >> n;
      if (n < 0) bad(path, "bad config line count");
      for (int i = 0; i < n; ++i) {
        next_line(&line);
        f.config_text += line + "\n";
      }
    } else if (key == "meta") {
      std::string k, v;
      ls >> k;
      std::getline(ls >> std::ws, v);
      f.meta[k] = v;
    } else if (key == "data") {
      if (!(ls >> data_n) || data_n < 0) bad(path, "bad data count");
    } else {
      bad(path, "unknown header line '" + line + "'");
    }
  }
  if (f.shape.obs_dim <= 0 || f.shape.extractor.empty() || f.shape.head.empty() || f.shape.bins.empty() || !have_rate)
    bad(path, "the header lacks the network shape or the rate");
  if (f.bin_values.size() != f.shape.bins.size()) bad(path, "bin_values do not match bins");
  for (size_t a = 0; a < f.bin_values.size(); ++a)
    if (int(f.bin_values[a].size()) != f.shape.bins[a]) bad(path, "bin_values of axis " + std::to_string(a) + " do not match bins");
  if (hash != hex64(fnv1a(f.config_text.data(), f.config_text.size())))
    bad(path, "config_hash " + hash + " does not match the config it holds");
  f.norm = RunningNorm(f.shape.obs_dim);
  f.net = ActorCritic(f.shape, 0);
  if (f.kind == "checkpoint") {
    f.adam.m = Eigen::VectorXd::Zero(f.net.num_params());
    f.adam.v = Eigen::VectorXd::Zero(f.net.num_params());
  }
  auto b = blocks(f);
  long long n = 0;
  for (auto& [p, s] : b) n += s;
  if (n != data_n) bad(path, "header says " + std::to_string(data_n) + " parameters, the shape needs " + std::to_string(n));
  const size_t need = pos + size_t(n) * sizeof(double) + sizeof(uint64_t);
  if (all.size() < need)
    bad(path, "truncated: " + std::to_string(all.size()) + " bytes, the header needs " + std::to_string(need));
  if (all.size() > need) bad(path, std::to_string(all.size() - need) + " unexpected bytes after the checksum");
  uint64_t sum;
  std::memcpy(&sum, all.data() + pos + size_t(n) * sizeof(double), sizeof sum);
  if (sum != fnv1a(all.data(), pos + size_t(n) * sizeof(double))) bad(path, "checksum mismatch (the file is damaged)");
  const char* d = all.data() + pos;
  for (auto& [p, s] : b) {
    std::memcpy(p, d, size_t(s) * sizeof(double));
    d += size_t(s) * sizeof(double);
  }
  if (!f.norm.mean.allFinite() || !f.norm.var.allFinite() || (f.norm.var.array() < 0).any())
    bad(path, "the observation normaliser is not finite");
  for (const ParamRef& p : f.net.params())
    if (!Eigen::Map<const Eigen::VectorXd>(p.value, p.size).allFinite()) bad(path, "a network parameter is not finite");
  return f;
}

}  // namespace davil::rl
