#include "aimpc/viz/run_video.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace aimpc::viz {

OverlayState overlayState(const sim::EpisodeTick& tick, const sim::World& world,
                          const control::WholeBodyController& controller) {
  const control::ControllerDiagnostics& d = controller.diagnostics();
  OverlayState s;
  s.time = tick.time;
  s.task_time = tick.task_time;
  s.mode = control::toString(controller.mode());
  s.safety = control::toString(controller.safety().action());
  s.tilt_deg = tick.tilt_deg;
  s.door = world.hasDoor() && d.door;
  s.door_desired_deg = d.door_desired * 180.0 / M_PI;
  s.door_estimated_deg = d.door_estimated * 180.0 / M_PI;
  s.door_true_deg = tick.door_deg;
  s.lift = controller.config().task.task == control::TaskType::kLift;
  s.height_reference = d.ee_reference.z();
  s.height = tick.ee.z();
  s.ee = tick.ee;
  if (world.grasped()) s.force = world.graspForce();
  return s;
}

int followBody(const mjModel* m, const sim::RobotSpec& robot) {
  int body = robot.base_body.empty() ? -1 : mj_name2id(m, mjOBJ_BODY, robot.base_body.c_str());
  if (body < 0) {
    const int site = mj_name2id(m, mjOBJ_SITE, robot.grasp_frame.c_str());
    body = site >= 0 ? m->site_bodyid[site] : -1;
  }
  return body;
}

RunVideo::RunVideo(const VideoSettings& settings, const sim::RobotSpec& robot)
    : settings_(settings),
      robot_(robot),
      writer_(settings.path, settings.width, settings.height, settings.fps) {}

void RunVideo::tick(const sim::EpisodeTick& tick, sim::World& world,
                    const control::WholeBodyController& controller) {
  if (!error_.empty() || tick.time + 1e-9 < next_frame_ / settings_.fps) return;
  ++next_frame_;
  try {
    const auto start = std::chrono::steady_clock::now();
    if (!renderer_)
      renderer_ = std::make_unique<SceneRenderer>(world.model(), settings_.width, settings_.height,
                                                  followBody(world.model(), robot_));
    renderer_->renderOffscreen(world.data(), annotations(overlayState(tick, world, controller)),
                               rgb_);
    render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writer_.write(rgb_);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void RunVideo::close() {
  if (!error_.empty()) {
    writer_.close();  // ends ffmpeg; the part file is removed below
    std::remove((settings_.path + ".part.mp4").c_str());
    std::remove(settings_.path.c_str());
    throw std::runtime_error(error_);
  }
  writer_.close();
}

}  // namespace aimpc::viz
