// One interface for the three interaction controllers of the paper (section III), so that a
// task and the runner treat them alike. Each control tick the controller turns the task's
// references and the end-effector measurements into the environment terms of the MPC model
// (eq. 8; model::EnvironmentParameters: m, b, k, f_s, x0, v and the virtual force f_ee):
//   PD   (eq. 6):      f_ee = K (x_d - x) + D (xdot_d - xdot) in the task frame; no environment
//                      model (m = b = k = f_s = 0);
//   MIAC (eqs. 9-11):  the same PD, plus the Kalman filter's estimates of m, b, k, f_s along v,
//                      identified from the measured interaction force;
//   MRAC (eqs. 12-15): f_ee = lambda v from the adaptive law; no environment model (the MPC
//                      only tracks the adaptive force); needs no force measurement.
// Sign: `force_applied` is the force the robot applies ON the environment [N, world] (lifting a
// 2 kg mass: about +19.6 N upwards along v = up), i.e. minus the observer's force on the robot.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "aimpc/interaction/environment_kalman_filter.h"
#include "aimpc/interaction/impedance_pd.h"
#include "aimpc/interaction/mrac_law.h"
#include "aimpc/model/environment_dynamics.h"

namespace aimpc::interaction {

struct InteractionTask {
  double x_d = 0.0, xdot_d = 0.0, xddot_d = 0.0;             // along v [m, m/s, m/s^2]
  double x0 = 0.0;                                           // spring equilibrium along v [m]
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();      // v, unit, world
  Eigen::Vector3d p_d = Eigen::Vector3d::Zero();             // desired EE position [m, world]
  Eigen::Vector3d pdot_d = Eigen::Vector3d::Zero();          // desired EE velocity [m/s]
  Eigen::Matrix3d task_frame = Eigen::Matrix3d::Identity();  // PD gain axes (columns, world)
  // A mechanism holding the handle on its path (rail, hinge) across v: the guide of
  // model::EnvironmentParameters, anchored at p_d; task structure, the same for every
  // controller. 0 = a free object (a held payload).
  double guide_mass = 0.0;                            // [kg]
  double guide_stiffness = 0.0, guide_damping = 0.0;  // [N/m], [N s/m]
};

struct InteractionMeasurement {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();              // EE position [m, world]
  Eigen::Vector3d pdot = Eigen::Vector3d::Zero();           // EE velocity [m/s]
  Eigen::Vector3d force_applied = Eigen::Vector3d::Zero();  // [N], see the sign note above
  // False while the force estimate is not yet usable (e.g. the observer has not settled):
  // MIAC then does not update its filter (a confident filter fed zeros would gate out the true
  // force afterwards).
  bool force_valid = true;
};

// The two contributions to the force along v of the last update [N], for logs and the paper's
// Fig. 4: `feedback` is the PD term (PD and MIAC: v^T f_ee; MRAC: k_s sigma), `adaptive` the
// adapted one (MRAC: Y pi^; PD and MIAC: 0).
struct InteractionTerms {
  double feedback = 0.0, adaptive = 0.0;
};

class InteractionController {
 public:
  virtual ~InteractionController() = default;
  virtual std::string name() const = 0;
  virtual void reset() = 0;
  // One tick of length dt [s]: writes m, b, k, f_s, x0, v and f_ee into `out` (its frame is
  // kept). Returns false, leaving `out` unchanged, on non-finite or invalid input.
  virtual bool update(double dt, const InteractionTask& task, const InteractionMeasurement& meas,
                      model::EnvironmentParameters& out) = 0;
  const InteractionTerms& terms() const { return terms_; }
  // Estimator health for the safety supervisor: the last update's sample was rejected by an
  // innovation gate (MIAC's Kalman filter; the others have no gate).
  virtual bool lastSampleGated() const { return false; }

 protected:
  InteractionTerms terms_;
};

class PdInteraction : public InteractionController {
 public:
  explicit PdInteraction(const ImpedancePd& pd) : pd_(pd) {}
  std::string name() const override { return "pd"; }
  void reset() override {}
  bool update(double dt, const InteractionTask& task, const InteractionMeasurement& meas,
              model::EnvironmentParameters& out) override;

 private:
  ImpedancePd pd_;
};

// MIAC's force measurement comes from the momentum observer, i.e. the true force through a
// first-order low-pass of bandwidth K_O. Since the environment is linear in pi, filtering the
// regressor's signals x1, x2 with the same low-pass keeps eq. 9 exact for the filtered
// quantities (F(lambda) = F(H) pi); `measurement_bandwidth` [1/s] is that K_O (0 = no filter).
class MiacInteraction : public InteractionController {
 public:
  MiacInteraction(const ImpedancePd& pd, const EnvironmentKalmanFilter::Settings& filter,
                  double measurement_bandwidth = 0.0)
      : pd_(pd), filter_(filter), bandwidth_(measurement_bandwidth) {}
  std::string name() const override { return "miac"; }
  void reset() override {
    filter_.reset();
    started_ = gated_ = false;
  }
  bool update(double dt, const InteractionTask& task, const InteractionMeasurement& meas,
              model::EnvironmentParameters& out) override;
  const EnvironmentKalmanFilter& filter() const { return filter_; }
  bool lastSampleGated() const override { return gated_; }

 private:
  ImpedancePd pd_;
  EnvironmentKalmanFilter filter_;
  bool gated_ = false;
  double bandwidth_;
  bool started_ = false;
  double x1f_ = 0.0, x2f_ = 0.0;
};

class MracInteraction : public InteractionController {
 public:
  explicit MracInteraction(const MracLaw::Settings& settings) : law_(settings) {}
  std::string name() const override { return "mrac"; }
  void reset() override { law_.reset(); }
  bool update(double dt, const InteractionTask& task, const InteractionMeasurement& meas,
              model::EnvironmentParameters& out) override;
  const MracLaw& law() const { return law_; }

 private:
  MracLaw law_;
};

}  // namespace aimpc::interaction
