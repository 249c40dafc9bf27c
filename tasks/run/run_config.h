// Every parameter of a run, with the paper's defaults, read from and written to JSON.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/dart/dart_backend.h"
#include "engine/hexapod.h"
#include "qd/nn/conv_autoencoder.h"
#include "qd/qd_loop.h"
#include "qd/variants.h"
#include "tasks/hexapod/qd_tasks.h"

namespace ruda {

// "window" or "patience" (RunConfig::encoder_stopping); throws std::invalid_argument otherwise
EarlyStopping parse_early_stopping(const std::string& name);
const char* early_stopping_name(EarlyStopping stopping);
// the simulators a run can use: mujoco, dart
std::vector<std::string> engine_names();
// "mujoco" or "dart"; throws std::invalid_argument naming the choices otherwise
void check_engine_name(const std::string& name);

// the QD core's defaults, the paper's, which RunConfig's are (each written once, in qd/)
const VariantConfig& qd_defaults();

struct RunConfig {
  std::string task = "forward";
  std::string variant = variant_name(qd_defaults().variant);
  int iterations = 15000;
  std::uint64_t seed = 0;
  int threads = 0;    // 0: one per core; does not change results
  std::string model;  // MJCF path; empty: the default hexapod
  // the simulator: "mujoco", or "dart" (the paper's, engine/dart/dart_backend.h: about 3x
  // slower, local threads only) with its collision detector (ode, bullet, fcl or dart)
  std::string engine = "mujoco";
  std::string dart_collision = kDefaultDartCollision;
  // DART's floor: "box", the lab's, or "plane" (engine/dart/dart_backend.h); a DART run folder
  // written before the key ran on the plane, and keeps it (complete_earlier_run_config)
  std::string dart_floor = kDefaultDartFloor;
  // the engine's robot revision (engine/hexapod.h): recorded, never chosen
  int robot_revision = kRobotRevision;

  int batch_size = qd_defaults().loop.batch_size;
  int initial_batches = qd_defaults().loop.initial_batches;
  int target_size = 0;  // 0: the task's (1500 navigation, 5000 otherwise) times target_scale
  // a reduced grid scales every task's N_target alike (navigation's 1500 with the others' 5000)
  double target_scale = 1;
  double alpha = qd_defaults().loop.size_control.alpha;
  int refill_period = qd_defaults().loop.size_control.refill_period;
  double epsilon = qd_defaults().loop.archive.epsilon;
  int novelty_k = qd_defaults().loop.archive.k;
  double mutation_eta = qd_defaults().loop.mutation.eta;
  double mutation_rate = qd_defaults().loop.mutation.rate;

  // false: raw latents and stream means (qd/variants.h)
  bool normalise_descriptors = qd_defaults().normalise_descriptors;

  int buffer_size = qd_defaults().buffer_size;
  int relevance_k = qd_defaults().relevance_k;
  int task_period = qd_defaults().task_period;

  int latent_dimension = qd_defaults().encoder.shape.latent;
  double learning_rate = qd_defaults().encoder.learning_rate;
  // the auto-encoder's training, by default the lab's (qd/nn/conv_autoencoder.h): the training
  // rows in one batch, stopped when the validation error's window has risen, Adam anew at each
  // training. "patience" with batch 128, 50 epochs and no reset: ruda's earlier training
  // (docs/qd-core.md)
  int encoder_batch_size = qd_defaults().encoder.batch_size;
  int encoder_max_epochs = qd_defaults().encoder.max_epochs;
  // "window" (the lab's) or "patience"
  std::string encoder_stopping = early_stopping_name(qd_defaults().encoder.stopping);
  int encoder_window = qd_defaults().encoder.window;
  int encoder_patience = qd_defaults().encoder.patience;
  bool encoder_reset_adam = qd_defaults().encoder.reset_optimiser;
  int encoder_max_rows = qd_defaults().encoder.max_rows;
  int encoder_first_gap = qd_defaults().loop.encoder_first_gap;

  // navigation: at the end, also score by re-simulating every action from the robot's real
  // state, and report how far that and composing stored displacements disagree
  bool navigation_resimulate = false;

  int checkpoint_iterations = 500;  // a checkpoint every N iterations ...
  double checkpoint_minutes = 3;    // ... or every M minutes, whichever comes first

  // overrides fields from a JSON object; throws std::invalid_argument naming the key for an
  // unknown key, a wrong type or an out-of-range value (`source` names the file)
  void apply_json(const nlohmann::json& j, const std::string& source);
  // checks names and ranges; throws std::invalid_argument naming the field
  void validate() const;
  nlohmann::json to_json() const;

  TaskKind task_kind() const { return parse_task(task); }
  Variant variant_kind() const { return parse_variant(variant); }
  bool on_dart() const { return engine == "dart"; }
  // the DART world's options: this run's detector and floor at the model's timestep
  DartOptions dart_options() const { return {0, dart_collision, dart_floor}; }
  std::size_t resolved_target() const;
  // the QD core's settings of this run: the variant, its loop and its parts (qd/variants.h)
  VariantConfig variant_config() const;
};

// reads a JSON config file onto `config`; throws std::invalid_argument or std::runtime_error
void read_config_file(const std::string& path, RunConfig& config);

// a run's resolved config (its folder's config.json, its checkpoint's) written before a key
// existed, given the value that run had: dart_floor "plane" on DART (the default otherwise, which
// a MuJoCo run never reads); anything else is left to apply_json
void complete_earlier_run_config(nlohmann::json& j);
// read_config_file for a run folder's config.json, completed as above
void read_run_config_file(const std::string& path, RunConfig& config);

// the robot revision a run's config.json records: 1 when it has none (written before the key);
// throws as read_config_file when the file cannot be read or parsed
int config_file_robot_revision(const std::string& path);

// the same from JSON text; `source` names it in errors
void parse_config_text(const std::string& text, const std::string& source, RunConfig& config);

}  // namespace ruda
