// Dynamic scheduling (comparisons/point_scheduler.hpp): every task runs exactly once whatever
// the ranks and the durations, a slow task holds one rank while the others take the rest, and
// a failing task stops the handing out without leaving a rank waiting. Registered as is (one
// rank) and under mpiexec -n 2 (tests/comparisons/CMakeLists.txt).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "comparisons/point_scheduler.hpp"

namespace freecool::comparisons {
namespace {

int rank_and_size(int& size) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
    std::atexit([] { MPI_Finalize(); });
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return rank;
}

using Clock = std::chrono::steady_clock;

// Task i "runs" for seconds[i] of wall time; task `failing` throws when started.
class TimedRunner : public TaskRunner {
 public:
  explicit TimedRunner(std::vector<double> seconds, long failing = -1)
      : seconds_(std::move(seconds)), failing_(failing) {}
  void start(std::size_t task) override {
    if (long(task) == failing_) throw std::runtime_error("task failed to start");
    ends_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(seconds_.at(task)));
    task_ = task;
  }
  std::optional<int> finished() override {
    if (Clock::now() < ends_) return std::nullopt;
    return int(task_ % 3 == 2);  // every third task reports a failure status
  }

 private:
  std::vector<double> seconds_;
  long failing_;
  Clock::time_point ends_;
  std::size_t task_ = 0;
};

// Every rank's list of tasks, gathered on every rank.
std::vector<std::vector<std::size_t>> gather(const std::vector<std::size_t>& mine, int size) {
  std::vector<unsigned long long> local(mine.begin(), mine.end());
  int count = int(local.size());
  std::vector<int> counts(size), offsets(size);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  std::vector<unsigned long long> all(std::size_t(offsets.back() + counts.back()));
  MPI_Allgatherv(local.data(), count, MPI_UNSIGNED_LONG_LONG, all.data(), counts.data(),
                 offsets.data(), MPI_UNSIGNED_LONG_LONG, MPI_COMM_WORLD);
  std::vector<std::vector<std::size_t>> lists(static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r)
    lists[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return lists;
}

TEST(PointScheduler, EveryTaskRunsExactlyOnceInTheOrderHandedOut) {
  int size = 1;
  const int rank = rank_and_size(size);
  std::vector<double> seconds;
  for (int i = 0; i < 23; ++i) seconds.push_back(0.002 * ((i * 7) % 5));
  TimedRunner runner(seconds);
  ScheduleProgress last;
  ScheduleOptions options;
  options.poll_seconds = 0.001;
  options.on_progress = [&](const ScheduleProgress& p) { last = p; };
  const auto lists = gather(run_tasks(seconds.size(), runner, MPI_COMM_WORLD, options), size);
  std::vector<std::size_t> all;
  for (const auto& list : lists) {
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));  // each rank: in handed-out order
    all.insert(all.end(), list.begin(), list.end());
  }
  std::sort(all.begin(), all.end());
  std::vector<std::size_t> expected(seconds.size());
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(all, expected);
  if (rank == 0) {  // rank 0 saw every end, and the failure statuses (tasks 2, 5, ..., 20)
    EXPECT_EQ(last.tasks, 23u);
    EXPECT_EQ(last.done, 23u);
    EXPECT_EQ(last.failed, 7u);
    EXPECT_EQ(last.running, 0u);
  }
  EXPECT_EQ(run_tasks(0, runner, MPI_COMM_WORLD).size(), 0u);  // nothing to do: no wait
}

// One slow task (1.5 s) among eight of 0.1 s on two ranks: the rank that runs it runs nothing
// else, and the whole takes about max(slow, rest / (P - 1)), not the slow rank's fixed share
// (tasks 0, 2, 4, 6, 8 on one rank: 1.9 s).
TEST(PointScheduler, ASlowTaskHoldsOneRankWhileTheOthersTakeTheRest) {
  int size = 1;
  rank_and_size(size);
  if (size < 2) GTEST_SKIP() << "needs two ranks (the mpiexec registration runs it)";
  std::vector<double> seconds(9, 0.1);
  seconds[0] = 1.5;
  TimedRunner runner(seconds);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto started = Clock::now();
  const auto lists = gather(run_tasks(seconds.size(), runner, MPI_COMM_WORLD), size);
  const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
  for (const auto& list : lists)
    if (std::find(list.begin(), list.end(), 0u) != list.end())
      EXPECT_EQ(list.size(), 1u) << "the slow task's rank also ran others";
  EXPECT_LT(elapsed, 1.8);
  EXPECT_GE(elapsed, 1.5);
}

// A task that throws: its rank rethrows it, rank 0 stops handing out (and, if the task was
// another rank's, throws naming that rank), and no rank is left waiting (the test would hang).
TEST(PointScheduler, AFailingTaskStopsTheHandingOutOnEveryRank) {
  int size = 1;
  const int rank = rank_and_size(size);
  const std::vector<double> seconds(12, 0.01);
  TimedRunner runner(seconds, 3);
  std::string message;
  try {
    run_tasks(seconds.size(), runner, MPI_COMM_WORLD);
  } catch (const std::runtime_error& error) {
    message = error.what();
  }
  if (rank == 0)
    EXPECT_TRUE(message == "task failed to start" ||
                message.find("rank 1 stopped with an error") != std::string::npos)
        << message;
  else if (!message.empty())
    EXPECT_EQ(message, "task failed to start");
}

TEST(PointScheduler, TheSleepingBarrierWaitsForEveryRank) {
  int size = 1;
  const int rank = rank_and_size(size);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto started = Clock::now();
  if (rank == 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  sleeping_barrier(MPI_COMM_WORLD, 0.01);
  const double waited = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_GT(waited, 0.19);  // every rank left the barrier after rank 0 came
}

}  // namespace
}  // namespace freecool::comparisons
