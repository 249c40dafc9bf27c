#include "engine/util/output_folder.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "engine/util/atomic_file.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

const std::string kNoLinks = " is a symbolic link: ruda does not write through one";

// the first symbolic link at or below folder, or "" (links are not followed)
std::string first_link(const fs::path& folder) {
  std::error_code ec;
  if (fs::is_symlink(folder, ec)) return folder.string();
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec)) return it->path().string();
  }
  return {};
}

}  // namespace

void check_output_folder(const std::string& folder, bool overwrite) {
  const fs::path path(folder);
  std::error_code ec;
  if (fs::is_symlink(path, ec)) throw std::runtime_error(folder + kNoLinks);
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) {
      throw std::runtime_error(folder + " exists and is not a folder: choose another --out");
    }
    if (!fs::is_empty(path, ec) && !overwrite) {
      throw std::runtime_error(folder + " exists and is not empty: choose another --out, or " +
                               "give --force to replace what ruda writes there");
    }
    if (const std::string link = first_link(path); !link.empty()) {
      throw std::runtime_error(link + kNoLinks);
    }
  }
}

void check_new_output_file(const std::string& path) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec))) {
    throw std::runtime_error(path + " already exists: remove it or choose another --out");
  }
  // reserve_temporary_for throws "cannot write PATH: ..." where nothing can be created
  const std::string probe = reserve_temporary_for(path);
  std::remove(probe.c_str());
}

}  // namespace ruda
