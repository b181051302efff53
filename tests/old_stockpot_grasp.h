// A models directory like the default one but for the stockpot's right hand, which keeps the
// grasp orientation it had before its half turn (models/grasps.txt: TOP_X, as the left hand).
// That grasp turns the right wrist onto its position limit on the carry; the tests that show
// the braking bounds and the grasp posture holding such a joint use it.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim_server/scene.h"

namespace davil {

class OldStockpotGraspModels {
 public:
  OldStockpotGraspModels() {
    namespace fs = std::filesystem;
    const fs::path from = default_models_dir();
    char tmpl[] = "/tmp/davil_old_pot_grasp_XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
    for (const auto& e : fs::directory_iterator(from))
      if (e.path().filename() != "grasps.txt") fs::create_symlink(fs::absolute(e.path()), dir_ / e.path().filename());
    std::ifstream in(from / "grasps.txt");
    std::string line, text;
    std::map<std::string, std::string> left_q;  // pair -> the left hand's quaternion
    int changed = 0;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string object, pair, side, x, y, z, q[4];
      if (ls >> object >> pair >> side >> x >> y >> z >> q[0] >> q[1] >> q[2] >> q[3] && object == "stockpot") {
        const std::string quat = q[0] + " " + q[1] + " " + q[2] + " " + q[3];
        if (side == "left") left_q[pair] = quat;
        if (side == "right" && left_q.count(pair)) {
          line = object + " " + pair + " right " + x + " " + y + " " + z + " " + left_q[pair];
          ++changed;
        }
      }
      text += line + "\n";
    }
    if (changed == 0) throw std::runtime_error("no stockpot right-hand grasp in " + (from / "grasps.txt").string());
    std::ofstream(dir_ / "grasps.txt") << text;
  }
  ~OldStockpotGraspModels() { std::filesystem::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace davil
