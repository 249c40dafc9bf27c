#include "engine/util/file_read.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// the message of the std::runtime_error read_file throws ("" when none)
std::string read_error(const std::string& path, const std::string& what = "") {
  return testing::error_message<std::runtime_error>([&] { read_file(path, what); });
}

TEST(FileReadTest, ReadFileGivesEveryByteIncludingNulAndLineEnds) {
  const fs::path dir = fresh_folder("file-read");
  std::string bytes("a\0b\r\n\xff\x00\n", 8);
  bytes += std::string(100000, 'z');  // longer than any stream buffer
  bytes.push_back('\0');
  write_bytes(dir / "bytes.bin", bytes);
  EXPECT_EQ(read_file((dir / "bytes.bin").string()), bytes);
  EXPECT_EQ(read_file((dir / "bytes.bin").string(), "genome file"), bytes);
  write_bytes(dir / "empty", "");
  EXPECT_EQ(read_file((dir / "empty").string()), "");
  fs::remove_all(dir);
}

TEST(FileReadTest, AnUnreadableFileIsNamedInTheError) {
  EXPECT_EQ(read_error("/no/such", "config file"), "cannot read config file /no/such");
  EXPECT_EQ(read_error("/no/such"), "cannot read /no/such");
}

// a folder opens as a stream and reads as nothing: it must be an error, not an empty file
TEST(FileReadTest, AFolderIsNotAReadableFile) {
  const fs::path dir = fresh_folder("file-read-folder");
  EXPECT_EQ(read_file_if_readable(dir.string()), std::nullopt);
  EXPECT_EQ(read_error(dir.string(), "config file"),
            "cannot read config file " + dir.string() + ": not a regular file");
  fs::remove_all(dir);
}

// /dev/zero (or a link to it) would grow a read without end; a FIFO would block it
TEST(FileReadTest, ADeviceAFifoOrALinkToThemIsRefusedBeforeAnyRead) {
  const fs::path dir = fresh_folder("file-read-device");
  fs::create_symlink("/dev/zero", dir / "zero.json");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  for (const std::string& p :
       {std::string("/dev/zero"), (dir / "zero.json").string(), (dir / "fifo").string()}) {
    EXPECT_EQ(read_error(p, "genome file"),
              "cannot read genome file " + p + ": not a regular file");
    EXPECT_EQ(read_file_if_readable(p), std::nullopt);
  }
  // a link to a regular file is followed
  write_bytes(dir / "real", "{}");
  fs::create_symlink(dir / "real", dir / "link");
  EXPECT_EQ(read_file((dir / "link").string()), "{}");
  fs::remove_all(dir);
}

TEST(FileReadTest, AFileLargerThanItsKindsCapIsRefusedUnread) {
  const fs::path dir = fresh_folder("file-read-cap");
  write_bytes(dir / "big", std::string(101, 'x'));
  EXPECT_EQ(testing::error_message<std::runtime_error>(
                [&] { read_file((dir / "big").string(), "config file", 100); }),
            "cannot read config file " + (dir / "big").string() +
                ": 101 bytes, more than the 100 such a file may have");
  EXPECT_EQ(read_file_if_readable((dir / "big").string(), 100), std::nullopt);
  EXPECT_EQ(read_file((dir / "big").string(), "", 101).size(), 101u);
  fs::remove_all(dir);
}

TEST(FileReadTest, ReadFileIfReadableGivesNothingForAMissingFile) {
  EXPECT_EQ(read_file_if_readable("/no/such"), std::nullopt);
  const fs::path dir = fresh_folder("file-read-if");
  write_bytes(dir / "f", std::string("x\0y", 3));
  const auto bytes = read_file_if_readable((dir / "f").string());
  ASSERT_TRUE(bytes.has_value());
  EXPECT_EQ(*bytes, std::string("x\0y", 3));
  fs::remove_all(dir);
}

TEST(FileReadTest, LastLineOfSkipsTrailingEmptyLines) {
  const fs::path dir = fresh_folder("file-last-line");
  const auto last = [&](const std::string& text) {
    write_bytes(dir / "log", text);
    return last_line_of((dir / "log").string());
  };
  EXPECT_EQ(last("first\nsecond\n"), "second");
  EXPECT_EQ(last("first\nsecond\n\n\n"), "second");
  EXPECT_EQ(last("first\n\nmiddle\n\nlast without newline"), "last without newline");
  EXPECT_EQ(last("only\n"), "only");
  EXPECT_EQ(last("\n\n\n"), "");
  EXPECT_EQ(last(""), "");
  EXPECT_EQ(last_line_of("/no/such"), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
