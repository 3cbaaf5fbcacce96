#include "view_command.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "aimpc/sim/ballbot_state.h"
#include "aimpc/sim/world.h"
#include "aimpc/viz/run_video.h"
#include "aimpc/viz/viewer.h"

namespace aimpc::apps {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Paces a run to real time x the viewer's speed, draws at most 60 frames per wall second,
// holds while paused, hands the mouse push to the world, ends the run on quit, reset or
// max_time.
class LiveView : public sim::EpisodeObserver {
 public:
  LiveView(viz::Viewer& viewer, std::atomic<bool>& stop, double max_time)
      : viewer_(viewer), stop_(stop), max_time_(max_time) {}
  void tick(const sim::EpisodeTick& tick, sim::World& world,
            const control::WholeBodyController& controller) override {
    const auto now = Clock::now();
    if (!started_ || speed_ != viewer_.speed()) {  // (re)base the pacing
      started_ = true;
      speed_ = viewer_.speed();
      wall0_ = now;
      sim0_ = tick.time;
    }
    const auto draw = [&](const std::string& note) {
      viz::OverlayState s = viz::overlayState(tick, world, controller);
      s.note = note;
      viewer_.show(world.data(), viz::annotations(s));
      last_frame_ = Clock::now();
    };
    if (now - last_frame_ > std::chrono::milliseconds(16))
      draw(speed_ < 1.0 ? fmt::format("x{:g} of real time", speed_) : "");
    if (viewer_.paused() && !was_paused_) ++pauses_;
    was_paused_ = viewer_.paused();
    while (viewer_.paused() && viewer_.open() && !viewer_.takeStep()) {
      draw("paused (space: resume, right arrow: step)");
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      started_ = false;
    }
    world.setPerturbation(viewer_.perturbedBody(), viewer_.perturbForce(), viewer_.perturbTorque());
    if (viewer_.perturbedBody() > 0)
      largest_push_ = std::max(largest_push_, viewer_.perturbForce().norm());
    const auto due = wall0_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>((tick.time - sim0_) / speed_));
    if (due > Clock::now()) std::this_thread::sleep_until(due);
    if (!viewer_.open() || (max_time_ > 0.0 && tick.time >= max_time_)) stop_ = true;
    if (viewer_.takeReset()) {
      reset_ = true;
      stop_ = true;
    }
  }
  bool takeReset() { return std::exchange(reset_, false); }
  double largestPush() const { return largest_push_; }  // [N] of the mouse, over the run
  int pauses() const { return pauses_; }

 private:
  viz::Viewer& viewer_;
  std::atomic<bool>& stop_;
  double max_time_;
  bool started_ = false, reset_ = false, was_paused_ = false;
  double speed_ = 1.0, sim0_ = 0.0, largest_push_ = 0.0;
  int pauses_ = 0;
  Clock::time_point wall0_, last_frame_;
};

// The model of the run's truth world (as sim::runEpisode builds it) and its planning model.
struct ReplayWorld {
  std::shared_ptr<const model::RobotModel> planning;
  std::unique_ptr<sim::World> world;
};

ReplayWorld buildWorld(const sim::RunOptions& run) {
  ReplayWorld w;
  const control::ControllerConfig c =
      sim::controllerConfig(run.scenario, run.robot, run.mpc, nullptr, false);
  w.planning = c.robot;
  sim::RobotSpec spec = run.robot;
  sim::Scenario scenario = run.scenario;
  if (!run.truth_model.empty()) {
    spec.truth_model = run.truth_model;
    scenario.scene.clear();
  }
  w.world = std::make_unique<sim::World>(scenario, run.profile, spec, *w.planning,
                                         control::initialState(*w.planning, c.task), run.seed);
  return w;
}

// log.csv by column name; a name matches its column with or without a unit suffix (q_ball_x or
// q_ball_x_m).
class LogTable {
 public:
  explicit LogTable(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw std::invalid_argument(fmt::format("{}: cannot read", file.string()));
    std::string line;
    if (!std::getline(in, line)) throw std::invalid_argument(file.string() + ": empty");
    header_ = split(line);
    while (std::getline(in, line))
      if (!line.empty()) rows_.push_back(split(line));
    file_ = file.string();
  }
  int column(const std::string& name, bool required = true) const {
    static const char* units[] = {"", "_m", "_rad", "_m_s", "_rad_s", "_deg", "_s", "_n", "_nm"};
    for (const char* unit : units)
      for (std::size_t i = 0; i < header_.size(); ++i)
        if (header_[i] == name + unit) return static_cast<int>(i);
    if (required) throw std::invalid_argument(fmt::format("{}: no column {}", file_, name));
    return -1;
  }
  std::size_t rows() const { return rows_.size(); }
  double number(std::size_t row, int col) const {
    return col >= 0 && col < int(rows_[row].size()) ? std::strtod(rows_[row][col].c_str(), nullptr)
                                                    : 0.0;
  }
  std::string text(std::size_t row, int col) const {
    return col >= 0 && col < int(rows_[row].size()) ? rows_[row][col] : "";
  }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ','))
      out.push_back(cell);
    return out;
  }
  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace

int viewCommand(const ViewOptions& o) {
  sim::RunOptions run;
  std::string effective;
  try {
    prepareRun(o.run, run, effective);
    std::atomic<bool> stop{false};
    run.stop_requested = &stop;
    std::optional<viz::Viewer> viewer;
    double largest_push = 0.0;
    int pauses = 0, resets = 0;
    for (;;) {
      stop = false;
      // the viewer needs the world's model: build it once as the episode will
      if (!viewer) {
        const ReplayWorld w = buildWorld(run);
        viewer.emplace(w.world->model(), viz::followBody(w.world->model(), run.robot),
                       "aimpc view: " + run.scenario.name);
      }
      LiveView live(*viewer, stop, o.max_time);
      run.observers = {&live};
      std::ostringstream log, timing;
      const sim::RunSummary r = sim::runEpisode(run, log, timing);
      largest_push = std::max(largest_push, live.largestPush());
      pauses += live.pauses();
      if (live.takeReset()) {
        ++resets;
        continue;
      }
      fmt::print(
          "{}: {} after {:.2f} s simulated, {} frames drawn, {} pauses, {} resets, largest "
          "mouse push {:.1f} N, max tilt {:.1f} deg{}\n",
          run.scenario.name, r.fell ? "fell" : (r.safety_aborted ? "aborted" : "ended"), r.sim_time,
          viewer->frames(), pauses, resets, largest_push, r.max_tilt_deg,
          r.fault.empty() ? "" : " - " + r.fault);
      return 0;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc view: {}\n", e.what());
    return 2;
  }
}

int replayCommand(const ReplayOptions& o) {
  try {
    const fs::path dir(o.run_dir);
    if (!fs::is_regular_file(dir / "effective_config.yaml") ||
        !fs::is_regular_file(dir / "log.csv"))
      throw std::invalid_argument(fmt::format(
          "'{}' is not a run folder (it needs effective_config.yaml and log.csv)", o.run_dir));
    if (o.video.empty() == !o.view)
      throw std::invalid_argument("give one of --video FILE.mp4 or --view");
    RunCommandOptions ro;
    ro.scenario = (dir / "effective_config.yaml").string();
    sim::RunOptions run;
    std::string effective;
    prepareRun(ro, run, effective);
    ReplayWorld w = buildWorld(run);
    const mjModel* model = w.world->model();
    const sim::MjModelPtr model_copy(mj_copyModel(nullptr, model));
    const sim::MjDataPtr data(mj_makeData(model_copy.get()));
    mjModel* m = model_copy.get();
    mjData* d = data.get();
    const sim::BallbotTruthState state(m, *w.planning);
    const int hinge = mj_name2id(m, mjOBJ_JOINT, "door_hinge");
    const LogTable log(dir / "log.csv");
    const int nv = w.planning->nv();
    std::vector<int> q(nv), v(nv);
    for (int i = 0; i < nv; ++i) {
      q[i] = log.column("q_" + w.planning->dof(i).name);
      v[i] = log.column("v_" + w.planning->dof(i).name);
    }
    const int time = log.column("time"), door = log.column("door_true_deg", false),
              door_ref = log.column("door_ref_deg", false),
              door_est = log.column("door_est_deg", false), mode = log.column("mode"),
              safety = log.column("safety", false), tilt = log.column("tilt_deg"),
              ee_ref_z = log.column("ee_ref_z"), gf = log.column("grasp_force_x", false);
    const int ee[3] = {log.column("ee_x"), log.column("ee_y"), log.column("ee_z")};
    const bool is_door = hinge >= 0 && run.scenario.task == control::TaskType::kDoor;
    const bool is_lift = run.scenario.task == control::TaskType::kLift;
    std::optional<viz::HeadlessGlContext> gl;
    std::optional<viz::SceneRenderer> renderer;
    std::optional<viz::VideoWriter> writer;
    std::optional<viz::Viewer> viewer;
    const int follow = viz::followBody(m, run.robot);
    if (!o.video.empty()) {
      int width = 0, height = 0;
      parseVideoSize(o.video_size, width, height);
      gl.emplace();
      renderer.emplace(m, width, height, follow);
      writer.emplace(o.video, width, height, o.video_fps);
    }
    if (o.view) viewer.emplace(m, follow, "aimpc replay: " + o.run_dir);
    Eigen::VectorXd x(2 * nv);
    std::vector<unsigned char> rgb;
    long next_frame = 0;
    const auto wall0 = Clock::now();
    for (std::size_t row = 0; row < log.rows(); ++row) {
      const double t = log.number(row, time);
      if (t + 1e-9 < next_frame / o.video_fps) continue;
      ++next_frame;
      if (o.max_time > 0.0 && t > o.max_time) break;
      for (int i = 0; i < nv; ++i) {
        x[i] = log.number(row, q[i]);
        x[nv + i] = log.number(row, v[i]);
      }
      state.write(m, d, x);
      if (is_door && door >= 0) d->qpos[m->jnt_qposadr[hinge]] = log.number(row, door) * M_PI / 180;
      mj_forward(m, d);
      viz::OverlayState s;
      s.time = t;
      s.task_time = t - run.scenario.settle_time;
      s.mode = log.text(row, mode);
      s.safety = log.text(row, safety);
      s.tilt_deg = log.number(row, tilt);
      s.door = is_door;
      s.door_desired_deg = log.number(row, door_ref);
      s.door_estimated_deg = log.number(row, door_est);
      s.door_true_deg = log.number(row, door);
      s.lift = is_lift;
      s.height_reference = log.number(row, ee_ref_z);
      for (int k = 0; k < 3; ++k) {
        s.ee[k] = log.number(row, ee[k]);
        s.force[k] = gf >= 0 ? log.number(row, gf + k) : 0.0;
      }
      s.height = s.ee.z();
      s.note = "replay";
      const viz::FrameAnnotations a = viz::annotations(s);
      if (writer) {
        renderer->renderOffscreen(d, a, rgb);
        writer->write(rgb);
      }
      if (viewer) {
        if (!viewer->show(d, a)) break;
        while (viewer->paused() && viewer->open() && !viewer->takeStep()) {
          viewer->show(d, a);
          std::this_thread::sleep_for(std::chrono::milliseconds(15));
        }
        std::this_thread::sleep_until(
            wall0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)));
      }
    }
    if (writer) writer->close();
    fmt::print("aimpc replay: {} frames of {}{}\n", next_frame, o.run_dir,
               o.video.empty() ? "" : " into " + o.video);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "aimpc replay: {}\n", e.what());
    return 2;
  }
}

}  // namespace aimpc::apps
