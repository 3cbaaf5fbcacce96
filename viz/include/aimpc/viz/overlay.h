// The text and the force arrow drawn over every frame of the video, the replay and the viewer
// (issue 13), from the same few values whether they come from a running episode or a log row.
#pragma once

#include <Eigen/Core>
#include <string>

#include "aimpc/viz/scene_renderer.h"

namespace aimpc::viz {

struct OverlayState {
  double time = 0.0, task_time = 0.0;  // [s]
  std::string mode, safety;            // the controller's mode and safety action
  double tilt_deg = 0.0;               // [deg]
  bool door = false;                   // door angles [deg]: desired, estimated (EKF), true
  double door_desired_deg = 0.0, door_estimated_deg = 0.0, door_true_deg = 0.0;
  bool lift = false;  // grasp-point height [m]: reference, true
  double height_reference = 0.0, height = 0.0;
  Eigen::Vector3d ee = Eigen::Vector3d::Zero();     // true grasp point [m, world]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // interaction force at it [N, world]
  std::string note;  // an extra line (the viewer's "paused", "x0.25")
};

// Titles and values of the overlay's lines, and the force arrow at the grasp point.
FrameAnnotations annotations(const OverlayState& s);

}  // namespace aimpc::viz
