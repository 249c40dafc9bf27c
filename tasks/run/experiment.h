// One run of one variant on one task, from its config to its run folder, resumable.
//
// Owns the whole stack: the model, the batch evaluator, the scorer with the task's fitness and
// hand-coded descriptor, the variant's parts (qd/variants.h), the QD loop and the downstream task.
// Task and container scores are computed every task_period iterations and at the last one, for
// every variant; the standard QD metrics (tasks/hexapod/hexapod_qd_metrics.h) every iteration,
// since they cost no simulation.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "engine/evaluator.h"
#include "engine/mujoco_model.h"
#include "qd/qd_loop.h"
#include "qd/variants.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/hexapod/hexapod_scorer.h"
#include "tasks/run/run_config.h"
#include "tasks/run/run_folder.h"

namespace ruda {

// what the command line shows after each iteration
struct RunProgress {
  const IterationStats* stats;
  int iterations;                      // total
  double task_score, container_score;  // latest computed
  double wall_s;
};

class Experiment {
 public:
  // builds everything from config (validated); dir is the run folder
  Experiment(RunConfig config, std::string dir);
  ~Experiment();

  // a new run: writes config.json and the progress header (dir must exist and be empty)
  void start();
  // continues from dir/checkpoint.bin, or from the start when there is none; throws
  // std::runtime_error for a checkpoint that is damaged or belongs to another config
  void resume();

  // runs until the last iteration or until *stop becomes true (then checkpoints and returns
  // false); on completion writes the archive and summary.json and returns true
  bool run(const std::function<void(const RunProgress&)>& on_iteration = {},
           const std::atomic<bool>* stop = nullptr);

  const QdLoop& loop() const { return *loop_; }
  const RunConfig& config() const { return config_; }
  double task_score() const { return task_score_; }
  double container_score() const { return container_score_; }

  // writes the checkpoint now (atomically)
  void checkpoint();

 private:
  void append_progress(const IterationStats& s, bool scored);
  void finish();

  RunConfig config_;
  RunFolder folder_;
  Variant variant_;
  QdTask qd_task_;
  ModelPtr model_;
  std::unique_ptr<Evaluator> evaluator_;  // local, or over MPI workers (make_evaluator.h)
  std::unique_ptr<HexapodScorer> scorer_;
  VariantParts parts_;  // the variant's descriptor source, relevance buffer and metric
  std::unique_ptr<DownstreamTask> task_;
  std::unique_ptr<QdLoop> loop_;
  double task_score_ = std::numeric_limits<double>::quiet_NaN();
  double container_score_ = std::numeric_limits<double>::quiet_NaN();
  double wall_before_ = 0, evaluation_s_ = 0;  // carried over from earlier sessions of the run
  double session_start_ = 0;
  bool progress_has_qd_metrics_ = true;  // false for a run resumed from an older ruda's folder
};

// the default run folder: results/TASK-VARIANT-sSEED-YYYYmmdd-HHMMSS (a suffix when taken)
std::string default_run_folder(const RunConfig& config);

}  // namespace ruda
