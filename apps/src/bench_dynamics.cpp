#include "bench_dynamics.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/robot_data.h"
#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/planning_actuation.h"
#include "aimpc/sim/robot_model_builder.h"
#include "aimpc/solver/rk4.h"

namespace aimpc::apps {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Mean microseconds per call over `repeats` calls after one warm-up call.
template <class F>
double timePerCall(int repeats, F&& call) {
  using clock = std::chrono::steady_clock;
  call();
  const auto t0 = clock::now();
  for (int r = 0; r < repeats; ++r)
    call();
  const auto t1 = clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count() / repeats;
}

}  // namespace

std::string benchDynamics(const BenchDynamicsOptions& o) {
  const std::string path = o.model_path.empty() ? sim::planningModelPath() : o.model_path;
  const sim::MjModelPtr m = sim::loadModel(path);
  const sim::MjDataPtr d = sim::makeData(m.get());
  const model::RobotModel robot = sim::buildRobotModel(m.get());
  model::RobotData data(robot);
  const int nv = robot.nv(), nu = robot.nu(), nx = 2 * nv;

  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<Eigen::VectorXd> xs, us;
  for (int s = 0; s < o.states; ++s) {
    Eigen::VectorXd x(nx), u(nu);
    for (int i = 0; i < nv; ++i) {  // inside joint ranges, so no MuJoCo limit is active
      const auto& dof = robot.dof(i);
      const double lo = dof.limited ? std::max(-0.3, dof.lower) : -0.3;
      const double hi = dof.limited ? std::min(0.3, dof.upper) : 0.3;
      x[i] = lo + (hi - lo) * 0.5 * (uni(rng) + 1.0);
    }
    for (int i = nv; i < nx; ++i)
      x[i] = uni(rng);
    for (int k = 0; k < nu; ++k)
      u[k] = robot.input(k).limit * uni(rng);
    xs.push_back(x);
    us.push_back(u);
  }

  Eigen::MatrixXd a(nx, nx), b(nx, nu);
  std::vector<mjtNum> ad(nx * nx), bd(nx * nu);
  sim::PlanningActuation actuation(robot);
  sim::ScopedControlCallback callback(actuation);
  double sink = 0.0;
  const auto setMujocoState = [&](int s) {
    mju_copy(d->qpos, xs[s].data(), nv);
    mju_copy(d->qvel, xs[s].data() + nv, nv);
    mju_copy(d->ctrl, us[s].data(), nu);
  };
  // All methods are timed state by state, interleaved, so that they share machine conditions.
  std::vector<double> fd_us, lin_us, mj_us, mj_fwd_us, own_fd_us, rk4_us;
  // What the solver linearizes: one RK4 step of the timestep with its exact Jacobians, the
  // discrete transition that mjd_transitionFD differentiates numerically.
  const ocp::RobotDynamics dynamics(robot);
  const auto dyn_data = dynamics.createData();
  solver::Rk4Workspace rk4(nx, nu);
  Eigen::VectorXd x_next(nx);
  Eigen::MatrixXd ad_rk4(nx, nx), bd_rk4(nx, nu);
  Eigen::VectorXd qdd0(nv), xp(nx), up(nu);
  for (int s = 0; s < o.states; ++s) {
    fd_us.push_back(timePerCall(o.repeats, [&] {
      model::forwardDynamics(robot, data, xs[s].head(nv), xs[s].tail(nv), us[s]);
      sink += data.qdd[0];
    }));
    lin_us.push_back(timePerCall(o.repeats, [&] {
      model::stateSpaceJacobians(robot, data, xs[s], us[s], a, b);
      sink += a(nv, 0);
    }));
    // The alternative to analytic derivatives: forward differences of our own dynamics.
    own_fd_us.push_back(timePerCall(std::max(1, o.repeats / 5), [&] {
      model::forwardDynamics(robot, data, xs[s].head(nv), xs[s].tail(nv), us[s]);
      qdd0 = data.qdd;
      for (int j = 0; j < nx + nu; ++j) {
        xp = xs[s];
        up = us[s];
        if (j < nx)
          xp[j] += 1e-7;
        else
          up[j - nx] += 1e-7;
        model::forwardDynamics(robot, data, xp.head(nv), xp.tail(nv), up);
        (j < nx ? a.col(j) : b.col(j - nx)).tail(nv) = (data.qdd - qdd0) * 1e7;
      }
      sink += a(nv, 0);
    }));
    rk4_us.push_back(timePerCall(o.repeats, [&] {
      solver::rk4StepDerivatives(dynamics, *dyn_data, 0.0, xs[s], us[s], m->opt.timestep, rk4,
                                 x_next, ad_rk4, bd_rk4);
      sink += ad_rk4(0, 0);
    }));
    mj_us.push_back(timePerCall(std::max(1, o.repeats / 5), [&] {
      setMujocoState(s);
      const mjtNum time = d->time;
      mjd_transitionFD(m.get(), d.get(), 1e-6, 0, ad.data(), bd.data(), nullptr, nullptr);
      d->time = time;
      sink += ad[0];
    }));
    mj_fwd_us.push_back(timePerCall(o.repeats, [&] {
      setMujocoState(s);
      mj_forward(m.get(), d.get());
      sink += d->qacc[0];
    }));
  }

  const double fd = median(fd_us), lin = median(lin_us), mj = median(mj_us),
               mjf = median(mj_fwd_us), rk4d = median(rk4_us);
  return fmt::format(
      "{{\"benchmark\": \"dynamics\", \"model\": \"{}\", \"nq\": {}, \"nu\": {}, \"states\": {}, "
      "\"repeats\": {}, \"forward_dynamics_us_median\": {:.4f}, "
      "\"linearization_us_median\": {:.4f}, \"mujoco_forward_us_median\": {:.4f}, "
      "\"own_forward_difference_linearization_us_median\": {:.4f}, "
      "\"mjd_transitionFD_us_median\": {:.4f}, \"speedup_linearization_vs_mjd_transitionFD\": "
      "{:.2f}, \"rk4_step_derivatives_us_median\": {:.4f}, "
      "\"speedup_rk4_step_derivatives_vs_mjd_transitionFD\": {:.2f}, \"timestep_s\": {}, "
      "\"checksum\": {:.6g}}}",
      path, nv, nu, o.states, o.repeats, fd, lin, mjf, median(own_fd_us), mj, mj / lin, rk4d,
      mj / rk4d, m->opt.timestep, sink);
}

}  // namespace aimpc::apps
