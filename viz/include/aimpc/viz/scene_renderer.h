// Draws a MuJoCo world for the video, the replay and the viewer (issue 13): MuJoCo's own
// renderer (mjvScene / mjrContext) with
//   - a camera that follows a body (its subtree's centre of mass; e.g. the robot's base),
//     from the robot's right (azimuth 90 deg, elevation -25 deg, 3.5 m);
//   - for a scene with a door, a fixed camera looking over the robot at the door from behind
//     (elevation -45 deg; a ninth of the frame, top right);
//   - an overlay of text lines (top left) and an arrow for a force [N] at a point [m, world],
//     drawn 1 cm per N (the interaction force at the gripper).
// Shadows and reflections are off (2x the frame rate with the software renderer).
// Needs a current OpenGL context (HeadlessGlContext or a GLFW window) for its whole life. The
// model is copied (its offscreen buffer is sized to the frame); the data is only read.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace aimpc::viz {

struct FrameAnnotations {
  std::string titles, values;  // overlay lines ('\n'-separated), two columns
  bool has_force = false;
  Eigen::Vector3d force_point = Eigen::Vector3d::Zero();  // [m, world]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();        // [N, world]
};

class SceneRenderer {
 public:
  // width x height [px], each in [16, 4096]; follow_body: the body the main camera follows
  // (-1: the world origin). Throws std::invalid_argument for a bad size.
  SceneRenderer(const mjModel* model, int width, int height, int follow_body);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // One frame of d (its kinematics must be current: xpos, xmat, subtree_com) into rgb: width x
  // height x 3 bytes, top row first.
  void renderOffscreen(const mjData* d, const FrameAnnotations& a, std::vector<unsigned char>& rgb);
  // One frame into the current window's back buffer of w x h [px], with the camera `camera`
  // (the viewer's mouse camera; null = the follow camera) and MuJoCo's perturbation display.
  void renderWindow(const mjData* d, const FrameAnnotations& a, int w, int h,
                    const mjvCamera* camera, const mjvPerturb* perturb);

  const mjModel* model() const { return model_; }
  // The follow camera as of the last frame (the viewer's start for its mouse camera).
  const mjvCamera& followCamera() const { return follow_; }
  const mjvOption& option() const { return option_; }
  mjvScene& scene() { return scene_; }

 private:
  void draw(const mjData* d, const FrameAnnotations& a, mjrRect viewport, const mjvCamera* camera,
            const mjvPerturb* perturb);
  void followCamera(const mjData* d);

  mjModel* model_ = nullptr;
  mjData* scratch_ = nullptr;  // mjv_updateScene takes a mutable mjData: a copy is drawn
  int width_, height_, follow_body_, door_body_ = -1;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera follow_, door_camera_;
  mjvPerturb no_perturb_;
};

}  // namespace aimpc::viz
