#include "output.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <thread>

namespace aimpc::apps {
namespace fs = std::filesystem;
namespace {

std::string reason(int error) {
  return std::error_code(error, std::generic_category()).message();
}

// Makes the entries of a folder (a rename, a new file) durable; best effort.
void syncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// The pid written into a lock file by its holder (0 when unreadable); the holder writes it just
// after taking the lock, so an empty file is read again for a moment.
long lockHolder(const fs::path& lock) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    if (FILE* f = std::fopen(lock.c_str(), "r")) {
      long pid = 0;
      const int n = std::fscanf(f, "%ld", &pid);
      std::fclose(f);
      if (n == 1 && pid > 0) return pid;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

}  // namespace

// ---- FileWriter ----

FileWriter::Buffer::Buffer(int fd) : fd_(fd), data_(1 << 16) {
  setp(data_.data(), data_.data() + data_.size());
}

bool FileWriter::Buffer::drain() {
  const char* p = pbase();
  size_t n = static_cast<size_t>(pptr() - pbase());
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      fail(w < 0 ? errno : EIO);
      break;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  setp(data_.data(), data_.data() + data_.size());  // what failed is dropped, not retried
  return error_ == 0;
}

FileWriter::Buffer::int_type FileWriter::Buffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int FileWriter::Buffer::sync() {
  return drain() ? 0 : -1;
}

FileWriter::FileWriter(fs::path path) : path_(std::move(path)), stream_(nullptr) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw WriteError(fmt::format("cannot create '{}': {}", path_.string(), reason(errno)));
  buffer_ = std::make_unique<Buffer>(fd_);
  stream_.rdbuf(buffer_.get());
}

FileWriter::~FileWriter() {
  if (fd_ < 0) return;
  buffer_->drain();
  ::close(fd_);
}

void FileWriter::close() {
  if (fd_ < 0) throw WriteError(fmt::format("cannot write '{}': already closed", path_.string()));
  stream_.flush();
  if (!stream_) buffer_->fail(EIO);  // a failure the buffer did not see (formatting)
  // fsync: a delayed allocation can fail only now; a device without sync (/dev/full) is fine.
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) buffer_->fail(errno);
  if (::close(fd_) != 0 && errno != EINTR) buffer_->fail(errno);
  fd_ = -1;
  if (buffer_->error())
    throw WriteError(
        fmt::format("cannot write '{}': {}", path_.string(), reason(buffer_->error())));
}

void writeTextFile(const fs::path& path, const std::string& text) {
  FileWriter file(path);
  file.stream() << text;
  file.close();
}

// ---- OutputFolder ----

OutputFolder::OutputFolder(const std::string& out, bool overwrite) : overwrite_(overwrite) {
  fs::path p = fs::path(out).lexically_normal();
  if (!p.empty() && p.filename().empty()) p = p.parent_path();  // "a/b/" -> "a/b"
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == ".." || p == p.root_path())
    throw SetupError(fmt::format("--out must name a folder, got '{}'", out));
  out_ = p;
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw SetupError(
        fmt::format("cannot create the folder '{}': {}", parent.string(), ec.message()));

  // The lock: a held flock on a file that is still the one at the path (its last holder unlinks
  // it before releasing, so a lock taken on an unlinked file is tried again).
  lock_ = parent / (name + ".lock");
  for (int attempt = 0; lock_fd_ < 0; ++attempt) {
    const int fd = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0)
      throw SetupError(
          fmt::format("cannot create the lock file '{}': {}", lock_.string(), reason(errno)));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd);
      if (error != EWOULDBLOCK)
        throw SetupError(fmt::format("cannot lock '{}': {}", lock_.string(), reason(error)));
      const long pid = lockHolder(lock_);
      throw SetupError(fmt::format(
          "'{}' is being written by another aimpc process ({}; lock file '{}'); wait for it to end "
          "or choose another --out",
          out_.string(), pid > 0 ? fmt::format("pid {}", pid) : std::string("pid unknown"),
          lock_.string()));
    }
    struct stat held, now;
    if (::fstat(fd, &held) == 0 && ::stat(lock_.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
        held.st_ino == now.st_ino) {
      const std::string pid = fmt::format("{}\n", ::getpid());
      if (::ftruncate(fd, 0) != 0 || ::write(fd, pid.data(), pid.size()) < 0) {
        // the pid is only for the message of another writer: the lock holds without it
      }
      lock_fd_ = fd;
    } else {
      ::close(fd);
      if (attempt > 100)
        throw SetupError(fmt::format("cannot lock '{}': it keeps being replaced", lock_.string()));
    }
  }

  try {
    const fs::file_status st = fs::symlink_status(out_, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(out_, ec))
        throw SetupError(fmt::format("--out '{}' exists and is not a folder", out_.string()));
      if (!fs::is_empty(out_, ec) && !overwrite)
        throw SetupError(fmt::format(
            "--out '{}' exists and is not empty; use --overwrite to replace it (the old folder "
            "is then replaced when the new output is complete)",
            out_.string()));
    }
    std::string pattern = (parent / fmt::format("{}.tmp-{}-XXXXXX", name, ::getpid())).string();
    if (!::mkdtemp(pattern.data()))
      throw SetupError(fmt::format("cannot create the staging folder '{}' beside '{}': {}", pattern,
                                   out_.string(), reason(errno)));
    staging_ = pattern;
    // mkdtemp makes it 0700: give it the mode a plain mkdir would (the umask's)
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(staging_.c_str(), 0777 & ~mask);
  } catch (...) {
    ::unlink(lock_.c_str());
    ::close(lock_fd_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  ::unlink(lock_.c_str());  // before releasing: see the constructor
  ::close(lock_fd_);
}

void OutputFolder::commit() {
  if (committed_) return;
  syncDirectory(staging_);
  std::error_code ec;
  fs::path old;
  if (fs::exists(fs::symlink_status(out_, ec))) {
    if (!overwrite_ && !(fs::is_directory(out_, ec) && fs::is_empty(out_, ec))) {
      committed_ = true;  // keep the staging folder: it holds the data
      throw WriteError(
          fmt::format("'{}' was filled by another program during the run; the output "
                      "is kept in '{}'",
                      out_.string(), staging_.string()));
    }
    // the staging folder's random suffix keeps the name of the old folder unique as well
    const std::string suffix = staging_.filename().string().substr(out_.filename().string().size() +
                                                                   std::string(".tmp").size());
    old = out_.parent_path() / (out_.filename().string() + ".old" + suffix);
    fs::rename(out_, old, ec);
    if (ec) {
      committed_ = true;  // keep the staging folder: it holds the data
      throw WriteError(fmt::format("cannot move the old '{}' aside: {}; the new output is in '{}'",
                                   out_.string(), ec.message(), staging_.string()));
    }
  }
  fs::rename(staging_, out_, ec);
  if (ec) {
    committed_ = true;
    std::error_code back;
    if (!old.empty()) fs::rename(old, out_, back);
    throw WriteError(fmt::format("cannot rename '{}' to '{}': {}; the output is kept in '{}'",
                                 staging_.string(), out_.string(), ec.message(),
                                 staging_.string()));
  }
  committed_ = true;
  syncDirectory(out_.has_parent_path() ? out_.parent_path() : fs::path("."));
  if (!old.empty()) {
    fs::remove_all(old, ec);
    if (ec)
      fmt::print(stderr, "aimpc: warning: cannot remove the old output '{}': {}\n", old.string(),
                 ec.message());
  }
}

}  // namespace aimpc::apps
