// The CSV files runs and analyses write (progress.csv, final.csv, curves-*.csv), read back as
// named columns: RFC 4180 cells (a quoted cell may hold commas, line breaks and "" for a quote,
// as final.csv's run folders can).
#pragma once

#include <string>
#include <vector>

namespace ruda {

struct CsvTable {
  std::vector<std::string> columns;            // the header's names
  std::vector<std::vector<std::string>> rows;  // (rows x columns) cells as written

  // the column's index, or -1 when the table has none of that name
  int column(const std::string& name) const;
  // column i as numbers: NaN for an empty or non-numeric cell
  std::vector<double> numbers(std::size_t i) const;
  // whether column i holds a number in at least one row and nothing but numbers or blanks
  bool is_numeric(std::size_t i) const;
};

// parses CSV text; throws std::runtime_error naming `source` for a row of the wrong width
CsvTable parse_csv(const std::string& text, const std::string& source);

// reads (a text file: kMaxTextFileBytes at most, file_read.h) and parses path; throws
// std::runtime_error naming it
CsvTable read_csv(const std::string& path);

}  // namespace ruda
