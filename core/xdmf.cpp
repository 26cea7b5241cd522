// XDMF documents and their grids (xdmf.hpp). Dimensions are listed slowest first (z, y, x);
// a co-rectilinear topology counts nodes, one more than cells per direction.
#include "core/xdmf.hpp"

#include <fmt/format.h>

namespace freecool::xdmf {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

Element element(std::string tag, std::vector<std::pair<std::string, std::string>> attributes,
                std::vector<Element> children = {}) {
  return {std::move(tag), std::move(attributes), {}, std::move(children)};
}

Element time_element(double time) { return element("Time", {{"Value", fmt::format("{:.17g}", time)}}); }

// Slowest first: "z y x" (3D) or "y x" (2D) of per-direction counts.
template <typename T>
std::string slowest_first(int dimension, const std::array<T, 3>& values, const char* format) {
  std::string text;
  for (int a = dimension - 1; a >= 0; --a) {
    if (!text.empty()) text += ' ';
    text += fmt::format(fmt::runtime(format), values[std::size_t(a)]);
  }
  return text;
}

}  // namespace

std::string to_xml(const Element& e, int depth) {
  std::string out(std::size_t(depth), ' ');
  out += '<' + e.tag;
  for (const auto& [name, value] : e.attributes) out += ' ' + name + "=\"" + escaped(value) + '"';
  if (e.children.empty() && e.text.empty()) return out + " />\n";
  out += '>';
  if (!e.text.empty()) out += escaped(e.text);
  if (!e.children.empty()) {
    out += '\n';
    for (const auto& child : e.children) out += to_xml(child, depth + 1);
    out += std::string(std::size_t(depth), ' ');
  }
  return out + "</" + e.tag + ">\n";
}

Element hdf_item(const std::string& dimensions, const std::string& dataset) {
  Element item = element("DataItem", {{"Dimensions", dimensions}, {"NumberType", "Float"},
                                      {"Precision", "8"}, {"Format", "HDF"}});
  item.text = dataset;
  return item;
}

Element xml_item(const std::string& dimensions, const std::string& values) {
  Element item = element("DataItem", {{"Dimensions", dimensions}, {"NumberType", "Float"},
                                      {"Precision", "8"}, {"Format", "XML"}});
  item.text = values;
  return item;
}

std::string document(const std::string& collection_name, std::vector<Element> grids) {
  const Element collection =
      element("Grid", {{"Name", collection_name}, {"GridType", "Collection"},
                       {"CollectionType", "Temporal"}},
              std::move(grids));
  const Element root =
      element("Xdmf", {{"Version", "3.0"}}, {element("Domain", {}, {collection})});
  return "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n" + to_xml(root);
}

Element point_grid(const std::string& name, double time, const std::string& group,
                   std::int64_t points, int dimension) {
  const std::string dimensions = fmt::format("{} {}", points, dimension);
  return element(
      "Grid", {{"Name", name}, {"GridType", "Uniform"}},
      {time_element(time),
       element("Topology", {{"TopologyType", "Polyvertex"},
                            {"NumberOfElements", std::to_string(points)}}),
       element("Geometry", {{"GeometryType", dimension == 2 ? "XY" : "XYZ"}},
               {hdf_item(dimensions, group + "/position")}),
       element("Attribute", {{"Name", "velocity"}, {"AttributeType", "Vector"}, {"Center", "Node"}},
               {hdf_item(dimensions, group + "/velocity")})});
}

Element mesh_grid(const std::string& name, double time, const std::string& group, int dimension,
                  std::array<int, 3> cells, std::array<double, 3> cell_size,
                  const std::vector<std::string>& scalars) {
  const std::array<int, 3> nodes{cells[0] + 1, cells[1] + 1, cells[2] + 1};
  const std::string cell_dims = slowest_first(dimension, cells, "{}");
  const std::size_t n = std::size_t(cells[0]) * std::size_t(cells[1]) *
                        std::size_t(dimension == 3 ? cells[2] : 1);
  Element grid = element(
      "Grid", {{"Name", name}, {"GridType", "Uniform"}},
      {time_element(time),
       element("Topology", {{"TopologyType", dimension == 2 ? "2DCoRectMesh" : "3DCoRectMesh"},
                            {"Dimensions", slowest_first(dimension, nodes, "{}")}}),
       element("Geometry", {{"GeometryType", dimension == 2 ? "ORIGIN_DXDY" : "ORIGIN_DXDYDZ"}},
               {xml_item(std::to_string(dimension), dimension == 2 ? "0 0" : "0 0 0"),
                xml_item(std::to_string(dimension), slowest_first(dimension, cell_size, "{:.17g}"))})});
  for (const auto& scalar : scalars)
    grid.children.push_back(
        element("Attribute", {{"Name", scalar}, {"AttributeType", "Scalar"}, {"Center", "Cell"}},
                {hdf_item(cell_dims, group + "/" + scalar)}));
  // Velocity components as scalars: hyperslabs (start, stride, count) of the [N x D] set.
  const char* component_names[] = {"velocity_x", "velocity_y", "velocity_z"};
  for (int a = 0; a < dimension; ++a) {
    Element selection = element("DataItem", {{"Dimensions", "3 2"}, {"Format", "XML"}});
    selection.text = fmt::format("0 {} 1 1 {} 1", a, n);
    grid.children.push_back(element(
        "Attribute", {{"Name", component_names[a]}, {"AttributeType", "Scalar"}, {"Center", "Cell"}},
        {element("DataItem", {{"ItemType", "HyperSlab"}, {"Dimensions", cell_dims},
                              {"Type", "HyperSlab"}},
                 {selection, hdf_item(fmt::format("{} {}", n, dimension), group + "/velocity")})}));
  }
  return grid;
}

}  // namespace freecool::xdmf
