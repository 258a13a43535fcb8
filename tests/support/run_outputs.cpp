#include "support/run_outputs.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "io/tiff.h"
#include "support/vtk_xml_reader.h"

namespace filosim::test {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

namespace {

// The file of `frame` among those named <prefix>NNN<suffix> in `folder`, whatever the width.
std::optional<fs::path> find_numbered(const fs::path& folder, const std::string& prefix, int frame,
                                      const std::string& suffix) {
  for (const int width : {3, 4}) {
    std::string n = std::to_string(frame);
    n.insert(0, static_cast<std::size_t>(std::max(0, width - static_cast<int>(n.size()))), '0');
    const fs::path p = folder / (prefix + n + suffix);
    if (fs::exists(p)) return p;
  }
  return std::nullopt;
}

fs::path numbered_file(const fs::path& folder, const std::string& prefix, int frame,
                       const std::string& suffix) {
  if (auto p = find_numbered(folder, prefix, frame, suffix)) return *p;
  throw std::runtime_error("no " + prefix + "<" + std::to_string(frame) + ">" + suffix + " in " +
                           folder.string());
}

std::map<int, int> filopodium_cells(const fs::path& json_file) {
  std::map<int, int> cells;
  if (!fs::exists(json_file)) return cells;
  const auto json = nlohmann::json::parse(read_text(json_file));
  for (const auto& f : json.at("filopodia"))
    cells[f.at("label").get<int>()] = f.at("cell").get<int>();
  return cells;
}

std::vector<AuditBody> bodies_of(const VtkPiece& piece, const fs::path& file) {
  const auto label = piece.point_data.find("cell_label");
  if (label == piece.point_data.end()) throw std::runtime_error(file.string() + ": no cell_label");
  std::map<int, std::vector<std::array<long, 4>>> tets;
  for (std::size_t c = 0; c < piece.cells.size(); ++c) {
    if (piece.cell_types[c] != 10 || piece.cells[c].size() != 4)
      throw std::runtime_error(file.string() + ": a cell that is not a tetrahedron");
    const auto& t = piece.cells[c];
    const int cell = static_cast<int>(label->second(0, t[0]));
    for (const long i : t) {
      if (label->second(0, i) != cell)
        throw std::runtime_error(file.string() + ": a tetrahedron spanning two cells");
    }
    tets[cell].push_back({t[0], t[1], t[2], t[3]});
  }
  std::vector<AuditBody> bodies;
  for (const auto& [cell, list] : tets) {
    // Renumber the cell's nodes compactly.
    std::map<long, int> local;
    AuditBody b;
    b.cell = cell;
    b.tets.resize(4, static_cast<Eigen::Index>(list.size()));
    for (std::size_t e = 0; e < list.size(); ++e) {
      for (int k = 0; k < 4; ++k) {
        const auto [it, added] =
            local.try_emplace(list[e][static_cast<std::size_t>(k)], static_cast<int>(local.size()));
        b.tets(k, static_cast<Eigen::Index>(e)) = it->second;
      }
    }
    b.nodes.resize(3, static_cast<Eigen::Index>(local.size()));
    for (const auto& [global, i] : local) b.nodes.col(i) = piece.points.col(global);
    bodies.push_back(std::move(b));
  }
  return bodies;
}

std::vector<AuditChain> chains_of(const VtkPiece& piece, const std::map<int, int>& cells,
                                  const fs::path& file) {
  const auto label = piece.point_data.find("filopodium_label");
  const auto radius = piece.point_data.find("radius_um");
  if (label == piece.point_data.end() || radius == piece.point_data.end())
    throw std::runtime_error(file.string() + ": no filopodium_label or radius_um");
  std::vector<AuditChain> chains;
  for (const auto& line : piece.cells) {
    AuditChain c;
    c.label = static_cast<int>(label->second(0, line.front()));
    c.radius_um = radius->second(0, line.front());
    const auto cell = cells.find(c.label);
    if (cell == cells.end())
      throw std::runtime_error(file.string() + ": filopodium " + std::to_string(c.label) +
                               " is not in filopodia.json");
    c.cell = cell->second;
    c.nodes.resize(3, static_cast<Eigen::Index>(line.size()));
    for (std::size_t i = 0; i < line.size(); ++i)
      c.nodes.col(static_cast<Eigen::Index>(i)) = piece.points.col(line[i]);
    chains.push_back(std::move(c));
  }
  return chains;
}

}  // namespace

std::vector<int> mesh_frames(const fs::path& out) {
  std::vector<int> frames;
  const std::regex name(R"(cells_(\d+)\.vtu)");
  for (const auto& entry : fs::directory_iterator(out / "meshes")) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, m, name)) frames.push_back(std::stoi(m[1]));
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

AuditFrame read_mesh_frame(const fs::path& out, int frame, const std::string& sequence) {
  AuditFrame f;
  f.index = frame;
  const fs::path vtu = numbered_file(out / "meshes", "cells_", frame, ".vtu");
  f.bodies = bodies_of(read_vtk_piece(vtu), vtu);
  const auto cells = filopodium_cells(out / (sequence + "_GT") / "FIL" / "filopodia.json");
  if (const auto vtp = find_numbered(out / "meshes", "filopodia_", frame, ".vtp")) {
    f.chains = chains_of(read_vtk_piece(*vtp), cells, *vtp);
  }
  return f;
}

std::vector<FrameAudit> audit_run(const fs::path& out, const AuditSettings& settings,
                                  const std::string& sequence) {
  std::vector<FrameAudit> audit;
  for (const int frame : mesh_frames(out)) {
    audit.push_back({frame, audit_frame(read_mesh_frame(out, frame, sequence), settings)});
  }
  return audit;
}

Deepest deepest_penetration(const std::vector<FrameAudit>& audit) {
  Deepest d;
  for (const FrameAudit& f : audit) {
    for (const PairSeparation& p : f.pairs) {
      if (p.distance_um < d.distance_um) d = {p.distance_um, f.frame, p.a, p.b};
    }
  }
  return d;
}

std::vector<ContactCsvRow> read_contacts_csv(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string line;
  std::getline(in, line);
  if (line != "frame,class,a,b,rows,total_force_pN,min_gap_um")
    throw std::runtime_error(file.string() + ": unexpected header '" + line + "'");
  std::vector<ContactCsvRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    if (fields.size() != 7) throw std::runtime_error(file.string() + ": bad row '" + line + "'");
    rows.push_back({std::stoi(fields[0]), fields[1], fields[2], fields[3], std::stoi(fields[4]),
                    std::stod(fields[5]), std::stod(fields[6])});
  }
  return rows;
}

namespace {
std::vector<int> unique_sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}
}  // namespace

std::vector<int> frames_in_contact(const std::vector<ContactCsvRow>& rows,
                                   const std::string& pair_class) {
  std::vector<int> frames;
  for (const auto& r : rows) {
    if (r.pair_class == pair_class && r.total_force_pn > 0.0) frames.push_back(r.frame);
  }
  return unique_sorted(frames);
}

std::vector<int> frames_touching(const std::vector<FrameAudit>& audit,
                                 const std::string& pair_class, double touch_um) {
  std::vector<int> frames;
  for (const FrameAudit& f : audit) {
    for (const PairSeparation& p : f.pairs) {
      if (p.pair_class == pair_class && p.distance_um < touch_um) frames.push_back(f.frame);
    }
  }
  return unique_sorted(frames);
}

std::vector<std::set<int>> track_labels(const fs::path& out, int frames,
                                        const std::string& sequence) {
  std::vector<std::set<int>> labels;
  const fs::path folder = out / (sequence + "_GT") / "TRA";
  for (int f = 0; f < frames; ++f) {
    const TiffStack stack = read_tiff_stack(numbered_file(folder, "man_track", f, ".tif"));
    std::set<int> present;
    for (const float v : stack.values) {
      if (v != 0.0f) present.insert(static_cast<int>(v));
    }
    labels.push_back(std::move(present));
  }
  return labels;
}

std::string frame_ranges(const std::vector<int>& frames) {
  std::string out;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(frames[i]);
    if (j > i) out += "-" + std::to_string(frames[j]);
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

}  // namespace filosim::test
