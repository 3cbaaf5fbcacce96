// Contract test of every CostTerm (Crocoddyl style): one value-parameterized suite runs the same
// checks on each implementation, built by a list of factories for the ballbot planning model
// (nx = 16, nu = 6): QuadraticTrackingCost (running and terminal, time-varying reference),
// EndEffectorPoseCost (random pose knots, and targets more than 120 deg from the current
// orientation), BoxSoftConstraint (state, input and mixed bounds, at points in the log region
// and in the relaxed region, violated ones included) and every term of makeRobotProblem (with
// and without the end-effector cost), so terms added there are covered automatically.
// At seeded random (t, x, u) each term must have
//   1. a gradient equal to central differences of value(), and q.value == value();
//   2. a Hessian equal to 2 J^T J (J the finite-difference Jacobian of residual()) for
//      least-squares terms, else equal to finite differences of the analytic gradient;
//   3. a symmetric positive semidefinite Hessian;
//   4. addQuadratic that adds exactly scale times the scale-1 expansion;
//   5. an ActivationWindow honoured by runningCost/runningQuadratic (terminal: terminalCost);
//   6. constructors that reject bad input with std::invalid_argument naming the term;
// and a value equal to its written-out definition (paper eqs. 1 and 4) that reads the
// reference only at t.
// Direct tests of relaxedBarrier and quaternionError follow, and mutants (a flipped gradient
// sign, a halved Hessian, an overwriting addQuadratic, ...) show that the checks can fail.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"
#include "aimpc/model/robot_data.h"
#include "aimpc/ocp/box_soft_constraint.h"
#include "aimpc/ocp/cost.h"
#include "aimpc/ocp/end_effector_pose_cost.h"
#include "aimpc/ocp/problem.h"
#include "aimpc/ocp/quadratic_cost.h"
#include "aimpc/ocp/reference.h"
#include "aimpc/ocp/relaxed_barrier.h"
#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/ocp/robot_problem.h"
#include "ballbot_fixture.h"
#include "finite_difference.h"

namespace aimpc::ocp {
namespace {

using testing::centralDifference;
using testing::relativeError;

constexpr int kPoints = 24;            // random (t, x, u) per term
constexpr double kGradientTol = 1e-6;  // analytic vs finite-difference gradient
constexpr double kHessianTol = 1e-5;   // analytic vs finite-difference Hessian
constexpr double kExactTol = 1e-12;    // quantities that must agree up to rounding
constexpr double kKnotSpacing = 0.6;   // [s] between reference knots
constexpr double kPi = 3.14159265358979323846;

// The planning model, loaded once; cost terms keep references to its RobotModel.
const testing::PlanningModel& planning() {
  static const auto* p = new testing::PlanningModel();
  return *p;
}
const model::RobotModel& robot() {
  return planning().robot;
}

Eigen::Vector4d quatMul(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const Eigen::Quaterniond c =
      Eigen::Quaterniond(a[0], a[1], a[2], a[3]) * Eigen::Quaterniond(b[0], b[1], b[2], b[3]);
  return {c.w(), c.x(), c.y(), c.z()};
}

Eigen::Vector4d axisAngle(const Eigen::Vector3d& axis, double angle) {
  Eigen::Vector4d r;
  r << std::cos(0.5 * angle), std::sin(0.5 * angle) * axis.normalized();
  return r;
}

// Rotation angle between two unit quaternions, in [0, pi].
double rotationAngle(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

struct GraspPose {
  Eigen::Vector3d position;
  Eigen::Vector4d quaternion;  // (w, x, y, z)
};

GraspPose graspPose(const Vector& x) {
  const model::RobotModel& m = robot();
  model::RobotData d(m);
  model::forwardKinematics(m, d, x.head(m.nv()));
  const model::FramePose pose = model::framePose(m, d, m.frameIndex("grasp"));
  const Eigen::Quaterniond q(pose.rotation);
  return {pose.translation, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())};
}

// ---------------------------------------------------------------------------------------------
// Cases: a term, its reference and the points at which the contract is checked.

struct Point {
  double t = 0.0;
  Vector x, u;  // u is empty for terminal terms (as terminalCost passes it)
};

struct CostCase {
  std::string label;
  std::shared_ptr<CostTerm> term;
  Reference ref;
  bool terminal = false;
  std::vector<Point> points;
  // The term's value written out independently from its documented definition (empty when
  // unknown, e.g. a term added to makeRobotProblem later).
  std::function<double(const Reference&, const Point&)> definition;
};

struct BadInput {
  std::string what;
  std::function<void()> construct;   // must throw std::invalid_argument ...
  std::vector<std::string> message;  // ... whose what() contains all of these
};

struct CostFactory {
  std::string name;
  std::function<std::vector<CostCase>()> cases;
  std::function<std::vector<BadInput>()> bad_inputs;
};

class Sampler {
 public:
  explicit Sampler(unsigned seed) : rs_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * 0.5 * (rs_.uni(rs_.rng) + 1.0); }
  Vector state() {
    Vector x(robot().nx());
    x << rs_.q(robot()), rs_.v(robot());
    return x;
  }
  Vector input() { return rs_.u(robot()); }
  Eigen::Vector3d unitVector() {
    std::normal_distribution<double> n;
    Eigen::Vector3d v(n(rs_.rng), n(rs_.rng), n(rs_.rng));
    return v.normalized();
  }
  Eigen::Vector4d unitQuaternion() {
    std::normal_distribution<double> n;
    Eigen::Vector4d q(n(rs_.rng), n(rs_.rng), n(rs_.rng), n(rs_.rng));
    return q.normalized();
  }
  double time() { return uniform(-0.3, 4 * kKnotSpacing + 0.3); }
  // A value of z in a box [lower, upper] whose barrier arguments h = z - lower, upper - z fall in
  // region `mode % 4`: 0 deep inside (log region), 1 log region near a bound (delta < h < 5 delta),
  // 2 relaxed region feasible (0 < h < delta), 3 relaxed region violated (h < 0).
  double place(double lower, double upper, double delta, int mode) {
    const bool at_lower = uniform(-1.0, 1.0) < 0.0;
    const double range = upper - lower;
    double h = 0.0;
    switch (mode % 4) {
      case 0:
        return uniform(lower + 0.1 * range, upper - 0.1 * range);
      case 1:
        h = uniform(1.2 * delta, 5.0 * delta);
        break;
      case 2:
        h = uniform(0.1 * delta, 0.8 * delta);
        break;
      default:
        h = uniform(-3.0 * delta, -0.1 * delta);
        break;
    }
    return at_lower ? lower + h : upper - h;
  }

 private:
  testing::RandomState rs_;
};

// State/input knots every kKnotSpacing seconds from t = 0, all different.
Reference timeVaryingReference(Sampler& s, int knots = 5) {
  Reference ref(robot().nx(), robot().nu());
  std::vector<double> times;
  std::vector<Vector> states, inputs;
  for (int k = 0; k < knots; ++k) {
    times.push_back(kKnotSpacing * k);
    states.push_back(s.state());
    inputs.push_back(s.input());
  }
  ref.setStateInput(times, states, inputs);
  return ref;
}

// Pose knots with random positions and random unit quaternions.
void setRandomPoses(Reference& ref, Sampler& s, int knots = 4) {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector4d> quaternions;
  for (int k = 0; k < knots; ++k) {
    times.push_back(0.1 + 1.3 * kKnotSpacing * k);
    positions.emplace_back(s.uniform(-1.0, 1.0), s.uniform(-1.0, 1.0), s.uniform(0.3, 1.5));
    quaternions.push_back(s.unitQuaternion());
  }
  ref.setPose(times, positions, quaternions);
}

std::vector<Point> randomPoints(Sampler& s, bool terminal, int n = kPoints) {
  std::vector<Point> points;
  for (int i = 0; i < n; ++i) {
    Point p;
    p.t = s.time();
    p.x = s.state();
    p.u = terminal ? Vector() : s.input();
    points.push_back(p);
  }
  return points;
}

// Random points moved so that every bound visits every barrier region (see Sampler::place).
std::vector<Point> boxPoints(Sampler& s, const std::vector<BoxBound>& bounds, double delta) {
  std::vector<Point> points = randomPoints(s, false);
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t b = 0; b < bounds.size(); ++b) {
      const BoxBound& bb = bounds[b];
      Vector& z = bb.kind == BoxBound::Kind::kState ? points[i].x : points[i].u;
      z[bb.index] = s.place(bb.lower, bb.upper, delta, static_cast<int>(i + b));
    }
  return points;
}

std::vector<BoxBound> armJointBounds() {
  std::vector<BoxBound> bounds;
  for (int i = 0; i < robot().nv(); ++i)
    if (robot().dof(i).limited)
      bounds.push_back({BoxBound::Kind::kState, i, robot().dof(i).lower, robot().dof(i).upper});
  return bounds;
}

std::vector<BoxBound> torqueBounds() {
  std::vector<BoxBound> bounds;
  for (int k = 0; k < robot().nu(); ++k)
    bounds.push_back({BoxBound::Kind::kInput, k, -robot().input(k).limit, robot().input(k).limit});
  return bounds;
}

Eigen::Matrix<double, 6, 1> poseWeights(double p, double o) {
  Eigen::Matrix<double, 6, 1> w;
  w << p, p, p, o, o, o;
  return w;
}

// --- definitions (paper eqs. 1 and 4), independent of the implementations --------------------

using Definition = std::function<double(const Reference&, const Point&)>;

Definition trackingDefinition(const Vector& q, const Vector& r) {
  return [q, r](const Reference& ref, const Point& p) {
    Vector xd(ref.nx()), ud(ref.nu());
    ref.state(p.t, xd);
    ref.input(p.t, ud);
    double v = 0.0;
    for (int i = 0; i < q.size(); ++i)
      v += q[i] * (xd[i] - p.x[i]) * (xd[i] - p.x[i]);
    for (int k = 0; k < r.size(); ++k)
      v += r[k] * (ud[k] - p.u[k]) * (ud[k] - p.u[k]);
    return v;
  };
}

Definition poseDefinition(const Eigen::Matrix<double, 6, 1>& w) {
  return [w](const Reference& ref, const Point& p) {
    const GraspPose g = graspPose(p.x);
    const Eigen::Vector3d ep = ref.position(p.t) - g.position;
    const Eigen::Vector3d eo = quaternionError(g.quaternion, ref.quaternion(p.t));
    return (w.head<3>().array() * ep.array().square()).sum() +
           (w.tail<3>().array() * eo.array().square()).sum();
  };
}

Definition boxDefinition(const std::vector<BoxBound>& bounds, double mu, double delta) {
  return [bounds, mu, delta](const Reference&, const Point& p) {
    double v = 0.0;
    for (const BoxBound& b : bounds) {
      const double z = b.kind == BoxBound::Kind::kState ? p.x[b.index] : p.u[b.index];
      v += relaxedBarrier(z - b.lower, mu, delta).value +
           relaxedBarrier(b.upper - z, mu, delta).value;
    }
    return v;
  };
}

// --- factories -------------------------------------------------------------------------------

std::vector<CostCase> trackingCases() {
  const int nx = robot().nx(), nu = robot().nu();
  Sampler s(101);
  Vector q(nx), r(nu), qf(nx);
  for (int i = 0; i < nx; ++i)
    q[i] = s.uniform(0.1, 50.0), qf[i] = s.uniform(1.0, 500.0);
  for (int k = 0; k < nu; ++k)
    r[k] = s.uniform(0.01, 5.0);
  std::vector<CostCase> cases;
  cases.push_back({"running",
                   std::make_shared<QuadraticTrackingCost>("track", q, r),
                   timeVaryingReference(s),
                   false,
                   {},
                   trackingDefinition(q, r)});
  cases.back().points = randomPoints(s, false);
  cases.push_back({"terminal",
                   std::make_shared<QuadraticTrackingCost>("final", qf, Vector()),
                   timeVaryingReference(s),
                   true,
                   {},
                   trackingDefinition(qf, Vector())});
  cases.back().points = randomPoints(s, true);
  return cases;
}

std::vector<BadInput> trackingBadInputs() {
  const int nx = robot().nx(), nu = robot().nu();
  const Vector q = Vector::Ones(nx), r = Vector::Ones(nu);
  auto with = [](Vector v, int i, double value) {
    v[i] = value;
    return v;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {
      {"negative Q weight",
       [=] { QuadraticTrackingCost("track_negq", with(q, 3, -1.0), r); },
       {"track_negq", "weight"}},
      {"negative R weight",
       [=] { QuadraticTrackingCost("track_negr", q, with(r, 5, -1e-9)); },
       {"track_negr", "weight"}},
      {"NaN Q weight",
       [=] { QuadraticTrackingCost("track_nan", with(q, 0, nan), r); },
       {"track_nan", "weight"}},
      {"infinite R weight",
       [=] { QuadraticTrackingCost("track_inf", q, with(r, 0, inf)); },
       {"track_inf", "weight"}},
      {"negative terminal weight",
       [=] { QuadraticTrackingCost("final_neg", with(q, nx - 1, -2.0), Vector()); },
       {"final_neg", "weight"}},
  };
}

std::vector<CostCase> poseCases() {
  Sampler s(202);
  std::vector<CostCase> cases;
  // Time-varying random targets (random unit quaternions: many are far from the current).
  {
    CostCase c{"random_targets",
               std::make_shared<EndEffectorPoseCost>("ee", robot(), "grasp", poseWeights(100, 10)),
               timeVaryingReference(s),
               false,
               randomPoints(s, false),
               poseDefinition(poseWeights(100, 10))};
    setRandomPoses(c.ref, s);
    cases.push_back(std::move(c));
  }
  // Targets 125..165 deg from the orientation at a nominal state, points near that state so the
  // error stays above 120 deg (and away from 180 deg, where the short way round switches).
  const Eigen::Matrix<double, 6, 1> weights[] = {
      poseWeights(100, 10), (Eigen::Matrix<double, 6, 1>() << 30, 80, 100, 3, 7, 10).finished()};
  for (int w = 0; w < 2; ++w) {
    const Vector x0 = s.state();
    const GraspPose nominal = graspPose(x0);
    const Eigen::Vector4d qd = quatMul(
        axisAngle(s.unitVector(), s.uniform(125.0, 165.0) * kPi / 180.0), nominal.quaternion);
    Reference ref = timeVaryingReference(s);
    ref.setPose({0.0}, {nominal.position + Eigen::Vector3d(0.2, -0.1, 0.3)}, {qd.normalized()});
    CostCase c{"far_orientation_" + std::to_string(w),
               std::make_shared<EndEffectorPoseCost>("ee_far", robot(), "grasp", weights[w]),
               ref,
               false,
               {},
               poseDefinition(weights[w])};
    while (static_cast<int>(c.points.size()) < kPoints) {
      Point p{s.time(), x0, s.input()};
      for (int i = 0; i < robot().nv(); ++i)
        p.x[i] += s.uniform(-0.08, 0.08);
      p.x.tail(robot().nv()) = s.state().tail(robot().nv());
      const double angle = rotationAngle(graspPose(p.x).quaternion, qd) * 180.0 / kPi;
      if (angle > 120.0 && angle < 170.0) c.points.push_back(p);
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<BadInput> poseBadInputs() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {
      {"unknown frame",
       [] { EndEffectorPoseCost("ee_frame", robot(), "no_such_site", poseWeights(1, 1)); },
       {"ee_frame", "no_such_site"}},
      {"negative weight",
       [] { EndEffectorPoseCost("ee_neg", robot(), "grasp", poseWeights(1, -1)); },
       {"ee_neg", "weight"}},
      {"NaN weight",
       [=] { EndEffectorPoseCost("ee_nan", robot(), "grasp", poseWeights(nan, 1)); },
       {"ee_nan", "weight"}},
  };
}

std::vector<CostCase> boxCases() {
  const int nx = robot().nx(), nu = robot().nu(), nv = robot().nv();
  Sampler s(303);
  std::vector<CostCase> cases;
  auto add = [&](const std::string& label, std::vector<BoxBound> bounds, double mu, double delta) {
    CostCase c{label,
               std::make_shared<BoxSoftConstraint>(label, nx, nu, bounds, mu, delta),
               timeVaryingReference(s),
               false,
               boxPoints(s, bounds, delta),
               boxDefinition(bounds, mu, delta)};
    cases.push_back(std::move(c));
  };
  add("arm_joint_ranges", armJointBounds(), 1e-2, 1e-2);
  add("torque_limits", torqueBounds(), 1e-2, 1e-2);
  std::vector<BoxBound> mixed = armJointBounds();
  mixed.push_back({BoxBound::Kind::kState, nv, -1.5, 1.5});
  mixed.push_back({BoxBound::Kind::kState, nx - 1, -0.5, 2.0});
  mixed.push_back({BoxBound::Kind::kInput, 0, -3.0, 7.0});
  mixed.push_back({BoxBound::Kind::kInput, nu - 1, -4.0, 1.0});
  add("mixed", mixed, 0.3, 0.05);
  return cases;
}

std::vector<BadInput> boxBadInputs() {
  const int nx = robot().nx(), nu = robot().nu();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<BoxBound> good = torqueBounds();
  auto with = [good](size_t i, BoxBound b) {
    std::vector<BoxBound> v = good;
    v[i] = b;
    return v;
  };
  using K = BoxBound::Kind;
  return {
      {"mu = 0", [=] { BoxSoftConstraint("box_mu0", nx, nu, good, 0.0, 1e-2); }, {"box_mu0", "mu"}},
      {"mu < 0",
       [=] { BoxSoftConstraint("box_mun", nx, nu, good, -1e-2, 1e-2); },
       {"box_mun", "mu"}},
      {"mu NaN",
       [=] { BoxSoftConstraint("box_mu_nan", nx, nu, good, std::nan(""), 1e-2); },
       {"box_mu_nan", "mu"}},
      {"delta = 0",
       [=] { BoxSoftConstraint("box_d0", nx, nu, good, 1e-2, 0.0); },
       {"box_d0", "delta"}},
      {"delta infinite",
       [=] { BoxSoftConstraint("box_dinf", nx, nu, good, 1e-2, inf); },
       {"box_dinf", "delta"}},
      {"lower > upper",
       [=] {
         BoxSoftConstraint("box_lu", nx, nu, with(2, {K::kInput, 2, 1.0, -1.0}), 1e-2, 1e-2);
       },
       {"box_lu", "bound 2"}},
      {"lower == upper",
       [=] {
         BoxSoftConstraint("box_eq", nx, nu, with(1, {K::kInput, 1, 0.5, 0.5}), 1e-2, 1e-2);
       },
       {"box_eq", "bound 1"}},
      {"infinite bound",
       [=] {
         BoxSoftConstraint("box_inf", nx, nu, with(0, {K::kInput, 0, -inf, 1.0}), 1e-2, 1e-2);
       },
       {"box_inf", "bound 0"}},
      {"input index = nu",
       [=] {
         BoxSoftConstraint("box_iu", nx, nu, with(3, {K::kInput, nu, -1, 1}), 1e-2, 1e-2);
       },
       {"box_iu", "bound 3", "index"}},
      {"state index = nx",
       [=] {
         BoxSoftConstraint("box_ix", nx, nu, with(4, {K::kState, nx, -1, 1}), 1e-2, 1e-2);
       },
       {"box_ix", "bound 4", "index"}},
      {"negative index",
       [=] {
         BoxSoftConstraint("box_ineg", nx, nu, with(5, {K::kState, -1, -1, 1}), 1e-2, 1e-2);
       },
       {"box_ineg", "bound 5", "index"}},
  };
}

RobotProblemSettings robotSettings(bool end_effector) {
  RobotProblemSettings settings = defaultRobotProblemSettings(robot());
  if (end_effector) {
    settings.end_effector_cost = true;
    settings.end_effector_weights = poseWeights(100, 10);
  }
  return settings;
}

// Every term of makeRobotProblem. The problem's terms are const; they were created non-const
// (make_shared), so the window test may set their ActivationWindow on this private copy.
std::vector<CostCase> robotProblemCases(bool end_effector) {
  const RobotProblemSettings settings = robotSettings(end_effector);
  const OptimalControlProblem problem = makeRobotProblem(robot(), settings);
  // Definitions of the documented terms, from the settings (not from the terms).
  std::vector<BoxBound> joint_bounds = armJointBounds(), torque_bounds = torqueBounds();
  auto definition = [&](const std::string& name) -> Definition {
    if (name == "tracking")
      return trackingDefinition(settings.state_weights, settings.input_weights);
    if (name == "terminal") return trackingDefinition(settings.terminal_weights, Vector());
    if (name == "end_effector") return poseDefinition(settings.end_effector_weights);
    if (name == "joint_limits")
      return boxDefinition(joint_bounds, settings.joint_limit_mu, settings.joint_limit_delta);
    if (name == "torque_limits")
      return boxDefinition(torque_bounds, settings.torque_limit_mu, settings.torque_limit_delta);
    return {};
  };
  Sampler s(end_effector ? 505 : 404);
  Reference ref = timeVaryingReference(s);
  if (end_effector) setRandomPoses(ref, s);
  auto make = [&](const std::shared_ptr<const CostTerm>& term, bool terminal,
                  const std::string& label) {
    CostCase c{label, std::const_pointer_cast<CostTerm>(term),
               ref,   terminal,
               {},    definition(term->name())};
    if (const auto* box = dynamic_cast<const BoxSoftConstraint*>(term.get()); box && !terminal)
      c.points = boxPoints(s, box->bounds(), box->delta());
    else
      c.points = randomPoints(s, terminal);
    return c;
  };
  std::vector<CostCase> cases;
  for (size_t i = 0; i < problem.running.size(); ++i)
    cases.push_back(make(problem.running[i], false,
                         "running[" + std::to_string(i) + "] " + problem.running[i]->name()));
  for (size_t i = 0; i < problem.terminal.size(); ++i)
    cases.push_back(make(problem.terminal[i], true,
                         "terminal[" + std::to_string(i) + "] " + problem.terminal[i]->name()));
  return cases;
}

std::vector<BadInput> robotProblemBadInputs() {
  auto build = [](std::function<void(RobotProblemSettings&)> change) {
    return [change] {
      RobotProblemSettings s = robotSettings(true);
      change(s);
      makeRobotProblem(robot(), s);
    };
  };
  return {
      {"state_weights size", build([](auto& s) { s.state_weights.resize(3); }), {"state_weights"}},
      {"input_weights size", build([](auto& s) { s.input_weights.resize(0); }), {"input_weights"}},
      {"terminal_weights size",
       build([](auto& s) { s.terminal_weights.resize(17); }),
       {"terminal_weights"}},
      {"negative state weight",
       build([](auto& s) { s.state_weights[2] = -1.0; }),
       {"tracking", "weight"}},
      {"negative terminal weight",
       build([](auto& s) { s.terminal_weights[0] = -1.0; }),
       {"terminal", "weight"}},
      {"unknown end-effector frame",
       build([](auto& s) { s.end_effector_frame = "nowhere"; }),
       {"end_effector", "nowhere"}},
      {"negative end-effector weight",
       build([](auto& s) { s.end_effector_weights[4] = -1.0; }),
       {"end_effector", "weight"}},
      {"joint_limit_mu = 0",
       build([](auto& s) { s.joint_limit_mu = 0.0; }),
       {"joint_limits", "mu"}},
      {"torque_limit_delta < 0",
       build([](auto& s) { s.torque_limit_delta = -1.0; }),
       {"torque_limits", "delta"}},
  };
}

void PrintTo(const CostFactory& f, std::ostream* os) {
  *os << f.name;
}

std::vector<CostFactory> factories() {
  return {
      {"QuadraticTrackingCost", trackingCases, trackingBadInputs},
      {"EndEffectorPoseCost", poseCases, poseBadInputs},
      {"BoxSoftConstraint", boxCases, boxBadInputs},
      {"RobotProblem", [] { return robotProblemCases(false); }, robotProblemBadInputs},
      {"RobotProblemWithEndEffector", [] { return robotProblemCases(true); },
       robotProblemBadInputs},
  };
}

// ---------------------------------------------------------------------------------------------
// The checks (AssertionResult so that the mutant tests can assert that they fail).

QuadraticApproximation expand(const CostCase& c, CostData& data, double t, ConstVectorRef x,
                              ConstVectorRef u, double scale) {
  QuadraticApproximation q(robot().nx(), robot().nu());
  c.term->addQuadratic(data, c.ref, t, x, u, scale, q);
  return q;
}

// [dx; du] and [dxx dux^T; dux duu] restricted to the first nu inputs (0 for terminal terms).
Vector gradientOf(const QuadraticApproximation& q, int nu) {
  Vector g(q.dx.size() + nu);
  g << q.dx, q.du.head(nu);
  return g;
}
Matrix hessianOf(const QuadraticApproximation& q, int nu) {
  const int nx = static_cast<int>(q.dx.size());
  Matrix h(nx + nu, nx + nu);
  h.topLeftCorner(nx, nx) = q.dxx;
  h.topRightCorner(nx, nu) = q.dux.topRows(nu).transpose();
  h.bottomLeftCorner(nu, nx) = q.dux.topRows(nu);
  h.bottomRightCorner(nu, nu) = q.duu.topLeftCorner(nu, nu);
  return h;
}

// max over the fields of relativeError(a.field, b.field).
double quadraticError(const QuadraticApproximation& a, const QuadraticApproximation& b) {
  return std::max({relativeError(Matrix::Constant(1, 1, a.value), Matrix::Constant(1, 1, b.value)),
                   relativeError(a.dx, b.dx), relativeError(a.du, b.du),
                   relativeError(a.dxx, b.dxx), relativeError(a.duu, b.duu),
                   relativeError(a.dux, b.dux)});
}

QuadraticApproximation combine(const QuadraticApproximation& a, double alpha,
                               const QuadraticApproximation& b, double beta) {
  QuadraticApproximation c = a;
  c.value = alpha * a.value + beta * b.value;
  c.dx = alpha * a.dx + beta * b.dx;
  c.du = alpha * a.du + beta * b.du;
  c.dxx = alpha * a.dxx + beta * b.dxx;
  c.duu = alpha * a.duu + beta * b.duu;
  c.dux = alpha * a.dux + beta * b.dux;
  return c;
}

std::string where(const CostCase& c, const Point& p) {
  return c.label + " at t = " + std::to_string(p.t);
}

// 1. Gradient vs central differences of value(); q.value == value(); no input terms when terminal.
::testing::AssertionResult checkGradient(const CostCase& c, const Point& p) {
  auto data = c.term->createData();
  const int nx = static_cast<int>(p.x.size()), nu = static_cast<int>(p.u.size());
  const QuadraticApproximation q = expand(c, *data, p.t, p.x, p.u, 1.0);
  const double v = c.term->value(*data, c.ref, p.t, p.x, p.u);
  if (!std::isfinite(v)) return ::testing::AssertionFailure() << where(c, p) << ": value " << v;
  if (std::abs(q.value - v) > kExactTol * std::max(1.0, std::abs(v)))
    return ::testing::AssertionFailure()
           << where(c, p) << ": q.value " << q.value << " != value() " << v;
  Vector z(nx + nu);
  z << p.x, p.u;
  const auto f = [&](const Vector& y) {
    Vector out(1);
    out[0] = c.term->value(*data, c.ref, p.t, y.head(nx), y.tail(nu));
    return out;
  };
  const Vector fd = centralDifference(f, z).transpose();
  const Vector g = gradientOf(q, nu);
  const double err = relativeError(g, fd);
  if (!(err <= kGradientTol))
    return ::testing::AssertionFailure()
           << where(c, p) << ": gradient relative error " << err << "\nanalytic " << g.transpose()
           << "\nfinite d " << fd.transpose();
  if (nu < q.du.size() && !(q.du.isZero(0.0) && q.duu.isZero(0.0) && q.dux.isZero(0.0)))
    return ::testing::AssertionFailure() << where(c, p) << ": terminal term wrote input terms";
  return ::testing::AssertionSuccess();
}

// 2. Hessian: 2 J^T J of the residual for least-squares terms, else d(gradient)/dz.
::testing::AssertionResult checkHessian(const CostCase& c, const Point& p) {
  auto data = c.term->createData();
  const int nx = static_cast<int>(p.x.size()), nu = static_cast<int>(p.u.size());
  const QuadraticApproximation q = expand(c, *data, p.t, p.x, p.u, 1.0);
  Vector z(nx + nu);
  z << p.x, p.u;
  Matrix expected;
  const int nr = c.term->residualSize();
  if (nr > 0) {
    const auto res = [&](const Vector& y) {
      Vector r = Vector::Constant(nr, std::nan(""));
      c.term->residual(*data, c.ref, p.t, y.head(nx), y.tail(nu), r);
      return r;
    };
    const Vector r0 = res(z);
    const double v = c.term->value(*data, c.ref, p.t, p.x, p.u);
    if (!(std::abs(v - r0.squaredNorm()) <= kExactTol * std::max(1.0, std::abs(v))))
      return ::testing::AssertionFailure()
             << where(c, p) << ": value() " << v << " != |residual|^2 " << r0.squaredNorm();
    const Matrix jac = centralDifference(res, z);
    expected = 2.0 * jac.transpose() * jac;
  } else {
    const auto grad = [&](const Vector& y) {
      return gradientOf(expand(c, *data, p.t, y.head(nx), y.tail(nu), 1.0), nu);
    };
    expected = centralDifference(grad, z);
  }
  const Matrix h = hessianOf(q, nu);
  const double err = relativeError(h, expected);
  if (!(err <= kHessianTol))
    return ::testing::AssertionFailure()
           << where(c, p) << ": Hessian relative error " << err << " ("
           << (nr > 0 ? "2 J^T J" : "d gradient") << ")\nanalytic\n"
           << h << "\nexpected\n"
           << expected;
  return ::testing::AssertionSuccess();
}

// 3. [dxx dux^T; dux duu] symmetric and positive semidefinite.
::testing::AssertionResult checkSymmetricPsd(const CostCase& c, const Point& p) {
  auto data = c.term->createData();
  const QuadraticApproximation q = expand(c, *data, p.t, p.x, p.u, 1.0);
  const int nx = static_cast<int>(q.dx.size()), nu = static_cast<int>(q.du.size());
  Matrix h(nx + nu, nx + nu);
  h << q.dxx, q.dux.transpose(), q.dux, q.duu;
  const double size = std::max(1.0, h.cwiseAbs().maxCoeff());
  const double asym = (h - h.transpose()).cwiseAbs().maxCoeff() / size;
  if (!(asym <= kExactTol))
    return ::testing::AssertionFailure() << where(c, p) << ": Hessian asymmetry " << asym;
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (h + h.transpose()),
                                                  Eigen::EigenvaluesOnly);
  const double min_eig = eig.eigenvalues().minCoeff();
  if (!(min_eig >= -1e-10 * size))
    return ::testing::AssertionFailure()
           << where(c, p) << ": Hessian not PSD, min eigenvalue " << min_eig;
  return ::testing::AssertionSuccess();
}

// 4. addQuadratic adds scale times the scale-1 expansion (and adds, not assigns).
::testing::AssertionResult checkScaleAndAccumulation(const CostCase& c, const Point& p,
                                                     unsigned seed) {
  auto data = c.term->createData();
  const QuadraticApproximation q1 = expand(c, *data, p.t, p.x, p.u, 1.0);
  for (const double s : {0.0, 0.25, 3.5}) {
    const double err = quadraticError(expand(c, *data, p.t, p.x, p.u, s), combine(q1, s, q1, 0.0));
    if (!(err <= kExactTol))
      return ::testing::AssertionFailure()
             << where(c, p) << ": scale " << s << " is not s * (scale 1), error " << err;
  }
  QuadraticApproximation twice(robot().nx(), robot().nu());
  c.term->addQuadratic(*data, c.ref, p.t, p.x, p.u, 1.0, twice);
  c.term->addQuadratic(*data, c.ref, p.t, p.x, p.u, 1.0, twice);
  const double err2 = quadraticError(twice, combine(q1, 2.0, q1, 0.0));
  if (!(err2 <= kExactTol))
    return ::testing::AssertionFailure()
           << where(c, p) << ": two calls do not double, error " << err2;
  std::srand(seed);
  QuadraticApproximation q0(robot().nx(), robot().nu());
  q0.value = 3.0;
  q0.dx.setRandom();
  q0.du.setRandom();
  q0.dxx.setRandom();
  q0.duu.setRandom();
  q0.dux.setRandom();
  QuadraticApproximation acc = q0;
  c.term->addQuadratic(*data, c.ref, p.t, p.x, p.u, 0.5, acc);
  const double err3 = quadraticError(acc, combine(q0, 1.0, q1, 0.5));
  if (!(err3 <= kExactTol))
    return ::testing::AssertionFailure()
           << where(c, p) << ": does not add onto existing contents, error " << err3;
  return ::testing::AssertionSuccess();
}

// 5. With window [t0, t1) the problem sums see the term only inside the window.
::testing::AssertionResult checkWindow(const CostCase& c, const Point& p) {
  const double t0 = 0.4, t1 = 1.7;
  const ActivationWindow saved = c.term->window;
  c.term->window = {t0, t1};
  OptimalControlProblem problem;
  problem.dynamics = std::make_shared<RobotDynamics>(robot());
  (c.terminal ? problem.terminal : problem.running).push_back(c.term);
  ProblemData pd = createProblemData(problem);
  auto data = c.term->createData();
  const double scale = 0.7;
  ::testing::AssertionResult result = ::testing::AssertionSuccess();
  const double inside[] = {t0, 0.5 * (t0 + t1), t1 - 1e-9, p.t >= t0 && p.t < t1 ? p.t : 1.0};
  const double outside[] = {t0 - 1e-9, t1, t1 + 0.5, -3.0, 1e6};
  for (const double t : inside) {
    const double v = c.term->value(*data, c.ref, t, p.x, p.u);
    QuadraticApproximation q(robot().nx(), robot().nu());
    q.dx.setConstant(7.0);  // must be overwritten
    double sum;
    QuadraticApproximation expected;
    if (c.terminal) {
      sum = terminalCost(problem, pd, c.ref, t, p.x);
      terminalQuadratic(problem, pd, c.ref, t, p.x, q);
      expected = expand(c, *data, t, p.x, p.u, 1.0);
    } else {
      sum = runningCost(problem, pd, c.ref, t, p.x, p.u);
      runningQuadratic(problem, pd, c.ref, t, p.x, p.u, scale, q);
      expected = expand(c, *data, t, p.x, p.u, scale);
    }
    if (!(std::abs(sum - v) <= kExactTol * std::max(1.0, std::abs(v))) ||
        !(quadraticError(q, expected) <= kExactTol)) {
      result = ::testing::AssertionFailure()
               << c.label << ": inside the window at t = " << t << " the problem cost " << sum
               << " != value() " << v << " or its quadratic differs";
      break;
    }
  }
  for (const double t : outside) {
    QuadraticApproximation q(robot().nx(), robot().nu());
    q.value = 5.0;
    q.dx.setConstant(7.0);
    q.dxx.setConstant(1.0);
    double sum;
    if (c.terminal) {
      sum = terminalCost(problem, pd, c.ref, t, p.x);
      terminalQuadratic(problem, pd, c.ref, t, p.x, q);
    } else {
      sum = runningCost(problem, pd, c.ref, t, p.x, p.u);
      runningQuadratic(problem, pd, c.ref, t, p.x, p.u, scale, q);
    }
    const QuadraticApproximation zero(robot().nx(), robot().nu());
    if (sum != 0.0 || quadraticError(q, zero) != 0.0) {
      result = ::testing::AssertionFailure() << c.label << ": outside the window at t = " << t
                                             << " the problem cost is " << sum << ", not 0";
      break;
    }
  }
  c.term->window = saved;
  return result;
}

// ---------------------------------------------------------------------------------------------
// The contract suite.

class CostContract : public ::testing::TestWithParam<CostFactory> {
 protected:
  void SetUp() override {
    cases_ = GetParam().cases();
    ASSERT_FALSE(cases_.empty());
    for (const CostCase& c : cases_) {
      ASSERT_TRUE(c.term) << c.label;
      ASSERT_GE(static_cast<int>(c.points.size()), 20) << c.label;
      ASSERT_EQ(c.ref.nx(), robot().nx());
    }
  }
  std::vector<CostCase> cases_;
};

TEST_P(CostContract, GradientMatchesFiniteDifferencesOfValue) {
  for (const CostCase& c : cases_)
    for (const Point& p : c.points)
      EXPECT_TRUE(checkGradient(c, p));
}

TEST_P(CostContract, HessianIsGaussNewtonOfResidualOrDerivativeOfGradient) {
  for (const CostCase& c : cases_)
    for (const Point& p : c.points)
      EXPECT_TRUE(checkHessian(c, p));
}

TEST_P(CostContract, HessianIsSymmetricPositiveSemidefinite) {
  for (const CostCase& c : cases_)
    for (const Point& p : c.points)
      EXPECT_TRUE(checkSymmetricPsd(c, p));
}

TEST_P(CostContract, AddQuadraticAddsScaleTimesExpansion) {
  unsigned seed = 1;
  for (const CostCase& c : cases_)
    for (const Point& p : c.points)
      EXPECT_TRUE(checkScaleAndAccumulation(c, p, seed++));
}

TEST_P(CostContract, ActivationWindowGatesProblemCost) {
  for (const CostCase& c : cases_)
    for (const Point& p : c.points)
      EXPECT_TRUE(checkWindow(c, p));
}

TEST_P(CostContract, ValueMatchesDefinition) {
  int checked = 0;
  for (const CostCase& c : cases_) {
    if (!c.definition) continue;  // a term without a written-out definition
    auto data = c.term->createData();
    for (const Point& p : c.points) {
      const double v = c.term->value(*data, c.ref, p.t, p.x, p.u), d = c.definition(c.ref, p);
      EXPECT_NEAR(v, d, 1e-10 * std::max(1.0, std::abs(d))) << where(c, p);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST_P(CostContract, UsesTheReferenceOnlyAtTimeT) {
  // Replacing the reference by the constant one equal to its values at t changes nothing.
  const int nx = robot().nx(), nu = robot().nu();
  for (const CostCase& c : cases_) {
    auto data = c.term->createData();
    for (const Point& p : c.points) {
      Reference frozen(nx, nu);
      Vector xd(nx), ud(nu);
      c.ref.state(p.t, xd);
      c.ref.input(p.t, ud);
      frozen.setConstant(xd, ud);
      if (c.ref.hasPose())
        frozen.setPose({p.t + 5.0}, {c.ref.position(p.t)}, {c.ref.quaternion(p.t)});
      const double v = c.term->value(*data, c.ref, p.t, p.x, p.u);
      const double vf = c.term->value(*data, frozen, p.t, p.x, p.u);
      EXPECT_NEAR(v, vf, kExactTol * std::max(1.0, std::abs(v))) << where(c, p);
      QuadraticApproximation q(nx, nu), qf(nx, nu);
      c.term->addQuadratic(*data, c.ref, p.t, p.x, p.u, 1.0, q);
      c.term->addQuadratic(*data, frozen, p.t, p.x, p.u, 1.0, qf);
      EXPECT_LT(quadraticError(q, qf), kExactTol) << where(c, p);
    }
  }
}

TEST_P(CostContract, ReferenceVariesInTime) {
  // The points must exercise references that differ in time (else tracking is not tested for
  // using ref(t)): the value at some point changes when only t moves by a knot spacing.
  for (const CostCase& c : cases_) {
    if (dynamic_cast<const BoxSoftConstraint*>(c.term.get())) continue;  // no reference
    if (c.label.rfind("far_orientation", 0) == 0) continue;              // constant pose on purpose
    auto data = c.term->createData();
    bool varies = false;
    for (const Point& p : c.points)
      varies |= c.term->value(*data, c.ref, p.t, p.x, p.u) !=
                c.term->value(*data, c.ref, p.t + kKnotSpacing, p.x, p.u);
    EXPECT_TRUE(varies) << c.label;
  }
}

TEST_P(CostContract, ConstructorsRejectBadInputNamingTheTerm) {
  const std::vector<BadInput> bad = GetParam().bad_inputs();
  ASSERT_FALSE(bad.empty());
  for (const BadInput& b : bad) {
    try {
      b.construct();
      ADD_FAILURE() << b.what << ": no exception";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      for (const std::string& s : b.message)
        EXPECT_NE(msg.find(s), std::string::npos)
            << b.what << ": message '" << msg << "' does not contain '" << s << "'";
    } catch (const std::exception& e) {
      ADD_FAILURE() << b.what << ": not std::invalid_argument: " << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllCostTerms, CostContract, ::testing::ValuesIn(factories()),
                         [](const ::testing::TestParamInfo<CostFactory>& info) {
                           return info.param.name;
                         });

TEST(CostContractCoverage, RobotProblemTermsAndBarrierRegionsAreExercised) {
  // The default problem has the tracking, joint-limit, torque-limit and terminal terms; the box
  // points of every factory visit the log region and the relaxed region, violated included.
  const std::vector<CostCase> cases = robotProblemCases(false);
  std::vector<std::string> names;
  for (const CostCase& c : cases)
    names.push_back(c.term->name());
  for (const char* n : {"tracking", "joint_limits", "torque_limits", "terminal"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  std::vector<CostCase> boxes = boxCases();
  for (const CostCase& c : cases)
    if (dynamic_cast<const BoxSoftConstraint*>(c.term.get())) boxes.push_back(c);
  for (const CostCase& c : boxes) {
    const auto& box = dynamic_cast<const BoxSoftConstraint&>(*c.term);
    int log = 0, relaxed = 0, violated = 0;
    for (const Point& p : c.points)
      for (const BoxBound& b : box.bounds()) {
        const double z = b.kind == BoxBound::Kind::kState ? p.x[b.index] : p.u[b.index];
        for (const double h : {z - b.lower, b.upper - z}) {
          log += h > box.delta();
          relaxed += h <= box.delta();
          violated += h < 0.0;
        }
      }
    EXPECT_GT(log, 0) << c.label;
    EXPECT_GT(relaxed, violated) << c.label;  // feasible relaxed points too
    EXPECT_GT(violated, 0) << c.label;
  }
}

// ---------------------------------------------------------------------------------------------
// Mutants: the checks must catch a broken term.

enum class Mutation {
  kGradientStateSign,
  kGradientInputSign,
  kHalfHessian,
  kSpuriousCrossTerm,
  kNegativeCurvature,
  kAsymmetricHessian,
  kAssignsInsteadOfAdds,
  kGradientIgnoresScale,
  kResidualScaled,
};

class MutantCost : public CostTerm {
 public:
  MutantCost(std::shared_ptr<const CostTerm> inner, Mutation m)
      : CostTerm(inner->name()), inner_(std::move(inner)), m_(m) {}
  std::unique_ptr<CostData> createData() const override { return inner_->createData(); }
  double value(CostData& d, const Reference& ref, double t, ConstVectorRef x,
               ConstVectorRef u) const override {
    return inner_->value(d, ref, t, x, u);
  }
  void addQuadratic(CostData& d, const Reference& ref, double t, ConstVectorRef x, ConstVectorRef u,
                    double scale, QuadraticApproximation& q) const override {
    QuadraticApproximation tmp(static_cast<int>(q.dx.size()), static_cast<int>(q.du.size()));
    const bool unscaled = m_ == Mutation::kGradientIgnoresScale;
    inner_->addQuadratic(d, ref, t, x, u, unscaled ? 1.0 : scale, tmp);
    Eigen::Index i;
    switch (m_) {
      case Mutation::kGradientStateSign:
        tmp.dx.cwiseAbs().maxCoeff(&i);
        tmp.dx[i] = -tmp.dx[i];
        break;
      case Mutation::kGradientInputSign:
        tmp.du.cwiseAbs().maxCoeff(&i);
        tmp.du[i] = -tmp.du[i];
        break;
      case Mutation::kHalfHessian:
        tmp.dxx *= 0.5;
        tmp.duu *= 0.5;
        break;
      case Mutation::kSpuriousCrossTerm:
        tmp.dux(0, 0) += 1.0;
        break;
      case Mutation::kNegativeCurvature:
        tmp.dxx(0, 0) = -1.0 - std::abs(tmp.dxx(0, 0));
        break;
      case Mutation::kAsymmetricHessian:
        tmp.dxx(0, 1) += 1.0;
        break;
      case Mutation::kGradientIgnoresScale:
        tmp.value *= scale;
        tmp.dxx *= scale;
        tmp.duu *= scale;
        tmp.dux *= scale;
        break;
      default:
        break;
    }
    if (m_ == Mutation::kAssignsInsteadOfAdds) {
      q = tmp;
      return;
    }
    q = combine(q, 1.0, tmp, 1.0);
  }
  int residualSize() const override { return inner_->residualSize(); }
  void residual(CostData& d, const Reference& ref, double t, ConstVectorRef x, ConstVectorRef u,
                VectorRef r) const override {
    inner_->residual(d, ref, t, x, u, r);
    if (m_ == Mutation::kResidualScaled) r *= 1.1;
  }

 private:
  std::shared_ptr<const CostTerm> inner_;
  Mutation m_;
};

TEST(CostContractChecks, CatchMutatedTerms) {
  const CostCase tracking = trackingCases()[0];
  const CostCase pose = poseCases()[0];
  const CostCase box = boxCases()[2];  // mixed state and input bounds, no residual
  using Check = std::function<::testing::AssertionResult(const CostCase&, const Point&)>;
  const Check gradient = checkGradient, hessian = checkHessian, psd = checkSymmetricPsd;
  const Check scale = [](const CostCase& c, const Point& p) {
    return checkScaleAndAccumulation(c, p, 7);
  };
  struct Expectation {
    Mutation m;
    const CostCase* base;
    Check check;
    const char* what;
  };
  const Expectation expectations[] = {
      {Mutation::kGradientStateSign, &tracking, gradient, "state gradient sign, tracking"},
      {Mutation::kGradientStateSign, &pose, gradient, "state gradient sign, pose"},
      {Mutation::kGradientStateSign, &box, gradient, "state gradient sign, box"},
      {Mutation::kGradientInputSign, &tracking, gradient, "input gradient sign, tracking"},
      {Mutation::kGradientInputSign, &box, gradient, "input gradient sign, box"},
      {Mutation::kHalfHessian, &tracking, hessian, "half Hessian, tracking (2 J^T J)"},
      {Mutation::kHalfHessian, &pose, hessian, "half Hessian, pose (2 J^T J)"},
      {Mutation::kHalfHessian, &box, hessian, "half Hessian, box (d gradient)"},
      {Mutation::kSpuriousCrossTerm, &tracking, hessian, "spurious dux, tracking"},
      {Mutation::kSpuriousCrossTerm, &box, hessian, "spurious dux, box"},
      {Mutation::kNegativeCurvature, &pose, psd, "negative curvature"},
      {Mutation::kAsymmetricHessian, &tracking, psd, "asymmetric Hessian"},
      {Mutation::kAssignsInsteadOfAdds, &tracking, scale, "assigns instead of adding"},
      {Mutation::kGradientIgnoresScale, &pose, scale, "gradient ignores scale"},
      {Mutation::kResidualScaled, &tracking, hessian, "residual inconsistent with value"},
  };
  for (const Expectation& e : expectations) {
    CostCase mutant = *e.base;
    mutant.term = std::make_shared<MutantCost>(e.base->term, e.m);
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(e.check(*e.base, e.base->points[i])) << e.what << " (unmutated)";
      EXPECT_FALSE(e.check(mutant, mutant.points[i])) << e.what << ": mutant not caught";
    }
  }
}

// ---------------------------------------------------------------------------------------------
// relaxedBarrier, directly.

struct BarrierParams {
  double mu, delta;
};
const BarrierParams kBarrierParams[] = {{1e-2, 1e-2}, {1e-2, 1e-3}, {0.5, 0.2}, {3.0, 1e-4}};

TEST(RelaxedBarrier, IsC2AtDelta) {
  for (const auto [mu, delta] : kBarrierParams) {
    const BarrierValue at = relaxedBarrier(delta, mu, delta);
    // The log branch's value, slope and curvature at h = delta.
    EXPECT_NEAR(at.value, -mu * std::log(delta), 1e-14 * std::abs(mu * std::log(delta)));
    EXPECT_NEAR(at.first, -mu / delta, 1e-14 * mu / delta);
    EXPECT_NEAR(at.second, mu / (delta * delta), 1e-14 * mu / (delta * delta));
    // One-sided limits agree (a jump in any of value/first/second would show here).
    const double eps = 1e-9;
    const BarrierValue below = relaxedBarrier(delta * (1.0 - eps), mu, delta);
    const BarrierValue above = relaxedBarrier(delta * (1.0 + eps), mu, delta);
    EXPECT_NEAR(below.value, above.value, 10 * eps * mu);
    EXPECT_NEAR(below.first, above.first, 10 * eps * mu / delta);
    EXPECT_NEAR(below.second, above.second, 10 * eps * mu / (delta * delta));
  }
}

TEST(RelaxedBarrier, DerivativesMatchFiniteDifferencesOnBothSides) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (const auto [mu, delta] : kBarrierParams)
    for (int i = 0; i < 40; ++i) {
      // Even i: relaxed region h in [-5 delta, 0.999 delta]; odd i: log region [1.001, 20] delta.
      const double h =
          i % 2 == 0 ? delta * (-5.0 + 5.999 * uni(rng)) : delta * (1.001 + 19.0 * uni(rng));
      const double step = 1e-5 * delta;
      const Vector at = Vector::Constant(1, h);
      const auto value = [&](const Vector& y) {
        return Vector::Constant(1, relaxedBarrier(y[0], mu, delta).value);
      };
      const auto first = [&](const Vector& y) {
        return Vector::Constant(1, relaxedBarrier(y[0], mu, delta).first);
      };
      const BarrierValue b = relaxedBarrier(h, mu, delta);
      EXPECT_LT(relativeError(Matrix::Constant(1, 1, b.first), centralDifference(value, at, step)),
                1e-6)
          << "mu " << mu << " delta " << delta << " h " << h;
      EXPECT_LT(relativeError(Matrix::Constant(1, 1, b.second), centralDifference(first, at, step)),
                1e-6)
          << "mu " << mu << " delta " << delta << " h " << h;
      EXPECT_LT(b.first, 0.0);  // decreasing everywhere
      EXPECT_GT(b.second, 0.0);
    }
}

TEST(RelaxedBarrier, RelaxedCurvatureIsCappedAndLogRegionIsMinusMuLogH) {
  for (const auto [mu, delta] : kBarrierParams) {
    for (const double f : {1.0, 0.7, 0.0, -1.0, -100.0, -1e6}) {
      const double h = f * delta;
      const BarrierValue b = relaxedBarrier(h, mu, delta);
      EXPECT_DOUBLE_EQ(b.second, mu / (delta * delta)) << "h " << h;
      const double zeta = (h - 2.0 * delta) / delta;
      EXPECT_NEAR(b.value, -mu * std::log(delta) + 0.5 * mu * (zeta * zeta - 1.0),
                  1e-12 * std::max(1.0, std::abs(b.value)));
      EXPECT_TRUE(std::isfinite(b.value) && std::isfinite(b.first)) << "h " << h;
    }
    for (const double f : {1.0 + 1e-6, 1.5, 10.0, 1e4}) {
      const double h = f * delta;
      const BarrierValue b = relaxedBarrier(h, mu, delta);
      EXPECT_DOUBLE_EQ(b.value, -mu * std::log(h)) << "h " << h;
      EXPECT_DOUBLE_EQ(b.first, -mu / h) << "h " << h;
      EXPECT_DOUBLE_EQ(b.second, mu / (h * h)) << "h " << h;
    }
  }
}

TEST(BoxSoftConstraint, ValueIsSumOfBarriersOnBothSidesIncludingViolation) {
  const int nx = robot().nx(), nu = robot().nu();
  const double mu = 0.2, delta = 0.05;
  const BoxSoftConstraint box(
      "box", nx, nu,
      {{BoxBound::Kind::kState, 6, -1.0, 2.0}, {BoxBound::Kind::kInput, 4, -3.0, 3.0}}, mu, delta);
  Vector x = Vector::Zero(nx), u = Vector::Zero(nu);
  x[6] = -1.02;  // violated below: h = -0.02 (relaxed), other side h = 3.02 (log)
  u[4] = 2.97;   // relaxed above: h = 0.03, other side h = 5.97
  const Reference ref(nx, nu);
  auto data = box.createData();
  const double expected =
      relaxedBarrier(-0.02, mu, delta).value + relaxedBarrier(3.02, mu, delta).value +
      relaxedBarrier(6.0 - 0.03, mu, delta).value + relaxedBarrier(0.03, mu, delta).value;
  EXPECT_NEAR(box.value(*data, ref, 0.0, x, u), expected, 1e-12);
  QuadraticApproximation q(nx, nu);
  box.addQuadratic(*data, ref, 0.0, x, u, 1.0, q);
  EXPECT_NEAR(q.dxx(6, 6), mu / (delta * delta) + mu / (3.02 * 3.02), 1e-9);
  EXPECT_NEAR(q.duu(4, 4), mu / (delta * delta) + mu / (5.97 * 5.97), 1e-9);
  EXPECT_LT(q.dx[6], 0.0);  // pushes x[6] up, back into the box
  EXPECT_GT(q.du[4], 0.0);  // pushes u[4] down
  EXPECT_EQ(q.dxx.cwiseAbs().sum() - std::abs(q.dxx(6, 6)), 0.0);
}

// ---------------------------------------------------------------------------------------------
// quaternionError and the quaternion sign.

TEST(QuaternionError, IsZeroAtTheTarget) {
  Sampler s(31);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector4d q = s.unitQuaternion();
    EXPECT_LT(quaternionError(q, q).norm(), 1e-15);
    EXPECT_LT(quaternionError(-q, q).norm(), 1e-15);  // same rotation
  }
}

TEST(QuaternionError, NormIsSinHalfAngleAboutRandomAxis) {
  Sampler s(32);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector4d q = s.unitQuaternion();
    const Eigen::Vector3d axis = s.unitVector();
    const double angle = s.uniform(0.0, kPi);
    const Eigen::Vector4d r = axisAngle(axis, angle);
    // Desired = current rotated by `angle` about a world axis: e_O = sin(angle/2) axis (world).
    const Eigen::Vector3d e_world = quaternionError(q, quatMul(r, q));
    EXPECT_NEAR(e_world.norm(), std::sin(0.5 * angle), 1e-12) << angle;
    EXPECT_LT((e_world - std::sin(0.5 * angle) * axis).norm(), 1e-12) << angle;
    // About a body axis: same magnitude.
    EXPECT_NEAR(quaternionError(q, quatMul(q, r)).norm(), std::sin(0.5 * angle), 1e-12) << angle;
  }
}

TEST(EndEffectorPoseCost, QuaternionSignDoesNotMatter) {
  const EndEffectorPoseCost cost("ee", robot(), "grasp", poseWeights(100, 10));
  auto data = cost.createData();
  Sampler s(33);
  const int nx = robot().nx(), nu = robot().nu();
  for (int i = 0; i < 30; ++i) {
    const Vector x = s.state(), u = s.input();
    const GraspPose current = graspPose(x);
    // At the current pose, with either sign of its quaternion: zero cost.
    for (const double sign : {1.0, -1.0}) {
      Reference at(nx, nu);
      at.setPose({0.0}, {current.position}, {sign * current.quaternion});
      EXPECT_LT(cost.value(*data, at, 0.0, x, u), 1e-20) << sign;
    }
    // A random target and its negation: same value and expansion.
    const Eigen::Vector4d qd = s.unitQuaternion();
    const Eigen::Vector3d pd(s.uniform(-1, 1), s.uniform(-1, 1), s.uniform(0, 1.5));
    Reference plus(nx, nu), minus(nx, nu);
    plus.setPose({0.0}, {pd}, {qd});
    minus.setPose({0.0}, {pd}, {-qd});
    const double vp = cost.value(*data, plus, 0.0, x, u);
    const double vm = cost.value(*data, minus, 0.0, x, u);
    EXPECT_NEAR(vp, vm, 1e-12 * std::max(1.0, vp));
    QuadraticApproximation qp(nx, nu), qm(nx, nu);
    cost.addQuadratic(*data, plus, 0.0, x, u, 1.0, qp);
    cost.addQuadratic(*data, minus, 0.0, x, u, 1.0, qm);
    EXPECT_LT(quadraticError(qp, qm), 1e-12);
  }
}

}  // namespace
}  // namespace aimpc::ocp
