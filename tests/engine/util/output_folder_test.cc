#include "engine/util/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ruda {
namespace {

namespace fs = std::filesystem;

// a fresh folder under the test's temporary directory
fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("output_folder_test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

std::string refusal(const std::string& folder, bool overwrite) {
  try {
    check_output_folder(folder, overwrite);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFolderTest, AnAbsentOrEmptyFolderIsTakenAndLeftAsItWas) {
  const fs::path dir = fresh("absent");
  EXPECT_EQ(refusal((dir / "new").string(), false), "");
  EXPECT_FALSE(fs::exists(dir / "new"));  // checked, not created
  EXPECT_EQ(refusal(dir.string(), false), "");
}

TEST(OutputFolderTest, AFolderHoldingFilesNeedsOverwriteAndKeepsThem) {
  const fs::path dir = fresh("files");
  write(dir / "notes.md", "mine");
  EXPECT_NE(refusal(dir.string(), false).find("exists and is not empty"), std::string::npos);
  EXPECT_NE(refusal(dir.string(), false).find("--force"), std::string::npos);
  EXPECT_EQ(refusal(dir.string(), true), "");
  std::ifstream in(dir / "notes.md");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "mine");
  write(dir / "a-file", "x");
  EXPECT_NE(refusal((dir / "a-file").string(), true).find("is not a folder"), std::string::npos);
}

TEST(OutputFolderTest, ALinkIsRefusedWhereverItIsEvenWithOverwrite) {
  const fs::path dir = fresh("links"), target = fresh("links-target");
  fs::create_directory_symlink(target, dir / "linked");
  EXPECT_NE(refusal((dir / "linked").string(), true).find("linked is a symbolic link"),
            std::string::npos);
  // deep inside: a figures/ folder that points elsewhere, or a dangling file link
  fs::create_directories(dir / "out" / "data");
  fs::create_directory_symlink(target, dir / "out" / "data" / "figures");
  EXPECT_NE(refusal((dir / "out").string(), true).find("figures is a symbolic link"),
            std::string::npos);
  fs::create_directories(dir / "out2");
  fs::create_symlink(dir / "nowhere", dir / "out2" / "report.md");
  EXPECT_NE(refusal((dir / "out2").string(), true).find("report.md is a symbolic link"),
            std::string::npos);
}

TEST(OutputFolderTest, ANewFileMustBeNewAndCreatableBeforeAnyWork) {
  const fs::path dir = fresh("file");
  EXPECT_NO_THROW(check_new_output_file((dir / "out.json").string()));
  EXPECT_FALSE(fs::exists(dir / "out.json"));
  EXPECT_TRUE(fs::is_empty(dir));  // the probe is gone
  write(dir / "taken.json", "{}");
  EXPECT_THROW(check_new_output_file((dir / "taken.json").string()), std::runtime_error);
  fs::create_symlink(dir / "nowhere", dir / "dangling.json");
  EXPECT_THROW(check_new_output_file((dir / "dangling.json").string()), std::runtime_error);
  // a folder that exists but takes no new file (procfs): refused now, not after the work
  EXPECT_THROW(check_new_output_file("/proc/ruda-out.json"), std::runtime_error);
  EXPECT_THROW(check_new_output_file("/no/such/folder/out.json"), std::runtime_error);
}

}  // namespace
}  // namespace ruda
