// Every parameter of a run, with the paper's defaults, read from and written to JSON.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/dart/dart_backend.h"
#include "engine/hexapod.h"
#include "qd/nn/conv_autoencoder.h"
#include "qd/qd_loop.h"
#include "tasks/hexapod/qd_tasks.h"

namespace ruda {

// which descriptor, fitness and relevance a run uses (the paper's Table 3)
enum class Variant { kRuda, kAurora, kRmes, kMes, kHc };

// "ruda", "aurora", "rmes", "mes" or "hc"; throws std::invalid_argument otherwise
Variant parse_variant(const std::string& name);
// "window" or "patience" (RunConfig::encoder_stopping); throws std::invalid_argument otherwise
EarlyStopping parse_early_stopping(const std::string& name);
const char* variant_name(Variant v);
// "mujoco" or "dart"; throws std::invalid_argument naming the choices otherwise
void check_engine_name(const std::string& name);

bool variant_has_fitness(Variant v);     // aurora, mes, hc
bool variant_uses_relevance(Variant v);  // ruda, rmes
bool variant_learns(Variant v);          // ruda, aurora

struct RunConfig {
  std::string task = "forward";
  std::string variant = "ruda";
  int iterations = 15000;
  std::uint64_t seed = 0;
  int threads = 0;    // 0: one per core; does not change results
  std::string model;  // MJCF path; empty: the default hexapod
  // the simulator: "mujoco", or "dart" (the paper's, engine/dart/dart_backend.h: about 3x
  // slower, local threads only) with its collision detector (ode, bullet, fcl or dart)
  std::string engine = "mujoco";
  std::string dart_collision = kDefaultDartCollision;
  // the engine's robot revision (engine/hexapod.h): recorded, never chosen
  int robot_revision = kRobotRevision;

  int batch_size = 128;
  int initial_batches = 2;
  int target_size = 0;  // 0: the task's (1500 navigation, 5000 otherwise) times target_scale
  // a reduced grid scales every task's N_target alike (navigation's 1500 with the others' 5000)
  double target_scale = 1;
  double alpha = 5e-6;
  int refill_period = 10;
  double epsilon = 0.1;
  int novelty_k = 15;
  double mutation_eta = 10;
  double mutation_rate = 0.3;

  // z-score learned and mean-stream descriptors over the container, as the lab's AURORA code
  // does (qd/descriptor_normalisation.h); false: raw latents and stream means. HC's hand-coded
  // descriptors are never normalised (neither are the lab's)
  bool normalise_descriptors = true;

  int buffer_size = 200;
  int relevance_k = 15;
  int task_period = 10;

  int latent_dimension = 10;
  double learning_rate = 1e-3;
  // the auto-encoder's training, by default the lab's (qd/nn/conv_autoencoder.h): the training
  // rows in one batch, up to 10000 epochs, stopped when the validation error's window of 5 has
  // risen, Adam anew at each training, at most 10000 rows an epoch. "patience" with batch 128,
  // 50 epochs and no reset is ruda's earlier training (docs/qd-core.md)
  int encoder_batch_size = 20000;
  int encoder_max_epochs = 10000;
  std::string encoder_stopping = "window";  // "window" (the lab's) or "patience"
  int encoder_window = 5;
  int encoder_patience = 3;
  bool encoder_reset_adam = true;
  int encoder_max_rows = 10000;
  int encoder_first_gap = 10;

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
  std::size_t resolved_target() const;
  LoopConfig loop_config() const;
};

// reads a JSON config file onto `config`; throws std::invalid_argument or std::runtime_error
void read_config_file(const std::string& path, RunConfig& config);

// the robot revision a run's config.json records: 1 when it has none (written before the key);
// throws as read_config_file when the file cannot be read or parsed
int config_file_robot_revision(const std::string& path);

// the same from JSON text; `source` names it in errors
void parse_config_text(const std::string& text, const std::string& source, RunConfig& config);

}  // namespace ruda
