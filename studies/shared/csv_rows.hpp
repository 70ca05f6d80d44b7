#pragma once
// The rows of a small CSV file the studies wrote themselves (no quoting: fields hold no commas),
// and the writing of such a file.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace study {

/// The fields of every row after the header; an empty list for a missing file.
inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return rows;  // the header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    rows.push_back(std::move(fields));
  }
  return rows;
}

/// Writes `header` and `rows` to `file`, replacing it.
inline void write_csv(const std::filesystem::path& file, const std::string& header,
                      const std::vector<std::string>& rows) {
  std::ofstream out(file);
  out << header << '\n';
  for (const auto& r : rows) out << r << '\n';
}

}  // namespace study
