// An exclusive lock on a run folder for the time of a run: flock(2) on DIR/.freecool.lock,
// which records the holder's pid, host and start time. The kernel drops the flock when its
// holder dies (also by kill -9), so a lock can never outlive its run on one host.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace freecool {

// The name of the lock file in a run folder.
inline constexpr const char* run_lock_name = ".freecool.lock";

// Who holds (or held) a lock, as recorded in its file.
struct LockHolder {
  long pid = 0;
  std::string host;
  std::string started;  // ISO 8601, UTC
  std::string describe() const;  // "pid 123 on host h (started ...)"
};

// Held by a live process for as long as the object lives; released (the file removed) by the
// destructor or release(). acquire(dir) creates the folder if needed. Its rules:
// - free: taken. A file left by a holder on this host that died without releasing it (kill -9)
//   is taken over with a note on stderr.
// - held by an ancestor process on this host (compare runs its stages, sweep its points, as
//   child processes in the folder it locked): the child works under its ancestor's lock and
//   the returned lock owns nothing.
// - held by another process, or left by a process of another host (whose life this host
//   cannot see): throws InputError naming the folder and the holder.
class RunLock {
 public:
  static RunLock acquire(const std::filesystem::path& dir);
  // As acquire, but nullopt instead of the exception when another process holds the folder
  // (e.g. a sweep task skipping a point another task runs).
  static std::optional<RunLock> try_acquire(const std::filesystem::path& dir);

  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

  void release();
  // False for a lock borrowed from an ancestor (or released).
  bool owns() const { return fd_ >= 0; }
  const std::filesystem::path& path() const { return path_; }

 private:
  RunLock(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  // The lock, or nullopt with `busy` set to the other process that holds it.
  static std::optional<RunLock> take(const std::filesystem::path& dir, LockHolder& busy);
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace freecool
