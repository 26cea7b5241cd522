// PETSc support of the hydro solver (see petsc_support.hpp) and the public PETSc set-up of
// hydro/solver.hpp: initialise once, finalise at program exit, rank and size of the world.
#include "hydro/petsc_support.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <set>
#include <stdexcept>

#include "core/case.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

void check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw std::runtime_error(fmt::format("PETSc: {} failed: {}", what, text ? text : "error"));
}

std::string validated_petsc_arguments(const std::vector<std::string>& args) {
  std::string joined;
  for (const auto& arg : args) {
    if (arg.find_first_of("\"'") != std::string::npos)
      throw InputError(fmt::format("PETSc option '{}': quotes are not supported", arg));
    joined += arg + " ";
  }
  if (!args.empty() && (args.front().empty() || args.front()[0] != '-'))
    throw InputError(fmt::format("PETSc options after '--' must start with an option name "
                                 "such as -ts_type; got '{}'", args.front()));
  return joined;
}

OptionsScope::OptionsScope(const std::vector<std::string>& args) {
  const std::string joined = validated_petsc_arguments(args);
  check(PetscOptionsCreate(&options_), "PetscOptionsCreate");
  if (PetscOptionsInsertString(options_, joined.c_str()) != 0) {
    PetscOptionsDestroy(&options_);
    throw InputError(fmt::format("PETSc options '{}' could not be parsed", joined));
  }
  check(PetscOptionsPush(options_), "PetscOptionsPush");
}

OptionsScope::~OptionsScope() {
  PetscOptionsPop();
  PetscOptionsDestroy(&options_);
}

void OptionsScope::require_all_used() const {
  PetscInt count = 0;
  char** names = nullptr;
  char** values = nullptr;
  check(PetscOptionsLeftGet(options_, &count, &names, &values), "PetscOptionsLeftGet");
  std::vector<std::string> left;  // as PETSc stores them: without the leading '-'
  for (PetscInt q = 0; q < count; ++q) left.push_back(names[q]);
  check(PetscOptionsLeftRestore(options_, &count, &names, &values), "PetscOptionsLeftRestore");
  if (left.empty()) return;
  // The global database is the default one while this scope is popped.
  check(PetscOptionsPop(), "PetscOptionsPop");
  std::vector<std::string> unknown;
  // Read by PetscFinalize only, so unused until the end in every database.
  const std::set<std::string> read_at_finalize = {"options_left", "objects_dump", "memory_view"};
  for (const auto& name : left) {
    PetscBool used = read_at_finalize.count(name) ? PETSC_TRUE : PETSC_FALSE;
    if (!used) PetscOptionsUsed(nullptr, name.c_str(), &used);
    if (!used) unknown.push_back("-" + name);
  }
  check(PetscOptionsPush(options_), "PetscOptionsPush");
  if (unknown.empty()) return;
  std::string list;
  for (const auto& name : unknown) list += (list.empty() ? "" : ", ") + name;
  throw InputError(fmt::format(
      "unknown PETSc option{} after '--': {} (no part of the hydro read {}; e.g. -ts_type, "
      "-ts_ssp_type, -hydro_limiter, -hydro_riemann, -log_view; -help lists PETSc's)",
      unknown.size() > 1 ? "s" : "", list, unknown.size() > 1 ? "them" : "it"));
}

std::string option_string(const char* name, const char* fallback) {
  char buffer[256];
  PetscBool set = PETSC_FALSE;
  check(PetscOptionsGetString(nullptr, nullptr, name, buffer, sizeof buffer, &set),
        "PetscOptionsGetString");
  return set ? std::string(buffer) : std::string(fallback);
}

namespace {

void finalize_petsc_at_exit() {
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (!finalized) PetscFinalize();
}

}  // namespace

void ensure_petsc_initialized(const std::vector<std::string>& petsc_args) {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (initialized) return;
  validated_petsc_arguments(petsc_args);
  // PETSc's own signal handler would hide the sanitizers' reports and our exceptions.
  check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "PetscOptionsSetValue");
  // The global database gets the arguments too, for what PETSc reads at PetscInitialize and
  // PetscFinalize (-log_view, -malloc_debug, ...).
  static std::vector<std::string> storage;
  static std::vector<char*> argv;
  storage.assign(1, "freecool");
  storage.insert(storage.end(), petsc_args.begin(), petsc_args.end());
  for (auto& arg : storage) argv.push_back(arg.data());
  argv.push_back(nullptr);
  int argc = int(storage.size());
  char** argv_pointer = argv.data();
  check(PetscInitialize(&argc, &argv_pointer, nullptr, nullptr), "PetscInitialize");
  std::atexit(finalize_petsc_at_exit);
}

int world_rank() {
  ensure_petsc_initialized();
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  ensure_petsc_initialized();
  int size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  return size;
}

}  // namespace freecool::hydro
