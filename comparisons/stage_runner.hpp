// Runs one freecool stage (`freecool theory|stability|particles|hydro|compare CASE ...`) as a
// child process of the same executable. The comparison drives the other modules through their
// command-line contract (docs/interface.md), which is stable, and each stage writes
// its own result file exactly as when run by hand. MPI/PMIx variables are removed from the
// child's environment, so a child of an mpirun rank is an independent program, not a rank.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace freecool::comparisons {

struct StageCommand {
  std::string stage;                   // subcommand name
  std::filesystem::path case_file;     // the resolved case the stage runs (no --set)
  std::filesystem::path out_dir;
  std::vector<std::string> extra_args; // appended after the options
};

// The executable to run stages with: $FREECOOL_EXECUTABLE if set, else /proc/self/exe.
std::filesystem::path freecool_executable();

// Runs the stage and waits. Exit status 2 -> throws InputError (the child printed why);
// any other failure -> std::runtime_error naming the stage and its status.
void run_stage(const StageCommand& command);

// Runs an arbitrary program (argv[0] = path) with the cleaned environment; returns its exit
// status (128 + signal when killed by a signal). SIGINT/SIGTERM received meanwhile are passed
// on to it, and once it has ended Interrupted (core/stop_signals.hpp) is thrown. `log` empty: the program writes to this
// process's stdout and stderr; else both go to that file (created or truncated, never
// through a symbolic link).
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& log = {});

// A program started by ChildProcess::start and polled until it ends, for a caller that does
// other work meanwhile (the sweep's rank 0 answers its workers). While it runs, SIGINT and
// SIGTERM are recorded (core/stop_signals.hpp) and passed on to it by poll(); once it has
// ended after such a signal, poll() throws Interrupted. Same environment and log as
// run_program.
class ChildProcess {
 public:
  static ChildProcess start(const std::vector<std::string>& argv,
                            const std::filesystem::path& log = {});
  // The exit status (128 + signal when killed) once the program has ended, else nullopt.
  std::optional<int> poll();
  // Waits for the end (polling every `seconds`) and returns the exit status.
  int wait(double seconds = 0.02);

 private:
  struct Running;
  explicit ChildProcess(std::shared_ptr<Running> running) : running_(std::move(running)) {}
  std::shared_ptr<Running> running_;
};

// The last `count` lines of a text file ("" if it cannot be read).
std::string last_lines(const std::filesystem::path& file, std::size_t count);

}  // namespace freecool::comparisons
