// VTK XML: the writers (io/vtk_xml) and the .vtu reader (geometry) agree, and the reader takes
// the encodings other writers use (appended raw or base64, a separately padded size header,
// big-endian data) and rejects what it does not support.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "geometry/cell_body.h"
#include "geometry/mesh_import.h"
#include "geometry/xml_scan.h"
#include "io/vtk_xml.h"
#include "mesh_checks.h"
#include "scene_builders.h"
#include "small_meshes.h"

namespace filosim {
namespace {

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("filosim_vtk_" + name);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(VtkRoundTrip, MeshedBodyExportsAndImportsWithIdenticalTopology) {
  const Scene s = test::scene_with({test::ellipsoid_cell(1, Vec3(5, 5, 5), Vec3(3, 2.5, 2), 1.0)});
  const CellGeometry body = build_cell_body(s, s.cells[0]);
  VtkArray label{"cell_label", MatX::Constant(1, body.mesh.node_count(), 1.0), true};
  VtkArray stress{"von_mises_Pa", MatX::Constant(1, body.mesh.tet_count(), 12.5), false};
  for (const VtkEncoding enc : {VtkEncoding::base64, VtkEncoding::ascii}) {
    const auto path = temp(enc == VtkEncoding::ascii ? "ascii.vtu" : "base64.vtu");
    write_vtu_tetrahedra(path, body.mesh.rest_positions, body.mesh.tets, {label}, {stress}, enc);
    const TetMesh back = import_tet_mesh(path);
    EXPECT_TRUE(test::identical_bytes(back, body.mesh)) << path;
    const std::string text = read_text(path);
    EXPECT_NE(text.find("Name=\"cell_label\""), std::string::npos);
    EXPECT_NE(text.find("<CellData>"), std::string::npos);
    EXPECT_NO_THROW(scan_xml(text, path));
  }
}

TEST(VtkRoundTrip, PolylinesAndCollectionAreWellFormed) {
  Mat3X points(3, 5);
  points << 0, 1, 2, 5, 6,  //
      0, 0, 0, 1, 1,        //
      0, 0, 1, 0, 0;
  VtkArray radius{"radius_um", MatX::Constant(1, 5, 0.15), false};
  VtkArray label{"filopodium_label", MatX(1, 5), true};
  label.values << 1, 1, 1, 2, 2;
  write_vtp_polylines(temp("f.vtp"), points, {3, 2}, {radius, label}, VtkEncoding::ascii);
  const std::string text = read_text(temp("f.vtp"));
  const auto elements = scan_xml(text, temp("f.vtp"));
  int lines = 0;
  for (const auto& e : elements) {
    if (e.name == "Piece") {
      EXPECT_EQ(e.attribute("NumberOfLines"), "2");
    }
    if (e.name == "DataArray" && e.attribute("Name") == "offsets") {
      EXPECT_NE(text.substr(e.content_begin, e.content_end - e.content_begin).find("3 5"),
                std::string::npos);
      ++lines;
    }
  }
  EXPECT_EQ(lines, 1);
  EXPECT_THROW(write_vtp_polylines(temp("bad.vtp"), points, {3, 3}, {}, VtkEncoding::ascii),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(temp("bad.vtp")));  // nothing under the final name
  write_pvd(temp("cells.pvd"), {{0.0, "cells_000.vtu", 0}, {0.2, "filopodia_000.vtp", 1}});
  const auto pvd = scan_xml(read_text(temp("cells.pvd")), temp("cells.pvd"));
  int datasets = 0;
  for (const auto& e : pvd) datasets += e.name == "DataSet";
  EXPECT_EQ(datasets, 2);
  EXPECT_EQ(base64_encode("Ma"), "TWE=");
  EXPECT_EQ(base64_encode("Man"), "TWFu");
  EXPECT_EQ(base64_encode("M"), "TQ==");
}

// A .vtu of the Kuhn cube with appended data, built byte by byte as other writers do.
struct AppendedVtu {
  std::string encoding = "raw";  // or "base64"
  bool big_endian = false;
  bool separate_header = false;  // base64: the size header encoded on its own, padded
  std::string arrays, data;

  template <class T>
  void add(const std::string& name, const std::string& type, int components,
           const std::vector<T>& v) {
    std::string bytes(v.size() * sizeof(T), '\0');
    std::memcpy(bytes.data(), v.data(), bytes.size());
    std::string header(4, '\0');
    const auto size = static_cast<std::uint32_t>(bytes.size());
    std::memcpy(header.data(), &size, 4);
    if (big_endian) {
      std::reverse(header.begin(), header.end());
      for (std::size_t i = 0; i < bytes.size(); i += sizeof(T))
        std::reverse(bytes.begin() + static_cast<long>(i),
                     bytes.begin() + static_cast<long>(i + sizeof(T)));
    }
    arrays += "<DataArray type=\"" + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
              std::to_string(components) + "\" format=\"appended\" offset=\"" +
              std::to_string(data.size()) + "\"/>\n";
    if (encoding == "raw")
      data += header + bytes;
    else if (separate_header)
      data += base64_encode(header) + base64_encode(bytes);
    else
      data += base64_encode(header + bytes);
  }

  std::string text(const TetMesh& m) {
    std::vector<double> points(m.rest_positions.data(),
                               m.rest_positions.data() + m.rest_positions.size());
    std::vector<std::int32_t> conn(m.tets.data(), m.tets.data() + m.tets.size()), offsets;
    std::vector<std::uint8_t> types(static_cast<std::size_t>(m.tet_count()), 10);
    for (Eigen::Index e = 1; e <= m.tet_count(); ++e)
      offsets.push_back(static_cast<std::int32_t>(4 * e));
    std::string head =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"" +
        std::string(big_endian ? "BigEndian" : "LittleEndian") +
        "\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" + std::to_string(m.node_count()) +
        "\" NumberOfCells=\"" + std::to_string(m.tet_count()) + "\">\n";
    add("Points", "Float64", 3, points);
    std::string out = head + "<Points>\n" + arrays + "</Points>\n";
    arrays.clear();
    add("connectivity", "Int32", 1, conn);
    add("offsets", "Int32", 1, offsets);
    add("types", "UInt8", 1, types);
    out += "<Cells>\n" + arrays +
           "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"" + encoding +
           "\">\n_" + data + "\n</AppendedData>\n</VTKFile>\n";
    return out;
  }
};

TetMesh import_text(const std::string& name, const std::string& text) {
  std::ofstream(temp(name), std::ios::binary) << text;
  return import_tet_mesh(temp(name));
}

TEST(VtuImport, AppendedRawBase64AndBigEndian) {
  const TetMesh cube = test::kuhn_block(2, 0.5);
  AppendedVtu raw;
  EXPECT_TRUE(test::identical_bytes(import_text("raw.vtu", raw.text(cube)), cube));
  AppendedVtu b64;
  b64.encoding = "base64";
  EXPECT_TRUE(test::identical_bytes(import_text("b64.vtu", b64.text(cube)), cube));
  AppendedVtu padded;
  padded.encoding = "base64";
  padded.separate_header = true;
  EXPECT_TRUE(test::identical_bytes(import_text("padded.vtu", padded.text(cube)), cube));
  AppendedVtu big;
  big.big_endian = true;
  EXPECT_TRUE(test::identical_bytes(import_text("big.vtu", big.text(cube)), cube));
}

std::string import_message(const std::string& name, const std::string& text) {
  try {
    import_text(name, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VtuImport, UnsupportedContentIsAClearError) {
  const TetMesh cube = test::kuhn_cube();
  write_vtu_tetrahedra(temp("plain.vtu"), cube.rest_positions, cube.tets, {}, {},
                       VtkEncoding::ascii);
  const std::string plain = read_text(temp("plain.vtu"));
  std::string compressed = plain;
  compressed.replace(compressed.find("header_type"), 0, "compressor=\"vtkZLibDataCompressor\" ");
  EXPECT_NE(import_message("z.vtu", compressed)
                .find("compressed data (vtkZLibDataCompressor) is not supported"),
            std::string::npos);
  std::string hexahedra = plain;
  const auto types = hexahedra.find("10 10 10");
  hexahedra.replace(types, 2, "12");
  const std::string hex_message = import_message("hex.vtu", hexahedra);
  EXPECT_NE(hex_message.find("hex.vtu:"), std::string::npos) << hex_message;
  EXPECT_NE(hex_message.find("cell 0 is a hexahedron"), std::string::npos) << hex_message;
  std::string broken = plain;
  broken.erase(broken.find("</Cells>"), 8);
  EXPECT_NE(import_message("broken.vtu", broken).find("end tag"), std::string::npos);
  std::string grid = plain;
  grid.replace(grid.find("type=\"UnstructuredGrid\""), 23, "type=\"PolyData\"");
  EXPECT_NE(import_message("poly.vtu", grid).find("expected \"UnstructuredGrid\""),
            std::string::npos);
  std::string number = plain;
  number.replace(number.find("10 10 10"), 2, "x1");
  const std::string nan_message = import_message("nan.vtu", number);
  EXPECT_NE(nan_message.find("\"x1\" is not a number"), std::string::npos) << nan_message;
}

}  // namespace
}  // namespace filosim
