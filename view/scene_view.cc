#include "view/scene_view.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <stdexcept>

namespace davil {

SceneView::SceneView(int width, int height, bool visible, const std::string& title) : visible_(visible), w_(width), h_(height) {
  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (no display? run under xvfb-run)");
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL context (no display? run under xvfb-run)");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);  // the display's rate: a window never draws faster than it can show
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjv_defaultScene(&scn_);
  mjr_defaultContext(&con_);
}

SceneView::~SceneView() {
  if (have_model_) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
  }
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void SceneView::use_model(const mjModel* m) {
  if (have_model_) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
  }
  mjv_makeScene(m, &scn_, 4000);
  mjr_makeContext(m, &con_, mjFONTSCALE_100);
  have_model_ = true;
  mjr_setBuffer(visible_ ? mjFB_WINDOW : mjFB_OFFSCREEN, &con_);
  if (visible_) {
    glfwGetFramebufferSize(window_, &viewport_.width, &viewport_.height);
  } else {
    viewport_ = {0, 0, std::min(w_, con_.offWidth), std::min(h_, con_.offHeight)};
  }
}

void SceneView::draw(const mjModel* m, mjData* d, const std::vector<Eigen::Vector3d>& path, const std::string& top_left,
                     const std::string& bottom_left) {
  if (!have_model_) use_model(m);
  if (visible_) glfwGetFramebufferSize(window_, &viewport_.width, &viewport_.height);
  cam_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam_.lookat[i] = camera_.lookat[i];
  cam_.distance = camera_.distance;
  cam_.azimuth = camera_.azimuth;
  cam_.elevation = camera_.elevation;
  mjv_updateScene(m, d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  // The path as small orange spheres, added after MuJoCo's own geoms while room is left.
  const mjtNum size[3] = {0.006, 0.006, 0.006};
  const float rgba[4] = {1.0f, 0.55f, 0.1f, 0.9f};
  for (const Eigen::Vector3d& p : path) {
    if (scn_.ngeom >= scn_.maxgeom) break;
    const mjtNum pos[3] = {p.x(), p.y(), p.z()};
    mjv_initGeom(&scn_.geoms[scn_.ngeom++], mjGEOM_SPHERE, size, pos, nullptr, rgba);
  }
  mjr_render(viewport_, &scn_, &con_);
  if (!top_left.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport_, top_left.c_str(), nullptr, &con_);
  if (!bottom_left.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport_, bottom_left.c_str(), nullptr, &con_);
}

std::vector<unsigned char> SceneView::pixels() {
  std::vector<unsigned char> rgb(size_t(viewport_.width) * viewport_.height * 3), out(rgb.size());
  mjr_readPixels(rgb.data(), nullptr, viewport_, &con_);
  const size_t row = size_t(viewport_.width) * 3;
  for (int y = 0; y < viewport_.height; ++y)  // OpenGL's first row is the bottom one
    std::copy(rgb.begin() + long(size_t(viewport_.height - 1 - y) * row), rgb.begin() + long(size_t(viewport_.height - y) * row),
              out.begin() + long(size_t(y) * row));
  return out;
}

bool SceneView::present() {
  if (!visible_) return true;
  glfwSwapBuffers(window_);
  glfwPollEvents();
  return !glfwWindowShouldClose(window_);
}

}  // namespace davil
