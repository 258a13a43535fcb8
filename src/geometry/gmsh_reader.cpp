#include "geometry/gmsh_reader.h"

#include <unordered_map>

#include "geometry/text_lines.h"

namespace filosim {
namespace {

constexpr int kTet4 = 4;

std::string volume_element_name(int type) {
  switch (type) {
    case 5: return "8-node hexahedron";
    case 6: return "6-node prism";
    case 7: return "5-node pyramid";
    case 11: return "10-node tetrahedron";
    case 12: return "27-node hexahedron";
    case 13: return "18-node prism";
    case 14: return "14-node pyramid";
    case 17: return "20-node hexahedron";
    case 18: return "15-node prism";
    case 19: return "13-node pyramid";
    default: return "element type " + std::to_string(type);
  }
}

class GmshParser {
 public:
  GmshParser(const std::filesystem::path& file) : lines_(file, read_file_bytes(file)) {}

  RawTetMesh parse() {
    std::string_view line;
    bool format_seen = false, nodes_seen = false, elements_seen = false;
    while (lines_.next(line)) {
      const auto f = split_fields(line);
      if (f.empty()) continue;
      if (f[0] == "$MeshFormat") {
        read_format();
        format_seen = true;
      } else if (!format_seen) {
        lines_.fail("not a Gmsh mesh: the file does not start with $MeshFormat");
      } else if (f[0] == "$Nodes") {
        read_nodes();
        nodes_seen = true;
      } else if (f[0] == "$Elements") {
        if (!nodes_seen) lines_.fail("$Elements before $Nodes");
        read_elements();
        elements_seen = true;
      } else if (f[0].starts_with("$")) {
        skip_section(f[0].substr(1));
      }
    }
    if (!format_seen) lines_.fail("not a Gmsh mesh: no $MeshFormat section");
    if (!elements_seen) lines_.fail("no $Elements section");
    mesh_.points.resize(3, static_cast<Eigen::Index>(points_.size()));
    for (std::size_t i = 0; i < points_.size(); ++i) {
      mesh_.points.col(static_cast<Eigen::Index>(i)) = points_[i];
    }
    return std::move(mesh_);
  }

 private:
  void read_format() {
    const auto f = lines_.fields("the format version");
    if (f.size() < 3) lines_.fail("expected \"version file-type data-size\"");
    if (f[0] != "4.1") {
      lines_.fail("MSH format version " + std::string(f[0]) +
                  " is not supported: save the mesh as version 4.1 ASCII (Gmsh: -format msh41)");
    }
    if (f[1] != "0") {
      lines_.fail("binary .msh files are not supported: save the mesh as ASCII (Gmsh: -bin 0)");
    }
    expect_end("MeshFormat");
  }

  void read_nodes() {
    const auto h = lines_.fields("the $Nodes header");
    if (h.size() != 4) lines_.fail("expected \"numEntityBlocks numNodes minNodeTag maxNodeTag\"");
    const auto blocks = lines_.number<long>(h[0], "a block count");
    for (long b = 0; b < blocks; ++b) {
      const auto bh = lines_.fields("a node block header");
      if (bh.size() != 4)
        lines_.fail("expected \"entityDim entityTag parametric numNodesInBlock\"");
      const int dim = lines_.number<int>(bh[0], "an entity dimension");
      const bool parametric = lines_.number<int>(bh[2], "0 or 1") != 0;
      const auto count = lines_.number<long>(bh[3], "a node count");
      std::vector<long> tags;
      for (long i = 0; i < count; ++i) {
        const auto t = lines_.fields("a node tag");
        if (t.size() != 1) lines_.fail("expected one node tag per line");
        tags.push_back(lines_.number<long>(t[0], "a node tag"));
      }
      const std::size_t expected = 3 + (parametric ? static_cast<std::size_t>(dim) : 0);
      for (long i = 0; i < count; ++i) {
        const auto c = lines_.fields("node coordinates");
        if (c.size() != expected) {
          lines_.fail("expected " + std::to_string(expected) + " numbers for node " +
                      std::to_string(tags[static_cast<std::size_t>(i)]));
        }
        const long tag = tags[static_cast<std::size_t>(i)];
        if (!index_.emplace(tag, static_cast<int>(points_.size())).second) {
          lines_.fail("node " + std::to_string(tag) + " is defined twice");
        }
        points_.emplace_back(lines_.number<double>(c[0], "a coordinate"),
                             lines_.number<double>(c[1], "a coordinate"),
                             lines_.number<double>(c[2], "a coordinate"));
        mesh_.point_names.push_back("node " + std::to_string(tag));
      }
    }
    expect_end("Nodes");
  }

  void read_elements() {
    const auto h = lines_.fields("the $Elements header");
    if (h.size() != 4) {
      lines_.fail("expected \"numEntityBlocks numElements minElementTag maxElementTag\"");
    }
    const auto blocks = lines_.number<long>(h[0], "a block count");
    for (long b = 0; b < blocks; ++b) {
      const auto bh = lines_.fields("an element block header");
      if (bh.size() != 4) {
        lines_.fail("expected \"entityDim entityTag elementType numElementsInBlock\"");
      }
      const int dim = lines_.number<int>(bh[0], "an entity dimension");
      const int type = lines_.number<int>(bh[2], "an element type");
      const auto count = lines_.number<long>(bh[3], "an element count");
      if (dim == 3 && type != kTet4) {
        lines_.fail("element type " + std::to_string(type) + " (" + volume_element_name(type) +
                    ") is not supported: only 4-node tetrahedra (type 4) make a cell body");
      }
      for (long i = 0; i < count; ++i) {
        const auto e = lines_.fields("an element");
        if (type == kTet4) read_tet(e);
      }
    }
    expect_end("Elements");
  }

  void read_tet(const std::vector<std::string_view>& e) {
    if (e.size() != 5) lines_.fail("expected \"elementTag node node node node\"");
    const long tag = lines_.number<long>(e[0], "an element tag");
    Eigen::Vector4i tet;
    for (int k = 0; k < 4; ++k) {
      const long node = lines_.number<long>(e[static_cast<std::size_t>(k + 1)], "a node tag");
      const auto it = index_.find(node);
      if (it == index_.end()) {
        lines_.fail("element " + std::to_string(tag) + " refers to node " + std::to_string(node) +
                    ", which $Nodes does not define");
      }
      tet[k] = it->second;
    }
    mesh_.tets.push_back(tet);
    mesh_.tet_names.push_back("element " + std::to_string(tag));
    mesh_.tet_lines.push_back(lines_.line_number());
  }

  void skip_section(std::string_view name) {
    const std::string end = "$End" + std::string(name);
    std::string_view line;
    while (lines_.next(line)) {
      const auto f = split_fields(line);
      if (!f.empty() && f[0] == end) return;
    }
    lines_.fail("section $" + std::string(name) + " has no " + end);
  }

  void expect_end(const std::string& name) {
    const auto f = lines_.fields("$End" + name);
    if (f.empty() || f[0] != "$End" + name) lines_.fail("expected $End" + name);
  }

  TextLines lines_;
  RawTetMesh mesh_;
  std::vector<Vec3> points_;
  std::unordered_map<long, int> index_;
};

}  // namespace

RawTetMesh read_gmsh(const std::filesystem::path& file) { return GmshParser(file).parse(); }

}  // namespace filosim
