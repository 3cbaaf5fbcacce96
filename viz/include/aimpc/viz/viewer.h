// The live viewer (issue 13; `aimpc view`, `aimpc replay --view`): a GLFW window drawn with
// SceneRenderer and its overlay, with MuJoCo simulate's mouse conventions:
//   left drag: rotate the camera; right drag: move it; scroll: zoom; double-click: select a body
//   (and look at it); Ctrl + left drag on the selected body: push it (a spring to the mouse
//   point, MuJoCo's mjv_applyPerturbForce; applied in the world, never known to the controller);
//   space: pause / resume; right arrow: one step while paused; '-' / '=': slower / faster
//   (x1/16 .. x1 of real time); backspace: reset (the run starts again); Esc or q: quit.
// The camera starts as the video's follow camera and stays free once moved.
// Throws std::runtime_error when no window can be opened (no display: run it under xvfb-run).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "aimpc/viz/scene_renderer.h"

struct GLFWwindow;

namespace aimpc::viz {

class Viewer {
 public:
  Viewer(const mjModel* model, int follow_body, const std::string& title, int width = 960,
         int height = 720);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Draws d (kinematics current) with the overlay, swaps, polls the events. False once the
  // window was closed or quit was asked.
  bool show(const mjData* d, const FrameAnnotations& a);
  // Polls the events without drawing (while paused between frames).
  void poll();

  bool open() const;
  bool paused() const { return paused_; }
  // True once per right-arrow press while paused.
  bool takeStep();
  bool takeReset();
  double speed() const { return speed_; }  // the fraction of real time, in [1/16, 1]
  // The push of the mouse on the selected body from the last show() [N, N m, world at its COM];
  // body -1 when none.
  int perturbedBody() const { return perturbed_body_; }
  const Eigen::Vector3d& perturbForce() const { return perturb_force_; }
  const Eigen::Vector3d& perturbTorque() const { return perturb_torque_; }
  long frames() const { return frames_; }

 private:
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onButton(GLFWwindow* w, int button, int action, int mods);
  static void onMove(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);

  GLFWwindow* window_ = nullptr;
  std::unique_ptr<SceneRenderer> renderer_;
  mjData* scratch_ = nullptr;  // the drawn data, for selection and the perturbation
  mjvCamera camera_;
  mjvPerturb perturb_;
  bool camera_moved_ = false, paused_ = false, step_ = false, reset_ = false;
  bool left_ = false, right_ = false;
  double last_x_ = 0.0, last_y_ = 0.0, last_click_ = -1.0, speed_ = 1.0;
  int perturbed_body_ = -1;
  Eigen::Vector3d perturb_force_ = Eigen::Vector3d::Zero(),
                  perturb_torque_ = Eigen::Vector3d::Zero();
  long frames_ = 0;
};

}  // namespace aimpc::viz
