// An MP4 (H.264, yuv420p) from raw RGB frames: ffmpeg is started with posix_spawnp and an
// argument vector (no shell) and reads the frames from its stdin (a socket):
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -preset veryfast
//          -pix_fmt yuv420p -movflags +faststart PATH.part.mp4
// The file is written as PATH.part.mp4 and renamed to PATH by close() when ffmpeg succeeded, so
// PATH never holds a cut video; an existing PATH is replaced only then. Every write is checked:
// a failure (no ffmpeg, a full disk, ffmpeg's exit code) throws std::runtime_error naming PATH
// and the reason. The destructor of an unclosed writer stops ffmpeg and removes the part file.
// W and H must be even (yuv420p).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace aimpc::viz {

class VideoWriter {
 public:
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame: width x height x 3 bytes, top row first.
  void write(const std::vector<unsigned char>& rgb);
  // Ends the stream, waits for ffmpeg, renames the part file to the path.
  void close();
  long frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  void abandon();
  std::string path_, part_;
  int width_, height_;
  int pipe_ = -1;
  pid_t pid_ = -1;
  long frames_ = 0;
};

}  // namespace aimpc::viz
