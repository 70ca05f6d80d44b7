#pragma once
// Triangle meshes from STL files, ASCII or binary, as wall::mesh. The format is told by the
// file: binary when its size is 84 + 50 n bytes with n the count at byte 80 (some binary files
// begin with "solid" too), otherwise ASCII, which must begin with "solid". The normals in the
// file are not used (a mesh wall is touched from both faces; the winding is kept). Lengths are
// multiplied by `scale` (0.001 for a CAD file in millimetres). Anything malformed or truncated is
// refused with the file, the place and what was expected.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/io/text_io.hpp>
#include <pebble/wall/mesh.hpp>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace pebble::io {

/// The triangles of an STL file's contents as a vertex list and index triples (three vertices
/// per triangle, before welding), lengths times scale.
struct stl_triangles {
  std::vector<vec3> vertices;
  std::vector<wall::triangle_indices> triangles;
};

namespace stl_format {

inline bool is_binary_stl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count);
}

inline stl_triangles parse_binary_stl(const std::string& bytes, double scale) {
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  stl_triangles out;
  out.vertices.reserve(3 * static_cast<std::size_t>(count));
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* facet = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, facet + 12 + 12 * v, 12);  // after the facet's normal
      out.vertices.emplace_back(scale * xyz[0], scale * xyz[1], scale * xyz[2]);
    }
    out.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  return out;
}

/// Reads the ASCII format's words one at a time, counting lines for the messages.
class stl_words {
 public:
  stl_words(const std::string& text, std::string name) : in_(text), name_(std::move(name)) {
    in_.imbue(std::locale::classic());
  }

  bool next(std::string& word) {
    while (true) {
      const int c = in_.peek();
      if (c == EOF) return false;
      if (c == '\n') ++line_;
      if (!std::isspace(c)) break;
      in_.get();
    }
    in_ >> word;
    return true;
  }
  void expect(const char* wanted) {
    std::string word;
    if (!next(word)) fail(concat("ends where '", wanted, "' was expected (truncated?)"));
    if (word != wanted) fail(concat("has '", word, "' where '", wanted, "' was expected"));
  }
  double number() {
    std::string word;
    if (!next(word)) fail("ends where a number was expected (truncated?)");
    double value = 0;
    if (!parse_number(word, value))
      fail(concat("has '", word, "' where a finite number was expected"));
    return value;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw invalid_parameter(concat("read_stl: ", name_, " line ", line_, " ", what));
  }
  template <class... Parts>
  static std::string concat(const Parts&... parts) {
    return pebble::detail::concat(parts...);
  }

 private:
  std::istringstream in_;
  std::string name_;
  std::size_t line_ = 1;
};

inline stl_triangles parse_ascii_stl(const std::string& text, const std::string& name,
                                     double scale) {
  stl_words words(text, name);
  std::string word;
  if (!words.next(word) || word != "solid")
    words.fail(
        "is neither binary STL (its size is not 84 + 50 n bytes) nor ASCII STL (it does "
        "not begin with 'solid')");
  stl_triangles out;
  // The solid's name runs to the end of its line; skip words until the first facet.
  while (words.next(word) && word != "facet" && word != "endsolid") {
  }
  while (word == "facet") {
    words.expect("normal");
    for (int k = 0; k < 3; ++k) words.number();
    words.expect("outer");
    words.expect("loop");
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (int v = 0; v < 3; ++v) {
      words.expect("vertex");
      const double x = words.number(), y = words.number(), z = words.number();
      out.vertices.emplace_back(scale * x, scale * y, scale * z);
    }
    words.expect("endloop");
    words.expect("endfacet");
    out.triangles.push_back({first, first + 1, first + 2});
    if (!words.next(word)) words.fail("ends without 'endsolid' (truncated?)");
  }
  if (word != "endsolid")
    words.fail(words.concat("has '", word, "' where 'facet' or 'endsolid' was expected"));
  return out;
}

}  // namespace stl_format

/// The triangles of STL contents `bytes` (named `name` in errors).
inline stl_triangles parse_stl(const std::string& bytes, const std::string& name,
                               double scale = 1.0) {
  pebble::detail::require_positive("read_stl: scale", scale);
  if (stl_format::is_binary_stl(bytes)) return stl_format::parse_binary_stl(bytes, scale);
  return stl_format::parse_ascii_stl(bytes, name, scale);
}

/// The triangles of an STL file.
inline stl_triangles read_stl_triangles(const std::filesystem::path& file, double scale = 1.0) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw invalid_parameter("read_stl: cannot open " + file.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_stl(bytes, file.string(), scale);
}

/// A mesh wall from an STL file (validated by wall::mesh: no degenerate triangle).
inline wall::mesh read_stl(const std::filesystem::path& file, double scale = 1.0) {
  stl_triangles t = read_stl_triangles(file, scale);
  return wall::mesh(std::move(t.vertices), t.triangles, "read_stl: " + file.string());
}

}  // namespace pebble::io
