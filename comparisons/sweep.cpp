// Running a sweep's points: over MPI ranks as they become free, or one point alone, each in its
// own locked folder; then collected into sweep.h5 and drawn (see sweep.hpp).
#include "comparisons/sweep.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <thread>

#include "comparisons/case_keys.hpp"
#include "comparisons/compare.hpp"
#include "comparisons/comparison_case.hpp"
#include "comparisons/point_scheduler.hpp"
#include "comparisons/stage_runner.hpp"
#include "comparisons/stored_case.hpp"
#include "comparisons/sweep_collect.hpp"
#include "core/case_identity.hpp"
#include "core/h5.hpp"
#include "core/progress.hpp"
#include "core/run_lock.hpp"

namespace freecool::comparisons {

namespace {

// `freecool compare DIR/point.toml` for one point, started in the background, its output in
// DIR/compare.log.
ChildProcess start_point(const SweepSpec& spec, const SweepPoint& point,
                         const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto case_file = dir / "point.toml";
  write_case_file(case_file, point.run_case);
  std::vector<std::string> arguments = {freecool_executable().string(),
                                        "compare",
                                        case_file.string(),
                                        "--out",
                                        dir.string(),
                                        "--no-report",
                                        "--no-stability",
                                        "--reuse",
                                        "--snapshots-per-decade",
                                        std::to_string(spec.snapshots_per_decade)};
  if (!spec.hydro) arguments.push_back("--no-hydro");
  if (!spec.particle_runs) arguments.push_back("--no-particles");
  return ChildProcess::start(arguments, dir / "compare.log");
}

// Whether a finished point's comparison.h5 holds the analysis of a hydro run, of a particle run.
bool has_hydro(const std::filesystem::path& comparison) {
  return h5::InputFile(comparison).exists("hydro_classification");
}
bool has_particles(const std::filesystem::path& comparison) {
  return h5::InputFile(comparison).exists("classification");
}

// A point is finished when its folder has a comparison.h5 of the point's case now (the case
// its compare run resolves: comparison_case.hpp) and, when the sweep runs hydro, with hydro
// results, and with particle results unless the sweep runs the hydro alone. Otherwise `stale`
// names the keys in which its results differ ("" if none).
struct PointStatus {
  bool finished = false;
  std::string stale;
};

PointStatus point_status(const SweepSpec& spec, const SweepPoint& point,
                         const std::filesystem::path& points_dir) {
  const auto comparison = points_dir / point.name / "comparison.h5";
  if (!std::filesystem::exists(comparison)) return {};
  auto differences = stored_case_differences(
      comparison, comparison_case(point.run_case, spec.snapshots_per_decade));
  if (spec.hydro && differences.empty() && !has_hydro(comparison))
    differences.push_back({"hydro", "false", "true"});
  if (spec.particle_runs && differences.empty() && !has_particles(comparison))
    differences.push_back({"particle_runs", "false", "true"});
  if (differences.empty()) return {true, {}};
  return {false, describe(differences)};
}

// Everything in a point folder but its lock: the results of another case.
void remove_results(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename() != run_lock_name) std::filesystem::remove_all(entry.path());
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs the pending points handed to this rank, one at a time in the background: its folder
// locked (a point another task holds is skipped), stale results removed, compare started;
// once it ends, a line saying so (and failed.txt and the end of its log if it failed).
class PointRunner : public TaskRunner {
 public:
  // `refuse_busy`: a point another run holds is an InputError naming the holder (`--point`).
  PointRunner(const SweepSpec& spec, std::vector<std::size_t> pending,
              std::filesystem::path points_dir, int rank, SweepOutcome& outcome,
              bool refuse_busy = false)
      : spec_(spec), pending_(std::move(pending)), points_dir_(std::move(points_dir)), rank_(rank),
        outcome_(outcome), refuse_busy_(refuse_busy) {}

  void start(std::size_t task) override {
    point_ = &spec_.points[pending_.at(task)];
    result_.reset();
    const auto dir = points_dir_ / point_->name;
    if (refuse_busy_)
      lock_.emplace(RunLock::acquire(dir));
    else
      lock_ = RunLock::try_acquire(dir);
    if (!lock_) {
      ++outcome_.failed_here;
      result_ = 1;
      fmt::print("sweep: rank {} point {} skipped: another freecool run holds {}\n", rank_,
                 point_->name, (dir / run_lock_name).string());
      std::fflush(stdout);
      return;
    }
    // Under the lock: another task may have finished or changed the point since the listing.
    const auto status = point_status(spec_, *point_, points_dir_);
    if (status.finished) {
      ++outcome_.finished_before;
      fmt::print("sweep: point {} {} is finished\n", point_->index, point_->name);
      std::fflush(stdout);
      lock_.reset();
      result_ = 0;
      return;
    }
    if (!status.stale.empty()) {
      fmt::print("sweep: point {} holds results of a different case ({}); running it again\n",
                 point_->name, status.stale);
      std::fflush(stdout);
      remove_results(dir);
    }
    started_ = std::chrono::steady_clock::now();
    child_.emplace(start_point(spec_, *point_, dir));
  }

  std::optional<int> finished() override {
    if (result_) return result_;
    const auto status = child_->poll();
    if (!status) return std::nullopt;
    report(*status);
    child_.reset();
    lock_.reset();
    result_ = *status;
    return result_;
  }

 private:
  void report(int status) {
    const auto dir = points_dir_ / point_->name;
    if (status == 0) {
      ++outcome_.run_here;
    } else {
      ++outcome_.failed_here;
      std::ofstream(dir / "failed.txt") << "freecool compare exited with status " << status << "\n";
    }
    fmt::print("sweep: rank {} point {} {} in {:.1f} s\n", rank_, point_->name,
               status == 0 ? "done" : fmt::format("FAILED (status {})", status),
               seconds_since(started_));
    if (status != 0) {
      const auto log = dir / "compare.log";
      fmt::print("sweep: the last lines of {}:\n{}", log.string(), last_lines(log, 12));
    }
    std::fflush(stdout);
  }

  const SweepSpec& spec_;
  std::vector<std::size_t> pending_;  // task -> index into spec_.points
  std::filesystem::path points_dir_;
  int rank_;
  SweepOutcome& outcome_;
  bool refuse_busy_;
  const SweepPoint* point_ = nullptr;
  std::optional<RunLock> lock_;
  std::optional<ChildProcess> child_;
  std::optional<int> result_;
  std::chrono::steady_clock::time_point started_;
};

// "1m20s" for a progress line.
std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02d}s", s / 60, s % 60);
  return fmt::format("{}h{:02d}m", s / 3600, (s / 60) % 60);
}

// "sweep: 3/12 points done (1 failed), 2 running, 1m20s elapsed, ETA 3m10s": the ETA assumes
// the points still to run take as long as those done, on as many ranks.
std::string progress_text(const ScheduleProgress& p, double elapsed) {
  const double eta = p.done == 0 ? INFINITY : elapsed / double(p.done) * double(p.tasks - p.done);
  return fmt::format("sweep: {}/{} points done{}, {} running, {} elapsed, ETA {}", p.done, p.tasks,
                     p.failed ? fmt::format(" ({} failed)", p.failed) : "", p.running,
                     duration_text(elapsed), duration_text(eta));
}

// The indices of the points not finished now, as rank 0 sees them, on every rank.
std::vector<std::size_t> pending_points(const SweepSpec& spec,
                                        const std::filesystem::path& points_dir, int rank) {
  std::vector<std::size_t> pending;
  if (rank == 0)
    for (const auto& point : spec.points)
      if (!point_status(spec, point, points_dir).finished) pending.push_back(point.index);
  unsigned long long count = pending.size();
  MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<unsigned long long> indices(pending.begin(), pending.end());
  indices.resize(count);
  MPI_Bcast(indices.data(), int(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  return {indices.begin(), indices.end()};
}

// The pending points over the ranks as they become free, with a progress line on rank 0.
void run_pending(const SweepSpec& spec, const std::vector<std::size_t>& pending,
                 const std::filesystem::path& points_dir, int rank, SweepOutcome& outcome) {
  PointRunner runner(spec, pending, points_dir, rank, outcome);
  ProgressLine line;
  const auto started = std::chrono::steady_clock::now();
  ScheduleOptions options;
  ScheduleProgress last;
  options.on_progress = [&](const ScheduleProgress& p) {
    last = p;
    line.update(progress_text(p, seconds_since(started)));
  };
  run_tasks(pending.size(), runner, MPI_COMM_WORLD, options);
  if (rank == 0 && !pending.empty()) line.finish(progress_text(last, seconds_since(started)));
}

}  // namespace

SweepOutcome run_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir, bool draw,
                       bool run_points, const CollectOptions& collect) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto points_dir = std::filesystem::absolute(out_dir) / "points";
  if (rank == 0) std::filesystem::create_directories(points_dir);
  SweepOutcome outcome;
  outcome.points = spec.points.size();
  const auto pending = pending_points(spec, points_dir, rank);
  outcome.finished_before = spec.points.size() - pending.size();
  if (rank == 0)
    fmt::print(
        "sweep: {} points ({} grid points x {} seeds), {} finished before, {} {} on {} "
        "rank(s)\n",
        outcome.points, spec.grid_points, spec.seeds_per_point, outcome.finished_before,
        pending.size(), run_points ? "to run" : "unfinished, not run (--collect)", size);
  std::fflush(stdout);
  if (run_points) run_pending(spec, pending, points_dir, rank, outcome);
  if (rank != 0) return outcome;

  // Rank 0: collect, write the lines, draw (every handle closed before the script opens it).
  outcome.result_file = std::filesystem::absolute(
      collect.result_file.empty() ? out_dir / "sweep.h5" : collect.result_file);
  std::filesystem::create_directories(outcome.result_file.parent_path());
  write_sweep_file(outcome.result_file, spec, points_dir, size, collect.criteria);
  fmt::print("sweep: collected {} points into {}\n", spec.points.size(),
             outcome.result_file.string());
  std::fflush(stdout);
  if (draw)
    run_report_script("phase_diagram.py", {std::filesystem::absolute(out_dir).string(),
                                           outcome.result_file.string()});
  return outcome;
}

SweepOutcome run_sweep_point(const SweepSpec& spec, const std::filesystem::path& out_dir,
                             std::size_t index) {
  const auto points_dir = std::filesystem::absolute(out_dir) / "points";
  SweepOutcome outcome;
  outcome.points = 1;
  PointRunner runner(spec, {index}, points_dir, 0, outcome, true);
  runner.start(0);
  while (!runner.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return outcome;
}

std::string list_points(const SweepSpec& spec,
                        const std::function<std::string(const SweepPoint&)>& needs) {
  std::string text;
  for (const auto& point : spec.points)
    text += fmt::format("{:>5}  {}  {}{}\n", point.index, point.name, fmt::join(point.keys, " "),
                        needs ? "  " + needs(point) : "");
  return text;
}

}  // namespace freecool::comparisons
