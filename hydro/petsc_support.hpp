// PETSc support of the hydro solver: the check that turns a PETSc error code into an
// exception, the validation of the PETSc options after '--', the options database of one run
// and the lookup of a string option. Initialisation, finalisation, rank and size are the public
// ensure_petsc_initialized, world_rank and world_size of hydro/solver.hpp, defined here.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool::hydro {

// Throws std::runtime_error "PETSc: <what> failed: <PETSc's message>" if code is not 0.
void check(PetscErrorCode code, const char* what);

// The arguments joined by spaces (for PetscOptionsInsertString). Throws InputError for an
// argument with quotes or a first argument that is not an option name.
std::string validated_petsc_arguments(const std::vector<std::string>& args);

// The options database of one run, made from its petsc_args and pushed for the scope's
// lifetime, so that two runs in one process (e.g. in tests) do not see each other's options.
class OptionsScope {
 public:
  explicit OptionsScope(const std::vector<std::string>& args);
  ~OptionsScope();
  OptionsScope(const OptionsScope&) = delete;
  OptionsScope& operator=(const OptionsScope&) = delete;

  // Throws InputError naming every option of this scope that nothing has read, neither here
  // nor in the global database (where PetscInitialize reads -log_view, -malloc_debug, ...).
  // Called once the run is set up, so a misspelt option stops the run before its first step.
  void require_all_used() const;

 private:
  PetscOptions options_ = nullptr;
};

// The value of string option `name` in the current database, `fallback` if it is not set.
std::string option_string(const char* name, const char* fallback);

// Collective over PETSC_COMM_WORLD: runs `work` on rank 0 only; an InputError it throws is
// thrown on every rank, with its message on rank 0 and `elsewhere` on the others.
template <typename Work>
void on_rank_zero(Work&& work, const char* elsewhere) {
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  int failed = 0;
  std::string message;
  if (rank == 0) {
    try {
      work();
    } catch (const InputError& error) {
      failed = 1;
      message = error.what();
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  if (failed) throw InputError(rank == 0 ? message : elsewhere);
}

}  // namespace freecool::hydro
