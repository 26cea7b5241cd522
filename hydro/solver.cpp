// The PETSc driver of the granular-hydrodynamics solver (physics.md section 5; API and
// scheme summary in hydro/solver.hpp): DMDA grid, right-hand side assembly (fluxes of
// hydro/equations.hpp), the step loop with its CFL step and positivity retry, sampling on
// the log clock, checkpoints, and the result files.
#include "hydro/solver.hpp"

#include <petscdmda.h>
#include <petscts.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include "core/clock.hpp"
#include "core/h5.hpp"
#include "core/kinetic.hpp"
#include "core/progress.hpp"
#include "core/transport.hpp"
#include "hydro/equations.hpp"
#include "hydro/fields_io.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

// ---------------------------------------------------------------------------------------
// Small helpers

namespace {

// splitmix64: the counter-based generator of the random initial phases, so every cell's
// value depends on (seed, mode, field) only, never on the MPI decomposition.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
double uniform01(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ a) ^ (b + 0x632be59bd9b4e019ULL));
  return double(h >> 11) * 0x1.0p-53;
}

// True if two cases describe the same hydro run up to run.* and output.* keys.
bool same_physics(const Case& a, const Case& b) {
  const auto& s = a.system;
  const auto& t = b.system;
  const auto& h = a.hydro;
  const auto& g = b.hydro;
  return s.dimension == t.dimension && s.particles == t.particles &&
         s.packing_fraction == t.packing_fraction && s.restitution == t.restitution &&
         a.potential.phi == b.potential.phi && a.potential.width == b.potential.width &&
         a.preparation.seed == b.preparation.seed && h.cells == g.cells &&
         h.initial == g.initial && h.perturbation == g.perturbation && h.mode == g.mode &&
         h.initial_file == g.initial_file && h.transport == g.transport && h.cfl == g.cfl;
}

// Smallest factor by which one step may reduce n or T in a cell (else the step is retried).
constexpr double minimum_step_ratio = 0.1;

// One sample of the clock: a time, its tau, and whether fields are stored there.
struct Target {
  double time = 0.0, tau = 0.0;
  bool snapshot = false;
};

}  // namespace

// ---------------------------------------------------------------------------------------
// The solver

namespace {

class Solver {
 public:
  Solver(const Case& run_case, const RunOptions& options);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
  Summary run();

 private:
  // Set-up.
  void read_solver_options();
  void create_grid();
  void create_integrator();
  void build_clock();
  void set_initial_state();
  void initial_primitive(int i, int j, int k, double& nu, double* u, double& T) const;
  void build_random_modes();
  struct RandomMode {
    int m[3] = {0, 0, 0};
    double cos_phase[max_dof] = {}, sin_phase[max_dof] = {};
  };
  std::vector<RandomMode> random_modes_;

  // Right-hand side dU/dt = -div F - I.
  static PetscErrorCode rhs_callback(TS ts, PetscReal t, Vec U, Vec F, void* context);
  void evaluate_rhs(Vec U, Vec F);

  // After a step: admissibility, sink total, next stable step, mean temperature.
  struct Inspection {
    bool admissible = true;
    double sink_total = 0.0, max_rate = 0.0, mean_temperature = 1.0;
    bool checkpoint_due = false;
    std::int64_t inadmissible_cells = 0;  // after the step
    bool inadmissible_stages = false;     // in an intermediate stage (or a ghost cell)
  };
  Inspection inspect(Vec U, bool rhs_domain_error, Vec previous = nullptr);
  bool advance(double t_limit);  // one step toward t_limit; false if it was rejected
  void record_sample(bool snapshot);

  // Natural-order gather to rank 0 and scatter from rank 0.
  std::vector<double> gather_natural(Vec U);
  void scatter_natural(const std::vector<double>& natural, Vec U);
  Fields fields_from_natural(const std::vector<double>& natural) const;

  void write_checkpoint();
  bool read_checkpoint();
  void write_results(const std::string& stop_reason);

  double tau_of(double time) const {
    return run_case_.dissipative()
               ? kinetic::tau_from_time(time, dimension_, run_case_.system.packing_fraction,
                                        run_case_.system.restitution)
               : 0.0;
  }
  double cell_volume() const { return cell_size_[0] * cell_size_[1] * cell_size_[2]; }

  const Case& run_case_;
  RunOptions options_;
  int dimension_, dof_;
  GranularGas gas_;
  Limiter limiter_ = Limiter::monotonized_central;
  RiemannSolver riemann_ = RiemannSolver::hll;
  int rank_ = 0, ranks_ = 1;

  std::array<int, 3> cells_{1, 1, 1};
  std::array<double, 3> cell_size_{1.0, 1.0, 1.0};
  double box_side_ = 1.0;
  // Owned and ghosted corners of this rank's part of the grid.
  int xs_[3] = {0, 0, 0}, xm_[3] = {1, 1, 1}, gs_[3] = {0, 0, 0}, gm_[3] = {1, 1, 1};

  DM da_ = nullptr;
  TS ts_ = nullptr;
  Vec U_ = nullptr, U_previous_ = nullptr, U_local_ = nullptr, natural_ = nullptr,
      natural_root_ = nullptr;
  VecScatter to_root_ = nullptr;
  std::vector<CellState> cells_state_;  // ghosted primitive states (RHS work array)
  bool rhs_domain_error_ = false;
  std::int64_t rhs_evaluations_ = 0;

  // Run state.
  std::vector<Target> targets_;
  std::size_t next_target_ = 0;
  double time_ = 0.0;
  double max_rate_ = 0.0;      // max over cells of the explicit rate (1/time)
  double step_shrink_ = 1.0;   // < 1 after rejected steps
  double energy_dissipated_ = 0.0, sink_total_ = 0.0;
  double collisions_ = 0.0, mean_temperature_ = 1.0;
  std::int64_t steps_ = 0, rejected_ = 0;
  double wall_before_ = 0.0;  // wall seconds of earlier (checkpointed) parts of the run
  int snapshot_counter_ = 0;
  Timeseries series_;
  std::vector<Snapshot> snapshots_;  // rank 0
  std::chrono::steady_clock::time_point start_, last_checkpoint_;
};

Solver::Solver(const Case& run_case, const RunOptions& options)
    : run_case_(run_case),
      options_(options),
      dimension_(run_case.system.dimension),
      dof_(run_case.system.dimension + 2),
      gas_(run_case.system.dimension, run_case.system.restitution, run_case.potential.phi,
           transport::TransportOptions{transport::parse_transport_model(run_case.hydro.transport),
                                       transport::ContactCorrelation::dense}) {
  rank_ = world_rank();
  ranks_ = world_size();
  if (run_case.hydro.transport == "garzo-dufty" && dimension_ != 3)
    throw InputError("hydro.transport = \"garzo-dufty\": implemented for system.dimension = 3 "
                     "only; use \"enskog\" in 2D");
  for (int a = 0; a < 3; ++a) {
    const int requested = options.cells[a] > 0 ? options.cells[a] : run_case.hydro.cells;
    cells_[a] = a < dimension_ ? requested : 1;
    if (a < dimension_ && (requested < 4 || requested > 4096))
      throw InputError(fmt::format("hydro cells along axis {} = {}: allowed 4 .. 4096", a,
                                   requested));
  }
  box_side_ = run_case.box_side();
  read_solver_options();
  create_grid();
  create_integrator();
  build_clock();
}

Solver::~Solver() {
  VecScatterDestroy(&to_root_);
  VecDestroy(&natural_root_);
  VecDestroy(&natural_);
  VecDestroy(&U_local_);
  VecDestroy(&U_previous_);
  VecDestroy(&U_);
  TSDestroy(&ts_);
  DMDestroy(&da_);
}

void Solver::read_solver_options() {
  try {
    limiter_ = parse_limiter(option_string("-hydro_limiter", "mc"));
    riemann_ = parse_riemann_solver(option_string("-hydro_riemann", "hll"));
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
}

void Solver::create_grid() {
  const DMBoundaryType periodic = DM_BOUNDARY_PERIODIC;
  // Stencil: two cells for the limited reconstruction, box shape for the transverse
  // derivatives of the viscous stress.
  if (dimension_ == 2)
    check(DMDACreate2d(PETSC_COMM_WORLD, periodic, periodic, DMDA_STENCIL_BOX, cells_[0],
                       cells_[1], PETSC_DECIDE, PETSC_DECIDE, dof_, 2, nullptr, nullptr, &da_),
          "DMDACreate2d");
  else
    check(DMDACreate3d(PETSC_COMM_WORLD, periodic, periodic, periodic, DMDA_STENCIL_BOX,
                       cells_[0], cells_[1], cells_[2], PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE,
                       dof_, 2, nullptr, nullptr, nullptr, &da_),
          "DMDACreate3d");
  check(DMSetFromOptions(da_), "DMSetFromOptions");
  if (DMSetUp(da_) != 0)
    throw InputError(fmt::format("hydro grid {} x {} x {} cannot be split over {} MPI ranks "
                                 "(each rank needs at least 2 cells per direction)",
                                 cells_[0], cells_[1], cells_[2], ranks_));
  PetscInt M, N, P;
  check(DMDAGetInfo(da_, nullptr, &M, &N, &P, nullptr, nullptr, nullptr, nullptr, nullptr,
                    nullptr, nullptr, nullptr, nullptr),
        "DMDAGetInfo");
  cells_ = {int(M), int(N), dimension_ == 3 ? int(P) : 1};
  for (int a = 0; a < 3; ++a) cell_size_[a] = a < dimension_ ? box_side_ / cells_[a] : 1.0;
  const char* names[] = {"number_density", "momentum_x", "momentum_y", "momentum_z", "energy"};
  for (int v = 0; v < dof_; ++v)
    check(DMDASetFieldName(da_, v, v == dof_ - 1 ? names[4] : names[v]), "DMDASetFieldName");
  PetscInt xs[3] = {0, 0, 0}, xm[3] = {1, 1, 1}, gs[3] = {0, 0, 0}, gm[3] = {1, 1, 1};
  check(DMDAGetCorners(da_, &xs[0], &xs[1], &xs[2], &xm[0], &xm[1], &xm[2]), "DMDAGetCorners");
  check(DMDAGetGhostCorners(da_, &gs[0], &gs[1], &gs[2], &gm[0], &gm[1], &gm[2]),
        "DMDAGetGhostCorners");
  for (int a = 0; a < 3; ++a) {
    xs_[a] = int(xs[a]);
    xm_[a] = a < dimension_ ? int(xm[a]) : 1;
    gs_[a] = a < dimension_ ? int(gs[a]) : 0;
    gm_[a] = a < dimension_ ? int(gm[a]) : 1;
  }
  cells_state_.resize(std::size_t(gm_[0]) * gm_[1] * gm_[2]);
  check(DMCreateGlobalVector(da_, &U_), "DMCreateGlobalVector");
  check(VecDuplicate(U_, &U_previous_), "VecDuplicate");
  check(DMCreateLocalVector(da_, &U_local_), "DMCreateLocalVector");
  check(DMDACreateNaturalVector(da_, &natural_), "DMDACreateNaturalVector");
  check(VecScatterCreateToZero(natural_, &to_root_, &natural_root_), "VecScatterCreateToZero");
}

void Solver::create_integrator() {
  check(TSCreate(PETSC_COMM_WORLD, &ts_), "TSCreate");
  check(TSSetDM(ts_, da_), "TSSetDM");
  check(TSSetProblemType(ts_, TS_NONLINEAR), "TSSetProblemType");
  check(TSSetType(ts_, TSSSP), "TSSetType");
  // Third-order strong-stability-preserving RK with 4 stages (SSP coefficient 2).
  check(TSSSPSetType(ts_, TSSSPRKS3), "TSSSPSetType");
  check(TSSSPSetNumStages(ts_, 4), "TSSSPSetNumStages");
  check(TSSetRHSFunction(ts_, nullptr, &Solver::rhs_callback, this), "TSSetRHSFunction");
  // The step loop is ours (advance()); TS only needs bounds that never bind.
  check(TSSetMaxTime(ts_, 1e300), "TSSetMaxTime");
  check(TSSetMaxSteps(ts_, PETSC_MAX_INT), "TSSetMaxSteps");
  check(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_STEPOVER), "TSSetExactFinalTime");
  check(TSSetTimeStep(ts_, 1e-3), "TSSetTimeStep");
  if (TSSetFromOptions(ts_) != 0)
    throw InputError("the PETSc TS options after '--' were rejected (see PETSc's message above)");
  check(TSSetSolution(ts_, U_), "TSSetSolution");
}

void Solver::build_clock() {
  const auto& run = run_case_.run;
  const auto& output = run_case_.output;
  const double nu = run_case_.system.packing_fraction;
  const double r = run_case_.system.restitution;
  if (run_case_.dissipative()) {
    const double stop_tau = run.stop_tau.value_or(1e12);
    std::set<double> taus;
    for (double tau : LogClock(output.first_tau, output.samples_per_decade).until(stop_tau))
      taus.insert(tau);
    for (double tau : output.snapshots_tau)
      if (tau > 0.0 && tau <= stop_tau) taus.insert(tau);
    for (double tau : options_.extra_sample_taus)
      if (tau > 0.0 && tau <= stop_tau) taus.insert(tau);
    std::set<double> snapshot_taus(output.snapshots_tau.begin(), output.snapshots_tau.end());
    for (double tau : taus) {
      Target target{kinetic::time_from_tau(tau, dimension_, nu, r), tau, false};
      if (tau == 0.0 || tau == stop_tau) target.snapshot = true;
      if (snapshot_taus.empty()) {
        // Default snapshots: every decade of the log clock.
        const double decades = std::log10(tau / output.first_tau);
        if (tau > 0.0 && std::abs(decades - std::round(decades)) < 1e-9) target.snapshot = true;
      } else if (snapshot_taus.count(tau)) {
        target.snapshot = true;
      }
      if (!targets_.empty() && target.time <= targets_.back().time) continue;
      targets_.push_back(target);
    }
  } else {
    // Elastic: tau stays 0; sample evenly in time, one Enskog time per collision per particle.
    const double t_E = run_case_.enskog_time();
    const int samples = std::max(1, output.elastic_samples);
    const double t_stop = run.stop_collisions_per_particle
                              ? *run.stop_collisions_per_particle * t_E
                              : std::numeric_limits<double>::infinity();
    const double spacing = std::isfinite(t_stop) ? t_stop / samples : t_E;
    const int count = std::isfinite(t_stop) ? samples : 100000000;
    for (int k = 0; k <= count; ++k)
      targets_.push_back({k * spacing, 0.0, k == 0 || k == count});
  }
}

// ---------------------------------------------------------------------------------------
// Initial state

void Solver::initial_primitive(int i, int j, int k, double& nu, double* u, double& T) const {
  const double nu0 = run_case_.system.packing_fraction;
  const double amplitude = run_case_.hydro.perturbation;
  const double x[3] = {(i + 0.5) * cell_size_[0], (j + 0.5) * cell_size_[1],
                       (k + 0.5) * cell_size_[2]};
  const double k_min = 2.0 * std::numbers::pi / box_side_;
  nu = nu0;
  T = 1.0;
  u[0] = u[1] = u[2] = 0.0;
  const auto& initial = run_case_.hydro.initial;
  if (initial == "mode") {
    const double c = std::cos(k_min * x[0]), s = std::sin(k_min * x[0]);
    if (run_case_.hydro.mode == "shear") {
      u[1] = amplitude * c;  // transverse velocity, T0 = 1
    } else {
      nu = nu0 * (1.0 + amplitude * c);
      T = 1.0 + options_.mode_temperature_ratio * amplitude * c;
      u[0] = options_.mode_velocity_ratio * amplitude * s;
    }
  } else if (initial == "random") {
    double field[max_dof] = {0.0, 0.0, 0.0, 0.0, 0.0};
    for (const auto& mode : random_modes_) {
      // cos(k.x + phase_f) = cos(k.x) cos(phase_f) - sin(k.x) sin(phase_f).
      const double phase_x = k_min * (mode.m[0] * x[0] + mode.m[1] * x[1] + mode.m[2] * x[2]);
      const double c = std::cos(phase_x), s = std::sin(phase_x);
      for (int f = 0; f < dof_; ++f) field[f] += c * mode.cos_phase[f] - s * mode.sin_phase[f];
    }
    const double normalisation = 1.0 / std::sqrt(0.5 * double(random_modes_.size()));
    nu = nu0 * (1.0 + amplitude * normalisation * field[0]);
    for (int a = 0; a < dimension_; ++a) u[a] = amplitude * normalisation * field[1 + a];
    T = 1.0 + amplitude * normalisation * field[dof_ - 1];
  }
}

void Solver::build_random_modes() {
  // Spectrum of hydro.initial = "random": every integer wave vector m with 0 < |m| <= 4
  // (k = 2 pi m / L; one of each pair +-m), equal amplitudes, phases uniform in [0, 2 pi) from
  // (seed, mode, field); each field normalised to unit RMS: f = sum cos(k.x + phase)/sqrt(M/2).
  // Then nu = nu0 (1 + A f_nu), u_a = A sqrt(T0) f_a, T = T0 (1 + A f_T), mean flow removed.
  const int m_max = 4;
  const int mz_max = dimension_ == 3 ? m_max : 0;
  std::uint64_t index = 0;
  for (int mz = -mz_max; mz <= mz_max; ++mz)
    for (int my = -m_max; my <= m_max; ++my)
      for (int mx = -m_max; mx <= m_max; ++mx, ++index) {
        const int norm2 = mx * mx + my * my + mz * mz;
        if (norm2 == 0 || norm2 > m_max * m_max) continue;
        // Half space: the first nonzero component (x, then y, then z) is positive.
        const bool representative = mx > 0 || (mx == 0 && (my > 0 || (my == 0 && mz > 0)));
        if (!representative) continue;
        RandomMode mode;
        mode.m[0] = mx;
        mode.m[1] = my;
        mode.m[2] = mz;
        for (int f = 0; f < dof_; ++f) {
          const double phase = 2.0 * std::numbers::pi *
                               uniform01(run_case_.preparation.seed, index, std::uint64_t(f));
          mode.cos_phase[f] = std::cos(phase);
          mode.sin_phase[f] = std::sin(phase);
        }
        random_modes_.push_back(mode);
      }
}

void Solver::set_initial_state() {
  const double V = gas_.particle_volume();
  if (run_case_.hydro.initial == "file") {
    std::vector<double> natural;
    int failed = 0;
    std::string message;
    if (rank_ == 0) {
      try {
        const Fields f = read_fields(run_case_.hydro.initial_file, dimension_, cells_);
        natural.resize(f.size() * dof_);
        for (std::size_t c = 0; c < f.size(); ++c)
          gas_.conserved(f.packing_fraction[c] / V, &f.velocity[c * dimension_],
                         f.granular_temperature[c], &natural[c * dof_]);
      } catch (const InputError& error) {
        failed = 1;
        message = error.what();
      }
    }
    MPI_Bcast(&failed, 1, MPI_INT, 0, PETSC_COMM_WORLD);
    if (failed) throw InputError(rank_ == 0 ? message : "hydro.initial_file cannot be used");
    scatter_natural(natural, U_);
  } else {
    if (run_case_.hydro.initial == "random") build_random_modes();
    PetscScalar* U;
    check(VecGetArray(U_, &U), "VecGetArray");
    std::size_t c = 0;
    for (int k = xs_[2]; k < xs_[2] + xm_[2]; ++k)
      for (int j = xs_[1]; j < xs_[1] + xm_[1]; ++j)
        for (int i = xs_[0]; i < xs_[0] + xm_[0]; ++i, ++c) {
          double nu, u[3], T;
          initial_primitive(i, j, k, nu, u, T);
          gas_.conserved(nu / V, u, T, &U[c * dof_]);
        }
    check(VecRestoreArray(U_, &U), "VecRestoreArray");
    if (run_case_.hydro.initial == "random") {
      // Remove the mean flow (total momentum = 0), keeping each cell's thermal energy.
      double local[4] = {0, 0, 0, 0}, total[4];
      check(VecGetArray(U_, &U), "VecGetArray");
      const std::size_t count = std::size_t(xm_[0]) * xm_[1] * xm_[2];
      for (std::size_t q = 0; q < count; ++q) {
        local[0] += U[q * dof_];
        for (int a = 0; a < dimension_; ++a) local[1 + a] += U[q * dof_ + 1 + a];
      }
      MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
      for (std::size_t q = 0; q < count; ++q) {
        CellState cell;
        gas_.primitive(&U[q * dof_], cell);
        for (int a = 0; a < dimension_; ++a) cell.u[a] -= total[1 + a] / total[0];
        gas_.conserved(cell.n, cell.u, cell.T, &U[q * dof_]);
      }
      check(VecRestoreArray(U_, &U), "VecRestoreArray");
    }
  }
}

// ---------------------------------------------------------------------------------------
// Right-hand side

PetscErrorCode Solver::rhs_callback(TS, PetscReal, Vec U, Vec F, void* context) {
  auto* solver = static_cast<Solver*>(context);
  try {
    solver->evaluate_rhs(U, F);
  } catch (const std::exception& error) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "freecool hydro right-hand side: %s", error.what());
  }
  return 0;
}

void Solver::evaluate_rhs(Vec U, Vec F) {
  ++rhs_evaluations_;
  check(DMGlobalToLocalBegin(da_, U, INSERT_VALUES, U_local_), "DMGlobalToLocalBegin");
  check(DMGlobalToLocalEnd(da_, U, INSERT_VALUES, U_local_), "DMGlobalToLocalEnd");
  const PetscScalar* local;
  check(VecGetArrayRead(U_local_, &local), "VecGetArrayRead");
  const double V = gas_.particle_volume();
  const std::size_t ghosted = cells_state_.size();
  for (std::size_t c = 0; c < ghosted; ++c) {
    CellState& cell = cells_state_[c];
    if (!gas_.primitive(&local[c * dof_], cell)) {
      // An inadmissible stage: flag it (the step is retried) and continue with a harmless
      // state so that nothing below produces NaN or throws.
      rhs_domain_error_ = true;
      if (!(cell.n > 0.0) || !std::isfinite(cell.n)) cell.n = 1e-6;
      cell.n = std::min(cell.n, 0.99 * packing_fraction_limit / V);
      if (!(cell.T > 0.0) || !std::isfinite(cell.T)) cell.T = 1e-12;
      for (int a = 0; a < dimension_; ++a)
        if (!std::isfinite(cell.u[a])) cell.u[a] = 0.0;
    }
    gas_.fill(cell);
  }
  check(VecRestoreArrayRead(U_local_, &local), "VecRestoreArrayRead");

  PetscScalar* f;
  check(VecZeroEntries(F), "VecZeroEntries");
  check(VecGetArray(F, &f), "VecGetArray");
  const int stride[3] = {1, gm_[0], gm_[0] * gm_[1]};
  const auto ghost_index = [&](int i, int j, int k) {
    return std::size_t(((k - gs_[2]) * gm_[1] + (j - gs_[1])) * gm_[0] + (i - gs_[0]));
  };
  const auto owned_index = [&](int i, int j, int k) {
    return std::size_t(((k - xs_[2]) * xm_[1] + (j - xs_[1])) * xm_[0] + (i - xs_[0]));
  };
  const int nw = dimension_ + 2;  // reconstructed: n, u_1..u_D, T
  const auto primitive_value = [&](const CellState& cell, int v) {
    return v == 0 ? cell.n : (v == nw - 1 ? cell.T : cell.u[v - 1]);
  };

  for (int a = 0; a < dimension_; ++a) {
    const double inverse_h = 1.0 / cell_size_[a];
    // Faces: the lower face of every owned cell, plus the upper face of the last one.
    const int upper[3] = {xs_[0] + xm_[0] + (a == 0), xs_[1] + xm_[1] + (a == 1),
                          xs_[2] + xm_[2] + (a == 2)};
    for (int k = xs_[2]; k < upper[2]; ++k)
      for (int j = xs_[1]; j < upper[1]; ++j)
        for (int i = xs_[0]; i < upper[0]; ++i) {
          const std::size_t R = ghost_index(i, j, k), L = R - stride[a];
          const CellState& cL = cells_state_[L];
          const CellState& cR = cells_state_[R];
          const CellState& cLL = cells_state_[L - stride[a]];
          const CellState& cRR = cells_state_[R + stride[a]];
          // Limited MUSCL reconstruction of (n, u, T) to the face.
          double wL[max_dof], wR[max_dof];
          for (int v = 0; v < nw; ++v) {
            const double l = primitive_value(cL, v), r = primitive_value(cR, v);
            wL[v] = l + 0.5 * limited_slope(l - primitive_value(cLL, v), r - l, limiter_);
            wR[v] = r - 0.5 * limited_slope(r - l, primitive_value(cRR, v) - r, limiter_);
          }
          if (!gas_.admissible(wL[0], wL[nw - 1]) || !gas_.admissible(wR[0], wR[nw - 1])) {
            // Only possible with the unlimited slope: fall back to first order here.
            for (int v = 0; v < nw; ++v) {
              wL[v] = primitive_value(cL, v);
              wR[v] = primitive_value(cR, v);
            }
          }
          double flux[max_dof];
          gas_.riemann_flux(a, riemann_, wL[0], &wL[1], wL[nw - 1], wR[0], &wR[1], wR[nw - 1],
                            flux);
          // Second-order central gradients at the face: normal from the two cells,
          // transverse from the mean of the two cells' central differences.
          double grad_u[max_dimension][max_dimension] = {};
          double u_face[max_dimension] = {0.0, 0.0, 0.0};
          for (int c = 0; c < dimension_; ++c) {
            grad_u[a][c] = (cR.u[c] - cL.u[c]) * inverse_h;
            u_face[c] = 0.5 * (cL.u[c] + cR.u[c]);
          }
          for (int b = 0; b < dimension_; ++b) {
            if (b == a) continue;
            const double scale = 0.25 / cell_size_[b];
            const CellState& Rp = cells_state_[R + stride[b]];
            const CellState& Rm = cells_state_[R - stride[b]];
            const CellState& Lp = cells_state_[L + stride[b]];
            const CellState& Lm = cells_state_[L - stride[b]];
            for (int c = 0; c < dimension_; ++c)
              grad_u[b][c] = (Rp.u[c] - Rm.u[c] + Lp.u[c] - Lm.u[c]) * scale;
          }
          gas_.add_dissipative_flux(a, grad_u, (cR.T - cL.T) * inverse_h,
                                    (cR.n - cL.n) * inverse_h, u_face, 0.5 * (cL.eta + cR.eta),
                                    0.5 * (cL.gamma_b + cR.gamma_b), 0.5 * (cL.kappa + cR.kappa),
                                    0.5 * (cL.mu_q + cR.mu_q), flux);
          // The face feeds its two cells, where they are owned by this rank.
          const int along = a == 0 ? i : (a == 1 ? j : k);
          if (along < xs_[a] + xm_[a]) {
            double* target = &f[owned_index(i, j, k) * dof_];
            for (int v = 0; v < dof_; ++v) target[v] += flux[v] * inverse_h;
          }
          if (along - 1 >= xs_[a]) {
            double* target = &f[owned_index(i - (a == 0), j - (a == 1), k - (a == 2)) * dof_];
            for (int v = 0; v < dof_; ++v) target[v] -= flux[v] * inverse_h;
          }
        }
  }
  // The sink of physics.md 5, I = (D/2) n zeta T psi(|phi|/T), cell by cell.
  for (int k = xs_[2]; k < xs_[2] + xm_[2]; ++k)
    for (int j = xs_[1]; j < xs_[1] + xm_[1]; ++j)
      for (int i = xs_[0]; i < xs_[0] + xm_[0]; ++i)
        f[owned_index(i, j, k) * dof_ + dof_ - 1] -= cells_state_[ghost_index(i, j, k)].sink;
  check(VecRestoreArray(F, &f), "VecRestoreArray");
}

// ---------------------------------------------------------------------------------------
// Step loop

Solver::Inspection Solver::inspect(Vec U, bool rhs_domain_error, Vec previous) {
  const PetscScalar* u;
  const PetscScalar* old = nullptr;
  check(VecGetArrayRead(U, &u), "VecGetArrayRead");
  if (previous) check(VecGetArrayRead(previous, &old), "VecGetArrayRead");
  const std::size_t count = std::size_t(xm_[0]) * xm_[1] * xm_[2];
  double local[6] = {0, 0, 0, 0, 0, rhs_domain_error ? 1.0 : 0.0};
  double local_rate = 0.0;
  double inverse_h2 = 0.0;
  for (int a = 0; a < dimension_; ++a) inverse_h2 += 1.0 / (cell_size_[a] * cell_size_[a]);
  for (std::size_t c = 0; c < count; ++c) {
    CellState cell;
    if (!gas_.primitive(&u[c * dof_], cell)) {
      local[3] += 1.0;
      continue;
    }
    if (old) {
      // A step may not take n or T below a tenth of their values: that only happens where
      // the step is too long for the scheme to stay positive (strong rarefactions), and
      // refusing it keeps the state away from n, T = 0 instead of finding it there.
      CellState before;
      gas_.primitive(&old[c * dof_], before);
      if (cell.n < minimum_step_ratio * before.n || cell.T < minimum_step_ratio * before.T) {
        local[3] += 1.0;
        continue;
      }
    }
    gas_.fill(cell);
    double speed = 0.0;
    for (int a = 0; a < dimension_; ++a) speed += (std::abs(cell.u[a]) + cell.c) / cell_size_[a];
    // Explicit bound: advection + diffusion + the sink's own rate, per cell.
    const double rate = speed + 2.0 * cell.diffusivity * inverse_h2 +
                        cell.sink / (0.5 * dimension_ * cell.n * cell.T);
    local_rate = std::max(local_rate, rate);
    local[0] += cell.sink;
    local[1] += cell.n * cell.T;
    local[2] += cell.n;
  }
  check(VecRestoreArrayRead(U, &u), "VecRestoreArrayRead");
  if (previous) check(VecRestoreArrayRead(previous, &old), "VecRestoreArrayRead");
  if (rank_ == 0 && run_case_.run.checkpoint_wall_seconds > 0.0 && options_.write_files) {
    const double since =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count();
    if (since >= run_case_.run.checkpoint_wall_seconds) local[4] = 1.0;
  }
  double total[6], rate = 0.0;
  MPI_Allreduce(local, total, 6, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Allreduce(&local_rate, &rate, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  Inspection result;
  result.admissible = total[3] == 0.0 && total[5] == 0.0;
  result.inadmissible_cells = std::int64_t(total[3]);
  result.inadmissible_stages = total[5] > 0.0;
  result.sink_total = total[0] * cell_volume();
  result.max_rate = rate;
  result.mean_temperature = total[2] > 0.0 ? total[1] / total[2] : 0.0;
  result.checkpoint_due = total[4] > 0.0;
  return result;
}

bool Solver::advance(double t_limit) {
  const double cfl = run_case_.hydro.cfl;
  double dt = step_shrink_ * cfl / max_rate_;
  const double remaining = t_limit - time_;
  bool hits_limit = false;
  if (dt >= remaining) {
    dt = remaining;
    hits_limit = true;
  } else if (dt > 0.5 * remaining) {
    dt = 0.5 * remaining;  // two even steps instead of a long one and a sliver
  }
  check(VecCopy(U_, U_previous_), "VecCopy");
  rhs_domain_error_ = false;
  check(TSSetTime(ts_, time_), "TSSetTime");
  check(TSSetTimeStep(ts_, dt), "TSSetTimeStep");
  check(TSStep(ts_), "TSStep");
  TSConvergedReason reason;
  check(TSGetConvergedReason(ts_, &reason), "TSGetConvergedReason");
  bool failed = reason < 0;
  if (failed) check(TSSetConvergedReason(ts_, TS_CONVERGED_ITERATING), "TSSetConvergedReason");
  PetscReal t_after;
  check(TSGetTime(ts_, &t_after), "TSGetTime");
  const Inspection inspection = inspect(U_, rhs_domain_error_, U_previous_);
  if (failed || !inspection.admissible) {
    check(VecCopy(U_previous_, U_), "VecCopy");
    check(TSSetTime(ts_, time_), "TSSetTime");
    ++rejected_;
    step_shrink_ *= 0.5;
    if (step_shrink_ < std::ldexp(1.0, -30))
      throw std::runtime_error(fmt::format(
          "hydro: positivity lost at t = {:.6g} (tau = {:.6g}): even a step 2^-30 times the "
          "CFL step makes the density or temperature non-positive, or drops one of them "
          "tenfold in a cell (or nu >= {}); the run "
          "stops ({} cells inadmissible after the last try{}). Try a smaller hydro.cfl, "
          "more cells, or -hydro_limiter minmod.",
          time_, tau_of(time_), packing_fraction_limit, inspection.inadmissible_cells,
          inspection.inadmissible_stages ? ", and in its stages" : ""));
    return false;
  }
  const double taken = hits_limit ? remaining : double(t_after) - time_;
  time_ = hits_limit ? t_limit : double(t_after);
  check(TSSetTime(ts_, time_), "TSSetTime");
  // Energy budget: trapezoid of the total sink over the step.
  energy_dissipated_ += 0.5 * taken * (sink_total_ + inspection.sink_total);
  const double nu0 = run_case_.system.packing_fraction;
  collisions_ += 0.5 * taken *
                 (kinetic::enskog_collision_frequency(dimension_, nu0, mean_temperature_) +
                  kinetic::enskog_collision_frequency(dimension_, nu0,
                                                      inspection.mean_temperature));
  sink_total_ = inspection.sink_total;
  max_rate_ = inspection.max_rate;
  mean_temperature_ = inspection.mean_temperature;
  step_shrink_ = std::min(1.0, step_shrink_ * 1.25);
  ++steps_;
  if (inspection.checkpoint_due) write_checkpoint();
  return true;
}

void Solver::record_sample(bool snapshot) {
  const PetscScalar* u;
  check(VecGetArrayRead(U_, &u), "VecGetArrayRead");
  const std::size_t count = std::size_t(xm_[0]) * xm_[1] * xm_[2];
  const double V = gas_.particle_volume();
  const double k_min = 2.0 * std::numbers::pi / box_side_;
  // Sums: n, n u (3), E, n T, n|u|^2/2, nu, u_y cos, u_y sin, nu cos, nu sin.
  double local[13] = {}, total[13];
  double local_min[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double local_max = 0.0;
  std::size_t c = 0;
  for (int k = xs_[2]; k < xs_[2] + xm_[2]; ++k)
    for (int j = xs_[1]; j < xs_[1] + xm_[1]; ++j)
      for (int i = xs_[0]; i < xs_[0] + xm_[0]; ++i, ++c) {
        CellState cell;
        gas_.primitive(&u[c * dof_], cell);
        const double nu = cell.n * V;
        const double x = (i + 0.5) * cell_size_[0];
        const double cs = std::cos(k_min * x), sn = std::sin(k_min * x);
        local[0] += cell.n;
        double u2 = 0.0;
        for (int a = 0; a < dimension_; ++a) {
          local[1 + a] += u[c * dof_ + 1 + a];
          u2 += cell.u[a] * cell.u[a];
        }
        local[4] += u[c * dof_ + dof_ - 1];
        local[5] += cell.n * cell.T;
        local[6] += 0.5 * cell.n * u2;
        local[7] += nu;
        local[8] += cell.u[1] * cs;
        local[9] += cell.u[1] * sn;
        local[10] += nu * cs;
        local[11] += nu * sn;
        local_min[0] = std::min(local_min[0], nu);
        local_min[1] = std::min(local_min[1], cell.T);
        local_max = std::max(local_max, nu);
      }
  MPI_Allreduce(local, total, 13, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  double global_min[2], global_max;
  MPI_Allreduce(local_min, global_min, 2, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD);
  MPI_Allreduce(&local_max, &global_max, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  const double cells = double(cells_[0]) * cells_[1] * cells_[2];
  const double mean_nu = total[7] / cells;
  // Second pass for the variance (no cancellation at small amplitude).
  double local_variance = 0.0, variance = 0.0;
  for (std::size_t q = 0; q < count; ++q) {
    const double d = u[q * dof_] * V - mean_nu;
    local_variance += d * d;
  }
  MPI_Allreduce(&local_variance, &variance, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  check(VecRestoreArrayRead(U_, &u), "VecRestoreArrayRead");

  const double dV = cell_volume();
  auto& s = series_;
  s.time.push_back(time_);
  s.tau.push_back(tau_of(time_));
  s.granular_temperature.push_back(total[5] / total[0]);
  s.density_variance.push_back(variance / cells);
  s.flow_kinetic_energy.push_back(total[6] / total[0]);
  s.shear_mode_amplitude.push_back(std::hypot(total[8], total[9]) / cells);
  s.density_mode_amplitude.push_back(std::hypot(total[10], total[11]) / cells);
  s.particles.push_back(total[0] * dV);
  for (int a = 0; a < 3; ++a) s.momentum.push_back(a < dimension_ ? total[1 + a] * dV : 0.0);
  s.total_energy.push_back(total[4] * dV);
  s.energy_dissipated.push_back(energy_dissipated_);
  s.kinetic_temperature.push_back(2.0 / dimension_ * total[4] / total[0]);
  s.min_packing_fraction.push_back(global_min[0]);
  s.max_packing_fraction.push_back(global_max);
  s.min_temperature.push_back(global_min[1]);

  if (snapshot && options_.write_files) {
    const auto natural = gather_natural(U_);
    if (rank_ == 0 && options_.write_files)
      snapshots_.push_back({snapshot_counter_, time_, tau_of(time_), fields_from_natural(natural)});
    ++snapshot_counter_;
  }
}

std::vector<double> Solver::gather_natural(Vec U) {
  check(DMDAGlobalToNaturalBegin(da_, U, INSERT_VALUES, natural_), "DMDAGlobalToNaturalBegin");
  check(DMDAGlobalToNaturalEnd(da_, U, INSERT_VALUES, natural_), "DMDAGlobalToNaturalEnd");
  check(VecScatterBegin(to_root_, natural_, natural_root_, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterBegin");
  check(VecScatterEnd(to_root_, natural_, natural_root_, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterEnd");
  std::vector<double> values;
  if (rank_ == 0) {
    PetscInt size;
    const PetscScalar* data;
    check(VecGetLocalSize(natural_root_, &size), "VecGetLocalSize");
    check(VecGetArrayRead(natural_root_, &data), "VecGetArrayRead");
    values.assign(data, data + size);
    check(VecRestoreArrayRead(natural_root_, &data), "VecRestoreArrayRead");
  }
  return values;
}

void Solver::scatter_natural(const std::vector<double>& natural, Vec U) {
  if (rank_ == 0) {
    PetscScalar* data;
    PetscInt size;
    check(VecGetLocalSize(natural_root_, &size), "VecGetLocalSize");
    if (std::size_t(size) != natural.size())
      throw std::runtime_error("hydro: natural vector size mismatch");
    check(VecGetArray(natural_root_, &data), "VecGetArray");
    std::copy(natural.begin(), natural.end(), data);
    check(VecRestoreArray(natural_root_, &data), "VecRestoreArray");
  }
  check(VecScatterBegin(to_root_, natural_root_, natural_, INSERT_VALUES, SCATTER_REVERSE),
        "VecScatterBegin");
  check(VecScatterEnd(to_root_, natural_root_, natural_, INSERT_VALUES, SCATTER_REVERSE),
        "VecScatterEnd");
  check(DMDANaturalToGlobalBegin(da_, natural_, INSERT_VALUES, U), "DMDANaturalToGlobalBegin");
  check(DMDANaturalToGlobalEnd(da_, natural_, INSERT_VALUES, U), "DMDANaturalToGlobalEnd");
}

Fields Solver::fields_from_natural(const std::vector<double>& natural) const {
  Fields f;
  f.cells = cells_;
  f.dimension = dimension_;
  const std::size_t count = natural.size() / dof_;
  f.packing_fraction.resize(count);
  f.velocity.resize(count * dimension_);
  f.granular_temperature.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    CellState cell;
    gas_.primitive(&natural[c * dof_], cell);
    f.packing_fraction[c] = cell.n * gas_.particle_volume();
    for (int a = 0; a < dimension_; ++a) f.velocity[c * dimension_ + a] = cell.u[a];
    f.granular_temperature[c] = cell.T;
  }
  return f;
}

// ---------------------------------------------------------------------------------------
// Checkpoint and results

void Solver::write_checkpoint() {
  const auto natural = gather_natural(U_);
  last_checkpoint_ = std::chrono::steady_clock::now();
  if (rank_ != 0) return;
  const auto path = options_.out_dir / "hydro.checkpoint.h5";
  auto file = h5::File::create(path, run_case_.text);
  file.write("state", natural);
  file.attribute("time", time_);
  file.attribute("steps", steps_);
  file.attribute("rejected_steps", rejected_);
  file.attribute("energy_dissipated", energy_dissipated_);
  file.attribute("sink_total", sink_total_);
  file.attribute("collisions_per_particle", collisions_);
  file.attribute("next_target", std::int64_t(next_target_));
  file.attribute("snapshot_counter", std::int64_t(snapshot_counter_));
  file.attribute("wall_seconds",
                 wall_before_ + std::chrono::duration<double>(last_checkpoint_ - start_).count());
  file.attribute("cells", std::vector<double>{double(cells_[0]), double(cells_[1]),
                                              double(cells_[2])});
  auto series = file.create_group("timeseries");
  write_timeseries(series, series_);
  auto fields = file.create_group("fields");
  write_snapshots(fields, snapshots_);
  file.commit();
}

bool Solver::read_checkpoint() {
  const auto path = options_.out_dir / "hydro.checkpoint.h5";
  int ok = 1;
  std::string message;
  std::vector<double> natural;
  double scalars[9] = {};
  if (rank_ == 0) {
    try {
      if (!std::filesystem::exists(path))
        throw InputError(fmt::format("--resume: no checkpoint {} (run without --resume)",
                                     path.string()));
      h5::InputFile file(path);
      const Case saved = parse_case(file.read_string_attribute("case"), path.string());
      if (!same_physics(saved, run_case_))
        throw InputError(fmt::format("--resume: checkpoint {} belongs to a different case "
                                     "(a [system], [potential], [hydro] key or the seed "
                                     "differs)", path.string()));
      const auto cells = file.read_doubles_attribute("cells");
      if (cells.size() != 3 || int(cells[0]) != cells_[0] || int(cells[1]) != cells_[1] ||
          int(cells[2]) != cells_[2])
        throw InputError(fmt::format("--resume: checkpoint {} has another grid", path.string()));
      natural = file.read_doubles("state");
      series_ = read_timeseries(file.open_group("timeseries"));
      snapshots_ = read_snapshots(file.open_group("fields"), dimension_, cells_);
      scalars[0] = file.read_double_attribute("time");
      scalars[1] = double(file.read_integer_attribute("steps"));
      scalars[2] = double(file.read_integer_attribute("rejected_steps"));
      scalars[3] = file.read_double_attribute("energy_dissipated");
      scalars[4] = file.read_double_attribute("sink_total");
      scalars[5] = file.read_double_attribute("collisions_per_particle");
      scalars[6] = double(file.read_integer_attribute("next_target"));
      scalars[7] = double(file.read_integer_attribute("snapshot_counter"));
      scalars[8] = file.read_double_attribute("wall_seconds");
    } catch (const InputError& error) {
      ok = 0;
      message = error.what();
    } catch (const h5::Error& error) {
      ok = 0;
      message = fmt::format("--resume: checkpoint {} is unreadable: {}", path.string(),
                            error.what());
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  if (!ok) throw InputError(rank_ == 0 ? message : "--resume failed on rank 0");
  MPI_Bcast(scalars, 9, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  // The time series lives on every rank.
  const auto broadcast = [&](std::vector<double>& values) {
    long size = long(values.size());
    MPI_Bcast(&size, 1, MPI_LONG, 0, PETSC_COMM_WORLD);
    values.resize(std::size_t(size));
    if (size > 0) MPI_Bcast(values.data(), int(size), MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  };
  auto& s = series_;
  for (auto* v : {&s.time, &s.tau, &s.granular_temperature, &s.density_variance,
                  &s.flow_kinetic_energy, &s.shear_mode_amplitude, &s.density_mode_amplitude,
                  &s.particles, &s.momentum, &s.total_energy, &s.energy_dissipated,
                  &s.kinetic_temperature, &s.min_packing_fraction, &s.max_packing_fraction,
                  &s.min_temperature})
    broadcast(*v);
  scatter_natural(natural, U_);
  time_ = scalars[0];
  steps_ = std::int64_t(scalars[1]);
  rejected_ = std::int64_t(scalars[2]);
  energy_dissipated_ = scalars[3];
  sink_total_ = scalars[4];
  collisions_ = scalars[5];
  // The clock may differ (other run.* / output.* keys): continue at the first later sample.
  next_target_ = 0;
  while (next_target_ < targets_.size() && targets_[next_target_].time <= time_) ++next_target_;
  snapshot_counter_ = int(scalars[7]);
  wall_before_ = scalars[8];
  return true;
}

void Solver::write_results(const std::string& stop_reason) {
  if (rank_ != 0 || !options_.write_files) return;
  const auto path = options_.out_dir / "hydro.h5";
  auto file = h5::File::create(path, run_case_.text);
  auto series = file.create_group("timeseries");
  write_timeseries(series, series_);
  series.attribute("granular_temperature",
                   "mass-weighted mean thermal temperature sum(n T)/sum(n)");
  series.attribute("density_variance", "variance over cells of the packing fraction");
  series.attribute("flow_kinetic_energy", "sum(n |u|^2/2)/sum(n), per particle, units of T0");
  series.attribute("shear_mode_amplitude",
                   "|(1/N_cells) sum u_y exp(-i k_min x)|; a wave A cos(k_min x) gives A/2");
  series.attribute("density_mode_amplitude",
                   "|(1/N_cells) sum nu exp(-i k_min x)|; a wave A cos(k_min x) gives A/2");
  series.attribute("energy_dissipated", "trapezoid integral over steps of sum(I dV) dt");
  series.attribute("kinetic_temperature", "(2/D) total kinetic energy per particle (thermal + flow)");
  auto fields = file.create_group("fields");
  write_snapshots(fields, snapshots_);
  fields.attribute("layout", "natural order, x fastest: index = (z*ny + y)*nx + x; velocity [N x D]");
  fields.attribute("cells", std::vector<double>{double(cells_[0]), double(cells_[1]),
                                                double(cells_[2])});
  fields.attribute("cell_size", std::vector<double>{cell_size_[0], cell_size_[1], cell_size_[2]});
  fields.attribute("box_side", box_side_);
  auto grid = file.create_group("solver");
  const char* ts_type = nullptr;
  TSGetType(ts_, &ts_type);
  grid.attribute("ts_type", ts_type ? ts_type : "unknown");
  grid.attribute("limiter", to_string(limiter_));
  grid.attribute("riemann_solver", to_string(riemann_));
  grid.attribute("transport", run_case_.hydro.transport);
  grid.attribute("contact_correlation", "dense (Torquato 1995, capped)");
  grid.attribute("cfl", run_case_.hydro.cfl);
  grid.attribute("steps", steps_);
  grid.attribute("rejected_steps", rejected_);
  grid.attribute("rhs_evaluations", rhs_evaluations_);
  grid.attribute("mpi_ranks", ranks_);
  grid.attribute("stop_reason", stop_reason);
  const double wall =
      wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  auto performance = file.create_group("performance");
  performance.attribute("wall_seconds", wall);
  performance.attribute("cell_updates_per_second",
                        double(cells_[0]) * cells_[1] * cells_[2] * double(steps_) / wall);
  file.commit();
  h5::write_file_atomically(options_.out_dir / "hydro.xdmf",
                            xdmf_text("hydro.h5", snapshots_, dimension_, cells_, cell_size_,
                                      run_case_.dissipative()));
}

// ---------------------------------------------------------------------------------------
// The run

Summary Solver::run() {
  start_ = last_checkpoint_ = std::chrono::steady_clock::now();
  if (options_.resume) {
    read_checkpoint();
  } else {
    set_initial_state();
  }
  {
    const Inspection first = inspect(U_, false);
    if (!first.admissible)
      throw InputError("hydro: the initial state has a non-positive density or temperature "
                       "(hydro.perturbation too large?)");
    max_rate_ = first.max_rate;
    if (!options_.resume) sink_total_ = first.sink_total;
    mean_temperature_ = first.mean_temperature;
  }
  if (!options_.resume) {
    record_sample(targets_.front().snapshot);
    next_target_ = 1;
  }
  ProgressLine progress;
  const auto& stop = run_case_.run;
  std::string stop_reason = run_case_.dissipative() ? "stop_tau" : "stop_collisions_per_particle";
  const auto progress_text = [&] {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return fmt::format("hydro: tau = {:.4g}, T = {:.4g}, {} steps ({} rejected), {:.3g} "
                       "cell-updates/s, {:.0f} s",
                       tau_of(time_), mean_temperature_, steps_, rejected_,
                       double(cells_[0]) * cells_[1] * cells_[2] * steps_ / std::max(wall, 1e-9),
                       wall);
  };
  const auto stepping_start = std::chrono::steady_clock::now();
  const std::int64_t steps_before = steps_;
  try {
    bool stopped = false;
    while (!stopped && next_target_ < targets_.size()) {
      const Target& target = targets_[next_target_];
      while (time_ < target.time) {
        advance(target.time);
        if (options_.progress && rank_ == 0) progress.update(progress_text());
        // Stops that are not on the clock: record the state where they are reached.
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const bool reached[3] = {
            stop.stop_temperature && mean_temperature_ <= *stop.stop_temperature,
            stop.stop_collisions_per_particle && run_case_.dissipative() &&
                collisions_ >= *stop.stop_collisions_per_particle,
            stop.stop_wall_seconds && wall_before_ + wall >= *stop.stop_wall_seconds};
        double flags[3] = {reached[0] ? 1.0 : 0.0, reached[1] ? 1.0 : 0.0, reached[2] ? 1.0 : 0.0};
        // Rank 0 decides (wall clocks differ between ranks).
        MPI_Bcast(flags, 3, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
        const char* names[3] = {"stop_temperature", "stop_collisions_per_particle",
                                "stop_wall_seconds"};
        for (int q = 0; q < 3 && !stopped; ++q)
          if (flags[q] != 0.0) {
            stopped = true;
            stop_reason = names[q];
          }
        if (!stopped && options_.max_steps > 0 && steps_ >= options_.max_steps) {
          stopped = true;
          stop_reason = "max_steps";
        }
        if (stopped) break;
      }
      record_sample(stopped || target.snapshot || next_target_ + 1 == targets_.size());
      if (!stopped) ++next_target_;
    }
  } catch (const std::runtime_error& error) {
    if (dynamic_cast<const InputError*>(&error)) throw;
    // A failed run still leaves its (finite) samples behind, then reports the failure.
    if (options_.progress && rank_ == 0) progress.finish(progress_text());
    write_results(std::string("failed: ") + error.what());
    throw;
  }
  const double stepping_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stepping_start).count();
  if (options_.progress && rank_ == 0) progress.finish(progress_text());
  write_results(stop_reason);
  const bool clock_finished = next_target_ >= targets_.size();
  if (options_.write_files && !clock_finished) {
    write_checkpoint();  // a stop before the end of the clock: keep a point to resume from
  } else if (rank_ == 0 && options_.write_files) {
    std::error_code ignored;
    std::filesystem::remove(options_.out_dir / "hydro.checkpoint.h5", ignored);
  }

  Summary summary;
  summary.time = time_;
  summary.tau = tau_of(time_);
  summary.granular_temperature = series_.granular_temperature.back();
  summary.steps = steps_;
  summary.rejected_steps = rejected_;
  summary.rhs_evaluations = rhs_evaluations_;
  summary.wall_seconds =
      wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  summary.stepping_seconds = stepping_seconds;
  summary.cell_updates_per_second = double(cells_[0]) * cells_[1] * cells_[2] *
                                    double(steps_ - steps_before) / stepping_seconds;
  summary.ranks = ranks_;
  summary.stop_reason = stop_reason;
  if (options_.write_files) summary.result_file = options_.out_dir / "hydro.h5";
  summary.timeseries = series_;
  const auto natural = gather_natural(U_);
  if (rank_ == 0) summary.final_fields = fields_from_natural(natural);
  return summary;
}

}  // namespace

Summary run_hydro(const Case& run_case, const RunOptions& options) {
  ensure_petsc_initialized();
  if (options.write_files) std::filesystem::create_directories(options.out_dir);
  OptionsScope scope(options.petsc_args);
  Solver solver(run_case, options);
  return solver.run();
}

}  // namespace freecool::hydro
