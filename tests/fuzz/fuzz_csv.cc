// The explorer's CSV reader (progress.csv, final.csv, the analysis's curves-*.csv of a folder
// someone handed over): RFC 4180 cells, every row as wide as the header.
#include <cstdlib>

#include "engine/util/csv_table.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ruda::fuzz::expect_clean(data, size, [](const std::string& text) {
    const ruda::CsvTable t = ruda::parse_csv(text, "fuzz.csv");
    for (const auto& row : t.rows) {
      if (row.size() != t.columns.size()) std::abort();  // a ragged table got through
    }
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      if (t.numbers(i).size() != t.rows.size()) std::abort();
      (void)t.is_numeric(i);
    }
  });
  return 0;
}
