#include "bench_mpc.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "aimpc/config/mpc_settings.h"
#include "aimpc/mpc/mpc.h"
#include "aimpc/ocp/robot_environment_dynamics.h"
#include "aimpc/ocp/robot_problem.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/robot_model_builder.h"
#include "aimpc/sim/statistics.h"
#include "aimpc/solver/rk4.h"
#include "run_command.h"

namespace aimpc::apps {
namespace {

using sim::percentile;

struct RunStats {
  std::vector<double> total, rollout, linearization, backward, line_search;
  double max_tilt_deg = 0.0, max_tracking_error = 0.0;
  long failures = 0;
};

RunStats run(const model::RobotModel& robot, const BenchMpcOptions& o, mpc::MpcSettings settings) {
  auto problem = ocp::makeRobotProblem(robot, ocp::defaultRobotProblemSettings(robot));
  if (o.problem == "ballbot-environment") {
    auto env = std::make_shared<ocp::RobotEnvironmentDynamics>(robot, "grasp");
    // The push's cart as MIAC identifies it, along world x at the grasp point; no guide (one
    // anchored at a fixed point would fight the circle). dt 1e9: no rate limit.
    model::EnvironmentParameters e = env->parameters();
    e.mass = 2.0;
    e.damping = 13.0;
    e.static_force = -2.0;
    e.direction = Eigen::Vector3d::UnitX();
    if (env->setParameters(e, 1e9).rejected)
      throw std::logic_error("bench environment parameters rejected");
    problem.dynamics = env;
  }
  mpc::Mpc mpc(problem, settings);
  const int nv = robot.nv(), nx = robot.nx(), nu = robot.nu();
  const auto& w = robot.omniwheels();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx), u(nu), xn(nx);
  const int pitch_dof = robot.dofIndex("shoulder_pitch"), elbow_dof = robot.dofIndex("elbow");
  if (pitch_dof >= 0) x[pitch_dof] = 0.3;
  if (elbow_dof >= 0) x[elbow_dof] = 0.6;
  const Eigen::VectorXd x_home = x;
  ocp::Reference ref(nx, nu);
  std::vector<double> times(4);
  std::vector<Eigen::VectorXd> states(4, x_home), inputs(4, Eigen::VectorXd::Zero(nu));
  const double radius = 0.5, omega = 2 * M_PI / 8.0;
  auto plant = problem.dynamics->createData();
  solver::Rk4Workspace rk4(nx, nu);
  RunStats s;
  const double dt = 0.001;
  for (int update = 0; update < o.updates; ++update) {
    const double t = 0.005 * update;
    for (int i = 0; i < 4; ++i) {
      const double ti = t + 0.5 * i;
      times[i] = ti;
      states[i] = x_home;
      states[i][w.dof_x] = radius * std::sin(omega * ti);
      states[i][w.dof_y] = radius * (1 - std::cos(omega * ti));
      states[i][nv + w.dof_x] = radius * omega * std::cos(omega * ti);
      states[i][nv + w.dof_y] = radius * omega * std::sin(omega * ti);
    }
    ref.setStateInput(times, states, inputs);
    const auto start = std::chrono::steady_clock::now();
    const mpc::MpcUpdate up = mpc.update(t, x, ref);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (!up.published) ++s.failures;
    s.total.push_back(us);
    s.rollout.push_back(up.solve.timings.rollout);
    s.linearization.push_back(up.solve.timings.linearization);
    s.backward.push_back(up.solve.timings.backward_pass);
    s.line_search.push_back(up.solve.timings.line_search);
    for (int k = 0; k < 5; ++k) {
      const double tk = t + k * dt;
      if (!mpc.policy().evaluate(tk, x, u)) throw std::runtime_error("policy evaluation failed");
      for (int i = 0; i < nu; ++i)
        u[i] = std::clamp(u[i], -robot.input(i).limit, robot.input(i).limit);
      if (!solver::rk4Step(*problem.dynamics, *plant, tk, x, u, dt, rk4, xn))
        throw std::runtime_error("plant integration failed");
      x = xn;
    }
    s.max_tilt_deg = std::max({s.max_tilt_deg, std::abs(x[w.dof_pitch]) * 180 / M_PI,
                               std::abs(x[w.dof_roll]) * 180 / M_PI});
    if (update >= o.updates / 2) {  // after the start-up transient
      const double tx = radius * std::sin(omega * (t + 0.005)),
                   ty = radius * (1 - std::cos(omega * (t + 0.005)));
      s.max_tracking_error =
          std::max(s.max_tracking_error, std::hypot(x[w.dof_x] - tx, x[w.dof_y] - ty));
    }
  }
  return s;
}

std::string statsJson(const RunStats& s) {
  const auto med = [](const std::vector<double>& v) { return percentile(v, 0.5); };
  return fmt::format(
      "{{\"update_us\": {{\"p50\": {:.1f}, \"p99\": {:.1f}, \"max\": {:.1f}}}, "
      "\"split_us_median\": {{\"rollout\": {:.1f}, \"linearization\": {:.1f}, "
      "\"backward_pass\": {:.1f}, \"line_search\": {:.1f}}}, \"failures\": {}, "
      "\"max_tilt_deg\": {:.3f}, \"max_tracking_error_m\": {:.4f}}}",
      med(s.total), percentile(s.total, 0.99), *std::max_element(s.total.begin(), s.total.end()),
      med(s.rollout), med(s.linearization), med(s.backward), med(s.line_search), s.failures,
      s.max_tilt_deg, s.max_tracking_error);
}

// The door task's own problem (`--problem door`): the light door with MIAC in the `sim` profile,
// synchronous, as `aimpc run` builds it (environment model with the identified terms, the
// end-effector cost, the guide); the update wall times from its timing rows.
std::string doorStatsJson(const BenchMpcOptions& o, solver::Algorithm algorithm, int threads,
                          int& updates) {
  RunCommandOptions command;
  command.scenario = "door_light";
  command.controller = "miac";
  command.mpc_config = o.config;
  sim::RunOptions run;
  std::string effective;
  prepareRun(command, run, effective);
  run.mpc.solver.threads = threads;
  run.mpc.solver.algorithm = algorithm;
  if (o.updates > 0)  // stop after that many updates instead of at the end of the task
    run.scenario.duration = o.updates * run.scenario.mpc_period - run.scenario.settle_time;
  if (run.scenario.duration <= 0.0)
    throw std::invalid_argument(fmt::format(
        "bench mpc --problem door: --updates {} ends before the task starts (settle {} s)",
        o.updates, run.scenario.settle_time));
  std::ostringstream log, timing;
  const sim::RunSummary r = sim::runEpisode(run, log, timing);
  std::istringstream rows(timing.str());
  std::string line;
  std::getline(rows, line);  // header: time,solve_ms,...
  std::vector<double> us;
  while (std::getline(rows, line)) {
    const size_t a = line.find(','), b = line.find(',', a + 1);
    us.push_back(1e3 * std::stod(line.substr(a + 1, b - a - 1)));
  }
  if (us.empty()) throw std::runtime_error("bench mpc --problem door: no MPC update was timed");
  const long over = std::count_if(us.begin(), us.end(),
                                  [&](double u) { return u > 1e6 * run.scenario.mpc_period; });
  updates = static_cast<int>(us.size());
  return fmt::format(
      "{{\"update_us\": {{\"p50\": {:.1f}, \"p99\": {:.1f}, \"max\": {:.1f}}}, "
      "\"overruns\": {}, \"failures\": {}, \"task_succeeded\": {}, \"max_tilt_deg\": {:.3f}, "
      "\"door_rmse_deg\": {:.4f}}}",
      percentile(us, 0.5), percentile(us, 0.99), *std::max_element(us.begin(), us.end()), over,
      r.mpc_failures, r.succeeded(), r.max_tilt_deg, r.door_rmse_estimated_deg);
}

// Untimed updates of the configured solver (its configured threads) before the timed runs
// (benchMpc).
constexpr int kWarmupUpdates = 200;

std::string threadsKey(int threads) {
  return threads == 1   ? "one_thread"
         : threads == 2 ? "two_threads"
                        : fmt::format("threads_{}", threads);
}

solver::Algorithm algorithmNamed(const std::string& name) {
  if (name == "slq") return solver::Algorithm::kSlq;
  if (name == "sqp") return solver::Algorithm::kSqp;
  throw std::invalid_argument("--solvers: unknown solver '" + name + "' (slq or sqp)");
}

// "<threads key>": stats, ... of one solver.
template <class Stats>
std::string threadPairs(const BenchMpcOptions& o, const std::string& name, Stats&& stats) {
  std::string pairs;
  for (int threads : o.threads)
    pairs += fmt::format("{}\"{}\": {}", pairs.empty() ? "" : ", ", threadsKey(threads),
                         stats(algorithmNamed(name), threads));
  return pairs;
}

// The JSON tail: the first solver's pairs at the top level, "solver" and "solvers".
template <class Stats>
std::string solversJson(const BenchMpcOptions& o, Stats&& stats) {
  if (o.solvers.empty() || o.threads.empty())
    throw std::invalid_argument("bench mpc: --solvers and --threads need at least one value");
  std::string first, all;
  for (size_t i = 0; i < o.solvers.size(); ++i) {
    const std::string pairs = threadPairs(o, o.solvers[i], stats);
    if (i == 0) first = pairs;
    all += fmt::format("{}\"{}\": {{{}}}", i ? ", " : "", o.solvers[i], pairs);
  }
  return fmt::format("\"solver\": \"{}\", {}, \"solvers\": {{{}}}", o.solvers.front(), first, all);
}

}  // namespace

std::string benchMpc(const BenchMpcOptions& options) {
  const std::string config_path =
      options.config.empty() ? config::configDirectory() + "/mpc.yaml" : options.config;
  const mpc::MpcSettings settings =
      config::readMpcSettings(config::loadYamlFile(config_path).root());
  BenchMpcOptions o = options;
  if (o.solvers.empty()) {  // the configured solver first
    const bool sqp = settings.solver.algorithm == solver::Algorithm::kSqp;
    o.solvers =
        sqp ? std::vector<std::string>{"sqp", "slq"} : std::vector<std::string>{"slq", "sqp"};
  }
  if (o.problem == "door") {
    int updates = 0;
    const std::string tail = solversJson(
        o, [&](solver::Algorithm a, int threads) { return doorStatsJson(o, a, threads, updates); });
    return fmt::format(
        "{{\"benchmark\": \"mpc\", \"problem\": \"door\", \"scenario\": \"door_light\", "
        "\"controller\": \"miac\", \"mpc_period_s\": 0.005, \"updates\": {}, \"config\": "
        "\"{}\", {}}}",
        updates, config_path, tail);
  }
  std::string file;
  if (o.problem == "ballbot-manipulator" || o.problem == "ballbot-environment")
    file = sim::planningModelPath();
  else if (o.problem == "ballbot-base")
    file = sim::modelsDirectory() + "/planning/ballbot_base.xml";
  else
    throw std::invalid_argument(
        "--problem must be ballbot-manipulator, ballbot-environment or ballbot-base, got '" +
        o.problem + "'");
  const sim::MjModelPtr m = sim::loadModel(file);
  const model::RobotModel robot = sim::buildRobotModel(
      m.get(),
      sim::RobotModelOptions{o.problem == "ballbot-base" ? std::vector<std::string>{}
                                                         : std::vector<std::string>{"grasp"}});
  const solver::TimeGrid& grid = settings.grid;
  BenchMpcOptions circle = o;
  if (circle.updates <= 0) circle.updates = 600;
  // An untimed run first: the first run of a process was 5-10 % slower in p50 and several
  // times slower in p99 (the first touches of its memory and code), whichever solver it was.
  BenchMpcOptions warmup = circle;
  warmup.updates = kWarmupUpdates;
  run(robot, warmup, settings);
  const std::string tail = solversJson(o, [&](solver::Algorithm a, int threads) {
    mpc::MpcSettings s = settings;
    s.solver.algorithm = a;
    s.solver.threads = threads;
    return statsJson(run(robot, circle, s));
  });
  return fmt::format(
      "{{\"benchmark\": \"mpc\", \"problem\": \"{}\", \"nx\": {}, \"nu\": {}, \"horizon_s\": "
      "{:.3f}, "
      "\"intervals\": {}, \"first_step_s\": {:.4f}, \"last_step_s\": {:.4f}, "
      "\"mpc_period_s\": 0.005, \"updates\": {}, \"warmup_updates\": {}, "
      "\"iterations_per_update\": {}, \"config\": \"{}\", {}}}",
      o.problem, robot.nx(), robot.nu(), grid.horizon(), grid.intervals(), grid.steps.front(),
      grid.steps.back(), circle.updates, kWarmupUpdates, settings.iterations_per_update,
      config_path, tail);
}

}  // namespace aimpc::apps
