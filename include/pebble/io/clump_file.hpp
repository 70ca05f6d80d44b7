#pragma once
// Clump files: plain text, one element sphere per line, "x y z r" in metres; blank lines and
// lines starting with '#' are ignored. A file written from a clump type is in the body frame;
// one written for a placed particle is in world coordinates. Reading either gives the element
// list, from which a clump computes its own centroid and principal frame.
#include <pebble/core/error.hpp>
#include <pebble/io/text_io.hpp>
#include <pebble/shape/clump.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pebble::io {

/// Most elements read_clump_elements accepts by default: the union's mass integration visits
/// every element per grid cell (docs/benchmarks.md: 3000 elements take 24 s at the default
/// tolerance), and a clump of more spheres than this is better meshed or split.
inline constexpr std::size_t default_max_clump_elements = 1000;

/// The elements of clump file text read from `in` (`name` names it in errors). Throws
/// invalid_parameter naming it and the line for a line that is not four finite numbers, whose
/// radius is not in (0, inf), or beyond `max_elements` elements.
inline std::vector<shape::element> parse_clump_elements(
    std::istream& in, const std::string& name,
    std::size_t max_elements = default_max_clump_elements) {
  std::vector<shape::element> elements;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[4];
    int count = 0;
    std::string word;
    const std::string at = detail::concat(name, " line ", number);
    while (fields >> word) {
      if (count == 4) throw invalid_parameter(at + ": more than four numbers; expected 'x y z r'");
      if (!parse_number(word, v[count]))
        throw invalid_parameter(at + ": '" + word + "' is not a finite number; expected 'x y z r'");
      ++count;
    }
    if (count != 4)
      throw invalid_parameter(
          detail::concat(at, ": ", count, " numbers; expected four, 'x y z r'"));
    detail::require_positive(at + " radius", v[3]);
    if (elements.size() == max_elements)
      throw invalid_parameter(detail::concat(at, ": more than ", max_elements,
                                             " elements; allowed range [1, ", max_elements,
                                             "] (max_elements)"));
    elements.push_back({vec3(v[0], v[1], v[2]), v[3]});
  }
  if (elements.empty()) throw invalid_parameter(name + " has no elements");
  return elements;
}

/// The elements of a clump file (see parse_clump_elements); also refused when it cannot be
/// opened.
inline std::vector<shape::element> read_clump_elements(
    const std::filesystem::path& file, std::size_t max_elements = default_max_clump_elements) {
  std::ifstream in(file);
  if (!in) throw invalid_parameter("clump file '" + file.string() + "' cannot be opened");
  return parse_clump_elements(in, "clump file '" + file.string() + "'", max_elements);
}

/// A clump type from a file (mass properties integrated to `tolerance`).
inline shape::clump read_clump(const std::filesystem::path& file, std::string type_name,
                               double tolerance = shape::clump::default_tolerance) {
  return shape::clump(std::move(type_name), read_clump_elements(file), tolerance);
}

inline void write_clump_elements(const std::filesystem::path& file,
                                 const std::vector<shape::element>& elements,
                                 const std::string& comment) {
  // 17 significant digits: every double reads back to itself.
  std::ofstream out = open_output(file, "write_clump", 17);
  out << "# " << comment << "\n# x y z r [m]\n";
  for (const auto& e : elements)
    out << e.centre.x() << ' ' << e.centre.y() << ' ' << e.centre.z() << ' ' << e.radius << '\n';
  check_written(out, file, "write_clump");
}

/// Writes a clump type in its body frame.
inline void write_clump(const std::filesystem::path& file, const shape::clump& c) {
  write_clump_elements(file, c.elements(), "clump '" + c.type_name() + "', body frame");
}

/// Writes a particle of type c placed at `position` with `orientation`, in world coordinates.
inline void write_clump(const std::filesystem::path& file, const shape::clump& c,
                        const vec3& position, const Eigen::Quaterniond& orientation) {
  std::vector<shape::element> world;
  for (const auto& e : c.elements()) world.push_back({position + orientation * e.centre, e.radius});
  write_clump_elements(file, world, "clump '" + c.type_name() + "', world frame");
}

}  // namespace pebble::io
