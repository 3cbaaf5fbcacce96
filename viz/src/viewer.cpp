#include "aimpc/viz/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace aimpc::viz {
namespace {

Viewer* self(GLFWwindow* w) {
  return static_cast<Viewer*>(glfwGetWindowUserPointer(w));
}

}  // namespace

Viewer::Viewer(const mjModel* model, int follow_body, const std::string& title, int width,
               int height) {
  if (!glfwInit())
    throw std::runtime_error(
        "viewer: cannot initialize GLFW (no display? set DISPLAY or run under xvfb-run)");
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("viewer: cannot open a " + std::to_string(width) + "x" +
                             std::to_string(height) + " OpenGL window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);
  renderer_ = std::make_unique<SceneRenderer>(model, 64, 64, follow_body);
  scratch_ = mj_makeData(renderer_->model());
  mjv_defaultCamera(&camera_);
  mjv_defaultPerturb(&perturb_);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetCursorPosCallback(window_, onMove);
  glfwSetScrollCallback(window_, onScroll);
}

Viewer::~Viewer() {
  renderer_.reset();
  mj_deleteData(scratch_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Viewer::open() const {
  return window_ && !glfwWindowShouldClose(window_);
}

bool Viewer::takeStep() {
  return std::exchange(step_, false);
}
bool Viewer::takeReset() {
  return std::exchange(reset_, false);
}

void Viewer::poll() {
  glfwPollEvents();
}

bool Viewer::show(const mjData* d, const FrameAnnotations& a) {
  if (!open()) return false;
  const mjModel* m = renderer_->model();
  mj_copyData(scratch_, m, d);
  // the push of the mouse: MuJoCo's spring from the selected body to the mouse point
  perturbed_body_ = -1;
  if (perturb_.active && perturb_.select > 0) {
    mju_zero(scratch_->xfrc_applied, 6 * m->nbody);
    mjv_applyPerturbForce(m, scratch_, &perturb_);
    perturbed_body_ = perturb_.select;
    perturb_force_ =
        Eigen::Map<const Eigen::Vector3d>(scratch_->xfrc_applied + 6 * perturb_.select);
    perturb_torque_ =
        Eigen::Map<const Eigen::Vector3d>(scratch_->xfrc_applied + 6 * perturb_.select + 3);
  }
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  renderer_->renderWindow(scratch_, a, w, h, camera_moved_ ? &camera_ : nullptr, &perturb_);
  if (!camera_moved_) camera_ = renderer_->followCamera();
  glfwSwapBuffers(window_);
  ++frames_;
  glfwPollEvents();
  return open();
}

void Viewer::onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  Viewer* v = self(w);
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(w, GLFW_TRUE);
      break;
    case GLFW_KEY_SPACE:
      v->paused_ = !v->paused_;
      break;
    case GLFW_KEY_RIGHT:
      v->step_ = v->paused_;
      break;
    case GLFW_KEY_MINUS:
      v->speed_ = std::max(1.0 / 16.0, v->speed_ / 2.0);
      break;
    case GLFW_KEY_EQUAL:
      v->speed_ = std::min(1.0, v->speed_ * 2.0);
      break;
    case GLFW_KEY_BACKSPACE:
      v->reset_ = true;
      break;
    default:
      break;
  }
}

void Viewer::onButton(GLFWwindow* w, int button, int action, int mods) {
  Viewer* v = self(w);
  v->left_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v->right_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  // (not glfwGetCursorPos: on X11 it asks the server, which may be ahead of the event queue;
  // the position is the last motion event's)
  const mjModel* m = v->renderer_->model();
  if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS) {
    const double now = glfwGetTime();
    if (now - v->last_click_ < 0.3) {  // double-click: select the body under the mouse
      int width = 0, height = 0;
      glfwGetWindowSize(w, &width, &height);
      mjtNum point[3];
      int geom = -1, skin = -1;
      const int body =
          mjv_select(m, v->scratch_, &v->renderer_->option(), static_cast<mjtNum>(width) / height,
                     v->last_x_ / width, (height - v->last_y_) / height, &v->renderer_->scene(),
                     point, &geom, &skin);
      v->perturb_.select = body > 0 ? body : 0;
      if (body > 0) {
        mjtNum local[3], rel[3];
        mju_sub3(rel, point, v->scratch_->xpos + 3 * body);
        mju_mulMatTVec(local, v->scratch_->xmat + 9 * body, rel, 3, 3);
        mju_copy3(v->perturb_.localpos, local);
      }
    }
    v->last_click_ = now;
    if ((mods & GLFW_MOD_CONTROL) && v->perturb_.select > 0) {
      mjv_initPerturb(m, v->scratch_, &v->renderer_->scene(), &v->perturb_);
      v->perturb_.active = mjPERT_TRANSLATE;
    }
  }
  if (action == GLFW_RELEASE && button == GLFW_MOUSE_BUTTON_LEFT) v->perturb_.active = 0;
}

void Viewer::onMove(GLFWwindow* w, double x, double y) {
  Viewer* v = self(w);
  const double dx = x - v->last_x_, dy = y - v->last_y_;
  v->last_x_ = x;
  v->last_y_ = y;
  if (!v->left_ && !v->right_) return;
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  if (height <= 0) return;
  const mjModel* m = v->renderer_->model();
  if (v->perturb_.active) {
    mjv_movePerturb(m, v->scratch_, mjMOUSE_MOVE_V, dx / height, dy / height,
                    &v->renderer_->scene(), &v->perturb_);
    return;
  }
  v->camera_moved_ = true;
  const int action = v->right_ ? mjMOUSE_MOVE_V : mjMOUSE_ROTATE_V;
  mjv_moveCamera(m, action, dx / height, dy / height, &v->renderer_->scene(), &v->camera_);
}

void Viewer::onScroll(GLFWwindow* w, double, double dy) {
  Viewer* v = self(w);
  v->camera_moved_ = true;
  mjv_moveCamera(v->renderer_->model(), mjMOUSE_ZOOM, 0.0, -0.05 * dy, &v->renderer_->scene(),
                 &v->camera_);
}

}  // namespace aimpc::viz
