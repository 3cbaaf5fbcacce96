// The video of a run (viz/run_video.h): the heavy door with MRAC as an MP4 that ffprobe reads
// with the run's duration and frame count, whose frames change and whose door inset shows the
// door moving; the log is byte-identical with and without the video; the writer's errors name
// the file.
#include "aimpc/viz/run_video.h"

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "shipped_scenario.h"
#include "temp_dir.h"

extern char** environ;

namespace aimpc::viz {
namespace {

// Runs a program with an argument vector (no shell) and returns its stdout.
std::string capture(std::vector<std::string> args) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string out;
  char buffer[65536];
  for (ssize_t n; rc == 0 && (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
    out.append(buffer, n);
  ::close(fds[0]);
  int status = 0;
  if (rc == 0) ::waitpid(pid, &status, 0);
  EXPECT_EQ(rc, 0) << args[0] << " did not start";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args[0] << " failed";
  return out;
}

// One decoded frame at time t [s] as RGB bytes.
std::vector<unsigned char> frameAt(const std::string& video, double t, int w, int h) {
  const std::string raw = capture({"ffmpeg", "-v", "error", "-ss", std::to_string(t), "-i", video,
                                   "-frames:v", "1", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"});
  EXPECT_EQ(raw.size(), static_cast<std::size_t>(w) * h * 3);
  return {raw.begin(), raw.end()};
}

// Fraction of pixels in [x0, x1) x [y0, y1) whose colour changed by more than 30 (of 255).
double changed(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int w,
               int x0, int x1, int y0, int y1) {
  if (a.size() != b.size() || a.empty()) return 0.0;
  long n = 0, moved = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) {
      const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
      int d = 0;
      for (int c = 0; c < 3; ++c)
        d += std::abs(int(a[i + c]) - int(b[i + c]));
      if (d > 30) ++moved;
    }
  return n ? double(moved) / n : 0.0;
}

sim::RunSummary runWith(const sim::RunOptions& o, std::string& log, RunVideo* video) {
  sim::RunOptions run = o;
  if (video) run.observers.push_back(video);
  std::ostringstream l, timing;
  const sim::RunSummary r = sim::runEpisode(run, l, timing);
  log = l.str();
  return r;
}

TEST(RunVideo, HeavyDoorWithMracIsAnMp4OfTheDoorOpening) {
  const testing::UniqueTempDir dir("run_video");
  sim::RunOptions o = testing::shippedScenario("door_heavy", "sim", "mrac");
  o.scenario.duration = 3.0;  // task time: the door opens to about 35 deg
  VideoSettings v;
  v.path = (dir.path() / "door_heavy.mp4").string();
  v.width = 320;
  v.height = 240;
  std::string log;
  RunVideo video(v, o.robot);
  const sim::RunSummary r = runWith(o, log, &video);
  ASSERT_TRUE(r.succeeded()) << r.fault;
  video.close();
  const double seconds = o.scenario.settle_time + o.scenario.duration;
  EXPECT_EQ(video.frames(), std::lround(seconds * 30.0));
  EXPECT_FALSE(std::filesystem::exists(v.path + ".part.mp4"));
  const std::string probe =
      capture({"ffprobe", "-v", "error", "-count_frames", "-show_entries",
               "format=duration:stream=nb_read_frames,width,height,codec_name", "-of",
               "default=nw=1", v.path});
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=320"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=" + std::to_string(video.frames())), std::string::npos)
      << probe;
  const std::size_t at = probe.find("duration=");
  ASSERT_NE(at, std::string::npos) << probe;
  EXPECT_NEAR(std::stod(probe.substr(at + 9)), seconds, 0.05) << probe;

  // the robot settles (t = 1 s, 1.9 s), then opens the door (t = 4.9 s)
  const auto a = frameAt(v.path, 1.0, 320, 240), b = frameAt(v.path, 1.9, 320, 240),
             c = frameAt(v.path, 4.9, 320, 240);
  EXPECT_GT(changed(b, c, 320, 0, 320, 0, 240), 0.02) << "frames differ";
  // the door inset (top right ninth): still while settling, moving while the door opens
  const double inset_settling = changed(a, b, 320, 320 - 106, 320, 0, 80);
  const double inset_opening = changed(b, c, 320, 320 - 106, 320, 0, 80);
  EXPECT_GT(inset_opening, 0.03);
  EXPECT_GT(inset_opening, 3.0 * inset_settling);
}

TEST(RunVideo, TheLogIsTheSameWithAndWithoutTheVideo) {
  const testing::UniqueTempDir dir("run_video_log");
  sim::RunOptions o = testing::shippedScenario("door_light", "sim", "mrac");
  o.scenario.duration = 0.5;
  std::string plain, with_video;
  runWith(o, plain, nullptr);
  VideoSettings v;
  v.path = (dir.path() / "light.mp4").string();
  v.width = 160;
  v.height = 120;
  RunVideo video(v, o.robot);
  runWith(o, with_video, &video);
  video.close();
  EXPECT_GT(video.frames(), 0);
  EXPECT_EQ(plain.size(), with_video.size());
  EXPECT_TRUE(plain == with_video) << "the video changed the log";
}

TEST(VideoWriter, ErrorsNameTheFile) {
  const testing::UniqueTempDir dir("video_writer");
  try {
    VideoWriter w((dir.path() / "odd.mp4").string(), 33, 20, 30.0);
    ADD_FAILURE() << "an odd width was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("odd.mp4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
  const std::string missing = (dir.path() / "no_such_folder" / "x.mp4").string();
  VideoWriter w(missing, 32, 32, 30.0);
  const std::vector<unsigned char> frame(32 * 32 * 3, 128);
  try {
    w.write(frame);  // ffmpeg may already have given up: either write or close reports it
    w.close();
    ADD_FAILURE() << "a video into a missing folder was reported written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
}

}  // namespace
}  // namespace aimpc::viz
