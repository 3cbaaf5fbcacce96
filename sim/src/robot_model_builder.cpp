#include "aimpc/sim/robot_model_builder.h"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::sim {
namespace {

struct Placement {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Placement operator*(const Placement& o) const { return {r * o.r, p + r * o.p}; }
};

Eigen::Matrix3d quatToMatrix(const mjtNum* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}
Eigen::Vector3d vec3(const mjtNum* v) {
  return {v[0], v[1], v[2]};
}

std::string name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : fmt::format("#{}", id);
}

struct InertiaSum {  // about the dof frame origin, in the dof frame
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();
  void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& i_com) {
    mass += m;
    first_moment += m * c;
    rotational += i_com + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

[[noreturn]] void fail(const std::string& what) {
  throw MujocoError("planning model: " + what);
}

void checkBaseJoint(const model::RobotDescription& d, int dof, const char* jname,
                    model::JointType type, const Eigen::Vector3d& axis, int parent) {
  if (dof < 0) fail(fmt::format("joint '{}' is missing (needed by the omniwheel map)", jname));
  const auto& j = d.dofs[dof];
  if (j.type != type || (j.axis - axis).norm() > 1e-9 || j.parent != parent ||
      (j.placement_rotation - Eigen::Matrix3d::Identity()).norm() > 1e-9)
    fail(
        fmt::format("joint '{}' must be a {} along ({}, {}, {}) directly after the previous base "
                    "joint (ZYX Euler base at the ball centre)",
                    jname, type == model::JointType::kPrismatic ? "slide" : "hinge", axis.x(),
                    axis.y(), axis.z()));
}

int dofByName(const model::RobotDescription& d, const char* n) {
  for (size_t i = 0; i < d.dofs.size(); ++i)
    if (d.dofs[i].name == n) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::vector<double> customNumeric(const mjModel* m, const std::string& n, int size) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, n.c_str());
  if (id < 0) fail(fmt::format("custom numeric '{}' is missing", n));
  if (m->numeric_size[id] != size)
    fail(fmt::format("custom numeric '{}' has {} values, expected {}", n, m->numeric_size[id],
                     size));
  const mjtNum* data = m->numeric_data + m->numeric_adr[id];
  std::vector<double> out(data, data + size);
  for (double v : out)
    if (!std::isfinite(v)) fail(fmt::format("custom numeric '{}' is not finite", n));
  return out;
}

model::RobotModel buildRobotModel(const mjModel* m, const RobotModelOptions& options) {
  model::RobotDescription d;
  d.gravity = vec3(m->opt.gravity);
  d.dofs.resize(m->njnt);
  for (int j = 0; j < m->njnt; ++j) {
    const int t = m->jnt_type[j];
    if (t != mjJNT_HINGE && t != mjJNT_SLIDE)
      fail(fmt::format("joint '{}' is a {} joint; only hinge and slide are supported",
                       name(m, mjOBJ_JOINT, j), t == mjJNT_FREE ? "free" : "ball"));
    if (m->jnt_dofadr[j] != j || m->jnt_qposadr[j] != j)
      fail(fmt::format("joint '{}' is not at dof index {}", name(m, mjOBJ_JOINT, j), j));
  }
  if (m->nq != m->nv || m->nv != m->njnt) fail("nq, nv and njnt differ");

  // attach[b]: the dof whose frame body b moves with (-1 = world); to_body[b]: body frame in it.
  std::vector<int> attach(m->nbody, -1);
  std::vector<Placement> to_body(m->nbody);
  std::vector<InertiaSum> inertia(m->njnt);
  for (int b = 1; b < m->nbody; ++b) {
    const int parent = m->body_parentid[b];
    const Placement local{quatToMatrix(m->body_quat + 4 * b), vec3(m->body_pos + 3 * b)};
    const Placement in_parent_dof = to_body[parent] * local;
    const int njnt = m->body_jntnum[b];
    if (njnt == 0) {
      attach[b] = attach[parent];
      to_body[b] = in_parent_dof;
    } else {
      const int j0 = m->body_jntadr[b];
      Eigen::Vector3d previous_anchor = Eigen::Vector3d::Zero();
      for (int k = 0; k < njnt; ++k) {
        const int j = j0 + k;
        auto& dof = d.dofs[j];
        dof.name = name(m, mjOBJ_JOINT, j);
        dof.type = m->jnt_type[j] == mjJNT_HINGE ? model::JointType::kRevolute
                                                 : model::JointType::kPrismatic;
        const Eigen::Vector3d anchor = vec3(m->jnt_pos + 3 * j);
        if (k == 0) {
          dof.parent = attach[parent];
          dof.placement_rotation = in_parent_dof.r;
          dof.placement_translation = in_parent_dof.p + in_parent_dof.r * anchor;
        } else {
          dof.parent = j - 1;
          dof.placement_translation = anchor - previous_anchor;
        }
        dof.axis = vec3(m->jnt_axis + 3 * j).normalized();
        dof.armature = m->dof_armature[j];
        dof.limited = m->jnt_limited[j] != 0;
        dof.lower = m->jnt_range[2 * j];
        dof.upper = m->jnt_range[2 * j + 1];
        if (m->dof_damping[j] != 0.0 || m->jnt_stiffness[j] != 0.0 || m->dof_frictionloss[j] != 0.0)
          fail(
              fmt::format("joint '{}' has damping, stiffness or frictionloss, which the "
                          "planning dynamics does not model",
                          dof.name));
        previous_anchor = anchor;
      }
      attach[b] = j0 + njnt - 1;
      to_body[b] = Placement{Eigen::Matrix3d::Identity(), -previous_anchor};
    }
    if (attach[b] >= 0 && m->body_mass[b] > 0.0) {
      const Placement inertial =
          to_body[b] * Placement{quatToMatrix(m->body_iquat + 4 * b), vec3(m->body_ipos + 3 * b)};
      const Eigen::Matrix3d principal = vec3(m->body_inertia + 3 * b).asDiagonal();
      inertia[attach[b]].add(m->body_mass[b], inertial.p,
                             inertial.r * principal * inertial.r.transpose());
    }
  }
  for (int j = 0; j < m->njnt; ++j) {
    const InertiaSum& s = inertia[j];
    auto& dof = d.dofs[j];
    dof.mass = s.mass;
    if (s.mass > 0.0) {
      dof.com = s.first_moment / s.mass;
      dof.inertia_com =
          s.rotational - s.mass * (dof.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                                   dof.com * dof.com.transpose());
    } else {
      dof.inertia_com = s.rotational;
    }
  }

  for (const std::string& fname : options.frames) {
    const int s = mj_name2id(m, mjOBJ_SITE, fname.c_str());
    if (s < 0) fail(fmt::format("site '{}' is missing", fname));
    const int b = m->site_bodyid[s];
    const Placement site =
        to_body[b] * Placement{quatToMatrix(m->site_quat + 4 * s), vec3(m->site_pos + 3 * s)};
    d.frames.push_back({fname, attach[b], site.r, site.p});
  }

  // Omniwheel ballbot base.
  const bool ballbot = mj_name2id(m, mjOBJ_NUMERIC, "aimpc_ball_radius") >= 0;
  if (ballbot) {
    auto& w = d.omniwheels;
    w.ball_radius = customNumeric(m, "aimpc_ball_radius", 1)[0];
    w.wheel_radius = customNumeric(m, "aimpc_wheel_radius", 1)[0];
    w.zenith = customNumeric(m, "aimpc_wheel_zenith", 1)[0];
    const auto az = customNumeric(m, "aimpc_wheel_azimuth", 3);
    for (int i = 0; i < 3; ++i)
      w.azimuth[i] = az[i];
    const double ball_inertia = customNumeric(m, "aimpc_ball_inertia", 1)[0];
    w.dof_x = dofByName(d, "ball_x");
    w.dof_y = dofByName(d, "ball_y");
    w.dof_yaw = dofByName(d, "base_yaw");
    w.dof_pitch = dofByName(d, "base_pitch");
    w.dof_roll = dofByName(d, "base_roll");
    using model::JointType;
    checkBaseJoint(d, w.dof_x, "ball_x", JointType::kPrismatic, Eigen::Vector3d::UnitX(), -1);
    checkBaseJoint(d, w.dof_y, "ball_y", JointType::kPrismatic, Eigen::Vector3d::UnitY(), w.dof_x);
    checkBaseJoint(d, w.dof_yaw, "base_yaw", JointType::kRevolute, Eigen::Vector3d::UnitZ(),
                   w.dof_y);
    checkBaseJoint(d, w.dof_pitch, "base_pitch", JointType::kRevolute, Eigen::Vector3d::UnitY(),
                   w.dof_yaw);
    checkBaseJoint(d, w.dof_roll, "base_roll", JointType::kRevolute, Eigen::Vector3d::UnitX(),
                   w.dof_pitch);
    const double expected_armature = ball_inertia / (w.ball_radius * w.ball_radius);
    for (int dof : {w.dof_x, w.dof_y})
      if (std::abs(d.dofs[dof].armature - expected_armature) > 1e-6 * expected_armature)
        fail(fmt::format("joint '{}' armature {} differs from I_b / R_b^2 = {}", d.dofs[dof].name,
                         d.dofs[dof].armature, expected_armature));
    const double z = d.dofs[w.dof_x].placement_translation.z();
    if (std::abs(z - w.ball_radius) > 1e-9)
      fail(
          fmt::format("ball centre height {} differs from aimpc_ball_radius {}", z, w.ball_radius));
    d.has_omniwheels = true;
  }

  for (int k = 0; k < m->nu; ++k) {
    model::InputDescription in;
    in.name = name(m, mjOBJ_ACTUATOR, k);
    const mjtNum* gear = m->actuator_gear + 6 * k;
    const mjtNum* range = m->actuator_ctrlrange + 2 * k;
    if (!m->actuator_ctrllimited[k] || std::abs(range[0] + range[1]) > 1e-12 || !(range[1] > 0))
      fail(fmt::format("actuator '{}' needs a symmetric ctrlrange [-L, L], L > 0", in.name));
    in.limit = range[1];
    if (m->actuator_gaintype[k] != mjGAIN_FIXED || m->actuator_gainprm[mjNGAIN * k] != 1.0 ||
        m->actuator_biastype[k] != mjBIAS_NONE || m->actuator_dyntype[k] != mjDYN_NONE)
      fail(fmt::format("actuator '{}' must be a plain motor", in.name));
    const bool zero_gear = std::all_of(gear, gear + 6, [](mjtNum g) { return g == 0.0; });
    if (zero_gear && in.name.rfind("wheel_", 0) == 0 && in.name.size() == 7) {
      if (!ballbot)
        fail(
            fmt::format("actuator '{}' is a wheel but the model has no ballbot "
                        "numerics",
                        in.name));
      in.kind = model::InputKind::kWheel;
      in.index = in.name[6] - '0';
      if (in.index < 0 || in.index > 2) fail(fmt::format("actuator '{}': wheel index", in.name));
    } else {
      if (m->actuator_trntype[k] != mjTRN_JOINT)
        fail(fmt::format("actuator '{}' must act on a joint", in.name));
      in.kind = model::InputKind::kJoint;
      in.index = m->jnt_dofadr[m->actuator_trnid[2 * k]];
      in.gear = gear[0];
    }
    d.inputs.push_back(in);
  }
  try {
    return model::RobotModel(std::move(d));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

}  // namespace aimpc::sim
