#pragma once
// A minimal XML element scanner for VTK's XML files: elements with attributes, their nesting,
// their text spans and lines. No DTDs, no namespaces; character entities in attribute values
// are decoded. Scanning stops inside an <AppendedData> element, whose content is binary.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace filosim {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  int parent = -1;                ///< index of the enclosing element, −1 for the root
  int line = 0;                   ///< line of the start tag, 1-based
  std::size_t content_begin = 0;  ///< text between the start and the end tag
  std::size_t content_end = 0;    ///< (for <AppendedData>: the end of the text)

  /// The attribute's value, or `fallback` if absent.
  std::string attribute(const std::string& key, const std::string& fallback = "") const;
};

/// The elements of `text` in document order. Throws InputError naming `file` and the line for
/// malformed markup (unterminated tags or comments, mismatched end tags).
std::vector<XmlElement> scan_xml(std::string_view text, const std::filesystem::path& file);

/// 1-based line number of byte `offset` of `text`.
int line_of(std::string_view text, std::size_t offset);

}  // namespace filosim
