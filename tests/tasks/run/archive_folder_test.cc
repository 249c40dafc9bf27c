#include "tasks/run/archive_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/util/atomic_file.h"
#include "tasks/run/npy.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

TEST(NpyTest, ReadsBackWhatItWrites) {
  const NpyArray f =
      parse_npy(npy_bytes(std::vector<double>{1.5, -2, 3, 4e-300, 5, 6}, {2, 3}), "f");
  EXPECT_EQ(f.descr, "<f8");
  EXPECT_EQ(f.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(f.rows(), 2u);
  EXPECT_EQ(f.row_width(), 3u);
  EXPECT_EQ(f.values, (std::vector<double>{1.5, -2, 3, 4e-300, 5, 6}));
  const NpyArray i = parse_npy(npy_bytes(std::vector<std::int64_t>{7, -8, 1LL << 40}, {3}), "i");
  EXPECT_EQ(i.descr, "<i8");
  EXPECT_EQ(i.values, (std::vector<double>{7, -8, static_cast<double>(1LL << 40)}));
  const NpyArray u = parse_npy(npy_bytes(std::vector<std::uint8_t>{0, 1, 255}, {3}), "u");
  EXPECT_EQ(u.values, (std::vector<double>{0, 1, 255}));
  const NpyArray empty = parse_npy(npy_bytes(std::vector<double>{}, {0, 4}), "e");
  EXPECT_EQ(empty.rows(), 0u);
  EXPECT_EQ(empty.row_width(), 4u);
}

TEST(NpyTest, RefusesWhatItCannotRead) {
  const std::string good = npy_bytes(std::vector<double>{1, 2}, {2});
  std::string fortran = good;
  fortran.replace(fortran.find("False"), 5, "True ");
  std::string other_type = good;
  other_type.replace(other_type.find("<f8"), 3, "<f4");
  for (const std::string& bad :
       {std::string("not npy"), good.substr(0, good.size() - 3), good + "x", fortran, other_type}) {
    EXPECT_THROW(parse_npy(bad, "bad.npy"), std::runtime_error);
  }
  try {
    parse_npy(good.substr(0, 20), "cut.npy");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.npy"), std::string::npos);
  }
}

TEST(ArchiveFolderTest, AFolderWithoutAnArchiveOrWithMismatchedFilesIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("ruda-run-folder-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "archive");
  try {
    read_archive_folder(dir.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no archive"), std::string::npos) << e.what();
  }
  // every file present, but fitness has a row too few
  write_file_atomically((dir / "archive" / "index.json").string(), "{}");
  auto put = [&](const char* name, std::string bytes) {
    write_file_atomically((dir / "archive" / name).string(), bytes);
  };
  put("genomes.npy", npy_bytes(std::vector<double>(2 * 3, 0.0), {2, 3}));
  put("descriptors.npy", npy_bytes(std::vector<double>(2 * 2, 0.0), {2, 2}));
  put("fitness.npy", npy_bytes(std::vector<double>(1, 0.0), {1}));
  for (const char* six :
       {"final_pose.npy", "final_pose_initial.npy", "duty_factor.npy", "body_orientation.npy"})
    put(six, npy_bytes(std::vector<double>(12, 0.0), {2, 6}));
  put("servo_extremes.npy", npy_bytes(std::vector<double>(4, 0.0), {2, 2}));
  put("up_z.npy", npy_bytes(std::vector<double>(2, 1.0), {2}));
  put("observations.npy", npy_bytes(std::vector<double>(2 * 4, 0.0), {2, 4}));
  put("ids.npy", npy_bytes(std::vector<std::int64_t>{0, 1}, {2}));
  put("in_buffer.npy", npy_bytes(std::vector<std::uint8_t>{0, 1}, {2}));
  try {
    read_archive_folder(dir.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fitness.npy does not match"), std::string::npos)
        << e.what();
  }
  // fixed, it reads back row by row
  put("fitness.npy", npy_bytes(std::vector<double>{0.5, -1}, {2}));
  const ArchiveRecords a = read_archive_folder(dir.string());
  ASSERT_EQ(a.elites.size(), 2u);
  EXPECT_EQ(a.elites[1].fitness, -1);
  EXPECT_EQ(a.elites[1].id, 1);
  EXPECT_EQ(a.in_buffer, (std::vector<bool>{false, true}));
  EXPECT_EQ(a.descriptors.cols(), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
