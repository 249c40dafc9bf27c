#include "tasks/run/elite_selection.h"

#include <gtest/gtest.h>

#include <set>

#include "tasks/hexapod/downstream_task.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

// an archive whose elite r ends at x = xs[r]
ArchiveRecords archive_at(const std::vector<double>& xs, std::vector<bool> buffer = {}) {
  ArchiveRecords a;
  for (std::size_t r = 0; r < xs.size(); ++r) {
    Individual e;
    e.features.assign(kFeatureCount, 0.0);
    e.features[kFeatureFinalPose] = xs[r];
    e.id = static_cast<std::int64_t>(100 + r);
    a.elites.push_back(e);
  }
  a.descriptors = RowMatrix::Zero(static_cast<Eigen::Index>(xs.size()), 2);
  a.in_buffer = buffer.empty() ? std::vector<bool>(xs.size(), false) : buffer;
  return a;
}

std::vector<std::size_t> select(const std::string& spec, const ArchiveRecords& a,
                                std::uint64_t seed = 0) {
  return select_elites(parse_elite_selection(spec), a, TaskKind::kForward, seed);
}

TEST(EliteSelectionTest, BestAndTopRankByTheTaskScore) {
  const ArchiveRecords a = archive_at({0.1, 0.9, -0.3, 0.9, 0.5});
  EXPECT_EQ(select("best", a), (std::vector<std::size_t>{1}));
  // ties keep the lower row first; more than the archive holds gives all of it
  EXPECT_EQ(select("top:3", a), (std::vector<std::size_t>{1, 3, 4}));
  EXPECT_EQ(select("top:50", a).size(), 5u);
}

TEST(EliteSelectionTest, IndexKeepsTheOrderGiven) {
  const ArchiveRecords a = archive_at({0, 1, 2, 3});
  EXPECT_EQ(select("index:3,0,2", a), (std::vector<std::size_t>{3, 0, 2}));
}

TEST(EliteSelectionTest, BufferSelectsItsMembersBestFirst) {
  const ArchiveRecords a = archive_at({0.1, 0.9, 0.4, 0.2}, {true, false, true, true});
  EXPECT_EQ(select("buffer", a), (std::vector<std::size_t>{2, 3, 0}));
}

TEST(EliteSelectionTest, RandomIsDistinctAndReproducible) {
  const ArchiveRecords a = archive_at(std::vector<double>(40, 0.0));
  const auto first = select("random:10", a, 7);
  EXPECT_EQ(first, select("random:10", a, 7));
  EXPECT_NE(first, select("random:10", a, 8));
  EXPECT_EQ(std::set<std::size_t>(first.begin(), first.end()).size(), 10u);
  EXPECT_EQ(select("random:100", a, 7).size(), 40u);
}

TEST(EliteSelectionTest, BadSpecificationsNameTheProblem) {
  for (const char* bad : {"worst", "top", "top:", "top:0", "top:x", "random:-1",
                          "index:", "index:1,,2", "index:1,", "best:2", "buffer:1"}) {
    EXPECT_THROW(parse_elite_selection(bad), std::invalid_argument) << bad;
  }
  EXPECT_NE(testing::error_message([] { parse_elite_selection("worst"); }).find("is not one of"),
            std::string::npos);
}

TEST(EliteSelectionTest, EmptySelectionsAndRowsOutOfRangeAreErrors) {
  const ArchiveRecords a = archive_at({0, 1, 2});
  EXPECT_EQ(testing::error_message([&] { select("index:1,3", a); }),
            "--select index 3 is out of range: the archive holds 3 elites (rows 0..2)");
  EXPECT_NE(testing::error_message([&] { select("buffer", a); }).find("no relevance buffer"),
            std::string::npos);
  EXPECT_NE(
      testing::error_message([&] { select("best", archive_at({})); }).find("archive is empty"),
      std::string::npos);
}

}  // namespace
}  // namespace ruda
