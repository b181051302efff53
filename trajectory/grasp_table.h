// GraspTable: the grasp pairs of every object, read from models/grasps.txt. A grasp pair is the
// tool-point pose of the left and of the right hand in the object frame; it stays fixed while
// the object is held, so end-effector references follow from the object reference.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "robot/pose.h"

namespace davil {

struct GraspPair {
  Pose left, right;
  double width() const { return (left.p - right.p).norm(); }  // W_G: distance between the grasps
};

class GraspTable {
 public:
  // Throws std::runtime_error naming the file and line for a missing file or a malformed line.
  static GraspTable load(const std::string& path);
  static std::string default_path();  // <models dir>/grasps.txt

  std::vector<std::string> objects() const;
  // Throws std::invalid_argument naming the valid objects, or the valid pair indices.
  const std::vector<GraspPair>& pairs(const std::string& object) const;
  const GraspPair& pair(const std::string& object, int index) const;

 private:
  std::map<std::string, std::vector<GraspPair>> pairs_;
};

}  // namespace davil
