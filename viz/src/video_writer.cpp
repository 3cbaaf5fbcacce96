#include "aimpc/viz/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace aimpc::viz {
namespace {

std::string format(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), part_(path + ".part.mp4"), width_(width), height_(height) {
  if (width < 16 || height < 16 || width % 2 || height % 2)
    throw std::invalid_argument("video " + path + ": the frame size " + std::to_string(width) +
                                "x" + std::to_string(height) +
                                " must be even and at least 16x16 px");
  if (!std::isfinite(fps) || fps <= 0.0 || fps > 240.0)
    throw std::invalid_argument("video " + path + ": fps " + format(fps) + " must be in (0, 240]");
  // a socket rather than a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE without a
  // process-wide SIGPIPE disposition; fds[0] becomes ffmpeg's stdin
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw std::runtime_error("video " + path + ": socketpair: " + std::strerror(errno));
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = format(fps);
  std::vector<std::string> args{"ffmpeg",  "-hide_banner", "-loglevel",  "error",    "-y",
                                "-f",      "rawvideo",     "-pix_fmt",   "rgb24",    "-s",
                                size,      "-r",           rate,         "-i",       "-",
                                "-c:v",    "libx264",      "-preset",    "veryfast", "-pix_fmt",
                                "yuv420p", "-movflags",    "+faststart", part_};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw std::runtime_error("video " + path + ": cannot start ffmpeg (" + std::strerror(rc) +
                             "); install Debian's ffmpeg");
  }
  pipe_ = fds[1];
}

void VideoWriter::write(const std::vector<unsigned char>& rgb) {
  const std::size_t n = static_cast<std::size_t>(width_) * height_ * 3;
  if (pipe_ < 0) throw std::runtime_error("video " + path_ + ": written after close");
  if (rgb.size() != n)
    throw std::invalid_argument("video " + path_ + ": a frame of " + std::to_string(rgb.size()) +
                                " bytes, expected " + std::to_string(n));
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::send(pipe_, rgb.data() + done, n - done, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const std::string reason = std::strerror(errno);
      abandon();
      throw std::runtime_error("video " + path_ + ": ffmpeg stopped reading frames (" + reason +
                               ")");
    }
    done += static_cast<std::size_t>(w);
  }
  ++frames_;
}

void VideoWriter::close() {
  if (pipe_ < 0) return;
  ::shutdown(pipe_, SHUT_WR);
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(part_.c_str());
    throw std::runtime_error("video " + path_ + ": ffmpeg failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "); the disk may be full or the folder not writable");
  }
  if (std::rename(part_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(part_.c_str());
    throw std::runtime_error("video " + path_ + ": cannot rename " + part_ + ": " + reason);
  }
}

void VideoWriter::abandon() {
  if (pipe_ >= 0) ::close(pipe_);
  pipe_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  std::remove(part_.c_str());
}

VideoWriter::~VideoWriter() {
  if (pipe_ >= 0) abandon();
}

}  // namespace aimpc::viz
