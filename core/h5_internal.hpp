// Pieces of core/h5.cpp shared with core/h5_blocks.cpp (not part of the h5 interface).
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

#include "core/h5.hpp"

namespace freecool::h5 {

template <typename T>
T check(T status, std::string_view what) {
  if (status < 0) throw Error(fmt::format("HDF5: {} failed", what));
  return status;
}

// The transfer property list of a write: H5FD_MPIO_COLLECTIVE in a collective file.
Handle transfer(const Access& access);
// Writes a whole dataset: from rank 0 in a collective file (the others select nothing).
void write_from_root(hid_t dataset, hid_t type, const void* data, const Access& access,
                     const std::string& name);
// The `units` attribute of a new dataset, from its path (core/units.hpp).
void label_dataset(hid_t dataset);
std::string object_path(hid_t object);
void write_attribute_raw(hid_t object, const std::string& name, hid_t type, hid_t space,
                         const void* data);
void write_string_attribute(hid_t object, const std::string& name, const std::string& value);
// The dimension scales of every time-series group below `file` (h5_scales.cpp).
void attach_time_scales(hid_t file);

}  // namespace freecool::h5
