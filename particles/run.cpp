// The particle run of a case (run.hpp): preparation, the sampling schedule (LogClock in tau for
// cooling runs; evenly spaced in collisions per particle for elastic runs, interface.md),
// snapshots, stop conditions, checkpoints (atomic, bit-identical resume), SIGINT/SIGTERM, the
// progress line, and the result file particles.h5 with its XDMF sidecar.
#include "particles/run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <optional>

#include "core/case_identity.hpp"
#include "core/clock.hpp"
#include "core/h5.hpp"
#include "core/kinetic.hpp"
#include "core/progress.hpp"
#include "core/snapshots.hpp"
#include "core/stop_signals.hpp"
#include "core/time_series.hpp"
#include "core/write_failure.hpp"
#include "core/xdmf.hpp"
#include "particles/checkpoint_file.hpp"
#include "particles/preparation.hpp"
#include "particles/run_needs.hpp"

namespace freecool::particles {
namespace {

// One row per sample (interface.md /timeseries).
struct Series {
  std::vector<double> time, tau, granular_temperature, kinetic_energy, potential_energy,
      energy_dissipated, kurtosis_component, kurtosis_speed, pressure, collisions_per_particle;
  std::vector<std::int64_t> collisions, events;
};

// The datasets of /timeseries, defined once: created, appended, read back on resume.
const output::TimeSeries<Series> series_fields = {
    {"time", &Series::time},
    {"tau", &Series::tau},
    {"granular_temperature", &Series::granular_temperature},
    {"kinetic_energy", &Series::kinetic_energy},
    {"potential_energy", &Series::potential_energy},
    {"energy_dissipated", &Series::energy_dissipated},
    {"collisions", &Series::collisions},
    {"events", &Series::events},
    {"kurtosis_component", &Series::kurtosis_component,
     "<v_x^4>/<v_x^2>^2 pooled over the D components"},
    {"kurtosis_speed", &Series::kurtosis_speed, "mu4/mu2^2 of |v| (central moments)"},
    {"pressure", &Series::pressure,
     "virial pressure averaged since the previous sample (kinetic part + core and step "
     "impulses); the first sample: kinetic part N T/V"},
    {"collisions_per_particle", &Series::collisions_per_particle},
};

// The times of a snapshot; its positions and velocities go to the result file when taken.
struct Snapshot {
  double time = 0.0, tau = 0.0;
};

// Everything of a run besides the engine and the result file; checkpointed with them (the
// series and the snapshots as the number of rows and groups the partial result file holds).
struct RunState {
  Series series;
  std::vector<Snapshot> snapshots;
  std::int64_t next_clock_sample = 0;     // LogClock index (cooling) or sample number (elastic)
  std::int64_t next_snapshot = 0;         // index into the sorted snapshot taus
  double wall_seconds = 0.0;              // cooling phase, previous sessions
  double preparation_seconds = 0.0;
  std::int64_t events_at_session_start = 0, collisions_at_session_start = 0;
  InvariantReport invariants;
  std::size_t series_rows = 0;            // rows of the partial result file (on resume)
};

// The format line of the sealed checkpoint file (checkpoint_file.hpp).
constexpr std::string_view checkpoint_magic = "freecool particles checkpoint v5\n";

constexpr std::string_view snapshots_group = "snapshots";

std::vector<double> sorted_snapshot_taus(const Case& c) {
  std::vector<double> taus = c.output.snapshots_tau;
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
  return taus;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.1f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

void write_xdmf(const std::filesystem::path& path, const std::vector<Snapshot>& snapshots,
                std::int64_t particles, int dimension) {
  std::vector<xdmf::Element> grids;
  for (std::size_t k = 0; k < snapshots.size(); ++k)
    grids.push_back(xdmf::point_grid(
        "snapshot " + output::snapshot_name(k), snapshots[k].time,
        "particles.h5:/" + std::string(snapshots_group) + "/" + output::snapshot_name(k),
        particles, dimension));
  h5::write_file_atomically(path, xdmf::document("particles", std::move(grids)));
}

template <int D>
class ParticleRun {
 public:
  ParticleRun(const Case& c, const std::filesystem::path& out, const RunOptions& options)
      : case_(c), out_(out), options_(options), clock_(c.output.first_tau, c.output.samples_per_decade),
        snapshot_taus_(sorted_snapshot_taus(c)) {}

  RunSummary run() {
    validate_particle_case(case_);
    validate_engine_tuning(case_, options_.tuning);
    std::filesystem::create_directories(out_);
    require_run_fits(case_, out_);
    checkpoint_path_ = out_ / "particles.checkpoint";
    StopSignals signals(options_.handle_signals);  // preparation and cooling
    if (options_.resume) {
      restore();
    } else {
      const auto start = std::chrono::steady_clock::now();
      engine_ = std::make_unique<Engine<D>>(
          prepare_engine<D>(case_, options_.tuning, preparation_control(start)));
      state_.preparation_seconds = seconds_since(start);
      create_result_file();
      if (!case_.dissipative())
        for (double tau : snapshot_taus_)
          if (tau > 0.0)
            fmt::print(stderr, "freecool particles: output.snapshots_tau = {} ignored: tau stays "
                               "0 in an elastic run (r = 1)\n", tau);
    }
    return cool();
  }

 private:
  // Progress of the equilibration, and its stop on SIGINT/SIGTERM or at run.stop_wall_seconds
  // (which bounds the preparation on its own as well as the cooling).
  PreparationControl preparation_control(std::chrono::steady_clock::time_point start) {
    return [this, start, progress = std::make_shared<ProgressLine>()](
               const PreparationProgress& p) -> std::string {
      if (const int signal = pending_stop_signal(); signal != 0)
        return signal == SIGINT ? "SIGINT" : "SIGTERM";
      const double seconds = seconds_since(start);
      const auto& limit = case_.run.stop_wall_seconds;
      if (limit && seconds >= *limit) {
        const double rate = p.collisions_per_particle / seconds;
        const double rest = rate > 0.0 ? (p.wanted - p.collisions_per_particle) / rate : never;
        return fmt::format("run.stop_wall_seconds = {} reached; at this rate it needs {} more",
                           *limit, format_duration(rest));
      }
      if (options_.progress)
        progress->update(fmt::format(
            "particles: preparing, {:.4g} of {} equilibration collisions/particle  {:.2f}M "
            "events/s  {:.0f} s",
            p.collisions_per_particle, p.wanted, double(p.events) / std::max(seconds, 1e-9) / 1e6,
            seconds));
      return "";
    };
  }

  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  double particles() const { return double(case_.system.particles); }
  double collisions_per_particle() const { return 2.0 * double(engine_->counts().core) / particles(); }
  double tau_of(double time) const {
    if (!case_.dissipative()) return 0.0;
    return kinetic::tau_from_time(time, D, case_.system.packing_fraction, case_.system.restitution);
  }
  double time_of(double tau) const {
    return kinetic::time_from_tau(tau, D, case_.system.packing_fraction, case_.system.restitution);
  }
  // Elastic runs: samples evenly spaced in collisions per particle.
  double elastic_spacing() const {
    const auto& stop = case_.run.stop_collisions_per_particle;
    return stop ? *stop / std::max(1, case_.output.elastic_samples) : 1.0;
  }
  std::int64_t core_target(double collisions_per_particle) const {
    return std::int64_t(std::ceil(0.5 * collisions_per_particle * particles() - 1e-9));
  }

  void record_sample(Series& series, double time, bool reset_pressure_window) {
    Engine<D>& e = *engine_;
    const auto moments = e.velocity_moments();
    series.time.push_back(time);
    series.tau.push_back(tau_of(time));
    series.kinetic_energy.push_back(e.kinetic_energy());
    series.granular_temperature.push_back(2.0 * series.kinetic_energy.back() / (D * particles()));
    series.potential_energy.push_back(e.potential_energy());
    series.energy_dissipated.push_back(e.energy_dissipated());
    series.kurtosis_component.push_back(moments.kurtosis_component);
    series.kurtosis_speed.push_back(moments.kurtosis_speed);
    if (reset_pressure_window) {
      series.pressure.push_back(e.take_pressure(time));
    } else {
      // The final sample, off the schedule: the window is left as the checkpoint has it, so
      // a resumed run continues exactly as an uninterrupted one would.
      series.pressure.push_back(e.pressure_at(time));
    }
    series.collisions.push_back(e.counts().core);
    series.events.push_back(e.counts().events());
    series.collisions_per_particle.push_back(collisions_per_particle());
    write_result_file([&] {
      series_file_.append(series);
      file_->flush();
    });
    if (options_.check_every_samples > 0 &&
        std::int64_t(series.time.size()) % options_.check_every_samples == 0)
      accumulate_invariants();
  }

  void accumulate_invariants() {
    const auto report = engine_->check_invariants();
    auto& total = state_.invariants;
    total.overlapping_pairs += report.overlapping_pairs;
    total.wrong_side_pairs += report.wrong_side_pairs;
    total.inconsistent_lists += report.inconsistent_lists;
    total.smallest_distance = std::min(total.smallest_distance, report.smallest_distance);
  }

  void record_snapshot(double time) {
    Snapshot s;
    s.time = time;
    s.tau = tau_of(time);
    std::vector<double> position, velocity;
    std::vector<std::int32_t> image;
    engine_->positions_at(time, position, image);
    engine_->velocities(velocity);
    write_result_file([&] {
      auto group = output::create_snapshot(*file_, std::string(snapshots_group),
                                           state_.snapshots.size(), s.time, s.tau);
      group.write("position", position, std::size_t(case_.system.particles), D);
      group.write("image", image, std::size_t(case_.system.particles), D);
      group.write("velocity", velocity, std::size_t(case_.system.particles), D);
      group.attribute("box", std::vector<double>(std::size_t(D), case_.box_side()));
      file_->flush();
    });
    state_.snapshots.push_back(s);
  }

  // The result file under its partial name, written as the run goes: the series' datasets
  // (with their descriptions and the clock) now, samples and snapshots when taken.
  void create_result_file() {
    write_result_file([&] {
      file_.emplace(h5::File::create(out_ / "particles.h5", case_.text, h5::File::Partial::keep));
      auto ts = file_->create_group("timeseries");
      series_file_ = output::SeriesAppender<Series>::create(ts, series_fields);
      ts.attribute("clock", case_.dissipative()
                                ? "log-spaced in tau (output.first_tau, output.samples_per_decade) "
                                  "plus the prepared and the final state"
                                : "evenly spaced in collisions per particle (output.elastic_samples)");
    });
  }

  // Runs `write` on the result file. A failure (a full disk, ...) ends the run (WriteError,
  // exit 1) naming the file and the OS error; the samples so far stay in the partial file and
  // the last checkpoint is kept, so that a --resume continues once there is room. The failed
  // file stays open until exit (core/write_failure.hpp).
  template <typename Write>
  void write_result_file(Write&& write) {
    const WriteErrorCapture capture;
    try {
      write();
    } catch (const InputError&) {
      throw;
    } catch (const std::runtime_error& error) {
      const auto partial = out_ / "particles.h5.partial";
      std::string message = capture.error(partial, error).what();
      if (file_) {
        message += fmt::format("; the samples so far stay in {}", partial.string());
        keep_open_until_exit(std::move(*file_));
        file_.reset();
      }
      if (checkpoint_written_)
        message += fmt::format("; the last checkpoint {} is kept: continue with --resume once "
                               "there is room", checkpoint_path_.string());
      throw WriteError(message);
    }
  }

  // The partial result file as the checkpoint left it: its first `rows` samples and
  // `snapshots` snapshots, no performance group (a committed result is continued as a copy).
  void reopen_result_file(std::size_t rows, std::size_t snapshots) {
    const auto path = out_ / "particles.h5";
    try {
      file_.emplace(h5::File::reopen(path, case_.text));
      // Checked before anything is cut: a refused resume leaves the file as it was.
      output::require_snapshots(*file_, std::string(snapshots_group), snapshots);
      auto ts = file_->open_group("timeseries");
      series_file_ = output::SeriesAppender<Series>::reopen(ts, series_fields, rows);
      output::keep_snapshots(*file_, std::string(snapshots_group), snapshots);
      if (file_->exists("performance")) file_->remove("performance");
      state_.series = series_fields.read(ts);
      file_->flush();
    } catch (const h5::Error& error) {
      throw InputError(fmt::format("--resume: the result file {}(.partial) does not hold what "
                                   "the checkpoint recorded ({} samples, {} snapshots): {}",
                                   path.string(), rows, snapshots, error.what()));
    }
  }

  RunSummary cool() {
    ProgressLine progress;
    const auto session_start = std::chrono::steady_clock::now();
    auto last_checkpoint = session_start;
    state_.events_at_session_start = engine_->counts().events();
    state_.collisions_at_session_start = engine_->counts().core;
    const bool cooling = case_.dissipative();
    const auto& stop = case_.run;
    const double stop_time = cooling && stop.stop_tau ? time_of(*stop.stop_tau) : never;
    const std::int64_t stop_collisions =
        stop.stop_collisions_per_particle ? core_target(*stop.stop_collisions_per_particle)
                                          : std::numeric_limits<std::int64_t>::max();

    // The first sample (and tau = 0 snapshots) describe the prepared state.
    if (state_.next_clock_sample == 0) {
      record_sample(state_.series, 0.0, true);
      state_.next_clock_sample = 1;
    }
    while (state_.next_snapshot < std::int64_t(snapshot_taus_.size()) &&
           snapshot_taus_[state_.next_snapshot] <= 0.0) {
      if (state_.snapshots.size() == std::size_t(state_.next_snapshot)) record_snapshot(0.0);
      ++state_.next_snapshot;
    }

    std::string stop_reason;
    bool interrupted = false;
    while (stop_reason.empty()) {
      AdvanceLimits limits;
      limits.max_queue_pops = 1 << 15;
      limits.core_collisions = stop_collisions;
      if (stop.stop_temperature) limits.min_temperature = *stop.stop_temperature;
      double next_sample_time = never, next_snapshot_time = never;
      std::int64_t next_sample_collisions = std::numeric_limits<std::int64_t>::max();
      if (cooling) {
        const double tau = clock_.at(state_.next_clock_sample);
        if (!stop.stop_tau || tau < *stop.stop_tau * (1.0 - 1e-12)) next_sample_time = time_of(tau);
        if (state_.next_snapshot < std::int64_t(snapshot_taus_.size())) {
          const double snap_tau = snapshot_taus_[state_.next_snapshot];
          if (!stop.stop_tau || snap_tau <= *stop.stop_tau) next_snapshot_time = time_of(snap_tau);
        }
        limits.true_time = std::min({next_sample_time, next_snapshot_time, stop_time});
      } else {
        next_sample_collisions = core_target(double(state_.next_clock_sample) * elastic_spacing());
        limits.core_collisions = std::min(stop_collisions, next_sample_collisions);
      }
      const AdvanceResult result = engine_->advance(limits);
      const double now = engine_->current_time();
      switch (result) {
        case AdvanceResult::time_reached: {
          const double t = limits.true_time;
          if (!std::isfinite(t))
            throw std::runtime_error("the event queue ran dry (every particle at rest?)");
          if (t == next_snapshot_time) {
            record_snapshot(t);
            ++state_.next_snapshot;
          }
          if (t == stop_time) {
            stop_reason = "stop_tau";
          } else if (t == next_sample_time) {
            record_sample(state_.series, t, true);
            ++state_.next_clock_sample;
          }
          break;
        }
        case AdvanceResult::collisions_reached:
          if (engine_->counts().core >= stop_collisions) {
            stop_reason = "stop_collisions_per_particle";
          } else if (!cooling && engine_->counts().core >= next_sample_collisions) {
            record_sample(state_.series, now, true);
            ++state_.next_clock_sample;
          }
          break;
        case AdvanceResult::temperature_reached:
          stop_reason = "stop_temperature";
          break;
        case AdvanceResult::budget_spent:
          break;
      }
      if (!stop_reason.empty()) continue;
      // Housekeeping between batches of events (at most every 2^15 queue operations, and
      // after every sample: elastic runs may sample more often than that).
      const double session = seconds_since(session_start);
      if (const int signal = pending_stop_signal(); signal != 0) {
        interrupted = true;
        stop_reason = signal == SIGINT ? "SIGINT" : "SIGTERM";
        break;
      }
      check_for_stall();
      if (stop.stop_wall_seconds && state_.wall_seconds + session >= *stop.stop_wall_seconds) {
        stop_reason = "stop_wall_seconds";
        break;
      }
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint)
              .count() >= stop.checkpoint_wall_seconds) {
        periodic_checkpoint(session);
        last_checkpoint = std::chrono::steady_clock::now();
      }
      if (options_.progress) progress.update(progress_text(session, false));
    }

    const double session = seconds_since(session_start);
    // The checkpoint holds the state before the final (off-schedule) sample, so a resumed run
    // continues exactly as an uninterrupted one would. A finished run whose checkpoint cannot
    // be written still writes its result; an interrupted one has nothing else to keep.
    if (interrupted) {
      try {
        write_checkpoint(session);
      } catch (const std::runtime_error& error) {
        throw WriteError(fmt::format("{}; {}", error.what(),
                                     checkpoint_written_ ? "the previous checkpoint is kept"
                                                         : "no checkpoint of this run is left"));
      }
    } else {
      try_checkpoint(session, "the result is written all the same");
    }
    RunSummary summary;
    summary.checkpoint_file = checkpoint_path_;
    summary.stop_reason = stop_reason;
    summary.interrupted = interrupted;
    const double now = stop_reason == "stop_tau" ? stop_time : engine_->current_time();
    Series output = state_.series;
    if (!interrupted) {
      record_sample(output, now, false);
      write_result(session);
      summary.completed = true;
      summary.result_file = out_ / "particles.h5";
    }
    if (options_.progress) progress.finish(progress_text(session, true));
    const auto& n = engine_->counts();
    summary.time = now;
    summary.tau = tau_of(now);
    summary.granular_temperature = engine_->granular_temperature();
    summary.collisions_per_particle = collisions_per_particle();
    summary.wall_seconds = state_.wall_seconds + session;
    summary.preparation_seconds = state_.preparation_seconds;
    summary.events_per_second = double(n.events() - state_.events_at_session_start) / session;
    summary.collisions_per_second = double(n.core - state_.collisions_at_session_start) / session;
    summary.bytes_per_particle = double(engine_->bytes()) / particles();
    summary.counts = n;
    summary.samples = output.time.size();
    summary.snapshots = state_.snapshots.size();
    if (options_.check_every_samples > 0) accumulate_invariants();
    summary.invariants = state_.invariants;
    return summary;
  }

  // A stall: stall_events_per_particle x N events during which neither the time nor T moved
  // by a relative stall_tolerance (inelastic collapse: ever more collisions at a fixed time).
  // The run stops; its samples so far stay in the partial result file.
  static constexpr double stall_events_per_particle = 1000.0;
  static constexpr double stall_tolerance = 1e-9;

  void check_for_stall() {
    const std::int64_t events = engine_->counts().events();
    const double time = engine_->current_time();
    auto moved = [](double now, double then) {
      return std::abs(now - then) > stall_tolerance * std::max(std::abs(now), std::abs(then));
    };
    // T (a sum over the particles) only once the time stands still.
    if (!stall_mark_ || moved(time, stall_mark_->time)) {
      stall_mark_ = StallMark{events, time, std::nullopt};
      return;
    }
    const double temperature = engine_->granular_temperature();
    if (!stall_mark_->temperature) stall_mark_->temperature = temperature;
    if (moved(temperature, *stall_mark_->temperature)) {
      stall_mark_ = StallMark{events, time, temperature};
      return;
    }
    if (double(events - stall_mark_->events) < stall_events_per_particle * particles()) return;
    const bool collapse =
        case_.dissipative() && case_.run.tc == 0.0 && case_.run.elastic_speed == 0.0;
    throw std::runtime_error(fmt::format(
        "the run stalled at tau {:.6g} (time {:.6g}, T {:.6g}): {} events without progress in "
        "time or temperature. Likely cause: {}. The {} samples so far are in {}, kept under "
        "the partial name: the run did not reach its stop condition, so it is no result",
        tau_of(time), time, temperature, events - stall_mark_->events,
        collapse ? fmt::format("inelastic collapse (system.restitution = {} with run.tc = 0); "
                               "set run.tc > 0 (the TC model)", case_.system.restitution)
                 : fmt::format("inelastic collapse or a numerical trap (run.tc = {}); raise "
                               "run.tc", case_.run.tc),
        series_file_.rows(), (out_ / "particles.h5.partial").string()));
  }

  std::string progress_text(double session, bool final) const {
    const auto& n = engine_->counts();
    const double rate = double(n.events() - state_.events_at_session_start) / std::max(session, 1e-9);
    const double collision_rate =
        2.0 * double(n.core - state_.collisions_at_session_start) / particles() / std::max(session, 1e-9);
    const double C = collisions_per_particle();
    const double r = case_.system.restitution;
    double eta = never;
    const auto& stop = case_.run;
    auto consider = [&](double target_c) {
      // A target the Haff estimate puts behind us gives no ETA (a stalled run, "?").
      if (collision_rate > 0 && target_c > C) eta = std::min(eta, (target_c - C) / collision_rate);
    };
    if (stop.stop_collisions_per_particle) consider(*stop.stop_collisions_per_particle);
    if (case_.dissipative() && stop.stop_tau)  // Haff: C = (2D/(1-r^2)) ln(1 + tau)
      consider(2.0 * D / (1.0 - r * r) * std::log1p(*stop.stop_tau));
    if (case_.dissipative() && stop.stop_temperature)
      consider(-D * std::log(*stop.stop_temperature) / (1.0 - r * r));
    if (stop.stop_wall_seconds) eta = std::min(eta, *stop.stop_wall_seconds - state_.wall_seconds - session);
    const double t = engine_->current_time();
    return fmt::format("particles: tau {:.4g}  T {:.4e}  collisions/particle {:.1f}  {:.2f}M events/s"
                       "  {}{}",
                       tau_of(t), engine_->granular_temperature(), C, rate / 1e6,
                       final ? "done in " : "ETA ", format_duration(final ? session : eta));
  }

  // A periodic checkpoint that cannot be written (a full disk) does not end the run: a
  // warning names the file and the OS error, the previous checkpoint stays, and the next
  // checkpoint tries again.
  void periodic_checkpoint(double session) {
    try_checkpoint(session, fmt::format("the run goes on and tries again in {} s "
                                        "(run.checkpoint_wall_seconds)",
                                        case_.run.checkpoint_wall_seconds));
  }

  void try_checkpoint(double session, const std::string& consequence) {
    try {
      write_checkpoint(session);
    } catch (const std::runtime_error& error) {
      if (dynamic_cast<const InputError*>(&error)) throw;
      fmt::print(stderr, "\nfreecool particles: warning: {}; {}{}\n", error.what(), consequence,
                 checkpoint_written_ ? "; the previous checkpoint is kept" : "");
    }
  }

  void write_checkpoint(double session) {
    BinaryWriter w;
    w.put(std::int32_t(D));
    w.put_string(case_.text);
    engine_->save(w);
    w.put(std::uint64_t(series_file_.rows()));
    w.put(std::uint64_t(state_.snapshots.size()));
    for (const auto& s : state_.snapshots) {
      w.put(s.time);
      w.put(s.tau);
    }
    w.put(state_.next_clock_sample);
    w.put(state_.next_snapshot);
    w.put(state_.wall_seconds + session);
    w.put(state_.preparation_seconds);
    w.put(state_.invariants);
    h5::write_file_atomically(checkpoint_path_, seal_checkpoint(checkpoint_magic, w.bytes()));
    checkpoint_written_ = true;
  }

  // The checkpoint's checksum is verified before anything is parsed; a payload that passes
  // it but does not parse (a file written by a different build) is bad input as well.
  void restore() {
    BinaryReader r(open_checkpoint(checkpoint_path_, checkpoint_magic, "--resume"));
    try {
      restore_from(r);
      checkpoint_written_ = true;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& error) {
      throw InputError(fmt::format("--resume: corrupt checkpoint {} ({})",
                                   checkpoint_path_.string(), error.what()));
    }
    reopen_result_file(state_.series_rows, state_.snapshots.size());
  }

  void restore_from(BinaryReader& r) {
    if (r.get<std::int32_t>() != D)
      throw InputError("--resume: the checkpoint has a different system.dimension");
    const Case saved = parse_case(r.get_string(), "checkpoint");
    require_same_physics(saved, case_, ResultKind::particles, "--resume",
                         fmt::format("the checkpoint '{}'", checkpoint_path_.string()));
    engine_ = std::make_unique<Engine<D>>(engine_parameters(case_, options_.tuning), r);
    const auto rows = r.get<std::uint64_t>();
    const auto count = r.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < count; ++k) {
      Snapshot s;
      s.time = r.get<double>();
      s.tau = r.get<double>();
      state_.snapshots.push_back(s);
    }
    state_.next_clock_sample = r.get<std::int64_t>();
    state_.next_snapshot = r.get<std::int64_t>();
    state_.wall_seconds = r.get<double>();
    state_.preparation_seconds = r.get<double>();
    state_.invariants = r.get<InvariantReport>();
    state_.series_rows = std::size_t(rows);
  }

  void write_result(double session) {
    write_result_file([&] { write_performance(session); file_->commit(); });
    write_xdmf(out_ / "particles.xdmf", state_.snapshots, case_.system.particles, D);
  }

  void write_performance(double session) {
    auto& file = *file_;
    const auto& n = engine_->counts();
    auto perf = file.create_group("performance");
    const double wall = state_.wall_seconds + session;
    perf.attribute("wall_seconds", wall);
    perf.attribute("preparation_seconds", state_.preparation_seconds);
    perf.attribute("session_wall_seconds", session);
    perf.attribute("events_per_second",
                   double(n.events() - state_.events_at_session_start) / std::max(session, 1e-9));
    perf.attribute("collisions_per_second",
                   double(n.core - state_.collisions_at_session_start) / std::max(session, 1e-9));
    perf.attribute("core_collisions", n.core);
    perf.attribute("captures", n.capture);
    perf.attribute("escapes", n.escape);
    perf.attribute("bounces", n.bounce);
    perf.attribute("cell_crossings", n.cell_crossing);
    perf.attribute("neighbour_list_updates", n.list_updates);
    perf.attribute("layout_switches", n.layout_switches);
    perf.attribute("invalidated_predictions", n.invalidated);
    perf.attribute("grazing_no_ops", n.grazing);
    perf.attribute("made_elastic_by_tc", n.made_elastic);
    perf.attribute("velocity_rescalings", n.rescales);
    perf.attribute("grazing_bounces_at_minimum_angle", n.grazing_bounces);
    perf.attribute("events", n.events());
    perf.attribute("bytes_per_particle", double(engine_->bytes()) / particles());
    perf.attribute("cells_per_side", std::int64_t(engine_->cells_per_side()));
    perf.attribute("cell_side", engine_->cell_side());
    perf.attribute("neighbour_skin", engine_->neighbour_skin());
    perf.attribute("rates_cover", "the last session (a resumed run counts from its resume)");
  }

  const Case& case_;
  std::filesystem::path out_, checkpoint_path_;
  RunOptions options_;
  LogClock clock_;
  std::vector<double> snapshot_taus_;
  std::unique_ptr<Engine<D>> engine_;
  RunState state_;
  struct StallMark {
    std::int64_t events;
    double time;
    std::optional<double> temperature;
  };
  std::optional<StallMark> stall_mark_;  // when the time or T last moved
  bool checkpoint_written_ = false;      // DIR/particles.checkpoint holds a state of this run
  std::optional<h5::File> file_;  // DIR/particles.h5.partial while the run goes
  output::SeriesAppender<Series> series_file_;
};

}  // namespace

RunSummary run_particles(const Case& run_case, const std::filesystem::path& out_dir,
                         const RunOptions& options) {
  if (run_case.system.dimension == 2) return ParticleRun<2>(run_case, out_dir, options).run();
  return ParticleRun<3>(run_case, out_dir, options).run();
}

}  // namespace freecool::particles
