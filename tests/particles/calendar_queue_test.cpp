// The calendar queue (calendar_queue.hpp) against a sorted reference: over random event times
// (due now, within the year of buckets, far future in the overflow, never), with and without
// deferred insertions, every pop must give the earliest time of the reference, while popped
// particles are rescheduled, others moved earlier or later, and some leave the schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "particles/calendar_queue.hpp"

namespace freecool::particles {
namespace {

// The queue's host: links and event times of `count` particles.
struct Host {
  std::vector<QueueLinks> link;
  std::vector<double> time;
  QueueLinks& links(std::int32_t i) { return link[i]; }
  const QueueLinks& links(std::int32_t i) const { return link[i]; }
  double event_time(std::int32_t i) const { return time[i]; }
  void entering_heap(std::int32_t) const {}
};

class Schedule {
 public:
  Schedule(std::int32_t count, bool defer, std::uint64_t seed) : random_(seed) {
    host_.link.resize(count);
    host_.time.resize(count);
    for (std::int32_t i = 0; i < count; ++i) set(i, next_time(0.0));
    queue_.build(host_, count, 0.0, defer);
  }
  // A time after `now`: due at once, a typical delay, the overflow beyond a year, or never.
  double next_time(double now) {
    const double u = uniform_(random_);
    if (u < 0.1) return now;
    if (u < 0.75) return now + exponential_(random_);
    if (u < 0.9) return now + 20.0 + 200.0 * uniform_(random_);
    return never;
  }
  // Changes i's time (it is in the queue) in both the queue and the reference.
  void change(std::int32_t i, double time) {
    reference_.erase({host_.time[i], i});
    set(i, time);
    queue_.update(host_, i);
  }
  // Pops the earliest event, checks it against the reference and reschedules its particle.
  void pop_and_check(double& now) {
    ASSERT_FALSE(queue_.empty());
    const std::int32_t i = queue_.top();
    ASSERT_EQ(queue_.top_time(), host_.time[i]);
    ASSERT_EQ(host_.time[i], reference_.begin()->first) << "popped " << i << " out of order";
    now = host_.time[i];
    change(i, next_time(now));
  }
  void move_some(double now) {  // a random particle to a random later (or earlier) time
    const auto i = std::int32_t(random_() % host_.time.size());
    if (host_.time[i] == now) return;  // not one due now (the pop order among ties is free)
    change(i, next_time(now));
  }
  std::int64_t inconsistencies() const {
    return queue_.inconsistencies(host_, std::int32_t(host_.time.size()));
  }
  bool empty() const { return queue_.empty(); }
  bool all_never() const { return reference_.empty() || reference_.begin()->first == never; }

 private:
  void set(std::int32_t i, double time) {
    host_.time[i] = time;
    if (time < never) reference_.insert({time, i});
  }
  Host host_;
  CalendarQueue<Host> queue_;
  std::set<std::pair<double, std::int32_t>> reference_;  // the finite times
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> uniform_;
  std::exponential_distribution<double> exponential_;
};

void run(std::int32_t count, bool defer, std::uint64_t seed) {
  Schedule schedule(count, defer, seed);
  double now = 0.0;
  for (int pop = 0; pop < 200000 && !schedule.all_never(); ++pop) {
    schedule.pop_and_check(now);
    if (::testing::Test::HasFatalFailure()) return;
    if (pop % 3 == 0) schedule.move_some(now);
    if (pop % 20000 == 0) {
      ASSERT_EQ(schedule.inconsistencies(), 0);
    }
  }
  ASSERT_EQ(schedule.inconsistencies(), 0);
}

TEST(CalendarQueue, PopsInTimeOrder) { run(1000, false, 1); }
TEST(CalendarQueue, PopsInTimeOrderWithDeferredInsertions) { run(1000, true, 2); }
// A few particles: the heap often empties, whole years of buckets pass empty, and events wait
// in the overflow until the queue jumps to them.
TEST(CalendarQueue, PopsInTimeOrderFewParticles) {
  for (std::uint64_t seed = 3; seed < 13; ++seed) run(5, false, seed);
}

TEST(CalendarQueue, DrainsToEmptyWhenEveryEventLeaves) {
  // Every particle leaves the schedule once popped: the pops come out sorted, then none.
  Host host;
  const std::int32_t count = 3000;
  std::mt19937_64 random(4);
  std::exponential_distribution<double> exponential;
  std::vector<double> sorted;
  for (std::int32_t i = 0; i < count; ++i) {
    const double t = i % 10 == 0 ? 50.0 + exponential(random) : exponential(random);
    host.time.push_back(t);
    sorted.push_back(t);
  }
  host.link.resize(count);
  std::sort(sorted.begin(), sorted.end());
  CalendarQueue<Host> queue;
  queue.build(host, count, 0.0, true);
  for (double expected : sorted) {
    ASSERT_FALSE(queue.empty());
    const std::int32_t i = queue.top();
    ASSERT_EQ(host.time[i], expected);
    host.time[i] = never;
    queue.update(host, i);
  }
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.top_time(), never);
  EXPECT_EQ(queue.inconsistencies(host, count), 0);
}

}  // namespace
}  // namespace freecool::particles
