// Rank 0 hands out tasks on request and runs its own between requests (point_scheduler.hpp).
// Messages: a worker sends {kind, status} (ready for its first task, done with the previous
// one and its status, or leaving after an exception); rank 0 answers a request with the next
// task index, or `count` for "no more".
#include "comparisons/point_scheduler.hpp"

#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <stdexcept>
#include <thread>

namespace freecool::comparisons {

namespace {

constexpr int request_tag = 7101, reply_tag = 7102;
enum Kind : int { ready = 0, done_previous = 1, leaving = 2 };

void pause(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

// Rank 0's state: what it has handed out, who still works, and its own task.
struct Dispatcher {
  Dispatcher(std::size_t tasks, TaskRunner& task_runner, MPI_Comm communicator)
      : count(tasks), runner(task_runner), comm(communicator) {}
  std::size_t count;
  TaskRunner& runner;
  MPI_Comm comm;
  std::size_t next = 0;
  int workers = 0;  // ranks not yet told "no more" (nor left)
  bool local_running = false, stopping = false;
  std::exception_ptr error;
  int left = -1;  // a worker that stopped with an error
  ScheduleProgress progress;
  std::vector<std::size_t> mine;

  void count_end(int status) {
    --progress.running;
    ++progress.done;
    if (status != 0) ++progress.failed;
  }

  // Answers one waiting request, if there is one.
  bool answer_request() {
    int flag = 0;
    MPI_Status probe;
    MPI_Iprobe(MPI_ANY_SOURCE, request_tag, comm, &flag, &probe);
    if (!flag) return false;
    int message[2];
    MPI_Recv(message, 2, MPI_INT, probe.MPI_SOURCE, request_tag, comm, MPI_STATUS_IGNORE);
    if (message[0] != ready) count_end(message[1]);
    if (message[0] == leaving) {
      --workers;
      left = probe.MPI_SOURCE;
      stopping = true;
      return true;
    }
    long long task = (!stopping && next < count) ? (long long)(next++) : (long long)(count);
    if (task == (long long)(count))
      --workers;
    else
      ++progress.running;
    MPI_Send(&task, 1, MPI_LONG_LONG, probe.MPI_SOURCE, reply_tag, comm);
    return true;
  }

  // Polls rank 0's own task and starts the next when it is free.
  void run_local() {
    try {
      if (local_running) {
        const auto status = runner.finished();
        if (!status) return;
        local_running = false;
        count_end(*status);
      }
      if (stopping || next >= count) return;
      ++progress.running;
      local_running = true;
      mine.push_back(next);
      runner.start(next++);
    } catch (...) {
      if (local_running) count_end(1);
      local_running = false;
      stopping = true;
      if (!error) error = std::current_exception();
    }
  }

  bool finished() const { return !local_running && workers == 0 && (stopping || next >= count); }
};

std::vector<std::size_t> dispatch(std::size_t count, TaskRunner& runner, MPI_Comm comm,
                                  const ScheduleOptions& options, int size) {
  Dispatcher d(count, runner, comm);
  d.workers = size - 1;
  d.progress.tasks = count;
  while (!d.finished()) {
    const bool answered = d.answer_request();
    d.run_local();
    if (options.on_progress) options.on_progress(d.progress);
    if (!answered && !d.finished()) pause(options.poll_seconds);
  }
  if (d.error) std::rethrow_exception(d.error);
  if (d.left >= 0)
    throw std::runtime_error(
        fmt::format("rank {} stopped with an error (see its message); no "
                    "more tasks were handed out",
                    d.left));
  return d.mine;
}

std::vector<std::size_t> work(std::size_t count, TaskRunner& runner, MPI_Comm comm,
                              const ScheduleOptions& options) {
  std::vector<std::size_t> mine;
  int message[2] = {ready, 0};
  for (;;) {
    MPI_Send(message, 2, MPI_INT, 0, request_tag, comm);
    long long task = 0;
    MPI_Recv(&task, 1, MPI_LONG_LONG, 0, reply_tag, comm, MPI_STATUS_IGNORE);
    if (task >= (long long)(count)) return mine;
    try {
      mine.push_back(std::size_t(task));
      runner.start(std::size_t(task));
      std::optional<int> status;
      while (!(status = runner.finished())) pause(options.poll_seconds);
      message[0] = done_previous;
      message[1] = *status;
    } catch (...) {
      int leave[2] = {leaving, 1};
      MPI_Send(leave, 2, MPI_INT, 0, request_tag, comm);
      throw;
    }
  }
}

}  // namespace

std::vector<std::size_t> run_tasks(std::size_t count, TaskRunner& runner, MPI_Comm comm,
                                   const ScheduleOptions& options) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  return rank == 0 ? dispatch(count, runner, comm, options, size)
                   : work(count, runner, comm, options);
}

void sleeping_barrier(MPI_Comm comm, double poll_seconds) {
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    pause(poll_seconds);
  }
}

}  // namespace freecool::comparisons
