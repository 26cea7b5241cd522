// Child processes for the comparison stages (see stage_runner.hpp): posix_spawn of the
// freecool executable with an environment stripped of MPI launcher variables.
#include "comparisons/stage_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/case.hpp"
#include "core/stop_signals.hpp"

extern char** environ;

namespace freecool::comparisons {

namespace {

bool launcher_variable(const char* entry) {
  for (const char* prefix : {"OMPI_", "PMIX_", "PMI_", "HYDRA_", "MPI_LOCALRANK", "OPAL_"})
    if (std::strncmp(entry, prefix, std::strlen(prefix)) == 0) return true;
  return false;
}

}  // namespace

std::filesystem::path freecool_executable() {
  if (const char* path = std::getenv("FREECOOL_EXECUTABLE"); path && *path) return path;
  return std::filesystem::read_symlink("/proc/self/exe");
}

struct ChildProcess::Running {
  std::string program;  // "freecool compare", for the message of Interrupted
  pid_t pid = 0;
  int forwarded = 0;
  std::optional<int> exit_status;
  // SIGINT/SIGTERM while the child runs are recorded and go on to it (a stage checkpoints and
  // ends), and the caller ends after it instead of leaving it running or starting the next.
  StopSignals signals{true};
};

ChildProcess ChildProcess::start(const std::vector<std::string>& arguments,
                                 const std::filesystem::path& log) {
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> environment;
  for (char** e = environ; *e; ++e)
    if (!launcher_variable(*e)) environment.push_back(*e);
  environment.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log_name = log.string();
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_name.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  auto running = std::make_shared<Running>();
  running->program = std::filesystem::path(arguments[0]).filename().string();
  if (arguments.size() > 1) running->program += " " + arguments[1];
  const int spawned =
      posix_spawn(&running->pid, argv[0], &actions, nullptr, argv.data(), environment.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error("cannot start " + arguments[0] + ": " + std::strerror(spawned));
  return ChildProcess(std::move(running));
}

std::optional<int> ChildProcess::poll() {
  Running& r = *running_;
  if (!r.exit_status) {
    if (const int signal = pending_stop_signal(); signal != 0 && signal != r.forwarded) {
      ::kill(r.pid, signal);
      r.forwarded = signal;
    }
    int status = 0;
    const pid_t ended = waitpid(r.pid, &status, WNOHANG);
    if (ended < 0 && errno != EINTR) throw std::runtime_error("waitpid failed for " + r.program);
    if (ended != r.pid) return std::nullopt;
    r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  if (const int signal = pending_stop_signal(); signal != 0)
    throw Interrupted(signal, fmt::format("{} received; it went on to {} (pid {}), which has "
                                          "ended with exit status {}",
                                          signal == SIGINT ? "SIGINT" : "SIGTERM", r.program,
                                          r.pid, *r.exit_status));
  return r.exit_status;
}

int ChildProcess::wait(double seconds) {
  const auto pause = std::chrono::duration<double>(seconds);
  for (;;) {
    if (const auto status = poll()) return *status;
    std::this_thread::sleep_for(pause);
  }
}

int run_program(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  return ChildProcess::start(arguments, log).wait();
}

std::string last_lines(const std::filesystem::path& file, std::size_t count) {
  std::ifstream input(file);
  std::deque<std::string> lines;
  for (std::string line; std::getline(input, line);) {
    lines.push_back(std::move(line));
    if (lines.size() > count) lines.pop_front();
  }
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

void run_stage(const StageCommand& command) {
  std::vector<std::string> arguments = {freecool_executable().string(), command.stage,
                                        command.case_file.string(), "--out",
                                        command.out_dir.string()};
  for (const auto& a : command.extra_args) arguments.push_back(a);
  const int status = run_program(arguments);
  if (status == 0) return;
  if (status == 2)
    throw InputError("freecool " + command.stage + " rejected the case (see its message above)");
  throw std::runtime_error("freecool " + command.stage + " failed with exit status " +
                           std::to_string(status));
}

}  // namespace freecool::comparisons
