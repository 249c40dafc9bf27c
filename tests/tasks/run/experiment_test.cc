#include "tasks/run/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "tasks/hexapod/hexapod_qd_metrics.h"
#include "tasks/run/archive_folder.h"
#include "tasks/run/checkpoint.h"
#include "tasks/run/run_folder.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;
using testing::read_csv_rows;

RunConfig small_config(const std::string& task, const std::string& variant) {
  RunConfig c;
  c.task = task;
  c.variant = variant;
  c.model = default_model_path();
  c.iterations = 12;
  c.batch_size = 16;
  c.initial_batches = 2;
  c.target_size = 60;
  c.encoder_max_epochs = 2;
  c.task_period = 5;
  c.refill_period = 4;
  c.encoder_first_gap = 3;
  c.checkpoint_iterations = 4;
  c.threads = 2;
  c.seed = 5;
  return c;
}

const char* kArchiveFiles[] = {"genomes.npy",      "descriptors.npy", "fitness.npy",
                               "final_pose.npy",   "ids.npy",         "in_buffer.npy",
                               "observations.npy", "archive.csv"};

TEST(ExperimentTest, EveryVariantOnEveryTaskRunsEndToEnd) {
  for (const char* task : {"navigation", "forward", "halfroll"}) {
    for (const char* variant : {"ruda", "aurora", "rmes", "mes", "hc"}) {
      SCOPED_TRACE(std::string(task) + "/" + variant);
      RunConfig c = small_config(task, variant);
      c.iterations = 6;
      c.batch_size = 8;  // 15 runs: the physics is what costs
      const std::string dir = fresh_folder(std::string(task) + "-" + variant);
      Experiment e(c, dir);
      e.start();
      ASSERT_TRUE(e.run());
      for (const char* f : {"config.json", "progress.csv", "summary.json", "checkpoint.bin",
                            "archive/index.json"}) {
        EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
      }
      for (const char* f : kArchiveFiles)
        EXPECT_TRUE(fs::exists(fs::path(dir) / "archive" / f)) << f;
      auto summary = nlohmann::json::parse(read_all(fs::path(dir) / "summary.json"));
      EXPECT_EQ(summary["iterations"], 6);
      EXPECT_EQ(summary["evaluations"], 16 + 5 * 8);
      EXPECT_TRUE(summary["task_score"].is_number());
      EXPECT_GT(summary["archive_size"].get<int>(), 0);
      // one header and one row per iteration
      std::string progress = read_all(fs::path(dir) / "progress.csv");
      EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), 7);
      const bool relevance = std::string(variant) == "ruda" || std::string(variant) == "rmes";
      EXPECT_EQ(summary["buffer_size"].get<int>() > 0, relevance);
      // what the servo step's solve was: the model's options and the warm start
      EXPECT_EQ(summary["servo"]["warm_start"], "commands");
      EXPECT_EQ(summary["servo"]["solver"], "Newton");
      EXPECT_EQ(summary["servo"]["collision"], "predefined");
      EXPECT_EQ(summary["servo"]["jacobian"], "sparse");
      fs::remove_all(dir);
    }
  }
}

TEST(ExperimentTest, ProgressAndSummaryCarryTheStandardQdMetricsOfTheArchive) {
  // a variant without QD fitness and one with, where the fitness is the archive's own
  for (const auto& [task, variant] : {std::pair{"forward", "ruda"}, {"navigation", "aurora"}}) {
    SCOPED_TRACE(std::string(task) + "/" + variant);
    RunConfig c = small_config(task, variant);
    c.iterations = 6;
    c.batch_size = 8;
    const std::string dir = fresh_folder(std::string("qd-metrics-") + variant);
    Experiment e(c, dir);
    e.start();
    ASSERT_TRUE(e.run());
    // the columns close the header, after run_folder.h's
    const std::string progress = read_all(fs::path(dir) / "progress.csv");
    std::string columns;
    for (const char* col : kQdMetricColumns) columns += std::string(",") + col;
    EXPECT_EQ(progress.substr(0, progress.find('\n') + 1),
              progress_header().substr(0, progress_header().size() - 1) + columns + "\n");
    const auto rows = read_csv_rows(fs::path(dir) / "progress.csv");
    ASSERT_EQ(rows.size(), 6u);
    for (const auto& row : rows) {
      for (const char* col : kQdMetricColumns) EXPECT_FALSE(row.at(col).empty()) << col;
      EXPECT_GT(std::stod(row.at("qd_score_duty_factor")), 0);
      EXPECT_LE(std::stod(row.at("coverage_body_orientation")), 100);
    }

    // the last row and summary.json are the archive's, recomputed from the files written
    const ArchiveRecords archive = read_archive_folder(dir);
    const ArchiveQdMetrics m = archive_qd_metrics(c.task_kind(), archive.elites);
    const auto values = qd_metric_values(m);
    for (std::size_t k = 0; k < kQdMetricColumns.size(); ++k) {
      EXPECT_EQ(rows.back().at(kQdMetricColumns[k]), format_number(values[k], 10))
          << kQdMetricColumns[k];
    }
    const auto summary = nlohmann::json::parse(read_all(fs::path(dir) / "summary.json"));
    const auto& q = summary.at("qd_metrics");
    EXPECT_EQ(q.at("offset").get<double>(), qd_score_offset(c.task_kind()));
    EXPECT_EQ(q.at("elites").get<std::size_t>(), archive.elites.size());
    EXPECT_EQ(q.at("max_fitness").get<double>(), m.duty_factor.max_fitness);
    EXPECT_EQ(q.at("mean_fitness").get<double>(), m.duty_factor.mean_fitness);
    for (HandCodedSpace space : {HandCodedSpace::kDutyFactor, HandCodedSpace::kBodyOrientation}) {
      const auto& g = q.at("grids").at(space_name(space));
      EXPECT_EQ(g.at("cells").get<long>(), kGridCells);
      EXPECT_EQ(g.at("filled_cells").get<long>(), m.on(space).filled_cells);
      EXPECT_EQ(g.at("qd_score").get<double>(), m.on(space).qd_score);
      EXPECT_EQ(g.at("coverage").get<double>(), m.on(space).coverage);
      EXPECT_EQ(g.at("norm_qd_score").get<double>(), m.on(space).norm_qd_score);
    }
    EXPECT_NE(q.at("fitness").get<std::string>().find(
                  std::string(variant) == "ruda" ? "x_T" : "orientation error"),
              std::string::npos);
    // where the variant has a QD fitness, the metrics' max and mean are the archive's own
    if (std::string(variant) == "aurora") {
      for (const auto& row : rows) {
        EXPECT_EQ(row.at("max_fitness"), row.at("fitness_max"));
        EXPECT_EQ(row.at("mean_fitness"), row.at("fitness_mean"));
      }
    } else {
      EXPECT_TRUE(rows.back().at("fitness_max").empty());
    }
    fs::remove_all(dir);
  }
}

TEST(ExperimentTest, ResumeRefusesAProgressFileItWouldCutIntoMergedRowsAndChangesNothing) {
  const RunConfig c = small_config("halfroll", "hc");
  const std::string dir = fresh_folder("bad-progress");
  {
    std::atomic<bool> stop{false};
    Experiment e(c, dir);
    e.start();
    EXPECT_FALSE(e.run([&](const RunProgress& p) { stop = p.stats->iteration == 3; }, &stop));
  }
  const fs::path progress = fs::path(dir) / "progress.csv";
  const fs::path ckpt = fs::path(dir) / "checkpoint.bin";
  const std::string good = read_all(progress), checkpoint = read_all(ckpt);
  // each damage, written with the checkpoint's length made to match it (as an edit would not)
  auto refused = [&](const std::string& damaged, std::size_t bytes, const std::string& reason) {
    std::ofstream(progress, std::ios::binary) << damaged;
    CheckpointData d = decode_checkpoint(checkpoint, ckpt.string());
    d.progress_bytes = bytes;
    write_file_atomically(ckpt.string(), encode_checkpoint(d));
    Experiment e(c, dir);
    const std::string message = testing::error_message([&] { e.resume(); });
    EXPECT_NE(message.find(reason), std::string::npos) << message;
    EXPECT_EQ(read_all(progress), damaged);  // nothing cut
  };
  // CRLF line ends (a spreadsheet's save)
  std::string crlf;
  for (char ch : good) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  refused(crlf, crlf.size(), "CR line ends");
  // a cut that falls inside a line
  refused(good + "garbage", good.size() - 3, "does not end a line at byte");
  // a row with an extra column
  std::string wide = good;
  wide.insert(wide.find('\n', wide.find('\n') + 1), ",1");
  refused(wide, wide.size(), "line 2 has");
  // a row too many before the checkpoint's byte
  const std::string last_row = good.substr(good.rfind('\n', good.size() - 2) + 1);
  refused(good + last_row, good.size() + last_row.size(),
          "iterations before its checkpoint's byte");
  // the good file resumes
  std::ofstream(progress, std::ios::binary) << good;
  write_file_atomically(ckpt.string(), checkpoint);
  Experiment e(c, dir);
  e.resume();
  ASSERT_TRUE(e.run());
  fs::remove_all(dir);
}

TEST(ExperimentTest, ARunBegunWithoutTheQdColumnsResumesWithout) {
  // a folder an older ruda wrote (its header lacks the columns) keeps its shape on resume
  const RunConfig c = small_config("halfroll", "hc");
  const std::string dir = fresh_folder("old-progress");
  {
    std::atomic<bool> stop{false};
    Experiment e(c, dir);
    e.start();
    EXPECT_FALSE(e.run([&](const RunProgress& p) { stop = p.stats->iteration == 3; }, &stop));
  }
  // rewrite progress.csv without the last six columns, and the checkpoint's length with it
  const fs::path progress = fs::path(dir) / "progress.csv";
  std::istringstream in(read_all(progress));
  std::string old;
  for (std::string line; std::getline(in, line);) {
    for (int k = 0; k < 6; ++k) line.erase(line.rfind(','));
    old += line + "\n";
  }
  ASSERT_EQ(old.substr(0, old.find('\n') + 1), progress_header());
  {
    std::ofstream(progress, std::ios::binary) << old;
    const fs::path ckpt = fs::path(dir) / "checkpoint.bin";
    CheckpointData d = decode_checkpoint(read_all(ckpt), ckpt.string());
    d.progress_bytes = old.size();
    std::ofstream(ckpt, std::ios::binary) << encode_checkpoint(d);
  }
  Experiment e(c, dir);
  e.resume();
  ASSERT_TRUE(e.run());
  const std::string after = read_all(progress);
  EXPECT_EQ(after.rfind(old, 0), 0u);
  const auto rows = read_csv_rows(progress);  // every row as wide as the old header
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(c.iterations));
  EXPECT_EQ(rows.back().count("max_fitness"), 0u);
  // summary.json has them all the same: they come from the archive
  const auto summary = nlohmann::json::parse(read_all(fs::path(dir) / "summary.json"));
  EXPECT_TRUE(summary.contains("qd_metrics"));
  fs::remove_all(dir);
}

TEST(ExperimentTest, NormalisationChangesMeanStreamDescriptorsButNeverHandCodedOnes) {
  for (const char* variant : {"mes", "hc"}) {
    std::string descriptors[2];
    for (bool normalise : {false, true}) {
      RunConfig c = small_config("forward", variant);
      c.iterations = 4;
      c.batch_size = 8;
      c.normalise_descriptors = normalise;
      const std::string dir = fresh_folder(std::string("norm-") + variant);
      Experiment e(c, dir);
      e.start();
      ASSERT_TRUE(e.run());
      descriptors[normalise] = read_all(fs::path(dir) / "archive" / "descriptors.npy");
      auto config = nlohmann::json::parse(read_all(fs::path(dir) / "config.json"));
      EXPECT_EQ(config["normalise_descriptors"], normalise);
      fs::remove_all(dir);
    }
    ASSERT_FALSE(descriptors[0].empty());
    if (std::string(variant) == "hc") {
      EXPECT_EQ(descriptors[0], descriptors[1]) << "hand-coded descriptors are never normalised";
    } else {
      EXPECT_NE(descriptors[0], descriptors[1]);
    }
  }
}

TEST(ExperimentTest, ResumingAfterAnInterruptionGivesIdenticalResults) {
  const RunConfig c = small_config("forward", "ruda");
  const std::string a = fresh_folder("whole"), b = fresh_folder("interrupted");
  {
    Experiment e(c, a);
    e.start();
    ASSERT_TRUE(e.run());
  }
  {
    // stop after iteration 6 (a checkpoint at the stop), then continue in a new process image
    std::atomic<bool> stop{false};
    Experiment e(c, b);
    e.start();
    EXPECT_FALSE(e.run([&](const RunProgress& p) { stop = p.stats->iteration == 6; }, &stop));
  }
  {
    Experiment e(c, b);
    e.resume();
    EXPECT_EQ(e.loop().next_iteration(), 7);
    ASSERT_TRUE(e.run());
  }
  for (const char* f : kArchiveFiles) {
    EXPECT_EQ(read_all(fs::path(a) / "archive" / f), read_all(fs::path(b) / "archive" / f)) << f;
  }
  auto sa = nlohmann::json::parse(read_all(fs::path(a) / "summary.json"));
  auto sb = nlohmann::json::parse(read_all(fs::path(b) / "summary.json"));
  for (const char* k :
       {"task_score", "container_score", "archive_size", "evaluations", "threshold"}) {
    EXPECT_EQ(sa[k], sb[k]) << k;
  }
  EXPECT_EQ(sa["qd_metrics"], sb["qd_metrics"]);
  // progress.csv has one row per iteration, none repeated, and the same QD metrics in each
  std::string progress = read_all(fs::path(b) / "progress.csv");
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), c.iterations + 1);
  const auto ra = read_csv_rows(fs::path(a) / "progress.csv");
  const auto rb = read_csv_rows(fs::path(b) / "progress.csv");
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    for (const char* col : kQdMetricColumns) EXPECT_EQ(ra[i].at(col), rb[i].at(col)) << i << col;
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(ExperimentTest, ADamagedCheckpointIsRefusedAndAnInterruptedWriteLeavesTheLastOne) {
  RunConfig c = small_config("halfroll", "rmes");
  c.iterations = 5;
  const std::string dir = fresh_folder("damaged");
  {
    Experiment e(c, dir);
    e.start();
    ASSERT_TRUE(e.run());
  }
  const fs::path ckpt = fs::path(dir) / "checkpoint.bin";
  const std::string good = read_all(ckpt);
  // a write killed before its rename leaves a temporary file and the old checkpoint
  {
    std::ofstream(fs::path(dir) / "checkpoint.bin.tmp-abc123", std::ios::binary)
        << good.substr(0, 100);
  }
  EXPECT_NO_THROW(decode_checkpoint(read_all(ckpt), ckpt.string()));
  // a truncated or flipped checkpoint is refused with its name
  EXPECT_THROW(decode_checkpoint(good.substr(0, good.size() - 9), "x"), std::runtime_error);
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 1;
  try {
    decode_checkpoint(flipped, ckpt.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos);
  }
  // a checkpoint of another configuration is refused, naming the key
  RunConfig other = c;
  other.seed = 99;
  fs::remove(fs::path(dir) / "summary.json");
  {
    Experiment e(other, dir);
    EXPECT_EQ(testing::error_message([&] { e.resume(); }),
              ckpt.string() + " belongs to another configuration (seed: " + std::to_string(c.seed) +
                  " in the checkpoint, 99 now)");
  }
  // one written before DART's floor was a key resumes: a MuJoCo run never reads it
  CheckpointData old = decode_checkpoint(good, ckpt.string());
  nlohmann::json config = nlohmann::json::parse(old.config_json);
  config.erase("dart_floor");
  old.config_json = config.dump();
  write_file_atomically(ckpt.string(), encode_checkpoint(old));
  {
    Experiment e(c, dir);
    EXPECT_EQ(testing::error_message([&] { e.resume(); }), "");
  }
  // and one an earlier build wrote for the earlier robot (no robot_revision) is refused
  config.erase("robot_revision");
  old.config_json = config.dump();
  write_file_atomically(ckpt.string(), encode_checkpoint(old));
  {
    Experiment e(c, dir);
    EXPECT_EQ(testing::error_message([&] { e.resume(); }),
              ckpt.string() +
                  " belongs to another configuration (robot_revision: absent in the checkpoint, 2 "
                  "now)");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
