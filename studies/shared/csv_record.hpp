#pragma once
// A study's result as one CSV row, its fields listed once by the result type itself:
//   template <class Visit> void fields(Visit&& visit) { visit("name", member); ... }
// (a name is a const char* or a std::string)
// with members of type std::string, int or double; the header, the row and the parsing of a
// row read back follow from that list.
#include <cstdio>
#include <filesystem>
#include <shared/csv_rows.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace study {

template <class Record>
std::string header_of(Record record) {
  std::string header;
  record.fields([&](const auto& name, const auto&) {
    if (!header.empty()) header += ',';
    header += name;
  });
  return header;
}

template <class Record>
std::string row_of(Record record) {
  std::string row;
  record.fields([&](const auto&, const auto& value) {
    if (!row.empty()) row += ',';
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::string>) {
      row += value;
    } else if constexpr (std::is_same_v<T, int>) {
      row += std::to_string(value);
    } else {
      char text[32];
      std::snprintf(text, sizeof text, "%.9g", value);
      row += text;
    }
  });
  return row;
}

/// The record a row of row_of holds; throws std::out_of_range or std::invalid_argument for a
/// row with too few or malformed fields.
template <class Record>
Record parse_row(const std::vector<std::string>& fields) {
  Record record;
  std::size_t k = 0;
  record.fields([&](const auto&, auto& value) {
    const std::string& f = fields.at(k++);
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::string>)
      value = f;
    else if constexpr (std::is_same_v<T, int>)
      value = std::stoi(f);
    else
      value = std::stod(f);
  });
  return record;
}

/// Writes `records` to `file` with their header.
template <class Record>
void write_records(const std::filesystem::path& file, const std::vector<Record>& records) {
  std::vector<std::string> rows;
  for (const auto& r : records) rows.push_back(row_of(r));
  write_csv(file, header_of(Record{}), rows);
}

/// The records of a file write_records wrote; none for a missing file.
template <class Record>
std::vector<Record> read_records(const std::filesystem::path& file) {
  std::vector<Record> records;
  for (const auto& f : csv_rows(file)) records.push_back(parse_row<Record>(f));
  return records;
}

}  // namespace study
