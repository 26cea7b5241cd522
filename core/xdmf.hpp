// XDMF 3 sidecars that let ParaView open the snapshots of a result file: a temporal
// collection of uniform grids whose arrays are datasets of the HDF5 file. Two kinds of grid:
// points (particle positions, a vector per point) and a cell-centred co-rectilinear mesh (the
// hydro's fields, with the velocity components as hyperslabs of its [N x D] dataset).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace freecool::xdmf {

// An XML element; to_xml() escapes the attribute values and the text.
struct Element {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;
  std::vector<Element> children;
};
std::string to_xml(const Element& element, int depth = 0);

// <DataItem> of 8-byte floats: a dataset "file.h5:/path" (Format HDF) or the values (XML).
Element hdf_item(const std::string& dimensions, const std::string& dataset);
Element xml_item(const std::string& dimensions, const std::string& values);

// The whole document: <Xdmf><Domain><Grid collection of `grids` over time></Domain></Xdmf>.
std::string document(const std::string& collection_name, std::vector<Element> grids);

// A point grid: `points` positions [points x D] in `group`/position, with a vector
// attribute `group`/velocity per point. `group` is "file.h5:/snapshots/NNNN".
Element point_grid(const std::string& name, double time, const std::string& group,
                   std::int64_t points, int dimension);

// A co-rectilinear mesh of cells[0] x cells[1] (x cells[2]) cells of size cell_size, with the
// cell-centred scalars `group`/<each scalar> [N] and the components velocity_x, _y (, _z) of
// `group`/velocity [N x D].
Element mesh_grid(const std::string& name, double time, const std::string& group, int dimension,
                  std::array<int, 3> cells, std::array<double, 3> cell_size,
                  const std::vector<std::string>& scalars);

}  // namespace freecool::xdmf
