#include "tasks/run/run_folder.h"

#include <unistd.h>

#include <ctime>
#include <stdexcept>

#include "engine/util/atomic_file.h"

namespace ruda {

namespace fs = std::filesystem;

namespace {

// a folder that is empty or holds only what a process killed while writing leaves (a start
// killed while writing its first file): a new run may take it
bool empty_but_for_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  bool only = true;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    only &= entry.is_regular_file(ec) && is_atomic_temporary(entry.path().filename().string());
  }
  return only && !ec;
}

}  // namespace

const char* run_state_name(RunState state) {
  switch (state) {
    case RunState::kNew:
      return "new";
    case RunState::kStarted:
      return "started";
    case RunState::kUnfinished:
      return "unfinished";
    case RunState::kFinished:
      return "finished";
    case RunState::kNotARun:
      return "not a run";
  }
  return "unknown";
}

RunState RunFolder::state() const {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) return RunState::kNew;
  if (!fs::exists(config(), ec)) {
    return empty_but_for_temporaries(dir_) ? RunState::kNew : RunState::kNotARun;
  }
  if (fs::exists(summary(), ec)) return RunState::kFinished;
  return fs::exists(checkpoint(), ec) ? RunState::kUnfinished : RunState::kStarted;
}

void RunFolder::require_run() const {
  if (!is_run())
    throw std::runtime_error(dir_.string() + " is not a run folder (no " + kConfig + ")");
}

void RunFolder::require_finished() const {
  if (!finished())
    throw std::runtime_error(dir_.string() + " has not finished (no " + kSummary + ")");
}

bool RunFolder::is_run() const {
  std::error_code ec;
  return fs::exists(config(), ec);
}

bool RunFolder::finished() const {
  std::error_code ec;
  return fs::exists(summary(), ec);
}

void RunFolder::prepare_new() const {
  const std::string dir = dir_.string();
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_)) throw std::runtime_error(dir + " exists and is not a folder");
    if (empty_but_for_temporaries(dir_)) remove_atomic_temporaries(dir);
    if (!fs::is_empty(dir_)) {
      throw std::runtime_error(dir +
                               " exists and is not empty (resume it with --resume, or "
                               "choose another --out)");
    }
  } else {
    fs::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  }
  if (access(dir.c_str(), W_OK) != 0) throw std::runtime_error(dir + " is not writable");
}

bool RunFolder::read_resumed_config(RunConfig& config) const {
  const std::string dir = dir_.string();
  if (!is_run()) {
    // only a temporary config.json: killed while starting, before anything worth keeping
    const bool killed_starting = fs::is_directory(dir_) && remove_atomic_temporaries(dir) > 0;
    throw std::runtime_error(dir + " is not a run folder (no " + kConfig +
                             (killed_starting ? ": it was killed while starting; start it "
                                                "again with --out " +
                                                    dir + ")"
                                              : ")"));
  }
  read_run_config_file(this->config().string(), config);
  if (access(dir.c_str(), W_OK) != 0) throw std::runtime_error(dir + " is not writable");
  // what a kill in the middle of a write left behind (a checkpoint's is ~20 MB), in the archive,
  // videos/ and anywhere else below the run
  remove_atomic_temporaries(dir, true);
  return !finished();
}

void RunFolder::write(const std::string& name, const std::string& text) const {
  write_file_atomically((dir_ / name).string(), text);
}

const std::string& progress_header() {
  static const std::string h =
      "iteration,archive_size,threshold,evaluated,invalid,added,replaced,rejected,"
      "offspring_novelty_mean,offspring_novelty_max,fitness_mean,fitness_max,encoder_updated,"
      "train_loss,validation_loss,encoder_epochs,refilled,lost_at_refill,relevant,buffer_size,task_"
      "score,"
      "container_score,evals_per_s,seconds,evaluation_seconds,archive_seconds,encoder_seconds\n";
  return h;
}

std::string timestamped_folder(const std::string& name) {
  std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  std::string base = "results/" + name + "-";
  base += stamp;
  std::string folder = base;
  for (int k = 2; fs::exists(folder); ++k) folder = base + "-" + std::to_string(k);
  return folder;
}

}  // namespace ruda
