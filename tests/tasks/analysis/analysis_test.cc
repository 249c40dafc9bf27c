#include "tasks/analysis/analysis.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/mujoco_model.h"
#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "engine/util/quantiles.h"
#include "tasks/analysis/run_metrics.h"
#include "tasks/run/experiment.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;
using testing::read_csv_rows;

using Table = testing::CsvRows;

// the task and container scores each run's summary.json is given: set by hand so that the
// comparison's answer is known exactly (hc below mes on both, one rank apart on the container)
struct Scores {
  const char* variant;
  int seed;
  double task, container;
};
const Scores kScores[] = {{"hc", 1, 1, 10}, {"hc", 2, 2, 30}, {"mes", 1, 3, 20}, {"mes", 2, 4, 40}};

// four finished runs on forward (hc and mes, seeds 1 and 2), made once for the suite: the
// smallest real runs, so that every file is as a run writes it
class AnalysisTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fresh_folder("analysis"));
    runs_ = new std::vector<std::string>;
    for (const auto& s : kScores) {
      RunConfig c;
      c.task = "forward";
      c.variant = s.variant;
      c.seed = s.seed;
      c.model = default_model_path();
      c.iterations = 3;
      c.batch_size = 8;
      c.initial_batches = 1;
      c.target_size = 40;
      c.task_period = 2;
      c.threads = 2;
      const std::string dir =
          (*root_ / "runs" / (std::string(s.variant) + "-s" + std::to_string(s.seed))).string();
      fs::create_directories(dir);
      Experiment e(c, dir);
      e.start();
      ASSERT_TRUE(e.run());
      auto summary = nlohmann::json::parse(read_all(fs::path(dir) / "summary.json"));
      summary["task_score"] = s.task;
      summary["container_score"] = s.container;
      write_file_atomically((fs::path(dir) / "summary.json").string(), summary.dump(2));
      runs_->push_back(dir);
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete runs_;
  }

  // a fresh output folder for one test
  static fs::path out(const std::string& name) {
    const fs::path p = *root_ / name;
    fs::remove_all(p);
    return p;
  }

  static fs::path* root_;
  static std::vector<std::string>* runs_;
};

fs::path* AnalysisTest::root_ = nullptr;
std::vector<std::string>* AnalysisTest::runs_ = nullptr;

TEST_F(AnalysisTest, FinalCsvHasARowPerRunInGroupAndSeedOrder) {
  const fs::path o = out("final");
  // given in another order: the rows follow (task, variant) and then the seed
  const std::vector<std::string> given = {(*runs_)[3], (*runs_)[0], (*runs_)[2], (*runs_)[1]};
  const AnalysisSummary s = analyze_runs(given, o.string());
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.groups, 2);
  const Table rows = read_csv_rows(o / "final.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(i);
    const auto& r = rows[i];
    EXPECT_EQ(r.at("task"), "forward");
    EXPECT_EQ(r.at("variant"), kScores[i].variant);
    EXPECT_EQ(r.at("seed"), std::to_string(kScores[i].seed));
    EXPECT_EQ(r.at("dir"), (*runs_)[i]);
    EXPECT_EQ(r.at("task_score"), format_number(kScores[i].task, 10));
    EXPECT_EQ(r.at("container_score"), format_number(kScores[i].container, 10));
    // the archive read back is the one the run reported
    const auto summary = nlohmann::json::parse(read_all(fs::path((*runs_)[i]) / "summary.json"));
    EXPECT_EQ(r.at("archive_size"), std::to_string(summary["archive_size"].get<int>()));
    for (const char* m : {"coverage_duty_factor", "coverage_body_orientation"}) {
      const double v = std::stod(r.at(m));
      EXPECT_GT(v, 0) << m;  // a non-empty archive fills some cells
      EXPECT_LE(v, 100) << m;
    }
    // the standard QD metrics recomputed from the archive are the ones the run reported
    const auto& q = summary.at("qd_metrics");
    for (const char* space : {"duty_factor", "body_orientation"}) {
      EXPECT_EQ(r.at(std::string("qd_score_") + space),
                format_number(q.at("grids").at(space).at("qd_score").get<double>(), 10));
      EXPECT_EQ(r.at(std::string("coverage_") + space),
                format_number(q.at("grids").at(space).at("coverage").get<double>(), 10));
    }
    EXPECT_EQ(r.at("max_fitness"), format_number(q.at("max_fitness").get<double>(), 10));
    EXPECT_EQ(r.at("mean_fitness"), format_number(q.at("mean_fitness").get<double>(), 10));
  }
}

TEST_F(AnalysisTest, StatsCsvComparesTheVariantsOnEveryMetric) {
  const fs::path o = out("stats");
  const AnalysisSummary s = analyze_runs(*runs_, o.string());
  // forward's metrics (run_metrics.h task_metrics): both scores, both coverages, both given the
  // paper's f_min = 1.4 m, the share near the task's 10 best and the standard QD metrics
  EXPECT_EQ(s.comparisons, 11);
  const Table finals = read_csv_rows(o / "final.csv");
  const Table stats = read_csv_rows(o / "stats.csv");
  ASSERT_EQ(stats.size(), 11u);
  const char* metrics[] = {"task_score",
                           "container_score",
                           "coverage_duty_factor",
                           "coverage_body_orientation",
                           "coverage_duty_factor_fmin_1.4",
                           "coverage_body_orientation_fmin_1.4",
                           "relevant_share",
                           "qd_score_duty_factor",
                           "qd_score_body_orientation",
                           "max_fitness",
                           "mean_fitness"};
  for (std::size_t k = 0; k < 11; ++k) {
    SCOPED_TRACE(metrics[k]);
    const auto& r = stats[k];
    EXPECT_EQ(r.at("task"), "forward");
    EXPECT_EQ(r.at("metric"), metrics[k]);
    EXPECT_EQ(r.at("variant_a"), "hc");
    EXPECT_EQ(r.at("variant_b"), "mes");
    EXPECT_EQ(r.at("n_a"), "2");
    EXPECT_EQ(r.at("n_b"), "2");
    // the medians are quantiles.h's of the runs' values in final.csv
    std::map<std::string, std::vector<double>> values;
    for (const auto& f : finals) values[f.at("variant")].push_back(std::stod(f.at(metrics[k])));
    EXPECT_EQ(r.at("median_a"), format_number(median(values["hc"])));
    EXPECT_EQ(r.at("median_b"), format_number(median(values["mes"])));
    EXPECT_EQ(r.at("p_holm"), r.at("p"));     // one pair: a family of one
    EXPECT_EQ(r.at("significant"), "false");  // 2 runs a side can never reach 0.05
  }
  // the scores set by hand: hc's two task scores hold ranks 1 and 2 (W = 3, U = 0, exact p =
  // 2 / 6), their container scores ranks 1 and 3 (W = 4, U = 1, p = 2 * 2 / 6)
  EXPECT_EQ(stats[0].at("median_a"), "1.5");
  EXPECT_EQ(stats[0].at("median_b"), "3.5");
  EXPECT_EQ(stats[0].at("w"), "3");
  EXPECT_EQ(stats[0].at("p"), format_number(1.0 / 3));
  EXPECT_EQ(stats[0].at("method"), "exact");
  EXPECT_EQ(stats[1].at("median_a"), "20");
  EXPECT_EQ(stats[1].at("median_b"), "30");
  EXPECT_EQ(stats[1].at("w"), "4");
  EXPECT_EQ(stats[1].at("p"), format_number(2.0 / 3));
}

TEST_F(AnalysisTest, TheReportHasTheTablesAndEveryFigureItLinks) {
  const fs::path o = out("report");
  const AnalysisSummary s = analyze_runs(*runs_, o.string());
  EXPECT_EQ(s.report, (o / "report.md").string());
  const std::string md = read_all(o / "report.md");
  EXPECT_EQ(md.rfind("# Analysis of 4 runs\n", 0), 0u);
  EXPECT_NE(md.find("\n## forward\n"), std::string::npos);
  // median [25th, 75th] of the scores set by hand
  EXPECT_NE(md.find("| hc | 2 | 1.5 [1.25, 1.75] | 20 [15, 25] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mes | 2 | 3.5 [3.25, 3.75] | 30 [25, 35] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| task score | hc | mes | 1.5 | 3.5 | 0.333 | 0.333 |"), std::string::npos)
      << md;
  // Figs. 3 (two), 2, 4, 5 (per variant), 6 (two) and the standard QD metrics
  EXPECT_EQ(s.figures, 11);
  // every image link ![...](figures/NAME.png) names a PNG written
  int links = 0;
  const std::string opening = "](figures/";
  for (std::size_t at = md.find(opening); at != std::string::npos; at = md.find(opening, at + 1)) {
    const std::size_t bracket = md.rfind('[', at);
    if (bracket == std::string::npos || bracket == 0 || md[bracket - 1] != '!') continue;
    const std::size_t start = at + 2, end = md.find(')', start);
    ASSERT_NE(end, std::string::npos) << md.substr(at);
    ++links;
    const fs::path png = o / md.substr(start, end - start);
    EXPECT_EQ(read_all(png).rfind("\x89PNG\r\n", 0), 0u) << png;
  }
  EXPECT_EQ(links, 11);
  EXPECT_NE(md.find("](figures/qd-metrics-forward.png)"), std::string::npos);
  // the data behind them, and no temporary or gnuplot script anywhere
  EXPECT_TRUE(fs::exists(o / "data" / "curves-forward-hc.csv"));
  EXPECT_TRUE(fs::exists(o / "data" / "archive-forward-mes.csv"));
  for (const auto& e : fs::recursive_directory_iterator(o)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << e.path();
    EXPECT_NE(name, ".figures.gp") << e.path();
  }
}

TEST_F(AnalysisTest, OneVariantHasNoComparisons) {
  const fs::path o = out("one-variant");
  const AnalysisSummary s = analyze_runs({(*runs_)[0], (*runs_)[1]}, o.string());
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.groups, 1);
  EXPECT_EQ(s.comparisons, 0);
  EXPECT_EQ(s.figures, 8);
  EXPECT_TRUE(read_csv_rows(o / "stats.csv").empty());
  EXPECT_NE(read_all(o / "report.md").find("One variant only: no comparisons."), std::string::npos);
}

TEST_F(AnalysisTest, TheQdMetricCurvesAreEachGroupsMedianOverIterations) {
  const fs::path o = out("qd-curves");
  analyze_runs(*runs_, o.string());
  for (const char* v : {"hc", "mes"}) {
    SCOPED_TRACE(v);
    const Table curve =
        read_csv_rows(o / "data" / (std::string("qd-curves-forward-") + v + ".csv"));
    ASSERT_EQ(curve.size(), 3u);  // every iteration of the 3-iteration runs
    // the runs' progress.csv, column by column: the median of the two seeds at each iteration
    std::vector<Table> progress;
    for (const auto& dir : *runs_) {
      if (fs::path(dir).filename().string().rfind(v, 0) == 0)
        progress.push_back(read_csv_rows(fs::path(dir) / "progress.csv"));
    }
    ASSERT_EQ(progress.size(), 2u);
    for (std::size_t k = 0; k < curve.size(); ++k) {
      EXPECT_EQ(curve[k].at("iteration"), std::to_string(k));
      for (const char* c : {"qd_score_duty_factor", "coverage_body_orientation", "max_fitness"}) {
        const double a = std::stod(progress[0][k].at(c)), b = std::stod(progress[1][k].at(c));
        EXPECT_EQ(curve[k].at(std::string(c) + "_median"), format_number(median({a, b}), 10)) << c;
        EXPECT_EQ(curve[k].at(std::string(c) + "_q25"), format_number(quantile({a, b}, 0.25), 10))
            << c;
      }
    }
  }
}

TEST_F(AnalysisTest, RunsWrittenBeforeTheQdMetricsAreReadWithoutTheirCurves) {
  // hc's runs as an older ruda wrote them: progress.csv without the six QD columns
  std::vector<std::string> dirs;
  for (int k : {0, 1}) {
    const fs::path old = *root_ / ("old-" + std::to_string(k));
    fs::remove_all(old);
    fs::copy((*runs_)[k], old, fs::copy_options::recursive);
    std::istringstream in(read_all(old / "progress.csv"));
    std::string text;
    for (std::string line; std::getline(in, line);) {
      for (int c = 0; c < 6; ++c) line.erase(line.rfind(','));
      text += line + "\n";
    }
    write_file_atomically((old / "progress.csv").string(), text);
    dirs.push_back(old.string());
  }
  const fs::path only_old = out("old-only");
  const AnalysisSummary s = analyze_runs(dirs, only_old.string());
  EXPECT_EQ(s.figures, 7);  // no QD-metric figure, and no failure
  EXPECT_NE(read_all(only_old / "report.md").find("No QD-metric curves for forward"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(only_old / "data" / "qd-curves-forward-hc.csv"));
  // beside new runs: the figure, with a curve for the new group only; the final tables still
  // have every run's QD metrics (they come from the archive)
  const fs::path mixed = out("old-and-new");
  const AnalysisSummary m =
      analyze_runs({dirs[0], dirs[1], (*runs_)[2], (*runs_)[3]}, mixed.string());
  EXPECT_EQ(m.figures, 11);
  EXPECT_FALSE(fs::exists(mixed / "data" / "qd-curves-forward-hc.csv"));
  EXPECT_TRUE(fs::exists(mixed / "data" / "qd-curves-forward-mes.csv"));
  for (const auto& row : read_csv_rows(mixed / "final.csv"))
    EXPECT_FALSE(row.at("qd_score_duty_factor").empty());
}

TEST(RunMetricsTest, TheQdMetricsAreNamedAndReadBackLikeTheOthers) {
  const MetricSpec q = parse_metric(
      nlohmann::json::parse(R"({"name": "qd_score", "space": "body_orientation"})"), "here");
  EXPECT_EQ(q.kind, MetricKind::kQdScore);
  EXPECT_EQ(metric_id(q), "qd_score_body_orientation");
  EXPECT_EQ(parse_metric(metric_json(q), "here").space, HandCodedSpace::kBodyOrientation);
  EXPECT_EQ(metric_label(q, "forward"), "QD-score, Body-Orientation grid (offset -10)");
  EXPECT_EQ(metric_id(parse_metric({{"name", "max_fitness"}}, "here")), "max_fitness");
  EXPECT_EQ(metric_label(parse_metric({{"name", "mean_fitness"}}, "here"), "navigation"),
            "mean QD fitness, orientation error (rad)");
  EXPECT_THROW(parse_metric({{"name", "qd_score"}}, "here"), std::invalid_argument);  // no space
  EXPECT_THROW(parse_metric({{"name", "qd_score"}, {"space", "duty_factor"}, {"f_min", 1}}, "here"),
               std::invalid_argument);
  EXPECT_THROW(parse_metric({{"name", "max_fitness"}, {"space", "duty_factor"}}, "here"),
               std::invalid_argument);
}

TEST_F(AnalysisTest, AFolderThatIsNotAFinishedRunIsNamed) {
  const fs::path bad = *root_ / "not-a-run";
  fs::create_directories(bad);
  const fs::path unfinished = *root_ / "unfinished";
  fs::remove_all(unfinished);
  fs::copy((*runs_)[0], unfinished, fs::copy_options::recursive);
  fs::remove(unfinished / "summary.json");
  auto error_of = [&](const std::vector<std::string>& dirs, const fs::path& o) {
    try {
      analyze_runs(dirs, o.string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const fs::path o = out("bad");
  EXPECT_EQ(error_of({(*runs_)[0], bad.string()}, o),
            bad.string() + " is not a run folder (no config.json)");
  EXPECT_EQ(error_of({unfinished.string(), (*runs_)[1]}, o),
            unfinished.string() + " has not finished (no summary.json)");
  // one run given twice, even by another spelling of its path, would count twice
  const std::string again =
      (fs::path((*runs_)[0]) / ".." / fs::path((*runs_)[0]).filename()).string();
  EXPECT_EQ(error_of({(*runs_)[0], again}, o),
            "run folder " + again + " is given twice (also as " + (*runs_)[0] + "): each run once");
  // every run is read before anything is written
  EXPECT_FALSE(fs::exists(o));
  EXPECT_THROW(analyze_runs({}, o.string()), std::invalid_argument);
  EXPECT_FALSE(fs::exists(o));
}

}  // namespace
}  // namespace ruda
