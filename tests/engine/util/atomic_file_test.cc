#include "engine/util/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFileTest, WritesAndReplacesLeavingNoTemporary) {
  const fs::path dir = fresh_folder("write");
  const fs::path f = dir / "config.json";
  write_file_atomically(f.string(), "first\n");
  EXPECT_EQ(read_all(f), "first\n");
  write_file_atomically(f.string(), std::string(100000, 'x'));
  EXPECT_EQ(read_all(f), std::string(100000, 'x'));
  EXPECT_EQ(entries(dir), 1);
  struct stat st {};
  ASSERT_EQ(stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  fs::remove_all(dir);
}

TEST(AtomicFileTest, AFailureNamesThePathAndLeavesWhatWasThere) {
  const fs::path dir = fresh_folder("fail");
  try {
    write_file_atomically((dir / "no" / "such" / "f.json").string(), "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + (dir / "no/such/f.json").string()),
              std::string::npos)
        << e.what();
  }
  // a rename over a folder that is not empty fails: the folder and its file stay, no temporary
  const fs::path target = dir / "archive";
  fs::create_directories(target);
  std::ofstream(target / "kept.npy") << "data";
  EXPECT_THROW(write_file_atomically(target.string(), "new"), std::runtime_error);
  EXPECT_EQ(read_all(target / "kept.npy"), "data");
  EXPECT_EQ(entries(dir), 1);
  fs::remove_all(dir);
}

TEST(AtomicFileTest, TemporariesAreRecognisedAndRemovedOnlyWhereAsked) {
  EXPECT_TRUE(is_atomic_temporary("config.json.tmp-Ab3xYz"));
  EXPECT_FALSE(is_atomic_temporary(".tmp-Ab3xYz"));  // no name before the mark
  EXPECT_FALSE(is_atomic_temporary("config.json.tmp-Ab3"));
  EXPECT_FALSE(is_atomic_temporary("config.json.tmp-Ab3xYz7"));
  EXPECT_FALSE(is_atomic_temporary("config.json"));
  const fs::path dir = fresh_folder("clean");
  std::ofstream(dir / "progress.csv.tmp-a1b2c3") << "half";
  std::ofstream(dir / "checkpoint.bin.tmp-zzzzzz") << "half";
  std::ofstream(dir / "progress.csv") << "whole";
  fs::create_directories(dir / "archive");
  std::ofstream(dir / "archive" / "ids.npy.tmp-qwerty") << "below";
  EXPECT_EQ(remove_atomic_temporaries(dir.string()), 2);
  EXPECT_TRUE(fs::exists(dir / "progress.csv"));
  EXPECT_TRUE(fs::exists(dir / "archive" / "ids.npy.tmp-qwerty"));
  EXPECT_EQ(remove_atomic_temporaries((dir / "missing").string()), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
