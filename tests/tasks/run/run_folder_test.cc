#include "tasks/run/run_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;
using testing::error_message;
using testing::fresh_folder;

void touch(const fs::path& p, const std::string& text = "x") { std::ofstream(p) << text; }

TEST(RunFolderTest, StatesFollowTheFilesARunWrites) {
  const fs::path root = fresh_folder("run-folder-states");
  const RunFolder absent(root / "absent");
  EXPECT_EQ(absent.state(), RunState::kNew);
  fs::create_directories(root / "run");
  const RunFolder run(root / "run");
  EXPECT_EQ(run.state(), RunState::kNew);  // empty
  EXPECT_FALSE(run.is_run());
  touch(root / "run" / "config.json.tmp-a1b2c3");  // a start killed writing its first file
  EXPECT_EQ(run.state(), RunState::kNew);
  touch(root / "run" / "notes.txt");
  EXPECT_EQ(run.state(), RunState::kNotARun);
  touch(run.config(), RunConfig().to_json().dump());
  EXPECT_EQ(run.state(), RunState::kStarted);
  EXPECT_TRUE(run.is_run());
  touch(run.checkpoint());
  EXPECT_EQ(run.state(), RunState::kUnfinished);
  EXPECT_FALSE(run.finished());
  touch(run.summary(), "{}");
  EXPECT_EQ(run.state(), RunState::kFinished);
  EXPECT_TRUE(run.finished());
  EXPECT_STREQ(run_state_name(RunState::kUnfinished), "unfinished");
  EXPECT_EQ(run.archive_index(), root / "run" / "archive" / "index.json");
  fs::remove_all(root);
}

TEST(RunFolderTest, ANewRunTakesOnlyAnAbsentOrEmptyFolder) {
  const fs::path root = fresh_folder("run-folder-new");
  RunFolder(root / "a" / "b").prepare_new();  // created, parents too
  EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
  // a start killed while writing its first file left only a temporary: taken, emptied
  touch(root / "a" / "b" / "config.json.tmp-abc123");
  RunFolder(root / "a" / "b").prepare_new();
  EXPECT_TRUE(fs::is_empty(root / "a" / "b"));
  touch(root / "a" / "b" / "config.json");
  EXPECT_EQ(error_message([&] { RunFolder(root / "a" / "b").prepare_new(); }),
            (root / "a" / "b").string() +
                " exists and is not empty (resume it with --resume, or choose another --out)");
  touch(root / "file");
  EXPECT_EQ(error_message([&] { RunFolder(root / "file").prepare_new(); }),
            (root / "file").string() + " exists and is not a folder");
  fs::remove_all(root);
}

TEST(RunFolderTest, AResumeReadsTheConfigAndClearsTemporaries) {
  const fs::path root = fresh_folder("run-folder-resume");
  RunConfig config;
  EXPECT_EQ(error_message([&] { RunFolder(root).read_resumed_config(config); }),
            root.string() + " is not a run folder (no config.json)");
  touch(root / "config.json.tmp-abc123");
  EXPECT_EQ(error_message([&] { RunFolder(root).read_resumed_config(config); }),
            root.string() + " is not a run folder (no config.json: it was killed while starting; " +
                "start it again with --out " + root.string() + ")");
  RunConfig saved;
  saved.iterations = 7;
  const RunFolder run(root);
  run.write(RunFolder::kConfig, saved.to_json().dump());
  fs::create_directories(run.archive());
  touch(run.archive() / "genomes.npy.tmp-zzz999");
  EXPECT_TRUE(run.read_resumed_config(config));  // unfinished: to continue
  EXPECT_EQ(config.iterations, 7);
  EXPECT_FALSE(fs::exists(run.archive() / "genomes.npy.tmp-zzz999"));
  run.write(RunFolder::kSummary, "{}");
  EXPECT_FALSE(run.read_resumed_config(config));  // finished: nothing to do
  fs::remove_all(root);
}

}  // namespace
}  // namespace ruda
