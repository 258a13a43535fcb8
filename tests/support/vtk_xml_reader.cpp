#include "support/vtk_xml_reader.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace filosim::test {

namespace {

struct Failure {
  std::string file;
  [[noreturn]] void operator()(const std::string& what) const {
    throw std::runtime_error(file + ": " + what);
  }
};

// The value of attribute `name` in an element's opening tag, or "".
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto begin = at + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

std::string base64_decode(const std::string& text, const Failure& fail) {
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=' || std::isspace(static_cast<unsigned char>(c)))
      continue;
    else
      fail(std::string("invalid base64 character '") + c + "'");
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> count) & 0xff));
    }
  }
  return out;
}

template <class T>
double read_scalar(const char* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return static_cast<double>(v);
}

std::vector<double> binary_values(const std::string& type, const std::string& payload,
                                  int header_bytes, const Failure& fail) {
  const std::string bytes = base64_decode(payload, fail);
  if (bytes.size() < static_cast<std::size_t>(header_bytes)) fail("binary array without header");
  const std::size_t size = header_bytes == 8
                               ? static_cast<std::size_t>(read_scalar<std::uint64_t>(bytes.data()))
                               : static_cast<std::size_t>(read_scalar<std::uint32_t>(bytes.data()));
  if (bytes.size() < header_bytes + size) fail("binary array shorter than its header says");
  const char* data = bytes.data() + header_bytes;
  std::size_t width = 0;
  double (*read)(const char*) = nullptr;
  if (type == "Float64")
    width = 8, read = read_scalar<double>;
  else if (type == "Float32")
    width = 4, read = read_scalar<float>;
  else if (type == "Int64")
    width = 8, read = read_scalar<std::int64_t>;
  else if (type == "UInt64")
    width = 8, read = read_scalar<std::uint64_t>;
  else if (type == "Int32")
    width = 4, read = read_scalar<std::int32_t>;
  else if (type == "UInt32")
    width = 4, read = read_scalar<std::uint32_t>;
  else if (type == "Int16")
    width = 2, read = read_scalar<std::int16_t>;
  else if (type == "UInt16")
    width = 2, read = read_scalar<std::uint16_t>;
  else if (type == "Int8")
    width = 1, read = read_scalar<std::int8_t>;
  else if (type == "UInt8")
    width = 1, read = read_scalar<std::uint8_t>;
  else
    fail("unsupported DataArray type " + type);
  if (size % width != 0) fail("binary array size is not a multiple of its type's size");
  std::vector<double> values(size / width);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = read(data + i * width);
  return values;
}

std::vector<double> ascii_values(const std::string& text, const Failure& fail) {
  std::istringstream in(text);
  std::vector<double> values;
  double v;
  while (in >> v) values.push_back(v);
  if (!in.eof()) fail("unreadable ascii DataArray");
  return values;
}

MatX as_columns(const std::vector<double>& values, int components, const Failure& fail) {
  if (components < 1 || values.size() % static_cast<std::size_t>(components) != 0)
    fail("DataArray size does not match NumberOfComponents");
  return Eigen::Map<const MatX>(values.data(), components,
                                static_cast<Eigen::Index>(values.size()) / components);
}

// The section (Points, PointData, CellData, Cells, Lines, ...) open at `position`.
std::string section_at(const std::string& text, std::size_t position) {
  std::string best;
  std::size_t best_at = 0;
  for (const char* s : {"Points", "PointData", "CellData", "Cells", "Lines", "Verts", "Polys"}) {
    const auto at = text.rfind(std::string("<") + s, position);
    if (at != std::string::npos && at >= best_at &&
        text.find(std::string("</") + s + ">", at) > position) {
      best = s;
      best_at = at;
    }
  }
  return best;
}

}  // namespace

VtkPiece read_vtk_piece(const std::filesystem::path& file) {
  const Failure fail{file.string()};
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto root = text.find("<VTKFile");
  if (root == std::string::npos) fail("no <VTKFile> element");
  const std::string root_tag = text.substr(root, text.find('>', root) - root);
  if (!attribute(root_tag, "compressor").empty()) fail("compressed data");
  if (attribute(root_tag, "byte_order") == "BigEndian") fail("big-endian data");
  const int header_bytes = attribute(root_tag, "header_type") == "UInt64" ? 8 : 4;
  if (text.find("<Piece", text.find("<Piece") + 1) != std::string::npos) fail("several pieces");

  VtkPiece piece;
  std::vector<double> connectivity, offsets;
  for (auto at = text.find("<DataArray"); at != std::string::npos;
       at = text.find("<DataArray", at + 1)) {
    const auto tag_end = text.find('>', at);
    const auto end = text.find("</DataArray>", tag_end);
    if (tag_end == std::string::npos || end == std::string::npos) fail("unterminated DataArray");
    const std::string tag = text.substr(at, tag_end - at);
    const std::string body = text.substr(tag_end + 1, end - tag_end - 1);
    const std::string format = attribute(tag, "format");
    std::vector<double> values;
    if (format == "ascii")
      values = ascii_values(body, fail);
    else if (format == "binary")
      values = binary_values(attribute(tag, "type"), body, header_bytes, fail);
    else
      fail("DataArray format \"" + format + "\" is not supported");
    const std::string components = attribute(tag, "NumberOfComponents");
    const int k = components.empty() ? 1 : std::stoi(components);
    const std::string section = section_at(text, at), name = attribute(tag, "Name");
    if (section == "Points")
      piece.points = as_columns(values, 3, fail);
    else if (section == "PointData")
      piece.point_data[name] = as_columns(values, k, fail);
    else if (section == "CellData")
      piece.cell_data[name] = as_columns(values, k, fail);
    else if (name == "connectivity")
      connectivity = values;
    else if (name == "offsets")
      offsets = values;
    else if (name == "types")
      piece.cell_types.assign(values.begin(), values.end());
  }
  std::size_t begin = 0;
  for (const double o : offsets) {
    const auto end = static_cast<std::size_t>(o);
    if (end < begin || end > connectivity.size()) fail("offsets out of range");
    piece.cells.emplace_back(connectivity.begin() + static_cast<long>(begin),
                             connectivity.begin() + static_cast<long>(end));
    begin = end;
  }
  for (const auto& c : piece.cells) {
    for (const long i : c) {
      if (i < 0 || i >= piece.points.cols()) fail("connectivity refers to a missing point");
    }
  }
  return piece;
}

}  // namespace filosim::test
