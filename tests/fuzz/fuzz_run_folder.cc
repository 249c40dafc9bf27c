// A run folder's archive/ (ruda render, analyze, compare --run): one of its files replaced by
// the input, the others a consistent two-elite archive, so the fuzzer probes both each file's
// parsing and the checks that the files agree with one another.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "tasks/run/archive_folder.h"
#include "tasks/run/npy.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

namespace fs = std::filesystem;

struct ArchiveFile {
  const char* name;
  std::string bytes;
};

std::vector<ArchiveFile> consistent_archive() {
  using ruda::npy_bytes;
  std::vector<ArchiveFile> files = {
      {"index.json", "{}\n"},
      {"genomes.npy", npy_bytes(std::vector<double>(2 * 3, 0.25), {2, 3})},
      {"descriptors.npy", npy_bytes(std::vector<double>{1, 2, 3, 4}, {2, 2})},
      {"fitness.npy", npy_bytes(std::vector<double>{0.5, -1}, {2})},
      {"observations.npy", npy_bytes(std::vector<double>(2 * 4, 0.0), {2, 4})},
      {"ids.npy", npy_bytes(std::vector<std::int64_t>{0, 1}, {2})},
      {"in_buffer.npy", npy_bytes(std::vector<std::uint8_t>{0, 1}, {2})},
      {"servo_extremes.npy", npy_bytes(std::vector<double>{4.9, 3.5, 5.0, 4.0}, {2, 2})},
      {"up_z.npy", npy_bytes(std::vector<double>{1.0, -1.0}, {2})},
  };
  for (const char* six :
       {"final_pose.npy", "final_pose_initial.npy", "duty_factor.npy", "body_orientation.npy"}) {
    files.push_back({six, npy_bytes(std::vector<double>(12, 0.1), {2, 6})});
  }
  return files;
}

void put(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;  // plain writes: speed
}

const std::vector<ArchiveFile>& files() {
  static const std::vector<ArchiveFile> f = consistent_archive();
  return f;
}

// the process's run folder, written once
const fs::path& scratch() {
  static const fs::path d = [] {
    const fs::path p =
        fs::temp_directory_path() / ("ruda-fuzz-run-folder-" + std::to_string(getpid()));
    fs::create_directories(p / "archive");
    for (const ArchiveFile& f : files()) put(p / "archive" / f.name, f.bytes);
    return p;
  }();
  return d;
}

void remove_scratch() {
  std::error_code ignored;
  fs::remove_all(scratch(), ignored);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // registered after scratch() exists, so it runs before the path is destroyed: a corpus
  // replay (or a fuzzing run that exits normally) leaves nothing under the temporary directory
  static const int registered = (scratch(), std::atexit(remove_scratch));
  (void)registered;
  const fs::path& dir = scratch();
  if (size == 0) return 0;
  const ArchiveFile& replaced = files()[data[0] % files().size()];
  put(dir / "archive" / replaced.name,
      std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  ruda::fuzz::expect_clean(data, size, [](const std::string&) {
    const ruda::ArchiveRecords a = ruda::read_archive_folder(scratch().string());
    if (a.in_buffer.size() != a.elites.size() ||
        static_cast<std::size_t>(a.descriptors.rows()) != a.elites.size()) {
      std::abort();  // accepted files must agree
    }
  });
  put(dir / "archive" / replaced.name, replaced.bytes);
  return 0;
}
