#include "engine/util/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "engine/util/file_read.h"

namespace ruda {
namespace {

// the cell as a number, NaN when it is blank or not wholly a number
double cell_number(const std::string& cell) {
  if (cell.empty()) return std::nan("");
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() ? x : std::nan("");
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::numbers(std::size_t i) const {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(cell_number(row.at(i)));
  return out;
}

bool CsvTable::is_numeric(std::size_t i) const {
  bool any = false;
  for (const auto& row : rows) {
    const std::string& cell = row.at(i);
    if (cell.empty()) continue;
    if (std::isnan(cell_number(cell)) && cell != "nan" && cell != "NaN") return false;
    any = true;
  }
  return any;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  // RFC 4180: a quoted cell may hold commas, line breaks and "" for a quote; CR before a line
  // break is dropped; blank lines are skipped
  CsvTable t;
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, was_quoted = false, any = false;
  int number = 1, record_line = 1;
  auto end_record = [&] {
    if (cells.empty() && cell.empty() && !was_quoted) return;  // a blank line
    cells.push_back(std::move(cell));
    cell.clear();
    if (t.columns.empty()) {
      t.columns = std::move(cells);
    } else if (cells.size() != t.columns.size()) {
      throw std::runtime_error(source + ": line " + std::to_string(record_line) + " has " +
                               std::to_string(cells.size()) + " cells, the header " +
                               std::to_string(t.columns.size()));
    } else {
      t.rows.push_back(std::move(cells));
    }
    cells.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        number += c == '\n';
        cell += c;
      }
      continue;
    }
    if (c == '"' && cell.empty()) {
      quoted = was_quoted = true;
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
      was_quoted = false;
    } else if (c == '\n') {
      end_record();
      was_quoted = false;
      record_line = ++number;
    } else if (c != '\r') {
      cell += c;
    }
    any = true;
  }
  if (quoted) throw std::runtime_error(source + ": a quoted cell is not closed");
  if (any) end_record();
  if (t.columns.empty()) throw std::runtime_error(source + " is empty (no header line)");
  return t;
}

CsvTable read_csv(const std::string& path) {
  return parse_csv(read_file(path, "", kMaxTextFileBytes), path);
}

}  // namespace ruda
