#include "tasks/run/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tasks/run/checkpoint.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;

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
      fs::remove_all(dir);
    }
  }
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
  // progress.csv has one row per iteration, none repeated
  std::string progress = read_all(fs::path(b) / "progress.csv");
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), c.iterations + 1);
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
  // a checkpoint of another configuration is refused
  RunConfig other = c;
  other.seed = 99;
  fs::remove(fs::path(dir) / "summary.json");
  Experiment e(other, dir);
  EXPECT_THROW(e.resume(), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
