#pragma once
// Reading back what io/vtk_writer.hpp wrote: a file's text and the numbers of a DataArray.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pebble::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The numbers inside <DataArray ... Name="name" ...> ... </DataArray>.
inline std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const std::string open = "Name=\"" + name + "\"";
  const auto at = xml.find(open);
  REQUIRE(at != std::string::npos);
  const auto begin = xml.find('>', at) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

}  // namespace pebble::test
