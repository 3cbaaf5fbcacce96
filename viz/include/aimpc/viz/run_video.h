// `aimpc run --video FILE.mp4` (issue 13): an episode observer that renders the truth world
// headless (HeadlessGlContext, SceneRenderer) at `fps` frames per second of simulated time and
// pipes the frames to ffmpeg (VideoWriter). Frame k shows the first tick at or after k / fps;
// the overlay shows the task time, the mode, the tilt, the door angles (desired, estimated,
// true) or the grasp-point height (reference, true), and the true grasp force as an arrow at the
// gripper. It only reads the world and the controller: the log is byte-identical with and
// without it (test).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "aimpc/sim/episode.h"
#include "aimpc/sim/world.h"
#include "aimpc/viz/gl_context.h"
#include "aimpc/viz/overlay.h"
#include "aimpc/viz/video_writer.h"

namespace aimpc::viz {

struct VideoSettings {
  std::string path;               // the MP4 to write (PATH.part.mp4 until it is complete)
  int width = 640, height = 480;  // [px], even, in [16, 4096]
  double fps = 30.0;              // frames per second of simulated time, in (0, 240]
};

// The overlay's values at one tick of a running episode.
OverlayState overlayState(const sim::EpisodeTick& tick, const sim::World& world,
                          const control::WholeBodyController& controller);
// The body a camera follows: the robot's base body, or (a fixed base) the grasp frame's body.
int followBody(const mjModel* m, const sim::RobotSpec& robot);

class RunVideo : public sim::EpisodeObserver {
 public:
  // Opens the GL context and starts ffmpeg before the run (throws std::runtime_error naming
  // what is missing); the renderer is made at the first tick, from the world's model. `robot`
  // names the body the camera follows (followBody).
  RunVideo(const VideoSettings& settings, const sim::RobotSpec& robot);
  // A failure while running (ffmpeg died, the disk is full) stops the video, not the run: it is
  // reported by close().
  void tick(const sim::EpisodeTick& tick, sim::World& world,
            const control::WholeBodyController& controller) override;
  // Finishes the file; throws std::runtime_error for a failure during the run or a failed
  // write (see VideoWriter::close), removing the part file.
  void close();
  long frames() const { return writer_.frames(); }
  double renderSeconds() const { return render_s_; }  // [s] wall time spent rendering

 private:
  VideoSettings settings_;
  sim::RobotSpec robot_;
  HeadlessGlContext gl_;
  std::unique_ptr<SceneRenderer> renderer_;
  VideoWriter writer_;
  std::string error_;
  std::vector<unsigned char> rgb_;
  long next_frame_ = 0;
  double render_s_ = 0.0;
};

}  // namespace aimpc::viz
