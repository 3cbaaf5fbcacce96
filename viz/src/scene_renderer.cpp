#include "aimpc/viz/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aimpc::viz {

SceneRenderer::SceneRenderer(const mjModel* model, int width, int height, int follow_body)
    : width_(width), height_(height), follow_body_(follow_body) {
  if (width < 16 || width > 4096 || height < 16 || height > 4096)
    throw std::invalid_argument("frame size " + std::to_string(width) + "x" +
                                std::to_string(height) + ": each side must be in [16, 4096] px");
  model_ = mj_copyModel(nullptr, model);
  model_->vis.global.offwidth = std::max(model_->vis.global.offwidth, width);
  model_->vis.global.offheight = std::max(model_->vis.global.offheight, height);
  scratch_ = mj_makeData(model_);
  door_body_ = mj_name2id(model_, mjOBJ_BODY, "door_leaf");
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_, &scene_, 4000);
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  mjr_defaultContext(&context_);
  mjr_makeContext(model_, &context_, mjFONTSCALE_100);
  mjv_defaultPerturb(&no_perturb_);
  mjv_defaultCamera(&follow_);
  follow_.type = mjCAMERA_FREE;
  follow_.azimuth = 90.0;
  follow_.elevation = -25.0;
  follow_.distance = 3.5;
  mjv_defaultCamera(&door_camera_);
  door_camera_.type = mjCAMERA_FREE;
  door_camera_.azimuth = 0.0;
  door_camera_.elevation = -45.0;
  door_camera_.distance = 3.0;
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  mj_deleteData(scratch_);
  mj_deleteModel(model_);
}

void SceneRenderer::followCamera(const mjData* d) {
  for (int i = 0; i < 3; ++i) {
    follow_.lookat[i] = follow_body_ >= 0 ? d->subtree_com[3 * follow_body_ + i] : 0.0;
    if (door_body_ >= 0)  // the door's camera looks over the robot at the door, from behind
      door_camera_.lookat[i] = d->xpos[3 * door_body_ + i];
  }
  follow_.lookat[2] = std::max(follow_.lookat[2], 0.5);
  if (door_body_ >= 0) {
    door_camera_.lookat[0] += 0.1;
    door_camera_.lookat[1] -= 0.4;
    door_camera_.lookat[2] = 0.5;
  }
}

void SceneRenderer::draw(const mjData* d, const FrameAnnotations& a, mjrRect viewport,
                         const mjvCamera* camera, const mjvPerturb* perturb) {
  mj_copyData(scratch_, model_, d);
  followCamera(d);
  const auto add_force = [&] {
    if (!a.has_force || scene_.ngeom >= scene_.maxgeom || a.force.norm() < 0.5) return;
    mjvGeom* g = scene_.geoms + scene_.ngeom++;
    const mjtNum size[3] = {0.02, 0.02, 0.1};
    const float rgba[4] = {0.95f, 0.15f, 0.1f, 1.0f};
    mjv_initGeom(g, mjGEOM_ARROW, size, nullptr, nullptr, rgba);
    const Eigen::Vector3d to = a.force_point + 0.01 * a.force;
    mjv_makeConnector(g, mjGEOM_ARROW, 0.015, a.force_point.x(), a.force_point.y(),
                      a.force_point.z(), to.x(), to.y(), to.z());
  };
  mjvCamera main = camera ? *camera : follow_;
  mjv_updateScene(model_, scratch_, &option_, perturb ? perturb : &no_perturb_, &main, mjCAT_ALL,
                  &scene_);
  add_force();
  mjr_render(viewport, &scene_, &context_);
  if (door_body_ >= 0) {  // the door camera, a ninth of the frame at the top right
    const int w = viewport.width / 3, h = viewport.height / 3;
    const mjrRect inset{viewport.left + viewport.width - w, viewport.bottom + viewport.height - h,
                        w, h};
    mjv_updateScene(model_, scratch_, &option_, &no_perturb_, &door_camera_, mjCAT_ALL, &scene_);
    add_force();
    mjr_render(inset, &scene_, &context_);
  }
  if (!a.titles.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, a.titles.c_str(), a.values.c_str(),
                &context_);
}

void SceneRenderer::renderOffscreen(const mjData* d, const FrameAnnotations& a,
                                    std::vector<unsigned char>& rgb) {
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport{0, 0, width_, height_};
  draw(d, a, viewport, nullptr, nullptr);
  rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context_);
  // OpenGL's rows are bottom first
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(rgb.begin() + y * row, rgb.begin() + (y + 1) * row,
                     rgb.begin() + (height_ - 1 - y) * row);
}

void SceneRenderer::renderWindow(const mjData* d, const FrameAnnotations& a, int w, int h,
                                 const mjvCamera* camera, const mjvPerturb* perturb) {
  mjr_setBuffer(mjFB_WINDOW, &context_);
  draw(d, a, mjrRect{0, 0, w, h}, camera, perturb);
}

}  // namespace aimpc::viz
