// Internal recursions shared by the public algorithms. Each pass reads what the previous one
// wrote into RobotData; none allocates.
#pragma once

#include <Eigen/Core>

#include "aimpc/model/robot_data.h"
#include "aimpc/model/robot_model.h"

namespace aimpc::model::detail {

// Joint frames, motion subspaces s_i and world inertias from q.
void kinematicsPass(const RobotModel& model, RobotData& data, ConstVectorRef q);
// V_i = V_parent + s_i v_i and h_i = I_i V_i.
void velocityPass(const RobotModel& model, RobotData& data, ConstVectorRef v);
// A_i, subtree forces and data.tau = s^T F + armature * a. v == nullptr means v = 0 (the
// velocities in data are then not read); a == nullptr means a = 0. with_gravity adds -g to the
// root acceleration. Requires kinematicsPass, and velocityPass(v) when v is given.
void accelerationPass(const RobotModel& model, RobotData& data, const ConstVectorRef* v,
                      const ConstVectorRef* a, bool with_gravity);
// actuationForce (actuation.h) right after kinematicsPass(q): the base's Euler terms from the
// cosines and sines the pass stored (data.joint_cos, joint_sin), the same values bit for bit.
void actuationForceAfterKinematics(const RobotModel& model, RobotData& data, ConstVectorRef q,
                                   ConstVectorRef u, bool with_derivative);
// Subtree inertias (and, when with_rates, subtree momenta and inertia rates).
void compositePass(const RobotModel& model, RobotData& data, bool with_rates);
// M(q) from the subtree inertias, armature included; I^c_i s_i into data.inertia_s (first, in a
// loop of its own: the dot products then read it from memory, not from stores in flight).
void massMatrixFromComposite(const RobotModel& model, RobotData& data);

inline const Vector6d& rootAcceleration(const RobotModel& model, bool with_gravity,
                                        Vector6d& storage) {
  storage.setZero();
  if (with_gravity) storage.tail<3>() = -model.gravity();
  return storage;
}

}  // namespace aimpc::model::detail

namespace aimpc::model::detail {
// dtau/dq and dtau/dv of inverse dynamics from the quantities of the passes above, run with the
// acceleration at which to differentiate (kinematics, velocity, acceleration with gravity,
// compositePass(with_rates = true) and massMatrixFromComposite, which leaves I^c_i s_i in
// data.inertia_s, must have run). World-frame derivation in
// model/README.md ("Derivatives").
void inverseDynamicsDerivativePairs(const RobotModel& model, RobotData& data);
}  // namespace aimpc::model::detail
