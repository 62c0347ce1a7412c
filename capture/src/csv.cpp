#include "capture/csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace speechface::capture {
namespace {

// Splits one record starting at `pos`; advances `pos` past it and `line` by
// the newlines consumed. Quoted fields may span lines.
std::vector<std::string> next_record(std::string_view text, size_t& pos, int& line,
                                     const std::filesystem::path& path) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  const int first_line = line;
  while (pos < text.size()) {
    const char c = text[pos++];
    if (quoted) {
      if (c == '"') {
        if (pos < text.size() && text[pos] == '"') {
          field += '"';
          ++pos;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && field.empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      ++line;
      break;
    } else if (c != '\r') {
      field += c;
    }
  }
  if (quoted) {
    throw std::runtime_error(path.string() + ":" + std::to_string(first_line) +
                             ": a quoted field is never closed (missing '\"')");
  }
  fields.push_back(std::move(field));
  return fields;
}

bool blank_or_comment(std::string_view text, size_t pos) {
  while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\r')) ++pos;
  return pos >= text.size() || text[pos] == '\n' || text[pos] == '#';
}

void skip_line(std::string_view text, size_t& pos, int& line) {
  while (pos < text.size() && text[pos] != '\n') ++pos;
  if (pos < text.size()) ++pos;
  ++line;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

CsvTable parse_csv(std::string_view text, const std::filesystem::path& path) {
  CsvTable table;
  table.path = path;
  size_t pos = 0;
  int line = 1;
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // UTF-8 BOM
  bool have_header = false;
  while (pos < text.size()) {
    if (blank_or_comment(text, pos)) {
      skip_line(text, pos, line);
      continue;
    }
    const int record_line = line;
    auto fields = next_record(text, pos, line, path);
    for (auto& f : fields) f = trim(std::move(f));
    if (!have_header) {
      table.header = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != table.header.size()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(record_line) + ": " +
                               std::to_string(fields.size()) + " fields where the header has " +
                               std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
    table.line_numbers.push_back(record_line);
  }
  if (!have_header) {
    throw std::runtime_error(path.string() + ": empty file (expected a header row)");
  }
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open (does the file exist?)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), path);
}

int CsvTable::column(std::string_view name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int CsvTable::require_column(std::string_view name) const {
  const int c = column(name);
  if (c < 0) {
    throw std::runtime_error(path.string() + ": no column '" + std::string(name) +
                             "' in the header");
  }
  return c;
}

std::string CsvTable::where(size_t row) const {
  return path.string() + ":" + std::to_string(line_numbers.at(row)) + ": ";
}

double CsvTable::number(size_t row, int col) const {
  const std::string& s = rows.at(row).at(static_cast<size_t>(col));
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw std::runtime_error(where(row) + "column '" + header[static_cast<size_t>(col)] + "': '" +
                             s + "' is not a number");
  }
  if (!std::isfinite(value)) {
    throw std::runtime_error(where(row) + "column '" + header[static_cast<size_t>(col)] + "' is " +
                             (std::isnan(value) ? "NaN" : "infinite"));
  }
  return value;
}

long long CsvTable::integer(size_t row, int col) const {
  const std::string& s = rows.at(row).at(static_cast<size_t>(col));
  long long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw std::runtime_error(where(row) + "column '" + header[static_cast<size_t>(col)] + "': '" +
                             s + "' is not an integer");
  }
  return value;
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace speechface::capture
