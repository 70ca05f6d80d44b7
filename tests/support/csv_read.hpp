#pragma once
// Reading back the CSV series the observers write: the header line and the rows of numbers.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pebble::test {

struct csv_table {
  std::string header;
  std::vector<std::vector<double>> rows;
  /// The values of the column named `name` in the header (empty if there is none).
  std::vector<double> column(const std::string& name) const {
    std::stringstream names(header);
    std::size_t index = 0;
    for (std::string field; std::getline(names, field, ','); ++index)
      if (field == name) {
        std::vector<double> out;
        for (const auto& row : rows) out.push_back(row.at(index));
        return out;
      }
    return {};
  }
};

inline csv_table read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  csv_table table;
  std::getline(in, table.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace pebble::test
