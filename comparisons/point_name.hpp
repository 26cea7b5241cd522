// The folder name of a sweep point: a hash of the point's resolved case (its result identity,
// core/case_identity.hpp) and a readable stem of its grid values, e.g.
// 5d0c2f9a41_D2_N400_nu0.05_w1.5_r0.9_phi-0.001_seed1. The name depends on the point's case
// only, never on its place in the grid, so inserting a grid value renames no existing point,
// and a point whose case changed (the base case or the sweep's `set`) gets a folder of its own.
// A point run with the hydro alone (particle_runs = false) is another result of the same case:
// its hash also covers that, and its stem ends in _hydro, so it never shares a folder with the
// particle run of that case.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/case.hpp"

namespace freecool::comparisons {

// 64-bit FNV-1a of `text` (Fowler, Noll, Vo): stable across machines and builds.
std::uint64_t fnv1a_64(std::string_view text);

// The first `digits` hex digits (most significant first) of the hash of result_identity(c),
// followed by "\nparticle_runs = false" when the particles are not run.
std::string case_hash(const Case& c, int digits = 10, bool particle_runs = true);

// "<case_hash(c)>_<stem>", and "_hydro" after the stem when the particles are not run.
std::string point_folder_name(const Case& c, const std::string& stem, bool particle_runs = true);

}  // namespace freecool::comparisons
