#include "io/vtk_xml.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace filosim {

std::string base64_encode(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3f] : '=';
    }
  }
  return out;
}

namespace {

// The shortest decimal text that reads back as the same double.
std::string shortest(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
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

// The values of one DataArray as VTK's scalar type, in file order.
struct Column {
  std::string type;  // Float64, Int64, Int32, UInt8
  std::vector<double> values;
};

template <class T>
void append_bytes(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

std::string binary_payload(const Column& c) {
  std::string data;
  for (const double v : c.values) {
    if (c.type == "Float64")
      append_bytes(data, v);
    else if (c.type == "Int64")
      append_bytes(data, static_cast<std::int64_t>(v));
    else if (c.type == "Int32")
      append_bytes(data, static_cast<std::int32_t>(v));
    else
      append_bytes(data, static_cast<std::uint8_t>(v));
  }
  std::string block;
  append_bytes(block, static_cast<std::uint64_t>(data.size()));
  return base64_encode(block + data);
}

void write_array(std::ostream& out, const std::string& name, int components, const Column& c,
                 VtkEncoding encoding) {
  out << "        <DataArray type=\"" << c.type << "\"";
  if (!name.empty()) out << " Name=\"" << xml_escaped(name) << "\"";
  if (components != 1) out << " NumberOfComponents=\"" << components << "\"";
  if (encoding == VtkEncoding::base64) {
    out << " format=\"binary\">\n          " << binary_payload(c) << "\n";
  } else {
    out << " format=\"ascii\">\n          ";
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      out << shortest(c.values[i]) << ((i + 1) % 12 == 0 ? "\n          " : " ");
    }
    out << "\n";
  }
  out << "        </DataArray>\n";
}

Column column_of(const MatX& m, const std::string& type) {
  Column c{type, std::vector<double>(m.data(), m.data() + m.size())};
  return c;
}

void write_data(std::ostream& out, const char* tag, const std::vector<VtkArray>& arrays,
                Eigen::Index count, VtkEncoding encoding) {
  if (arrays.empty()) return;
  out << "      <" << tag << ">\n";
  for (const VtkArray& a : arrays) {
    if (a.values.cols() != count) {
      throw std::invalid_argument("VTK array " + a.name + " has " +
                                  std::to_string(a.values.cols()) + " columns, expected " +
                                  std::to_string(count));
    }
    if (a.integer && !(a.values.array() == a.values.array().round()).all()) {
      throw std::invalid_argument("VTK array " + a.name +
                                  " is written as Int32 but holds non-integers");
    }
    write_array(out, a.name, static_cast<int>(a.values.rows()),
                column_of(a.values, a.integer ? "Int32" : "Float64"), encoding);
  }
  out << "      </" << tag << ">\n";
}

void write_header(std::ostream& out, const char* type) {
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
      << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" << type
      << ">\n";
}

void write_points(std::ostream& out, const Mat3X& points, VtkEncoding encoding) {
  out << "      <Points>\n";
  write_array(out, "Points", 3, column_of(points, "Float64"), encoding);
  out << "      </Points>\n";
}

}  // namespace

void write_vtu_tetrahedra(const std::filesystem::path& path, const Mat3X& points,
                          const Mat4Xi& tets, const std::vector<VtkArray>& point_data,
                          const std::vector<VtkArray>& cell_data, VtkEncoding encoding) {
  Column connectivity{"Int64", {}}, offsets{"Int64", {}}, types{"UInt8", {}};
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    for (int i = 0; i < 4; ++i) connectivity.values.push_back(tets(i, e));
    offsets.values.push_back(static_cast<double>(4 * (e + 1)));
    types.values.push_back(10);  // VTK_TETRA
  }
  write_file_atomically(path, [&](std::ostream& out) {
    write_header(out, "UnstructuredGrid");
    out << "    <Piece NumberOfPoints=\"" << points.cols() << "\" NumberOfCells=\"" << tets.cols()
        << "\">\n";
    write_data(out, "PointData", point_data, points.cols(), encoding);
    write_data(out, "CellData", cell_data, tets.cols(), encoding);
    write_points(out, points, encoding);
    out << "      <Cells>\n";
    write_array(out, "connectivity", 1, connectivity, encoding);
    write_array(out, "offsets", 1, offsets, encoding);
    write_array(out, "types", 1, types, encoding);
    out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  });
}

void write_vtp_polylines(const std::filesystem::path& path, const Mat3X& points,
                         const std::vector<Eigen::Index>& line_sizes,
                         const std::vector<VtkArray>& point_data, VtkEncoding encoding) {
  Column connectivity{"Int64", {}}, offsets{"Int64", {}};
  Eigen::Index next = 0;
  for (const Eigen::Index n : line_sizes) {
    for (Eigen::Index i = 0; i < n; ++i) connectivity.values.push_back(static_cast<double>(next++));
    offsets.values.push_back(static_cast<double>(next));
  }
  if (next != points.cols()) {
    throw std::invalid_argument("polyline sizes sum to " + std::to_string(next) +
                                ", but there are " + std::to_string(points.cols()) + " points");
  }
  write_file_atomically(path, [&](std::ostream& out) {
    write_header(out, "PolyData");
    out << "    <Piece NumberOfPoints=\"" << points.cols()
        << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << line_sizes.size()
        << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
    write_data(out, "PointData", point_data, points.cols(), encoding);
    write_points(out, points, encoding);
    out << "      <Lines>\n";
    write_array(out, "connectivity", 1, connectivity, encoding);
    write_array(out, "offsets", 1, offsets, encoding);
    out << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  });
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdDataSet>& datasets) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
           "byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const PvdDataSet& d : datasets) {
      out << "    <DataSet timestep=\"" << shortest(d.time_s) << "\" group=\"\" part=\"" << d.part
          << "\" file=\"" << xml_escaped(d.file) << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace filosim
