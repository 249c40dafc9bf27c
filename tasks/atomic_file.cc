#include "tasks/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace ruda {
namespace {

constexpr const char* kTemporaryMark = ".tmp-";

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  auto fail = [&](const char* what) {
    throw std::runtime_error(std::string("cannot write ") + path + ": " + what + " (" +
                             std::strerror(errno) + ")");
  };
  std::string tmp = path + kTemporaryMark + "XXXXXX";
  int fd = mkstemp(tmp.data());
  if (fd < 0) fail("cannot create a temporary file");
  size_t written = 0;
  while (written < text.size()) {
    ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      close(fd);
      std::remove(tmp.c_str());
      fail("write failed");
    }
    written += static_cast<size_t>(n);
  }
  if (fsync(fd) != 0 || close(fd) != 0) {
    std::remove(tmp.c_str());
    fail("flush failed");
  }
  // mkstemp makes the file 0600; give it the usual permissions
  chmod(tmp.c_str(), 0644);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    fail("rename failed");
  }
}

bool is_atomic_temporary(const std::string& filename) {
  const std::size_t mark = filename.rfind(kTemporaryMark);
  return mark != std::string::npos && mark > 0 && filename.size() == mark + 5 + 6;
}

int remove_atomic_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && is_atomic_temporary(entry.path().filename().string())) {
      removed += fs::remove(entry.path(), ec) ? 1 : 0;
    }
  }
  return removed;
}

}  // namespace ruda
