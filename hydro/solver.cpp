// The run of the hydro solver (API and scheme summary in hydro/solver.hpp): the Solver sets up
// the grid, the right-hand side and the stepper, starts from the initial state or a
// checkpoint, steps from sample to sample of the clock until a stop, and writes the results.
#include "hydro/solver.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/progress.hpp"
#include "core/transport.hpp"
#include "hydro/checkpoint.hpp"
#include "hydro/equations.hpp"
#include "hydro/grid.hpp"
#include "hydro/initial_state.hpp"
#include "hydro/petsc_support.hpp"
#include "hydro/results.hpp"
#include "hydro/right_hand_side.hpp"
#include "hydro/sample_clock.hpp"
#include "hydro/sampling.hpp"
#include "core/stop_signals.hpp"
#include "core/write_failure.hpp"
#include "hydro/step_control.hpp"

namespace freecool::hydro {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Progress of the run on a scale in which the steps come at a steady rate: ln(1 + tau) while
// Haff's law holds (the step grows as 1/sqrt(T) = 1 + tau, CFL and diffusive bounds alike),
// the time itself for an elastic gas.
double progress_variable(const Case& run_case, double time) {
  return run_case.dissipative() ? std::log1p(tau_of(run_case, time)) : time;
}

GranularGas make_gas(const Case& run_case) {
  const int dimension = run_case.system.dimension;
  const auto model = transport::parse_transport_model(run_case.hydro.transport);
  if (model == transport::TransportModel::garzo_dufty && dimension != 3)
    throw InputError("hydro.transport = \"garzo-dufty\": implemented for system.dimension = 3 "
                     "only; use \"enskog\" in 2D");
  GranularGas gas(dimension, run_case.system.restitution, run_case.potential.phi,
                  transport::TransportOptions{model, transport::ContactCorrelation::dense});
  const std::string energy = option_string("-hydro_energy", "dual");
  if (energy != "dual" && energy != "total")
    throw InputError(fmt::format(
        "-hydro_energy {}: allowed values are \"dual\" (default) and \"total\"", energy));
  gas.set_dual_energy(energy == "dual");
  return gas;
}

// Cells per direction: RunOptions::cells where given, else hydro.cells (1 beyond D).
std::array<int, 3> requested_cells(const Case& run_case, const RunOptions& options) {
  const int dimension = run_case.system.dimension;
  std::array<int, 3> cells{1, 1, 1};
  if (run_case.hydro.auto_cells() && options.cells[0] <= 0)
    throw InputError("hydro.cells = \"auto\" reached the hydro solver unresolved: `freecool "
                     "hydro` and `freecool compare` resolve it (comparisons/hydro_grid.hpp); a "
                     "library caller sets RunOptions::cells or uses with_resolved_cells");
  for (int a = 0; a < 3; ++a) {
    const int requested = options.cells[a] > 0 ? options.cells[a] : run_case.hydro.cells;
    cells[a] = a < dimension ? requested : 1;
    if (a < dimension && (requested < 4 || requested > 4096))
      throw InputError(fmt::format("hydro cells along axis {} = {}: allowed 4 .. 4096", a,
                                   requested));
  }
  return cells;
}

// Collective: rank 0 makes the folder and creates (exclusively) and removes a file in it, so a
// read-only or full folder is found before the run, not at its end. Throws InputError.
void require_writable_folder(const std::filesystem::path& folder) {
  std::string message;
  if (world_rank() == 0) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
      message = fmt::format("output folder {}: cannot be created: {}", folder.string(),
                            error.message());
    } else {
      const auto probe = folder / fmt::format(".freecool_write_test_{}", ::getpid());
      const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0600);
      if (fd < 0) {
        message = fmt::format("output folder {} is not writable: {}", folder.string(),
                              std::strerror(errno));
      } else {
        ::close(fd);
        ::unlink(probe.c_str());
      }
    }
  }
  int failed = message.empty() ? 0 : 1;
  MPI_Bcast(&failed, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  if (failed) throw InputError(world_rank() == 0 ? message : "the output folder is not writable");
}

// Why an initial state can be inadmissible: a random field of M unit-RMS modes reaches
// sqrt(2M) times its RMS at worst, so A < 1/sqrt(2M) is admissible for every seed and grid
// (M = 24 in 2D, 128 in 3D); a single mode needs A < 1.
std::string inadmissible_start_message(const Case& run_case) {
  const auto& hydro = run_case.hydro;
  std::string bound = "a fields file must hold admissible values";
  if (hydro.initial == "random") {
    const auto modes = random_modes(run_case.system.dimension, 1, 0).size();
    bound = fmt::format("admissible for every seed: < 1/sqrt(2 x {} modes) = {:.4g}", modes,
                        1.0 / std::sqrt(2.0 * double(modes)));
  } else if (hydro.initial == "mode") {
    bound = "admissible: < 1, with nu0 (1 + A) < 0.999";
  }
  return fmt::format("hydro.perturbation = {} (hydro.initial = \"{}\"): the initial state has a "
                     "cell with non-positive density or temperature (or nu >= 0.999); {}",
                     hydro.perturbation, hydro.initial, bound);
}

class Solver {
 public:
  Solver(const Case& run_case, const RunOptions& options);
  Summary run();

 private:
  void start();                    // initial state or checkpoint, first sample
  std::string step_to_the_end();   // the stop reason
  void report_density_singularity() const;
  const char* reached_stop() const;  // the name of a stop off the clock, or null
  void finish(const std::string& stop_reason);
  Summary summary(const std::string& stop_reason, double stepping_seconds,
                  std::int64_t steps_before) const;
  void record_sample(bool snapshot);
  bool checkpoint_wanted() const;
  bool interrupted_ = false;  // stopped by SIGINT/SIGTERM
  // Collective: runs `write` on every rank (the files are collective); a failure on any rank
  // ends the run on every rank (WriteError).
  template <typename Write>
  void collective_write(const std::filesystem::path& file, Write&& write);
  void write_checkpoint();
  void write_checkpoint_file();
  void resume();
  void write_results(const std::string& stop_reason);
  std::string progress_text(bool final) const;
  double remaining_seconds() const;
  void warn_if_cells_finer_than_mean_free_path() const;
  double wall_seconds() const { return wall_before_ + seconds_since(start_); }

  // Construction follows this order: the input checks (transport, cells, scheme options) come
  // before any PETSc object is created.
  const Case& run_case_;
  RunOptions options_;
  GranularGas gas_;
  std::array<int, 3> cells_;  // requested; the grid's own are grid_.cells()
  FluxScheme scheme_;
  int rank_ = 0, ranks_ = 1;
  Grid grid_;
  RightHandSide rhs_;
  Stepper stepper_;
  Sampler sampler_;
  std::optional<ResultFile> results_;  // every rank, with write_files
  std::vector<Target> targets_;
  std::size_t next_target_ = 0;
  double wall_before_ = 0.0;  // wall seconds of earlier (checkpointed) parts of the run
  Clock::time_point start_, last_checkpoint_;
  double progress_start_ = 0.0;      // the progress variable when this process began stepping
  std::int64_t steps_at_start_ = 0;  // steps before this process (a resumed run)
};

Solver::Solver(const Case& run_case, const RunOptions& options)
    : run_case_(run_case),
      options_(options),
      gas_(make_gas(run_case)),
      cells_(requested_cells(run_case, options)),
      scheme_(flux_scheme_from_options()),
      rank_(world_rank()),
      ranks_(world_size()),
      grid_(run_case.system.dimension, cells_, run_case.box_side()),
      rhs_(grid_, gas_, scheme_),
      stepper_(run_case_, grid_, gas_, rhs_),
      sampler_(grid_, gas_),
      targets_(sample_clock(run_case, options.extra_sample_taus)) {}

template <typename Write>
void Solver::collective_write(const std::filesystem::path& file, Write&& write) {
  std::string message;
  {
    WriteErrorCapture capture;
    try {
      write();
    } catch (const std::runtime_error& error) {
      if (dynamic_cast<const InputError*>(&error)) throw;
      message = capture.error(file, error).what();
      const auto checkpoint = checkpoint_path(options_.out_dir);
      if (std::filesystem::exists(checkpoint))
        message += fmt::format("; the last checkpoint {} is kept", checkpoint.string());
    }
  }
  int failed = message.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  if (!failed) return;
  if (results_) results_->abandon();  // on every rank: never closed (write_failure.hpp)
  results_.reset();
  throw WriteError(!message.empty() ? message : "writing the output failed on another rank");
}

void Solver::record_sample(bool snapshot) {
  const double time = stepper_.state().time;
  sampler_.record(stepper_.solution(), time, tau_of(run_case_, time),
                  stepper_.state().energy_dissipated, snapshot && options_.write_files);
  collective_write(options_.out_dir / "hydro.h5.partial", [&] {
    if (!results_) return;
    results_->append(sampler_.series);
    for (const Snapshot& taken : sampler_.snapshots) results_->add_snapshot(taken);
    sampler_.snapshots.clear();  // in the file now
  });
}

// Once per run, from the grid and the mean packing fraction (local values, in /timeseries,
// exceed 1 in every void of a clustered flow and would say nothing new).
void Solver::warn_if_cells_finer_than_mean_free_path() const {
  const auto& h = grid_.cell_size();
  const double side = *std::min_element(h.begin(), h.begin() + grid_.dimension());
  const double lambda = gas_.mean_free_path(run_case_.system.packing_fraction);
  if (rank_ != 0 || !(lambda > side)) return;
  fmt::print(stderr,
             "freecool hydro: warning: cells are smaller than the mean free path (h = {:.4g}, "
             "lambda = {:.4g} at nu = {}: lambda/h = {:.3g}): Navier-Stokes hydrodynamics needs "
             "h >~ lambda; hydro.cells = \"auto\" sizes the cells from lambda\n",
             side, lambda, run_case_.system.packing_fraction, lambda / side);
}

bool Solver::checkpoint_wanted() const {
  return rank_ == 0 && run_case_.run.checkpoint_wall_seconds > 0.0 && options_.write_files &&
         seconds_since(last_checkpoint_) >= run_case_.run.checkpoint_wall_seconds;
}

void Solver::write_checkpoint_file() {
  const StepState& s = stepper_.state();
  CheckpointScalars scalars;
  scalars.time = s.time;
  scalars.steps = s.steps;
  scalars.rejected_steps = s.rejected;
  scalars.energy_dissipated = s.energy_dissipated;
  scalars.sink_total = s.sink_total;
  scalars.collisions_per_particle = s.collisions;
  scalars.step_shrink = s.step_shrink;
  scalars.next_target = std::int64_t(next_target_);
  scalars.snapshot_counter = sampler_.snapshot_counter;
  scalars.samples = std::int64_t(sampler_.series.size());
  scalars.wall_seconds = wall_before_ + std::chrono::duration<double>(last_checkpoint_ - start_).count();
  hydro::write_checkpoint(checkpoint_path(options_.out_dir), run_case_.text, grid_.owned_block(),
                          grid_.dof(), scalars, grid_.owned_values(stepper_.solution()),
                          PETSC_COMM_WORLD);
}

void Solver::write_checkpoint() {
  last_checkpoint_ = Clock::now();
  collective_write(checkpoint_path(options_.out_dir), [&] { write_checkpoint_file(); });
}

void Solver::resume() {
  Checkpoint checkpoint = load_checkpoint(checkpoint_path(options_.out_dir), run_case_, grid_);
  const CheckpointScalars& scalars = checkpoint.scalars;
  if (auto results = reopen_results(options_.out_dir, run_case_, std::size_t(scalars.samples),
                                   std::size_t(scalars.snapshot_counter), sampler_.series))
    results_.emplace(std::move(*results));
  grid_.set_owned_values(checkpoint.state, stepper_.solution());
  StepState& s = stepper_.state();
  s.time = scalars.time;
  s.steps = scalars.steps;
  s.rejected = scalars.rejected_steps;
  s.energy_dissipated = scalars.energy_dissipated;
  s.sink_total = scalars.sink_total;
  s.collisions = scalars.collisions_per_particle;
  s.step_shrink = scalars.step_shrink;
  // The clock may differ (other run.* / output.* keys): continue at the first sample not yet
  // taken, not at the checkpoint's next_target. A target at exactly the checkpoint's time (a
  // signal on the step that reached it) is taken unless the file already holds it.
  const double last_sample = sampler_.series.time.empty() ? -1.0 : sampler_.series.time.back();
  next_target_ = 0;
  while (next_target_ < targets_.size() && (targets_[next_target_].time < s.time ||
                                             targets_[next_target_].time <= last_sample))
    ++next_target_;
  sampler_.snapshot_counter = int(scalars.snapshot_counter);
  wall_before_ = scalars.wall_seconds;
}

void Solver::start() {
  start_ = last_checkpoint_ = Clock::now();
  warn_if_cells_finer_than_mean_free_path();
  if (options_.resume) {
    resume();
  } else {
    set_initial_state(run_case_, options_, grid_, gas_, stepper_.solution());
    collective_write(options_.out_dir / "hydro.h5.partial", [&] {
      if (options_.write_files) results_.emplace(ResultFile::create(options_.out_dir, run_case_));
    });
  }
  const Inspection first = stepper_.inspect(stepper_.solution(), false, nullptr, false);
  if (!first.admissible) throw InputError(inadmissible_start_message(run_case_));
  StepState& s = stepper_.state();
  stepper_.take_rates(first);
  if (!options_.resume) s.sink_total = first.sink_total;
  s.mean_temperature = first.mean_temperature;
  progress_start_ = progress_variable(run_case_, s.time);
  steps_at_start_ = s.steps;
  if (!options_.resume) {
    record_sample(targets_.front().snapshot);
    next_target_ = 1;
  }
}

const char* Solver::reached_stop() const {
  const auto& stop = run_case_.run;
  const StepState& s = stepper_.state();
  const int signal = pending_stop_signal();
  constexpr int count = 6;
  const bool reached[count] = {
      signal == SIGINT,
      signal == SIGTERM,
      s.max_packing_fraction >= gas_.contact_cap(),
      stop.stop_temperature && s.mean_temperature <= *stop.stop_temperature,
      stop.stop_collisions_per_particle && run_case_.dissipative() &&
          s.collisions >= *stop.stop_collisions_per_particle,
      stop.stop_wall_seconds && wall_seconds() >= *stop.stop_wall_seconds};
  double flags[count];
  for (int q = 0; q < count; ++q) flags[q] = reached[q] ? 1.0 : 0.0;
  // Rank 0 decides (wall clocks and signals differ between ranks).
  MPI_Bcast(flags, count, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  const char* names[count] = {"SIGINT",           "SIGTERM",
                              "density_singularity", "stop_temperature",
                              "stop_collisions_per_particle", "stop_wall_seconds"};
  for (int q = 0; q < count; ++q)
    if (flags[q] != 0.0) return names[q];
  if (options_.max_steps > 0 && s.steps >= options_.max_steps) return "max_steps";
  return nullptr;
}

// The continuum equations can collapse a cluster to a point in finite time (Efrati, Livne &
// Meerson, PRL 94, 088001 (2005)); with the dense contact value the pressure diverges at random
// close packing and is held finite just below it, where the equations no longer describe hard
// particles. The run stops there and says so (its samples up to that step are written).
void Solver::report_density_singularity() const {
  const StepState& s = stepper_.state();
  fmt::print(stderr,
             "hydro: the equations formed a density singularity at tau = {:.6g} (t = {:.6g}): a "
             "cell reached nu = {:.4f}, at random close packing (nu_c = {}), where the contact "
             "value is capped; the run stops here (stop reason density_singularity).\n",
             tau_of(run_case_, s.time), s.time, s.max_packing_fraction, gas_.close_packing());
}

std::string Solver::step_to_the_end() {
  ProgressLine progress;
  std::string stop_reason = run_case_.dissipative() ? "stop_tau" : "stop_collisions_per_particle";
  try {
    bool stopped = false;
    while (!stopped && next_target_ < targets_.size()) {
      const Target& target = targets_[next_target_];
      while (stepper_.state().time < target.time) {
        if (stepper_.advance(target.time, checkpoint_wanted()).checkpoint_due)
          write_checkpoint();
        if (options_.progress && rank_ == 0) progress.update(progress_text(false));
        // Stops that are not on the clock: record the state where they are reached.
        if (const char* name = reached_stop()) {
          stopped = true;
          stop_reason = name;
          break;
        }
      }
      // A signal: the checkpoint holds the state after this step, and no off-clock sample is
      // taken, so a resumed run continues exactly as the uninterrupted run would.
      if (interrupted_ = is_signal_stop(stop_reason); interrupted_) break;
      record_sample(stopped || target.snapshot || next_target_ + 1 == targets_.size());
      if (!stopped) ++next_target_;
    }
  } catch (const std::runtime_error& error) {
    if (dynamic_cast<const InputError*>(&error) || dynamic_cast<const WriteError*>(&error))
      throw;
    // A failed run still leaves its (finite) samples behind, then reports the failure.
    if (options_.progress && rank_ == 0) progress.finish(progress_text(true));
    write_results(std::string("failed: ") + error.what());
    throw;
  }
  if (options_.progress && rank_ == 0) progress.finish(progress_text(true));
  if (stop_reason == "density_singularity" && rank_ == 0) report_density_singularity();
  return stop_reason;
}

// Wall seconds to the first stop the clock or the case sets, at this process's mean rate of
// progress (infinite before any progress; the wall-time stop caps it).
double Solver::remaining_seconds() const {
  const double session = seconds_since(start_);
  const double now = progress_variable(run_case_, stepper_.state().time);
  const double rate = (now - progress_start_) / std::max(session, 1e-9);
  double end = progress_variable(run_case_, targets_.back().time);
  const auto& stop = run_case_.run;
  if (run_case_.dissipative() && stop.stop_temperature)  // Haff: T = (1 + tau)^-2
    end = std::min(end, std::log(1.0 / std::sqrt(*stop.stop_temperature)));
  double eta = rate > 0.0 ? (end - now) / rate : std::numeric_limits<double>::infinity();
  if (stop.stop_wall_seconds) eta = std::min(eta, *stop.stop_wall_seconds - wall_seconds());
  return eta;
}

std::string Solver::progress_text(bool final) const {
  const StepState& s = stepper_.state();
  const double session = seconds_since(start_);
  return fmt::format("hydro: tau {:.4g}  T {:.4e}  {} steps ({} rejected)  {:.3g} "
                     "cell-updates/s  {}{}",
                     tau_of(run_case_, s.time), s.mean_temperature, s.steps, s.rejected,
                     grid_.total_cells() * (s.steps - steps_at_start_) / std::max(session, 1e-9),
                     final ? "done in " : "ETA ",
                     format_duration(final ? session : remaining_seconds()));
}

void Solver::write_results(const std::string& stop_reason) {
  if (!options_.write_files) return;
  const StepState& s = stepper_.state();
  SolverReport report;
  report.ts_type = stepper_.ts_type();
  report.diffusion = to_string(stepper_.diffusion());
  report.energy = gas_.dual_energy() ? "dual" : "total";
  report.limiter = to_string(scheme_.limiter);
  report.riemann_solver = to_string(scheme_.riemann);
  report.steps = s.steps;
  report.rejected_steps = s.rejected;
  report.rhs_evaluations = rhs_.evaluations();
  report.mpi_ranks = ranks_;
  report.stop_reason = stop_reason;
  report.wall_seconds = wall_seconds();
  collective_write(options_.out_dir / "hydro.h5", [&] {
    if (!results_) return;
    results_->finish(grid_, report);
    results_.reset();
  });
}

void Solver::finish(const std::string& stop_reason) {
  if (interrupted_) {
    // hydro.h5.partial keeps the samples so far (flushed with each one) for the resume.
    if (options_.write_files) write_checkpoint();
    results_.reset();
    return;
  }
  write_results(stop_reason);
  const bool clock_finished = next_target_ >= targets_.size();
  if (options_.write_files && !clock_finished) {
    write_checkpoint();  // a stop before the end of the clock: keep a point to resume from
  } else if (rank_ == 0 && options_.write_files) {
    std::error_code ignored;
    std::filesystem::remove(checkpoint_path(options_.out_dir), ignored);
  }
}

Summary Solver::summary(const std::string& stop_reason, double stepping_seconds,
                        std::int64_t steps_before) const {
  const StepState& s = stepper_.state();
  Summary summary;
  summary.time = s.time;
  summary.tau = tau_of(run_case_, s.time);
  summary.granular_temperature = sampler_.series.granular_temperature.back();
  summary.steps = s.steps;
  summary.rejected_steps = s.rejected;
  summary.rhs_evaluations = rhs_.evaluations();
  summary.wall_seconds = wall_seconds();
  summary.stepping_seconds = stepping_seconds;
  summary.cell_updates_per_second =
      grid_.total_cells() * double(s.steps - steps_before) / stepping_seconds;
  summary.ranks = ranks_;
  summary.cells = grid_.cells();
  summary.stop_reason = stop_reason;
  summary.interrupted = interrupted_;
  if (options_.write_files && interrupted_) summary.checkpoint_file = checkpoint_path(options_.out_dir);
  if (options_.write_files && !interrupted_) summary.result_file = options_.out_dir / "hydro.h5";
  summary.timeseries = sampler_.series;
  if (options_.keep_final_fields) {
    const auto natural = grid_.gather_natural(stepper_.solution());
    if (rank_ == 0) summary.final_fields = fields_from_natural(grid_, gas_, natural);
  }
  return summary;
}

Summary Solver::run() {
  start();
  const auto stepping_start = Clock::now();
  const std::int64_t steps_before = stepper_.state().steps;
  const std::string stop_reason = step_to_the_end();
  const double stepping_seconds = seconds_since(stepping_start);
  finish(stop_reason);
  return summary(stop_reason, stepping_seconds, steps_before);
}

}  // namespace

Summary run_hydro(const Case& run_case, const RunOptions& options) {
  ensure_petsc_initialized();
  if (options.write_files) require_writable_folder(options.out_dir);
  OptionsScope scope(options.petsc_args);
  StopSignals signals(options.handle_signals);
  Solver solver(run_case, options);
  scope.require_all_used();  // every option after '--' was read by the set-up
  return solver.run();
}

}  // namespace freecool::hydro
