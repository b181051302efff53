#include "trajectory/grasp_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#ifndef DAVIL_MODELS_DIR
#define DAVIL_MODELS_DIR "models"
#endif

namespace davil {

std::string GraspTable::default_path() {
  const char* env = std::getenv("DAVIL_MODELS_DIR");
  return std::string(env && *env ? env : DAVIL_MODELS_DIR) + "/grasps.txt";
}

GraspTable GraspTable::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open grasp table '" + path + "'");
  GraspTable t;
  // Halves of pairs seen so far: object -> index -> (left?, right?)
  std::map<std::string, std::map<int, std::pair<bool, bool>>> seen;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::string object, side;
    int index;
    double v[7];
    if (!(ls >> object)) continue;  // blank or comment
    auto fail = [&](const std::string& why) {
      return std::runtime_error(path + ":" + std::to_string(n) + ": " + why);
    };
    if (!(ls >> index >> side)) throw fail("expected: object pair side x y z qw qx qy qz");
    for (double& x : v)
      if (!(ls >> x) || !std::isfinite(x)) throw fail("expected 7 finite numbers after the side");
    std::string extra;
    if (ls >> extra) throw fail("unexpected text '" + extra + "'");
    if (side != "left" && side != "right") throw fail("side must be left or right, not '" + side + "'");
    if (index < 0 || index > 1000) throw fail("pair index out of range");
    double qn = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (std::abs(qn - 1.0) > 1e-6) throw fail("quaternion is not unit length");
    auto& pairs = t.pairs_[object];
    if (int(pairs.size()) <= index) pairs.resize(index + 1);
    auto& s = seen[object][index];
    if (side == "left") {
      pairs[index].left = Pose::from7(v);
      s.first = true;
    } else {
      pairs[index].right = Pose::from7(v);
      s.second = true;
    }
  }
  for (auto& [object, pairs] : t.pairs_)
    for (size_t i = 0; i < pairs.size(); ++i) {
      auto s = seen[object][int(i)];
      if (!s.first || !s.second)
        throw std::runtime_error(path + ": " + object + " pair " + std::to_string(i) + " lacks its " +
                                 (s.first ? "right" : "left") + " grasp");
    }
  return t;
}

std::vector<std::string> GraspTable::objects() const {
  std::vector<std::string> o;
  for (const auto& kv : pairs_) o.push_back(kv.first);
  return o;
}

const std::vector<GraspPair>& GraspTable::pairs(const std::string& object) const {
  auto it = pairs_.find(object);
  if (it == pairs_.end()) {
    std::string valid;
    for (const auto& kv : pairs_) valid += (valid.empty() ? "" : ", ") + kv.first;
    throw std::invalid_argument("unknown object '" + object + "': valid objects are " + valid);
  }
  return it->second;
}

const GraspPair& GraspTable::pair(const std::string& object, int index) const {
  const auto& p = pairs(object);
  if (index < 0 || index >= int(p.size()))
    throw std::invalid_argument("object '" + object + "' has grasp pairs 0.." + std::to_string(p.size() - 1) +
                                ", not " + std::to_string(index));
  return p[index];
}

}  // namespace davil
