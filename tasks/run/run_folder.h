// A run folder: the names of what a run writes there and the state they put it in.
//
//   config.json      every parameter, resolved (written first)
//   progress.csv     one row per iteration (progress_header's columns, then the QD metrics')
//   checkpoint.bin   the latest checkpoint (checkpoint.h)
//   summary.json     the final figures (scores, sizes, counts, throughput, versions, the robot
//                    revision and leg_joint_signs): written last, so it marks a finished run
//   archive/         the final archive (archive_folder.h)
//
// Every file but progress.csv is written atomically (temporary file, then rename); progress.csv
// is appended one whole line per write and cut back to the checkpoint's length on resume.
#pragma once

#include <filesystem>
#include <string>

#include "tasks/run/run_config.h"

namespace ruda {

enum class RunState {
  kNew,         // absent, empty, or only a killed start's temporaries: a run can start there
  kStarted,     // config.json and no checkpoint: a resume starts it over from its config
  kUnfinished,  // a checkpoint and no summary.json: a resume continues from the checkpoint
  kFinished,    // summary.json
  kNotARun,     // it holds other files, and no config.json
};

// "new", "started", "unfinished", "finished" or "not a run"
const char* run_state_name(RunState state);

class RunFolder {
 public:
  explicit RunFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}

  static constexpr const char* kConfig = "config.json";
  static constexpr const char* kProgress = "progress.csv";
  static constexpr const char* kCheckpoint = "checkpoint.bin";
  static constexpr const char* kSummary = "summary.json";
  static constexpr const char* kArchive = "archive";

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path config() const { return dir_ / kConfig; }
  std::filesystem::path progress() const { return dir_ / kProgress; }
  std::filesystem::path checkpoint() const { return dir_ / kCheckpoint; }
  std::filesystem::path summary() const { return dir_ / kSummary; }
  std::filesystem::path archive() const { return dir_ / kArchive; }
  std::filesystem::path archive_index() const { return archive() / "index.json"; }

  RunState state() const;
  // throw std::runtime_error "DIR is not a run folder (no config.json)", "DIR has not finished
  // (no summary.json)" unless it is
  void require_run() const;
  void require_finished() const;
  bool is_run() const;    // config.json is there (any state but new and not a run)
  bool finished() const;  // summary.json is there

  // takes the folder for a new run: creates it, or takes it empty (a start killed while writing
  // its first file leaves only a temporary, removed); throws std::runtime_error naming why not
  void prepare_new() const;
  // reads the configuration of a run to continue, once what a kill in the middle of a write
  // left behind is removed; false when the run has finished. Throws std::runtime_error for a
  // folder that is not a run or cannot be written
  bool read_resumed_config(RunConfig& config) const;
  // writes text to the file `name` of the run atomically
  void write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path dir_;
};

// the header line of progress.csv (with its newline): the loop's columns
const std::string& progress_header();

// results/NAME-YYYYmmdd-HHMMSS (local time), with -2, -3, ... appended while that exists
std::string timestamped_folder(const std::string& name);

}  // namespace ruda
