// Drawing a scene with MuJoCo's own renderer, one frame at a time: the in-process renders
// (render_episode) and the bus viewer (viewer) share it, so their frames of one state agree.
// An OpenGL context through GLFW: a window, or an invisible one for off-screen frames (under
// xvfb-run where there is no display).
#pragma once
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

struct GLFWwindow;

namespace davil {

struct ViewCamera {
  double azimuth = 150, elevation = -25, distance = 1.9;
  double lookat[3] = {0.45, 0.0, 0.35};
};

class SceneView {
 public:
  // Throws std::runtime_error when no OpenGL context can be made (no display).
  SceneView(int width, int height, bool visible, const std::string& title = "DA-VIL");
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // A model to draw (again when the object changes): makes MuJoCo's scene and GPU context.
  void use_model(const mjModel* m);
  // One frame of d: the scene, the path (small spheres, e.g. the object's reference), then the
  // texts in the top-left and bottom-left corners (empty: none).
  void draw(const mjModel* m, mjData* d, const std::vector<Eigen::Vector3d>& path, const std::string& top_left,
            const std::string& bottom_left);
  // The frame just drawn, 8-bit RGB, top row first.
  std::vector<unsigned char> pixels();
  // Window mode: shows the frame (at the display's rate with vsync); false once it is closed.
  bool present();
  int width() const { return viewport_.width; }
  int height() const { return viewport_.height; }
  ViewCamera& camera() { return camera_; }

 private:
  GLFWwindow* window_ = nullptr;
  bool visible_;
  int w_, h_;
  bool have_model_ = false;
  mjvCamera cam_;
  mjvOption opt_;
  mjvScene scn_;
  mjrContext con_;
  mjrRect viewport_{0, 0, 0, 0};
  ViewCamera camera_;
};

}  // namespace davil
