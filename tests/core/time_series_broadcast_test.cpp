// Broadcasting a time series (core/time_series.hpp) from rank 0: every rank ends with every
// field of rank 0, whatever it held before. Registered once as is (one rank) and once under
// mpiexec -n 2 (tests/core/CMakeLists.txt).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>

#include "core/time_series.hpp"

namespace freecool::output {
namespace {

struct Columns {
  std::vector<double> time, momentum;
  std::vector<std::int64_t> events;
};

const TimeSeries<Columns> definition = {
    {"time", &Columns::time},
    {"events", &Columns::events},
    {"momentum", &Columns::momentum, {}, 3},
};

int rank() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    MPI_Init(nullptr, nullptr);
    std::atexit([] { MPI_Finalize(); });
  }
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

TEST(TimeSeriesBroadcast, EveryRankGetsEveryFieldOfTheRoot) {
  const int me = rank();
  Columns c;
  if (me == 0) {
    for (int k = 0; k < 5; ++k) {
      c.time.push_back(0.5 * k);
      c.events.push_back((std::int64_t(1) << 40) + k);
      for (int a = 0; a < 3; ++a) c.momentum.push_back(k - a);
    }
  } else {
    c.time = {99.0};  // stale values of another rank are replaced
  }
  definition.broadcast(c, MPI_COMM_WORLD, 0);
  ASSERT_EQ(definition.rows(c), 5u);
  ASSERT_EQ(c.momentum.size(), 15u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(c.time[k], 0.5 * k);
    EXPECT_EQ(c.events[k], (std::int64_t(1) << 40) + k);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(c.momentum[3 * k + a], double(k - a));
  }
}

}  // namespace
}  // namespace freecool::output
