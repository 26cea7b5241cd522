// The run-folder lock of run_lock.hpp: flock(2) on DIR/.freecool.lock, the holder's pid, host
// and start time written into the file, and the ancestor rule for stages run as children.
#include "core/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>

#include "core/case.hpp"

namespace freecool {
namespace {

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string os_error() { return std::strerror(errno); }

// The holder recorded in the file ("pid P\nhost H\nstarted S\n"); pid 0 if it is empty.
LockHolder read_holder(int fd) {
  char buffer[1024] = {};
  const auto n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  LockHolder holder;
  if (n <= 0) return holder;
  std::istringstream in(std::string(buffer, std::size_t(n)));
  std::string key;
  while (in >> key) {
    if (key == "pid") in >> holder.pid;
    else if (key == "host") in >> holder.host;
    else if (key == "started") in >> holder.started;
  }
  return holder;
}

void write_holder(int fd, const std::filesystem::path& path) {
  const std::string text =
      fmt::format("pid {}\nhost {}\nstarted {:%Y-%m-%dT%H:%M:%SZ}\n", long(getpid()), host_name(),
                  fmt::gmtime(std::time(nullptr)));
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw InputError(fmt::format("cannot write the lock file '{}': {}", path.string(), os_error()));
}

// The parent of `pid` from /proc/<pid>/stat (0 if unknown): "pid (comm) state ppid ...".
long parent_of(long pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 1));
  std::string state;
  long parent = 0;
  fields >> state >> parent;
  return parent;
}

bool is_ancestor(long pid) {
  for (long p = long(getppid()); p > 1; p = parent_of(p))
    if (p == pid) return true;
  return false;
}

// The holder of a busy lock; a holder that has just taken the lock may not have written its
// record yet, so an empty record is read again for a short while.
LockHolder busy_holder(int fd) {
  LockHolder holder = read_holder(fd);
  for (int i = 0; i < 50 && holder.pid == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    holder = read_holder(fd);
  }
  return holder;
}

bool same_file(int fd, const std::filesystem::path& path) {
  struct stat opened {}, named {};
  return ::fstat(fd, &opened) == 0 && ::lstat(path.c_str(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

struct Attempt {
  int fd = -1;        // >= 0: taken
  bool busy = false;  // held by another live process
  LockHolder holder;  // the busy holder, or the one that left the file (pid 0: none)
};

Attempt attempt_lock(const std::filesystem::path& dir, const std::filesystem::path& path) {
  for (int tries = 0;; ++tries) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(fmt::format("run folder '{}': cannot create its lock file {}: {}",
                                   dir.string(), run_lock_name, os_error()));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      Attempt busy{-1, true, error == EWOULDBLOCK ? busy_holder(fd) : LockHolder{}};
      ::close(fd);
      if (error != EWOULDBLOCK)
        throw InputError(fmt::format("run folder '{}': cannot lock {}: {}", dir.string(),
                                     run_lock_name, std::strerror(error)));
      return busy;
    }
    // The previous holder removes the file as it releases the lock: a lock taken on the
    // removed file is worthless, so try again on the file now under that name.
    if (same_file(fd, path)) return {fd, false, read_holder(fd)};
    ::close(fd);
    if (tries == 20)
      throw InputError(fmt::format("run folder '{}': its lock file {} keeps changing",
                                   dir.string(), run_lock_name));
  }
}

}  // namespace

std::string LockHolder::describe() const {
  if (pid == 0) return "another process (its record not yet written)";
  return fmt::format("pid {} on host {} (started {})", pid, host, started);
}

std::optional<RunLock> RunLock::take(const std::filesystem::path& dir, LockHolder& busy) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw InputError(fmt::format("output folder '{}': cannot be created: {}", dir.string(),
                                 error.message()));
  const auto path = dir / run_lock_name;
  const Attempt attempt = attempt_lock(dir, path);
  if (attempt.busy) {
    const auto& holder = attempt.holder;
    if (holder.pid != 0 && holder.host == host_name() && is_ancestor(holder.pid))
      return RunLock(path, -1);
    busy = holder;
    return std::nullopt;
  }
  RunLock lock(path, attempt.fd);
  const auto& left = attempt.holder;
  if (left.pid != 0 && left.host != host_name()) {
    ::close(std::exchange(lock.fd_, -1));
    throw InputError(fmt::format(
        "run folder '{}': its lock file {} was left by {}; this host cannot tell whether that "
        "run still goes on: if it has ended, remove {}",
        dir.string(), run_lock_name, left.describe(), path.string()));
  }
  if (left.pid != 0)
    std::fprintf(stderr, "freecool: note: taking over the lock of '%s' left by %s, which ended "
                         "without releasing it\n",
                 dir.c_str(), left.describe().c_str());
  write_holder(lock.fd_, path);
  return lock;
}

std::optional<RunLock> RunLock::try_acquire(const std::filesystem::path& dir) {
  LockHolder busy;
  return take(dir, busy);
}

RunLock RunLock::acquire(const std::filesystem::path& dir) {
  LockHolder busy;
  if (auto lock = take(dir, busy)) return std::move(*lock);
  throw InputError(fmt::format(
      "run folder '{}' is in use by another freecool run: {} holds {}; wait for it to end or "
      "choose another --out",
      dir.string(), busy.describe(), (dir / run_lock_name).string()));
}

RunLock::RunLock(RunLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

RunLock::~RunLock() { release(); }

void RunLock::release() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still held: see attempt_lock
  ::close(std::exchange(fd_, -1));
}

}  // namespace freecool
