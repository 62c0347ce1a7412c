// CSV tables: the text form of corpora, trajectories and take indices.
//
// RFC 4180 fields (quotes, doubled quotes, commas inside quotes), a header
// row, '#' comment lines and blank lines skipped. Every error names the file
// and line. Not thread-affine: plain values.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace speechface::capture {

struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line_numbers;  // 1-based source line of each row

  // Index of the named column, or -1.
  int column(std::string_view name) const;
  // Index of the named column; throws naming the file when it is absent.
  int require_column(std::string_view name) const;
  // The field parsed as a finite double; throws naming file, line and column.
  double number(size_t row, int column) const;
  // The field parsed as an integer; throws naming file, line and column.
  long long integer(size_t row, int column) const;
  // "path:line: " for messages about a row.
  std::string where(size_t row) const;
};

// Reads a CSV file with a header row. Every row must have the header's width.
CsvTable read_csv(const std::filesystem::path& path);
// Parses CSV text (for tests and in-memory tables); `path` only names it in errors.
CsvTable parse_csv(std::string_view text, const std::filesystem::path& path);

// Quotes a field when it needs quoting.
std::string csv_field(std::string_view text);

}  // namespace speechface::capture
