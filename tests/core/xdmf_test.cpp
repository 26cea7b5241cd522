// The XDMF writer (core/xdmf.hpp), checked by parsing its output with expat: well-formed
// XML, a temporal collection with one grid per snapshot at its time, and DataItems that
// name the right datasets with the right dimensions, for point and mesh grids in 2D and 3D.
#include <expat.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/xdmf.hpp"

namespace freecool::xdmf {
namespace {

struct Node {
  std::string tag;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<std::unique_ptr<Node>> children;
  const Node& child(const std::string& tag, std::size_t k = 0) const {
    for (const auto& c : children)
      if (c->tag == tag && k-- == 0) return *c;
    throw std::runtime_error("no child " + tag);
  }
  std::vector<const Node*> all(const std::string& tag) const {
    std::vector<const Node*> found;
    for (const auto& c : children)
      if (c->tag == tag) found.push_back(c.get());
    return found;
  }
};

// Parses `text`; fails the test (and returns null) if it is not well-formed XML.
std::unique_ptr<Node> parse(const std::string& text) {
  struct State {
    std::unique_ptr<Node> root;
    std::vector<Node*> open;
  } state;
  XML_Parser parser = XML_ParserCreate("UTF-8");
  XML_SetUserData(parser, &state);
  XML_SetElementHandler(
      parser,
      [](void* data, const XML_Char* name, const XML_Char** attributes) {
        auto& s = *static_cast<State*>(data);
        auto node = std::make_unique<Node>();
        node->tag = name;
        for (int k = 0; attributes[k]; k += 2) node->attributes[attributes[k]] = attributes[k + 1];
        Node* raw = node.get();
        if (s.open.empty()) {
          s.root = std::move(node);
        } else {
          s.open.back()->children.push_back(std::move(node));
        }
        s.open.push_back(raw);
      },
      [](void* data, const XML_Char*) { static_cast<State*>(data)->open.pop_back(); });
  XML_SetCharacterDataHandler(parser, [](void* data, const XML_Char* text, int length) {
    auto& s = *static_cast<State*>(data);
    if (!s.open.empty()) s.open.back()->text.append(text, std::size_t(length));
  });
  const bool ok = XML_Parse(parser, text.data(), int(text.size()), 1) == XML_STATUS_OK;
  EXPECT_TRUE(ok) << XML_ErrorString(XML_GetErrorCode(parser)) << " at line "
                  << XML_GetCurrentLineNumber(parser) << "\n" << text;
  XML_ParserFree(parser);
  return ok ? std::move(state.root) : nullptr;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \n"), last = s.find_last_not_of(" \n");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

const Node& collection(const Node& root) {
  EXPECT_EQ(root.tag, "Xdmf");
  const Node& grid = root.child("Domain").child("Grid");
  EXPECT_EQ(grid.attributes.at("GridType"), "Collection");
  EXPECT_EQ(grid.attributes.at("CollectionType"), "Temporal");
  return grid;
}

TEST(Xdmf, PointGridsIn2DAnd3DNameTheirSnapshotDatasets) {
  for (int dimension : {2, 3}) {
    const double times[] = {0.0, 1.5, 1e-17 + 3.0};
    std::vector<Element> grids;
    for (int k = 0; k < 3; ++k)
      grids.push_back(point_grid(fmt::format("snapshot {:04d}", k), times[k],
                                 fmt::format("particles.h5:/snapshots/{:04d}", k), 1600, dimension));
    const auto root = parse(document("particles", std::move(grids)));
    ASSERT_TRUE(root);
    const auto snapshots = collection(*root).all("Grid");
    ASSERT_EQ(snapshots.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const Node& g = *snapshots[k];
      EXPECT_EQ(g.attributes.at("Name"), fmt::format("snapshot {:04d}", k));
      EXPECT_EQ(std::stod(g.child("Time").attributes.at("Value")), times[k]);
      EXPECT_EQ(g.child("Topology").attributes.at("TopologyType"), "Polyvertex");
      EXPECT_EQ(g.child("Topology").attributes.at("NumberOfElements"), "1600");
      const Node& geometry = g.child("Geometry");
      EXPECT_EQ(geometry.attributes.at("GeometryType"), dimension == 2 ? "XY" : "XYZ");
      const std::string dims = fmt::format("1600 {}", dimension);
      const Node& position = geometry.child("DataItem");
      EXPECT_EQ(position.attributes.at("Dimensions"), dims);
      EXPECT_EQ(position.attributes.at("Format"), "HDF");
      EXPECT_EQ(trimmed(position.text), fmt::format("particles.h5:/snapshots/{:04d}/position", k));
      const Node& velocity = g.child("Attribute");
      EXPECT_EQ(velocity.attributes.at("Name"), "velocity");
      EXPECT_EQ(velocity.attributes.at("AttributeType"), "Vector");
      EXPECT_EQ(velocity.child("DataItem").attributes.at("Dimensions"), dims);
      EXPECT_EQ(trimmed(velocity.child("DataItem").text),
                fmt::format("particles.h5:/snapshots/{:04d}/velocity", k));
    }
  }
}

TEST(Xdmf, MeshGridsIn2DAnd3DListDimensionsSlowestFirst) {
  for (int dimension : {2, 3}) {
    const std::array<int, 3> cells{8, 6, dimension == 3 ? 4 : 1};
    const std::array<double, 3> size{0.5, 0.25, 0.125};
    const std::string group = "hydro.h5:/fields/0007";
    const auto root = parse(document(
        "hydro", {mesh_grid("0007", 2.5, group, dimension, cells, size,
                            {"packing_fraction", "granular_temperature"})}));
    ASSERT_TRUE(root);
    const Node& g = collection(*root).child("Grid");
    EXPECT_EQ(g.attributes.at("Name"), "0007");
    EXPECT_EQ(std::stod(g.child("Time").attributes.at("Value")), 2.5);
    const std::string cell_dims = dimension == 2 ? "6 8" : "4 6 8";
    const std::size_t n = dimension == 2 ? 48 : 192;
    EXPECT_EQ(g.child("Topology").attributes.at("TopologyType"),
              dimension == 2 ? "2DCoRectMesh" : "3DCoRectMesh");
    EXPECT_EQ(g.child("Topology").attributes.at("Dimensions"), dimension == 2 ? "7 9" : "5 7 9");
    const Node& geometry = g.child("Geometry");
    EXPECT_EQ(trimmed(geometry.child("DataItem", 0).text), dimension == 2 ? "0 0" : "0 0 0");
    EXPECT_EQ(trimmed(geometry.child("DataItem", 1).text),
              dimension == 2 ? "0.25 0.5" : "0.125 0.25 0.5");
    const auto attributes = g.all("Attribute");
    ASSERT_EQ(attributes.size(), std::size_t(2 + dimension));
    for (int k = 0; k < 2; ++k) {
      const Node& item = attributes[k]->child("DataItem");
      EXPECT_EQ(attributes[k]->attributes.at("Center"), "Cell");
      EXPECT_EQ(item.attributes.at("Dimensions"), cell_dims);
      EXPECT_EQ(trimmed(item.text), group + "/" + attributes[k]->attributes.at("Name"));
    }
    const char* components[] = {"velocity_x", "velocity_y", "velocity_z"};
    for (int a = 0; a < dimension; ++a) {
      const Node& attribute = *attributes[2 + a];
      EXPECT_EQ(attribute.attributes.at("Name"), components[a]);
      const Node& slab = attribute.child("DataItem");
      EXPECT_EQ(slab.attributes.at("ItemType"), "HyperSlab");
      EXPECT_EQ(slab.attributes.at("Dimensions"), cell_dims);
      // start (0, a), stride (1, 1), count (N, 1) of the [N x D] velocity.
      EXPECT_EQ(trimmed(slab.child("DataItem", 0).text), fmt::format("0 {} 1 1 {} 1", a, n));
      const Node& source = slab.child("DataItem", 1);
      EXPECT_EQ(source.attributes.at("Dimensions"), fmt::format("{} {}", n, dimension));
      EXPECT_EQ(trimmed(source.text), group + "/velocity");
    }
  }
}

TEST(Xdmf, EscapesMarkupInNamesAndText) {
  Element e{"DataItem", {{"Name", "a<b & \"c\""}}, "x < y & z", {}};
  const auto root = parse(to_xml(e));
  ASSERT_TRUE(root);
  EXPECT_EQ(root->attributes.at("Name"), "a<b & \"c\"");
  EXPECT_EQ(root->text, "x < y & z");
}

}  // namespace
}  // namespace freecool::xdmf
