#include "engine/util/atomic_file.h"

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

std::string reserve_temporary_for(const std::string& path) {
  std::string tmp = path + kTemporaryMark + "XXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) {
    throw std::runtime_error("cannot write " + path + ": cannot create a temporary file (" +
                             std::strerror(errno) + ")");
  }
  fchmod(fd, 0644);
  close(fd);
  return tmp;
}

std::string process_temporary_for(const std::string& path) {
  // six base-36 digits hold every Linux process id (at most 2^22)
  std::string digits(6, '0');
  unsigned long id = static_cast<unsigned long>(getpid());
  for (int i = 5; i >= 0 && id > 0; --i, id /= 36)
    digits[i] = "0123456789abcdefghijklmnopqrstuvwxyz"[id % 36];
  return path + kTemporaryMark + digits;
}

bool is_atomic_temporary(const std::string& filename) {
  const std::size_t mark = filename.rfind(kTemporaryMark);
  return mark != std::string::npos && mark > 0 && filename.size() == mark + 5 + 6;
}

int remove_atomic_temporaries(const std::string& dir, bool recursive) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (recursive && entry.is_directory(ec) && !entry.is_symlink(ec)) {
      removed += remove_atomic_temporaries(entry.path().string(), true);
    } else if (entry.is_regular_file(ec) && is_atomic_temporary(entry.path().filename().string())) {
      removed += fs::remove(entry.path(), ec) ? 1 : 0;
    }
  }
  return removed;
}

}  // namespace ruda
