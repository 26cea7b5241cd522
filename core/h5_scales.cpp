// Dimension scales of the time series of a result file (h5_internal.hpp), so that netCDF-4
// readers (xarray, ncdump) see `time` as the coordinate of each series and `tau` beside it.
// A time-series group is one whose datasets all share their first length and which holds a
// one-dimensional `time` (or, without one, `tau`): that dataset becomes the scale of the
// other one-dimensional series, which, when the scale is `time`, also name `tau` in their CF
// `coordinates` attribute. Other groups (structure factors over modes, snapshots) get none.
#include <hdf5_hl.h>

#include <string>
#include <vector>

#include "core/h5.hpp"
#include "core/h5_internal.hpp"

namespace freecool::h5 {
namespace {

struct Member {
  std::string name;
  Handle dataset;
  std::vector<hsize_t> dims;
};

std::vector<hsize_t> dims_of(hid_t dataset) {
  Handle space(check(H5Dget_space(dataset), "H5Dget_space"));
  const int rank = check(H5Sget_simple_extent_ndims(space.id()), "H5Sget_simple_extent_ndims");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0)
    check(H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr), "H5Sget_simple_extent_dims");
  return dims;
}

void attach_in_group(const std::vector<Member>& datasets) {
  const Member* scale = nullptr;
  bool has_tau = false;
  for (const auto& member : datasets) {
    if (member.dims.size() != 1) continue;
    if (member.name == "time") scale = &member;
    if (member.name == "tau") has_tau = true;
  }
  if (!scale)
    for (const auto& member : datasets)
      if (member.name == "tau" && member.dims.size() == 1) scale = &member;
  if (!scale || datasets.size() < 2) return;
  for (const auto& member : datasets)
    if (member.dims.empty() || member.dims[0] != scale->dims[0]) return;
  const hid_t scale_id = scale->dataset.id();
  if (check(H5DSis_scale(scale_id), "H5DSis_scale") <= 0)
    check(H5DSset_scale(scale_id, scale->name.c_str()), "H5DSset_scale " + scale->name);
  for (const auto& member : datasets) {
    // netCDF readers refuse a dataset with one labelled and one unlabelled axis: a
    // [samples, 3] series keeps both unlabelled (netCDF's phony dimensions).
    if (&member == scale || member.dims.size() != 1) continue;
    const hid_t id = member.dataset.id();
    if (check(H5DSis_attached(id, scale_id, 0), "H5DSis_attached") <= 0)
      check(H5DSattach_scale(id, scale_id, 0), "H5DSattach_scale " + member.name);
    if (scale->name == "time" && has_tau && member.name != "tau")
      write_string_attribute(id, "coordinates", "tau");
  }
}

void attach_below(hid_t group) {
  std::vector<Member> datasets;
  std::vector<std::string> names;
  H5Literate(
      group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
      },
      &names);
  for (const auto& name : names) {
    Handle object(check(H5Oopen(group, name.c_str(), H5P_DEFAULT), "H5Oopen " + name));
    const H5I_type_t type = H5Iget_type(object.id());
    if (type == H5I_GROUP) {
      attach_below(object.id());
    } else if (type == H5I_DATASET) {
      auto dims = dims_of(object.id());
      datasets.push_back({name, std::move(object), std::move(dims)});
    }
  }
  attach_in_group(datasets);
}

}  // namespace

void attach_time_scales(hid_t file) { attach_below(file); }

}  // namespace freecool::h5
