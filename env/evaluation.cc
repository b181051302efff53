#include "env/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "policy/policy_file.h"

namespace davil {

namespace {
const std::vector<std::string> kObjects = {"chair", "monitor", "laptop", "stockpot", "stool", "crate"};  // Table I's order
const std::vector<double> kMasses = {0.5, 1.0, 2.5, 5.0};
const std::vector<std::string> kIdealMethods = {"ours", "oic", "ic", "rl+ic", "ours-no-ema", "best-fixed", "ic-osc"};
const std::vector<std::string> kRealMethods = {"ours", "oic", "best-fixed", "ic"};
const std::vector<std::string> kAllObjectMethods = {"ours-all", "ours-no-ema-all", "rl+ic-all"};

std::string file_checksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("evaluation: policy file '" + path + "' is missing (train it: tools/train_all.sh)");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)rl::fnv1a(bytes.data(), bytes.size()));
  return buf;
}

// results/landscape/best_fixed_k.csv: condition,object,k_x..k_psi,...
std::map<std::string, Vector6d> read_best_fixed(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("evaluation: best fixed K table '" + path + "' is missing (tools/landscape.sh)");
  std::map<std::string, Vector6d> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 1 || line.empty()) continue;
    std::stringstream ss(line);
    std::string cond, obj, cell;
    std::getline(ss, cond, ',');
    std::getline(ss, obj, ',');
    Vector6d k;
    for (int i = 0; i < 6; ++i) {
      if (!std::getline(ss, cell, ',')) throw std::runtime_error(path + " line " + std::to_string(n) + ": too few columns");
      char* end = nullptr;
      k[i] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(k[i]) || k[i] < 0)
        throw std::runtime_error(path + " line " + std::to_string(n) + ": bad stiffness '" + cell + "'");
    }
    out[cond + "|" + obj] = k;
  }
  return out;
}
}  // namespace

std::string EvalEpisode::key() const {
  EpisodeRow r;
  r.method = method;
  r.object = object;
  r.mass = mass;
  r.condition = condition;
  r.seed = seed;
  r.grasp = grasp;
  return r.key();
}

std::string Protocol::method_key(const std::string& method, const std::string& condition, const std::string& object) const {
  return method + "|" + condition + "|" + object;
}

Protocol::Protocol(const ProtocolOptions& options) : options_(options) {
  if (options.goals < 1 || options.real_goals < 0 || options.real_goals > options.goals)
    throw std::invalid_argument("evaluation: need goals >= 1 and 0 <= real goals <= goals");
  const std::string root = options.root.empty() ? "." : options.root;
  const auto best = read_best_fixed(root + "/results/landscape/best_fixed_k.csv");
  std::vector<std::string> objects = options.objects.empty() ? kObjects : options.objects;
  std::vector<double> masses = options.masses.empty() ? kMasses : options.masses;
  for (const auto& o : objects)
    if (std::find(kObjects.begin(), kObjects.end(), o) == kObjects.end())
      throw std::invalid_argument("evaluation: unknown object '" + o + "' (chair, monitor, laptop, stockpot, stool, crate)");
  for (double m : masses)
    if (std::find(kMasses.begin(), kMasses.end(), m) == kMasses.end())
      throw std::invalid_argument("evaluation: mass " + std::to_string(m) + " kg is not one of 0.5, 1, 2.5, 5");
  std::ostringstream fp;
  fp << "protocol 1\ngoals " << options.goals << "\nreal_goals " << options.real_goals << "\nfirst_seed "
     << options.first_seed << "\nobjects";
  for (const auto& o : objects) fp << " " << o;
  fp << "\nmasses";
  for (double m : masses) fp << " " << m;
  fp << "\n";
  auto add = [&](const std::string& method, const std::string& cond, const std::string& obj) {
    EvalMethod m;
    const std::string base = method.size() > 4 && method.compare(method.size() - 4, 4, "-all") == 0
                                 ? method.substr(0, method.size() - 4)
                                 : method;
    const std::string policy_obj = base == method ? obj : "all";
    if (base == "ours" || base == "ours-no-ema" || base == "rl+ic") {
      m.source = StiffnessSourceKind::kPolicy;
      m.law = base == "rl+ic" ? "ic" : "qp";
      const std::string stem = base == "rl+ic" ? "rl-ic" : base;
      m.policy = "policies/" + cond + "/" + stem + "_" + policy_obj + ".bin";
    } else if (method == "oic") {
      m.source = StiffnessSourceKind::kUniform;
    } else if (method == "ic" || method == "ic-osc") {
      m.law = method;
      m.k = default_stiffness();
    } else if (method == "best-fixed") {
      auto it = best.find(cond + "|" + obj);
      if (it == best.end()) throw std::runtime_error("evaluation: no best fixed K for " + cond + " " + obj);
      m.k = it->second;
    } else {
      throw std::logic_error("evaluation: unknown method " + method);
    }
    std::ostringstream line;
    line << cond << " " << obj << " " << method << " law " << m.law << " ";
    if (m.source == StiffnessSourceKind::kPolicy)
      line << "policy " << m.policy << " " << file_checksum(root + "/" + m.policy);
    else if (m.source == StiffnessSourceKind::kUniform)
      line << "uniform";
    else
      line << "k " << m.k.transpose();
    m.fingerprint = line.str();
    fp << m.fingerprint << "\n";
    methods_[method_key(method, cond, obj)] = m;
  };
  for (const auto& o : objects) {
    for (const auto& m : kIdealMethods) add(m, "ideal", o);
    for (const auto& m : kAllObjectMethods) add(m, "ideal", o);
    if (options.real_goals > 0)
      for (const auto& m : kRealMethods) add(m, "real", o);
  }
  fingerprint_ = fp.str();
  for (int g = 0; g < options.goals; ++g)
    for (const auto& o : objects)
      for (double mass : masses)
        for (const char* cond : {"ideal", "real"}) {
          std::vector<std::string> methods;
          if (std::string(cond) == "ideal") {
            methods = kIdealMethods;
            if (mass == 1.0)
              for (const auto& m : kAllObjectMethods) methods.push_back(m);
          } else if (g < options.real_goals) {
            methods = kRealMethods;
          }
          for (const auto& m : methods) {
            EvalEpisode e;
            e.index = episodes_.size();
            e.method = m;
            e.object = o;
            e.condition = cond;
            e.mass = mass;
            e.seed = options.first_seed + g;
            index_[e.key()] = e.index;
            episodes_.push_back(e);
          }
        }
}

const EvalMethod& Protocol::method(const EvalEpisode& e) const {
  auto it = methods_.find(method_key(e.method, e.condition, e.object));
  if (it == methods_.end()) throw std::logic_error("evaluation: no method " + e.method + " for " + e.condition + " " + e.object);
  return it->second;
}

std::vector<EvalEpisode> Protocol::shard(int i, int n) const {
  if (n < 1 || i < 0 || i >= n) throw std::invalid_argument("evaluation: shard " + std::to_string(i + 1) + " of " + std::to_string(n));
  std::vector<EvalEpisode> out;
  for (size_t j = size_t(i); j < episodes_.size(); j += size_t(n)) out.push_back(episodes_[j]);
  return out;
}

long Protocol::index_of(const EpisodeRow& row) const {
  auto it = index_.find(row.key());
  return it == index_.end() ? -1 : long(it->second);
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 1 || i > n)
    throw std::invalid_argument("--shard: '" + text + "' is not I/N with 1 <= I <= N (e.g. 1/2)");
  return {i - 1, n};
}

bool same_result(EpisodeRow a, EpisodeRow b) {
  a.wall_s = b.wall_s = 0;
  return to_csv(a) == to_csv(b);
}

std::vector<EpisodeRow> merge_episode_rows(const Protocol& protocol, const std::vector<std::vector<EpisodeRow>>& inputs,
                                           size_t* missing) {
  std::vector<EpisodeRow> slot(protocol.episodes().size());
  std::vector<char> have(slot.size(), 0);
  for (const auto& rows : inputs)
    for (const auto& r : rows) {
      const long i = protocol.index_of(r);
      if (i < 0) throw std::runtime_error("merge: episode " + r.key() + " is not part of this protocol");
      if (have[size_t(i)]) {
        if (!same_result(slot[size_t(i)], r))
          throw std::runtime_error("merge: episode " + r.key() + " appears twice with different results:\n  " +
                                   to_csv(slot[size_t(i)]) + "\n  " + to_csv(r));
        continue;
      }
      slot[size_t(i)] = r;
      have[size_t(i)] = 1;
    }
  std::vector<EpisodeRow> out;
  size_t miss = 0;
  for (size_t i = 0; i < slot.size(); ++i)
    if (have[i]) out.push_back(slot[i]);
    else ++miss;
  if (missing) *missing = miss;
  return out;
}

}  // namespace davil
