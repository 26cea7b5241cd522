// What the engine's large-N rate is bound by on this machine: the latency of one dependent
// random access to memory, and how many random cache lines per second independent accesses
// reach when several are in flight, against the footprint (and with the transparent-huge-page
// hint the engine gives its large arrays). At N = 1e6 the engine's working set is ~200 MB and
// each event touches ~10 cache lines nobody has touched for thousands of events
// (particles/README.md), so these two figures bound its rate there.
// Usage: bench_memory [largest footprint in MB, default 256]
#include <fmt/core.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr std::size_t line = 64;
volatile std::uint64_t sink = 0;  // where the walks end: keeps them from being optimised away

// A buffer of `bytes` whose cache lines form one random cycle (each line holds the offset of
// the next), so that a walk along it is a chain of dependent loads the prefetchers cannot guess.
class Cycle {
 public:
  Cycle(std::size_t bytes, bool huge) : bytes_(bytes) {
    constexpr std::size_t two_mb = std::size_t(2) << 20;
    mapped_ = bytes_ + two_mb;
    void* raw = mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::runtime_error("bench_memory: mmap failed");
    raw_ = static_cast<char*>(raw);
    data_ = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(raw_) + two_mb - 1) &
                                    ~(two_mb - 1));
    if (huge) madvise(data_, bytes_, MADV_HUGEPAGE);
    const std::size_t lines = bytes_ / line;
    std::vector<std::uint32_t> order(lines);
    std::iota(order.begin(), order.end(), 0u);
    std::uint64_t state = 0x9E3779B97F4A7C15ull;  // xorshift64: the same cycle every run
    for (std::size_t k = lines - 1; k > 0; --k) {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      std::swap(order[k], order[state % (k + 1)]);
    }
    for (std::size_t k = 0; k < lines; ++k) {
      const std::uint64_t next = std::uint64_t(order[(k + 1) % lines]) * line;
      std::memcpy(data_ + std::size_t(order[k]) * line, &next, sizeof next);
    }
    starts_.resize(64);
    for (std::size_t c = 0; c < starts_.size(); ++c)
      starts_[c] = std::uint64_t(order[c * (lines / starts_.size())]) * line;
  }
  Cycle(const Cycle&) = delete;
  Cycle& operator=(const Cycle&) = delete;
  ~Cycle() { munmap(raw_, mapped_); }

  // Random cache lines per second with `chains` independent walks in flight.
  double lines_per_second(int chains, std::int64_t loads) const {
    std::uint64_t at[64];
    for (int c = 0; c < chains; ++c) at[c] = starts_[std::size_t(c)];
    const std::int64_t steps = loads / chains;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::int64_t s = 0; s < steps; ++s)
      for (int c = 0; c < chains; ++c) std::memcpy(&at[c], data_ + at[c], sizeof at[c]);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (int c = 0; c < chains; ++c) sink = sink ^ at[c];
    return double(steps * chains) / seconds;
  }

 private:
  std::size_t bytes_, mapped_;
  char* raw_ = nullptr;
  char* data_ = nullptr;
  std::vector<std::uint64_t> starts_;
};

// AnonHugePages of this process (kB), as the kernel reports it: whether the hint was granted.
long huge_kilobytes() {
  std::ifstream status("/proc/self/smaps_rollup");
  std::string key;
  long value = 0;
  while (status >> key) {
    if (key == "AnonHugePages:") {
      status >> value;
      return value;
    }
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t largest_mb = argc > 1 ? std::size_t(std::atol(argv[1])) : 256;
  if (largest_mb < 4) {
    fmt::print(stderr, "bench_memory: the largest footprint must be at least 4 MB (got {})\n",
               argc > 1 ? argv[1] : "");
    return 2;
  }
  constexpr std::int64_t loads = 4'000'000;
  fmt::print("one dependent random load (ns), by footprint:\n");
  for (std::size_t mb = 1; mb <= largest_mb; mb *= 4) {
    double ns[2];
    long granted = 0;
    for (int huge = 0; huge < 2; ++huge) {
      const Cycle cycle(mb << 20, huge == 1);
      cycle.lines_per_second(1, loads / 4);  // warm-up (and page faults)
      ns[huge] = 1e9 / cycle.lines_per_second(1, loads);
      if (huge) granted = huge_kilobytes();
    }
    fmt::print("  {:5} MB  {:6.1f} ns   with the huge-page hint {:6.1f} ns ({} kB on huge pages)\n", mb,
               ns[0], ns[1], granted);
  }
  const Cycle cycle(largest_mb << 20, true);
  cycle.lines_per_second(1, loads / 4);
  fmt::print("random cache lines per second over {} MB, by walks in flight:\n", largest_mb);
  for (int chains : {1, 2, 4, 8, 16, 32}) {
    fmt::print("  {:2} in flight  {:6.1f} M lines/s\n", chains,
               1e-6 * cycle.lines_per_second(chains, 4 * loads));
  }
  return 0;
}
