#include "geometry/surface_extraction.h"

#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace filosim {
namespace {

// Outward faces of a positively oriented tetrahedron (0 1 2 3), face k opposite vertex k.
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct FaceRecord {
  std::array<int, 3> sorted;  // the face's nodes, ascending
  bool even = true;           // the face's outward order is an even permutation of `sorted`
  int tet = 0;
  int face = 0;
  bool operator<(const FaceRecord& o) const {
    return sorted < o.sorted ||
           (sorted == o.sorted && (tet < o.tet || (tet == o.tet && face < o.face)));
  }
};

std::vector<FaceRecord> face_records(const TetMesh& mesh) {
  std::vector<FaceRecord> faces;
  faces.reserve(static_cast<std::size_t>(4 * mesh.tet_count()));
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> v = {mesh.tets(kFaces[f][0], e), mesh.tets(kFaces[f][1], e),
                              mesh.tets(kFaces[f][2], e)};
      // The parity of the sort: count inversions.
      const int inversions = (v[0] > v[1]) + (v[0] > v[2]) + (v[1] > v[2]);
      std::sort(v.begin(), v.end());
      faces.push_back({v, inversions % 2 == 0, static_cast<int>(e), f});
    }
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

}  // namespace

Surface extract_surface(const TetMesh& mesh) {
  const std::vector<FaceRecord> faces = face_records(mesh);
  std::vector<std::pair<int, int>> boundary;  // (tet, face)
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].sorted == faces[i].sorted) ++j;
    if (j - i == 1) boundary.emplace_back(faces[i].tet, faces[i].face);
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());
  Surface s;
  s.triangles.resize(3, static_cast<Eigen::Index>(boundary.size()));
  std::vector<int> nodes;
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    const auto [tet, face] = boundary[k];
    for (int i = 0; i < 3; ++i) {
      const int v = mesh.tets(kFaces[face][i], tet);
      s.triangles(i, static_cast<Eigen::Index>(k)) = v;
      nodes.push_back(v);
    }
    s.triangle_tet.push_back(tet);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  s.nodes = std::move(nodes);
  return s;
}

namespace {

using NodeName = std::function<std::string(int)>;

std::string face_name(const std::array<int, 3>& f, const NodeName& name) {
  return "(" + name(f[0]) + ", " + name(f[1]) + ", " + name(f[2]) + ")";
}

std::string shared_face_defect(const TetMesh& mesh, const NodeName& name) {
  const std::vector<FaceRecord> faces = face_records(mesh);
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].sorted == faces[i].sorted) ++j;
    if (j - i > 2) {
      return "face " + face_name(faces[i].sorted, name) + " belongs to " + std::to_string(j - i) +
             " tetrahedra";
    }
    if (j - i == 2 && faces[i].even == faces[i + 1].even) {
      return "tetrahedra " + std::to_string(faces[i].tet) + " and " +
             std::to_string(faces[i + 1].tet) + " overlap: they lie on the same side of face " +
             face_name(faces[i].sorted, name);
    }
    i = j;
  }
  return "";
}

// Every directed boundary edge must appear once, and its reverse once.
std::string edge_defect(const Surface& s, const NodeName& name) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index t = 0; t < s.triangles.cols(); ++t) {
    for (int i = 0; i < 3; ++i) ++directed[{s.triangles(i, t), s.triangles((i + 1) % 3, t)}];
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || back != 1) {
      return "boundary edge (" + name(edge.first) + ", " + name(edge.second) + ") is shared by " +
             std::to_string(count + back) +
             " boundary triangles (a closed surface has 2 per edge, in opposite directions)";
    }
  }
  return "";
}

// With manifold edges, the triangles around a vertex form one or more closed fans; more than
// one means two sheets of the boundary touch at that vertex.
std::string vertex_defect(const Surface& s, const NodeName& name) {
  std::map<int, std::map<int, int>> link;  // vertex -> (edge start -> edge end) opposite it
  for (Eigen::Index t = 0; t < s.triangles.cols(); ++t) {
    for (int i = 0; i < 3; ++i) {
      link[s.triangles(i, t)][s.triangles((i + 1) % 3, t)] = s.triangles((i + 2) % 3, t);
    }
  }
  for (const auto& [vertex, next] : link) {
    std::size_t steps = 0;
    int at = next.begin()->first;
    do {
      at = next.at(at);
      ++steps;
    } while (at != next.begin()->first && steps <= next.size());
    if (steps != next.size()) {
      return "boundary sheets touch at " + name(vertex) +
             " (its boundary triangles form more than one fan)";
    }
  }
  return "";
}

}  // namespace

std::string boundary_defect(const TetMesh& mesh, const Surface& surface,
                            const std::function<std::string(int)>& node_name) {
  const NodeName name = node_name ? node_name : [](int v) { return "node " + std::to_string(v); };
  std::string d = shared_face_defect(mesh, name);
  if (d.empty()) d = edge_defect(surface, name);
  if (d.empty()) d = vertex_defect(surface, name);
  return d;
}

std::vector<int> surface_index_of_nodes(const Surface& surface, Eigen::Index node_count) {
  std::vector<int> index(static_cast<std::size_t>(node_count), -1);
  for (std::size_t k = 0; k < surface.nodes.size(); ++k) {
    index[static_cast<std::size_t>(surface.nodes[k])] = static_cast<int>(k);
  }
  return index;
}

}  // namespace filosim
