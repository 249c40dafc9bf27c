// The explorer's parts that need no run folder: its CSV reader, its JavaScript literals, the
// descriptor projection, and which elites get videos.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/util/text_quoting.h"
#include "engine/util/csv_table.h"
#include "tasks/explore/descriptor_projection.h"
#include "tasks/explore/js_literal.h"
#include "tasks/explore/run_page.h"
#include "tasks/explore/sweep_page.h"

namespace ruda {
namespace {

TEST(CsvTableTest, ReadsNamedColumnsWithBlanksAsMissing) {
  const CsvTable t = parse_csv("iteration,task_score,variant\n0,1.5,ruda\n1,,ruda\n", "p.csv");
  ASSERT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.column("task_score"), 1);
  EXPECT_EQ(t.column("missing"), -1);
  const auto v = t.numbers(1);
  EXPECT_DOUBLE_EQ(v[0], 1.5);
  EXPECT_TRUE(std::isnan(v[1]));
  EXPECT_TRUE(t.is_numeric(0));
  EXPECT_TRUE(t.is_numeric(1));
  EXPECT_FALSE(t.is_numeric(2));
}

TEST(CsvTableTest, RefusesARowOfTheWrongWidthNamingTheLine) {
  try {
    parse_csv("a,b\n1,2\n3\n", "bad.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv: line 3 has 1 cells"), std::string::npos);
  }
}

TEST(CsvTableTest, ReadsRfc4180CellsBackAsCsvCellWroteThem) {
  // final.csv's dir column: a folder named with a comma, quotes and a line break
  const std::string dir = "results/a,b \"c\"\nd";
  const CsvTable t = parse_csv("task,dir,x\r\nforward," + csv_cell(dir) + ",1.5\r\n\n", "f.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], dir);
  EXPECT_EQ(t.numbers(2)[0], 1.5);
  // an unclosed quote is refused
  EXPECT_THROW(parse_csv("a,b\n\"1,2\n", "bad.csv"), std::runtime_error);
}

TEST(JsLiteralTest, WritesFixedFormatNumbersAndNullForNaN) {
  EXPECT_EQ(js_number(0.1234567891), "0.123457");
  EXPECT_EQ(js_number(15000), "15000");
  EXPECT_EQ(js_number(-2.5e-9), "-2.5e-09");
  EXPECT_EQ(js_number(std::nan("")), "null");
  EXPECT_EQ(js_number(INFINITY), "null");
  EXPECT_EQ(js_numbers({1, std::nan(""), 2}), "[1,null,2]");
}

TEST(JsLiteralTest, EscapesStringsSoTheyCannotEndAScript) {
  EXPECT_EQ(js_string("a\"b\n</script>"), "\"a\\\"b\\n<\\/script>\"");
  EXPECT_EQ(js_strings({"x", "y"}), "[\"x\",\"y\"]");
}

TEST(DescriptorProjectionTest, DrawsTwoDimensionalDescriptorsAsTheyAre) {
  RowMatrix d(3, 2);
  d << 1, 2, 3, 4, 5, 6;
  const DescriptorProjection p = project_descriptors(d);
  EXPECT_EQ(p.method, "descriptor");
  EXPECT_EQ(p.points, d);
  EXPECT_EQ(p.x_label, "descriptor 0");
}

TEST(DescriptorProjectionTest, ProjectsLongerDescriptorsOnTheirPrincipalComponents) {
  // points spread along (1, 1, 0) mostly, and along (0, 0, 1) a little
  RowMatrix d(5, 3);
  for (int i = 0; i < 5; ++i) d.row(i) << i - 2.0, i - 2.0, (i % 2 ? 0.1 : -0.1);
  const DescriptorProjection p = project_descriptors(d);
  EXPECT_EQ(p.method, "pca");
  ASSERT_EQ(p.points.rows(), 5);
  // the first axis is the spread, with its sign fixed (largest loading positive): row 4 > row 0
  EXPECT_NEAR(p.points(4, 0), 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p.points(0, 0), -2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(std::abs(p.points(1, 1)), 0.1 + 0.02, 1e-9);  // the centred third coordinate
  EXPECT_NE(p.x_label.find("% of variance"), std::string::npos);
  // deterministic: the same rows, the same bytes
  EXPECT_EQ(project_descriptors(d).points, p.points);
}

TEST(DescriptorProjectionTest, PutsASingleEliteAtTheOrigin) {
  RowMatrix d = RowMatrix::Constant(1, 4, 3.0);
  EXPECT_EQ(project_descriptors(d).points, RowMatrix::Zero(1, 2));
}

TEST(RunPageVideoRowsTest, TakesTheBestByTaskScoreThenTheBuffersBest) {
  ArchiveRecords a;
  a.elites.resize(6);
  a.in_buffer = {true, false, true, false, false, true};
  const std::vector<double> score = {0.1, 0.9, 0.5, 0.8, std::nan(""), 0.3};
  // best two: rows 1 (0.9), 3 (0.8); the buffer's best two: rows 2 (0.5), 5 (0.3)
  EXPECT_EQ(run_page_video_rows(a, score, 2), (std::vector<std::size_t>{1, 3, 2, 5}));
  // a buffer member among the best is not rendered twice
  EXPECT_EQ(run_page_video_rows(a, score, 3), (std::vector<std::size_t>{1, 3, 2, 5, 0}));
  EXPECT_TRUE(run_page_video_rows(a, score, 0).empty());
}

TEST(SweepPageTest, TellsASweepFolderFromARunFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ruda-explore-sweep-test";
  fs::remove_all(dir);
  fs::create_directories(dir / "sweep" / "runs");
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "config.json") << "{}";
  EXPECT_TRUE(is_sweep_folder((dir / "sweep").string()));
  EXPECT_FALSE(is_sweep_folder((dir / "run").string()));
  EXPECT_THROW(write_sweep_page((dir / "run").string(), (dir / "out").string(), {}),
               std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
