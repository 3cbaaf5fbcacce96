#include "aimpc/sim/world.h"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace aimpc::sim {
namespace {

std::string truthPath(const Scenario& s, const RobotSpec& r) {
  if (!s.scene.empty()) return modelsDirectory() + "/truth/" + s.scene + ".xml";
  if (r.truth_model.empty()) return truthModelPath();
  return r.truth_model;
}

int requireId(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw MujocoError(fmt::format("truth model: {} '{}' is missing", what, name));
  return id;
}

}  // namespace

void connectAtCurrentPose(mjModel* m, const mjData* d, int eq, int site) {
  const int b2 = m->eq_obj2id[eq];
  const Eigen::Map<const Eigen::Vector3d> pg(d->site_xpos + 3 * site), pb(d->xpos + 3 * b2);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rb(d->xmat + 9 * b2);
  Eigen::Map<Eigen::Vector3d>(m->eq_data + mjNEQDATA * eq + 3) = rb.transpose() * (pg - pb);
  m->eq_active[eq] = 1;
}

World::World(const Scenario& scenario, const SimProfile& profile, const RobotSpec& robot,
             const model::RobotModel& planning, const Eigen::VectorXd& x_start, unsigned seed)
    : scenario_(scenario), planning_(planning), model_(loadModel(truthPath(scenario, robot))) {
  mjModel* m = model_.get();
  const int nu = planning.nu();
  for (int k = 0; k < nu; ++k)
    if (mj_name2id(m, mjOBJ_ACTUATOR, planning.input(k).name.c_str()) != k)
      throw MujocoError("truth model: actuator " + std::to_string(k) + " is not '" +
                        planning.input(k).name + "'");
  // Profile mismatch: the truth base differs from what the planning model believes.
  if (!robot.base_body.empty()) {
    const int b = base_body_ = requireId(m, mjOBJ_BODY, robot.base_body, "base body");
    m->body_mass[b] *= profile.base_mass_scale;
    for (int i = 0; i < 3; ++i) {
      m->body_inertia[3 * b + i] *= profile.base_mass_scale;
      m->body_ipos[3 * b + i] += profile.base_com_offset[i];
    }
  }
  gripper_body_ = requireId(m, mjOBJ_BODY, robot.gripper_body, "gripper body");
  grasp_site_ = requireId(m, mjOBJ_SITE, robot.grasp_frame, "grasp site");
  grasp_eq_ = mj_name2id(m, mjOBJ_EQUALITY, "grasp");
  if (!robot.wrist_servo.empty())
    wrist_servo_ = requireId(m, mjOBJ_ACTUATOR, robot.wrist_servo, "wrist servo");
  if (scenario.payload_mass > 0.0) {
    if (control::graspsObject(scenario.task))
      payload_pending_ = true;
    else
      addPayload();
  }
  if (scenario.task == TaskType::kDoor) {
    applyDoorParameters(m, scenario.door_overrides);
    door_ = true;
  }
  data_ = makeData(m);
  state_.emplace(m, planning);
  state_->write(m, data_.get(), x_start);
  sensors_.emplace(m, planning, profile, seed);
  sensors_->reset(data_.get());
  x_truth_ = Eigen::VectorXd::Zero(planning.nx());
  queue_.assign(std::max(0, profile.actuation_latency_ticks) + 1, Eigen::VectorXd::Zero(nu));
  readings_ =
      control::makeSensorReadings(static_cast<int>(control::nonBaseJointDofs(planning).size()), nu);
}

// A point mass at the grasp site, rigid on the gripper (inertia about the new COM kept: a
// compact payload).
void World::addPayload() {
  mjModel* m = model_.get();
  const int gb = gripper_body_, gs = grasp_site_;
  const double m0 = m->body_mass[gb], m1 = m0 + scenario_.payload_mass;
  gripper_mass_ = m0;
  for (int i = 0; i < 3; ++i)
    gripper_ipos_[i] = m->body_ipos[3 * gb + i];
  for (int i = 0; i < 3; ++i)
    m->body_ipos[3 * gb + i] =
        (m0 * m->body_ipos[3 * gb + i] + scenario_.payload_mass * m->site_pos[3 * gs + i]) / m1;
  m->body_mass[gb] = m1;
}

void World::removePayload() {
  mjModel* m = model_.get();
  const int gb = gripper_body_;
  m->body_mass[gb] = gripper_mass_;
  for (int i = 0; i < 3; ++i)
    m->body_ipos[3 * gb + i] = gripper_ipos_[i];
}

void World::setGrasp(bool on) {
  grasped_ = on;
  mjModel* m = model_.get();
  if (on && payload_pending_) {
    addPayload();
    payload_pending_ = false;
    payload_held_ = true;
  }
  if (!on && payload_held_) {  // a released payload is let go of
    removePayload();
    payload_held_ = false;
  }
  if (grasp_eq_ < 0) return;
  if (!on) {
    m->eq_active[grasp_eq_] = 0;
    return;
  }
  if (door_) {
    const Eigen::Map<const Eigen::Vector3d> site(data_->site_xpos + 3 * grasp_site_);
    const double miss = (site - door().handle).norm();
    if (miss > kHandleCaptureRadius) {
      grasp_miss_ = fmt::format(
          "the gripper closed {:.3f} m from the door handle (it catches it within {:.3f} m): "
          "the handle is at height {:.3f} m, the grasp point at {:.3f} m",
          miss, kHandleCaptureRadius, door().handle.z(), site.z());
      return;
    }
  }
  connectAtCurrentPose(m, data_.get(), grasp_eq_, grasp_site_);
}

const control::SensorReadings& World::sense() {
  sensors_->sense(model_.get(), data_.get(), timestep(), queue_.front(), readings_);
  readings_.time = data_->time;
  return readings_;
}

void World::act(const control::Command& command, double task_time) {
  if (command.grasp != grasped_) setGrasp(command.grasp);
  std::rotate(queue_.begin(), queue_.begin() + 1, queue_.end());
  queue_.back() = command.torque;
  mjData* d = data_.get();
  const Eigen::VectorXd& applied = queue_.front();
  for (int k = 0; k < planning_.nu(); ++k)
    d->ctrl[k] = applied[k];
  if (wrist_servo_ >= 0) d->ctrl[wrist_servo_] = 0.0;
  // disturbance at the grasp point
  disturbance_ = task_time >= scenario_.disturbance_start ? scenario_.disturbance_force
                                                          : Eigen::Vector3d::Zero();
  disturbance_ += gripper_push_;
  if (base_body_ >= 0) {
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * base_body_) = base_push_;
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * base_body_ + 3).setZero();
  }
  const Eigen::Map<const Eigen::Vector3d> at(d->site_xpos + 3 * grasp_site_);
  const Eigen::Map<const Eigen::Vector3d> com(d->xipos + 3 * gripper_body_);
  Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * gripper_body_) = disturbance_;
  Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * gripper_body_ + 3) =
      (at - com).cross(disturbance_);
  if (perturbed_body_ > 0 && perturbed_body_ < model_->nbody) {
    Eigen::Map<Eigen::Matrix<double, 6, 1>> f(d->xfrc_applied + 6 * perturbed_body_);
    if (perturbed_body_ != base_body_ && perturbed_body_ != gripper_body_) f.setZero();
    f += perturbation_;
  }
}

void World::setPerturbation(int body, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  if (perturbed_body_ > 0 && perturbed_body_ != body && perturbed_body_ != base_body_ &&
      perturbed_body_ != gripper_body_)
    Eigen::Map<Eigen::Matrix<double, 6, 1>>(data_->xfrc_applied + 6 * perturbed_body_).setZero();
  perturbed_body_ = body;
  perturbation_ << force, torque;
}

std::string World::step() {
  mj_step(model_.get(), data_.get());
  const std::string warn = activeWarning(data_.get());
  return warn.empty() ? "" : "MuJoCo warning " + warn;
}

const Eigen::VectorXd& World::truthState() {
  state_->read(model_.get(), data_.get(), x_truth_);
  return x_truth_;
}

double World::tiltDeg(const Eigen::VectorXd& x) const {
  if (!planning_.hasOmniwheels()) return 0.0;
  const auto& w = planning_.omniwheels();
  return std::acos(std::clamp(std::cos(x[w.dof_pitch]) * std::cos(x[w.dof_roll]), -1.0, 1.0)) *
         180.0 / M_PI;
}

// The connect's three constraint rows are world x, y, z on body1, the gripper.
Eigen::Vector3d World::graspForce() const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  if (grasp_eq_ < 0 || !m->eq_active[grasp_eq_]) return f;
  for (int i = 0, row = 0; i < d->nefc && row < 3; ++i)
    if (d->efc_type[i] == mjCNSTR_EQUALITY && d->efc_id[i] == grasp_eq_)
      f[row++] = -d->efc_force[i];
  return f;
}

std::string World::frameContact() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const int n = frameContacts(m, d);
  if (n == 0) return "";
  for (int i = 0; i < d->ncon; ++i) {
    const char* a = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom1);
    const char* b = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom2);
    const std::string sa = a ? a : "?", sb = b ? b : "?";
    if (sa.rfind("door_frame", 0) == 0 || sb.rfind("door_frame", 0) == 0)
      return fmt::format("{} contact(s), {} / {}", n, sa, sb);
  }
  return fmt::format("{} contact(s)", n);
}

}  // namespace aimpc::sim
