// Safe output of `aimpc run` and `aimpc bench paper`:
//   FileWriter:   a file written through an std::ostream whose every failed write is kept
//                 (errno of the first failure) and reported by close(), after a flush and an
//                 fsync, as a WriteError naming the file and the reason ("No space left on
//                 device"). Nothing is silently lost: a stream that went bad stays bad.
//   OutputFolder: the folder a command writes, made atomically. The constructor takes the lock
//                 <out>.lock beside it (flock; a second writer of the same folder is refused
//                 naming the pid of the first), refuses an existing `out` that is not an empty
//                 folder unless `overwrite`, and makes the staging folder
//                 <out>.tmp-<pid>-<random> beside it (same parent: a rename moves it). commit()
//                 renames the staging folder to `out` (an old `out` is renamed away first and
//                 removed after the new one is in place). Without commit() the staging folder is
//                 removed; the lock is released in both cases.
// Errors: SetupError (nothing written yet: exit code 2), WriteError (a write or rename failed:
// exit code 1). Both name the path and the reason.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

namespace aimpc::apps {

class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FileWriter {
 public:
  // Creates (or truncates) the file. Throws WriteError "cannot create '<path>': <reason>".
  explicit FileWriter(std::filesystem::path path);
  ~FileWriter();  // closes without reporting (call close() to know)
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  std::ostream& stream() { return stream_; }
  const std::filesystem::path& path() const { return path_; }
  // Flushes, fsyncs and closes. Throws WriteError "cannot write '<path>': <reason>" for the
  // first failure of any write so far, of the flush, the fsync or the close.
  void close();

 private:
  class Buffer : public std::streambuf {
   public:
    explicit Buffer(int fd);
    int error() const { return error_; }
    bool drain();  // writes the buffered bytes; false (and error()) on a failure
    void fail(int error) { error_ = error_ ? error_ : error; }

   protected:
    int_type overflow(int_type c) override;
    int sync() override;

   private:
    int fd_;
    int error_ = 0;  // errno of the first failure
    std::vector<char> data_;
  };

  std::filesystem::path path_;
  int fd_ = -1;
  std::unique_ptr<Buffer> buffer_;
  std::ostream stream_;
};

// The whole of `text` into `path` (FileWriter: created, written, flushed, fsynced, closed).
// Throws WriteError naming the file and the reason.
void writeTextFile(const std::filesystem::path& path, const std::string& text);

class OutputFolder {
 public:
  // Throws SetupError: `out` names no folder ("", ".", ".."), its parent cannot be made, the
  // lock is held by another process (the message names its pid), `out` exists and is not an
  // empty folder without `overwrite` (the message says to use --overwrite), or `out` is a file.
  OutputFolder(const std::string& out, bool overwrite);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& path() const { return out_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Puts the staging folder in place as `out`. Throws WriteError naming the folders; the data is
  // then left in the staging folder (named in the message), never removed.
  void commit();

 private:
  std::filesystem::path out_, staging_, lock_;
  int lock_fd_ = -1;
  bool overwrite_ = false;
  bool committed_ = false;
};

}  // namespace aimpc::apps
