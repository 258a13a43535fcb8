#include "geometry/vtu_reader.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "geometry/base64_decoder.h"
#include "geometry/text_lines.h"
#include "geometry/xml_scan.h"

namespace filosim {
namespace {

constexpr int kVtkTetra = 10;

// VTK cell types of dimension 0–2 (vtkCellType.h), which a tetrahedral body may carry along.
bool is_lower_dimensional(int type) {
  switch (type) {
    case 1:
    case 2:
    case 3:
    case 4:
    case 5:
    case 6:
    case 7:
    case 8:
    case 9:  // linear
    case 21:
    case 22:
    case 23:
    case 28:
    case 30:
    case 34:
    case 35:
    case 36:  // higher order
    case 68:
    case 69:
    case 70:
    case 75:
    case 76:
    case 77:  // Lagrange, Bézier
      return true;
    default: return false;
  }
}

std::string volume_cell_name(int type) {
  switch (type) {
    case 11: return "voxel";
    case 12: return "hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 24: return "quadratic tetrahedron";
    case 25: return "quadratic hexahedron";
    case 42: return "polyhedron";
    default: return "cell type " + std::to_string(type);
  }
}

struct ScalarType {
  int size = 0;
  bool is_float = false;
  bool is_signed = false;
};

class VtuParser {
 public:
  explicit VtuParser(const std::filesystem::path& file)
      : file_(file), text_(read_file_bytes(file)), elements_(scan_xml(text_, file)) {}

  RawTetMesh parse() {
    const XmlElement& root = find_root();
    header_size_ = root.attribute("header_type", "UInt32") == "UInt64" ? 8 : 4;
    swap_ = root.attribute("byte_order", "LittleEndian") == "BigEndian";
    const int piece = find_piece();
    const int points = child_array(child(piece, "Points"), "");
    const int cells = child(piece, "Cells");
    RawTetMesh mesh;
    read_points(points, mesh);
    read_cells(child_array(cells, "connectivity"), child_array(cells, "offsets"),
               child_array(cells, "types"), mesh);
    const long expected =
        integer_attribute(elements_[static_cast<std::size_t>(piece)], "NumberOfPoints");
    if (expected != mesh.points.cols()) {
      fail(elements_[static_cast<std::size_t>(piece)].line,
           "NumberOfPoints is " + std::to_string(expected) + " but Points holds " +
               std::to_string(mesh.points.cols()));
    }
    return mesh;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(file_location(file_.string(), line), message);
  }

  const XmlElement& find_root() const {
    for (const XmlElement& e : elements_) {
      if (e.name != "VTKFile") continue;
      if (e.attribute("type") != "UnstructuredGrid") {
        fail(e.line, "VTKFile type is \"" + e.attribute("type") +
                         "\", expected \"UnstructuredGrid\" (a .vtu file)");
      }
      if (!e.attribute("compressor").empty()) {
        fail(e.line, "compressed data (" + e.attribute("compressor") +
                         ") is not supported: write the file uncompressed (meshio: "
                         "compression=None; ParaView: Compressor Type None)");
      }
      return e;
    }
    fail(0, "not a VTK XML file: no <VTKFile> element");
  }

  int find_piece() const {
    int piece = -1;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (elements_[i].name != "Piece") continue;
      if (piece >= 0) fail(elements_[i].line, "several <Piece> elements are not supported");
      piece = static_cast<int>(i);
    }
    if (piece < 0) fail(0, "no <Piece> element");
    return piece;
  }

  int child(int parent, const std::string& name) const {
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (elements_[i].parent == parent && elements_[i].name == name) return static_cast<int>(i);
    }
    fail(elements_[static_cast<std::size_t>(parent)].line,
         "<" + elements_[static_cast<std::size_t>(parent)].name + "> has no <" + name + ">");
  }

  // The DataArray child of `parent` with that Name ("" = the first one).
  int child_array(int parent, const std::string& name) const {
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      const XmlElement& e = elements_[i];
      if (e.parent == parent && e.name == "DataArray" &&
          (name.empty() || e.attribute("Name") == name)) {
        return static_cast<int>(i);
      }
    }
    fail(elements_[static_cast<std::size_t>(parent)].line,
         "<" + elements_[static_cast<std::size_t>(parent)].name + "> has no DataArray" +
             (name.empty() ? "" : " named \"" + name + "\""));
  }

  long integer_attribute(const XmlElement& e, const std::string& key) const {
    const std::string v = e.attribute(key);
    long value = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
    if (v.empty() || ec != std::errc() || ptr != v.data() + v.size()) {
      fail(e.line, "<" + e.name + "> attribute " + key + " is \"" + v + "\", expected an integer");
    }
    return value;
  }

  ScalarType scalar_type(const XmlElement& e) const {
    const std::string t = e.attribute("type");
    static const std::pair<const char*, ScalarType> types[] = {
        {"Int8", {1, false, true}},    {"UInt8", {1, false, false}},  {"Int16", {2, false, true}},
        {"UInt16", {2, false, false}}, {"Int32", {4, false, true}},   {"UInt32", {4, false, false}},
        {"Int64", {8, false, true}},   {"UInt64", {8, false, false}}, {"Float32", {4, true, true}},
        {"Float64", {8, true, true}}};
    for (const auto& [name, type] : types) {
      if (t == name) return type;
    }
    fail(e.line, "DataArray type \"" + t + "\" is not a VTK scalar type");
  }

  std::vector<double> values(int index) const;
  std::vector<double> binary_values(const XmlElement& e, const std::string& bytes,
                                    ScalarType type) const;
  std::string encoded_bytes(const XmlElement& e, Base64Decoder decoder) const;
  std::string raw_bytes(const XmlElement& e, std::size_t at) const;
  void read_points(int index, RawTetMesh& mesh) const;
  void read_cells(int connectivity, int offsets, int types, RawTetMesh& mesh) const;

  std::filesystem::path file_;
  std::string text_;
  std::vector<XmlElement> elements_;
  int header_size_ = 4;
  bool swap_ = false;
};

std::vector<double> VtuParser::values(int index) const {
  const XmlElement& e = elements_[static_cast<std::size_t>(index)];
  const ScalarType type = scalar_type(e);
  const std::string format = e.attribute("format", "ascii");
  if (format == "ascii") {
    std::vector<double> out;
    for (const auto f : split_fields(
             std::string_view(text_).substr(e.content_begin, e.content_end - e.content_begin))) {
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || ptr != f.data() + f.size()) {
        fail(line_of(text_, static_cast<std::size_t>(f.data() - text_.data())),
             "DataArray \"" + e.attribute("Name") + "\": \"" + std::string(f) +
                 "\" is not a number");
      }
      out.push_back(v);
    }
    return out;
  }
  if (format == "binary") {
    return binary_values(e, encoded_bytes(e, Base64Decoder(text_, e.content_begin)), type);
  }
  if (format == "appended") {
    int appended = -1;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (elements_[i].name == "AppendedData") appended = static_cast<int>(i);
    }
    if (appended < 0) fail(e.line, "format=\"appended\" but the file has no <AppendedData>");
    const XmlElement& a = elements_[static_cast<std::size_t>(appended)];
    const std::size_t underscore = text_.find('_', a.content_begin);
    if (underscore == std::string::npos) fail(a.line, "<AppendedData> has no '_' marker");
    const auto offset = static_cast<std::size_t>(integer_attribute(e, "offset"));
    const std::size_t at = underscore + 1 + offset;
    const std::string encoding = a.attribute("encoding", "raw");
    if (encoding == "raw") return binary_values(e, raw_bytes(e, at), type);
    if (encoding == "base64")
      return binary_values(e, encoded_bytes(e, Base64Decoder(text_, at)), type);
    fail(a.line, "AppendedData encoding \"" + encoding + "\" is not supported (raw or base64)");
  }
  fail(e.line, "DataArray format \"" + format + "\" is not supported (ascii, binary, appended)");
}

// The header (the byte count) and the data of one binary array.
std::string VtuParser::encoded_bytes(const XmlElement& e, Base64Decoder decoder) const {
  std::string header;
  if (!decoder.read(static_cast<std::size_t>(header_size_), header)) {
    fail(e.line, "DataArray \"" + e.attribute("Name") + "\": malformed base64 data");
  }
  std::uint64_t size = 0;
  std::string h = header;
  if (swap_) std::reverse(h.begin(), h.end());
  std::memcpy(&size, h.data(), h.size());  // little-endian host: the low bytes first
  std::string data;
  if (!decoder.read(size, data)) {
    fail(e.line, "DataArray \"" + e.attribute("Name") + "\": base64 data ends before its " +
                     std::to_string(size) + " bytes");
  }
  return data;
}

std::string VtuParser::raw_bytes(const XmlElement& e, std::size_t at) const {
  if (at + static_cast<std::size_t>(header_size_) > text_.size()) {
    fail(e.line, "DataArray \"" + e.attribute("Name") + "\": offset beyond the end of the file");
  }
  std::string h = text_.substr(at, static_cast<std::size_t>(header_size_));
  if (swap_) std::reverse(h.begin(), h.end());
  std::uint64_t size = 0;
  std::memcpy(&size, h.data(), h.size());
  const std::size_t begin = at + static_cast<std::size_t>(header_size_);
  if (size > text_.size() - begin) {
    fail(e.line, "DataArray \"" + e.attribute("Name") + "\": data runs past the end of the file");
  }
  return text_.substr(begin, size);
}

std::vector<double> VtuParser::binary_values(const XmlElement& e, const std::string& bytes,
                                             ScalarType type) const {
  static_assert(std::endian::native == std::endian::little,
                "VTK binary reading assumes a little-endian host");
  if (bytes.size() % static_cast<std::size_t>(type.size) != 0) {
    fail(e.line, "DataArray \"" + e.attribute("Name") + "\": " + std::to_string(bytes.size()) +
                     " bytes is not a whole number of " + e.attribute("type") + " values");
  }
  std::vector<double> out(bytes.size() / static_cast<std::size_t>(type.size));
  for (std::size_t i = 0; i < out.size(); ++i) {
    unsigned char b[8] = {0};
    std::memcpy(b, bytes.data() + i * static_cast<std::size_t>(type.size),
                static_cast<std::size_t>(type.size));
    if (swap_) std::reverse(b, b + type.size);
    if (type.is_float) {
      if (type.size == 4) {
        float f;
        std::memcpy(&f, b, 4);
        out[i] = f;
      } else {
        std::memcpy(&out[i], b, 8);
      }
      continue;
    }
    std::uint64_t u = 0;
    std::memcpy(&u, b, static_cast<std::size_t>(type.size));
    if (type.is_signed && type.size < 8 && (b[type.size - 1] & 0x80)) {
      u |= ~std::uint64_t{0} << (8 * type.size);  // sign extension
    }
    out[i] =
        type.is_signed ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
  }
  return out;
}

void VtuParser::read_points(int index, RawTetMesh& mesh) const {
  const XmlElement& e = elements_[static_cast<std::size_t>(index)];
  if (e.attribute("NumberOfComponents", "1") != "3") {
    fail(e.line, "Points DataArray must have NumberOfComponents=\"3\"");
  }
  const std::vector<double> v = values(index);
  if (v.size() % 3 != 0)
    fail(e.line,
         "Points DataArray holds " + std::to_string(v.size()) + " numbers, not a multiple of 3");
  mesh.points = Eigen::Map<const Mat3X>(v.data(), 3, static_cast<Eigen::Index>(v.size() / 3));
  for (std::size_t i = 0; i < v.size() / 3; ++i)
    mesh.point_names.push_back("point " + std::to_string(i));
}

void VtuParser::read_cells(int connectivity, int offsets, int types, RawTetMesh& mesh) const {
  const std::vector<double> conn = values(connectivity), off = values(offsets),
                            type = values(types);
  const int line = elements_[static_cast<std::size_t>(connectivity)].line;
  if (off.size() != type.size()) {
    fail(
        elements_[static_cast<std::size_t>(offsets)].line,
        std::to_string(off.size()) + " offsets for " + std::to_string(type.size()) + " cell types");
  }
  double begin = 0.0;
  for (std::size_t c = 0; c < type.size(); ++c) {
    const double end = off[c];
    if (!(end >= begin && end <= static_cast<double>(conn.size()))) {
      fail(elements_[static_cast<std::size_t>(offsets)].line,
           "offsets of cell " + std::to_string(c) + " are out of order or out of range");
    }
    const int t = static_cast<int>(type[c]);
    if (t == kVtkTetra) {
      if (end - begin != 4)
        fail(line, "cell " + std::to_string(c) + " (a tetrahedron) has " +
                       std::to_string(static_cast<long>(end - begin)) + " points");
      Eigen::Vector4i tet;
      for (int k = 0; k < 4; ++k) {
        const double p = conn[static_cast<std::size_t>(begin) + static_cast<std::size_t>(k)];
        if (!(p >= 0 && p < static_cast<double>(mesh.points.cols())) || p != std::floor(p)) {
          fail(line, "cell " + std::to_string(c) + " refers to point " + std::to_string(p) +
                         ", which does not exist");
        }
        tet[k] = static_cast<int>(p);
      }
      mesh.tets.push_back(tet);
      mesh.tet_names.push_back("cell " + std::to_string(c));
      mesh.tet_lines.push_back(line);
    } else if (!is_lower_dimensional(t)) {
      fail(elements_[static_cast<std::size_t>(types)].line,
           "cell " + std::to_string(c) + " is a " + volume_cell_name(t) +
               ": only tetrahedra (VTK_TETRA, type 10) make a cell body");
    }
    begin = end;
  }
}

}  // namespace

RawTetMesh read_vtu(const std::filesystem::path& file) { return VtuParser(file).parse(); }

}  // namespace filosim
