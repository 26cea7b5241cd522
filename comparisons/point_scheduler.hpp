// Dynamic scheduling of a sweep's points over MPI ranks: rank 0 hands out the next point to
// whichever rank asks for one, so a slow point (a clustered gas costs ~100x a homogeneous
// one) holds up one rank while the others take the rest. Rank 0 runs points too: each point
// is a child process that rank 0 polls between the requests it answers, so a pure dispatcher
// would leave one of the P ranks idle (half the machine at P = 2) for no gain.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace freecool::comparisons {

// One task at a time in the background: start(i) begins task i, finished() is polled until it
// says the task has ended (with its status, 0 = success). Either may throw (e.g. Interrupted):
// the scheduler then hands out no more tasks and rethrows once every rank has stopped.
class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  virtual void start(std::size_t task) = 0;
  virtual std::optional<int> finished() = 0;
};

// Completed tasks on every rank, as rank 0 sees them (for a progress line); on other ranks
// only this rank's.
struct ScheduleProgress {
  std::size_t tasks = 0, done = 0, failed = 0, running = 0;
};

struct ScheduleOptions {
  double poll_seconds = 0.02;  // rank 0's pause between looking for requests and its task
  std::function<void(const ScheduleProgress&)> on_progress;  // rank 0, after each change/poll
};

// Runs tasks 0..count-1 over the ranks of `comm` (collective), each exactly once, in the order
// they are handed out (task i before task i+1 starts); returns the tasks run on this rank.
// When a worker rank's task throws, that rank leaves after telling rank 0, which hands out no
// more and, once every rank has stopped, throws std::runtime_error naming it (each rank then
// ends on its own error: no rank waits for one that left).
std::vector<std::size_t> run_tasks(std::size_t count, TaskRunner& runner, MPI_Comm comm,
                                   const ScheduleOptions& options = {});

// MPI_Barrier that sleeps between tests instead of spinning a core (ranks that have finished
// wait for rank 0's collection while other engineers' work shares the cores).
void sleeping_barrier(MPI_Comm comm, double poll_seconds = 0.05);

}  // namespace freecool::comparisons
