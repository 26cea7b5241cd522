// Snapshots in a result file, written when they are taken: one group <parent>/NNNN per
// snapshot (parent "snapshots" for particles, "fields" for the hydro) with the attributes
// time and tau, and the datasets the caller writes into it. A resumed run cuts the groups
// back to the number its checkpoint recorded. In a collective file (core/h5.hpp) every rank
// creates the same groups and writes its own block of each dataset (the hydro's fields).
#pragma once

#include <cstddef>
#include <string>

#include "core/h5.hpp"

namespace freecool::output {

// "NNNN": the name of snapshot `index`.
std::string snapshot_name(std::size_t index);

// Creates <parent>/NNNN (and parent on the first snapshot) with attributes time and tau.
h5::Group create_snapshot(h5::Group& file, const std::string& parent, std::size_t index,
                          double time, double tau);

// Throws h5::Error unless snapshots 0 .. count - 1 are there.
void require_snapshots(const h5::Group& file, const std::string& parent, std::size_t count);

// Removes the snapshots numbered `count` and above, and parent itself if none remains.
// Throws h5::Error, removing nothing, if fewer than `count` are there.
void keep_snapshots(h5::Group& file, const std::string& parent, std::size_t count);

}  // namespace freecool::output
