#include "tasks/run/experiment.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/controller.h"
#include "engine/dart/dart_evaluator.h"
#include "engine/hexapod.h"
#include "engine/mpi/make_evaluator.h"
#include "engine/mpi/mpi_session.h"
#include "engine/random_genomes.h"
#include "engine/servo_step.h"
#include "engine/util/atomic_file.h"
#include "engine/util/build_info.h"
#include "engine/util/file_read.h"
#include "engine/util/number_format.h"
#include "tasks/hexapod/hexapod_qd_metrics.h"
#include "tasks/hexapod/navigation_resimulation.h"
#include "tasks/run/archive_folder.h"
#include "tasks/run/checkpoint.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// progress.csv's numbers: ten significant digits
std::string csv_number(double x) { return format_number(x, 10); }

// the binary that made the run: results are bit-identical only within one build (docs/builds.md)
nlohmann::json build_json() {
  const BuildInfo& b = build_info();
  return {{"arch", b.arch},         {"flags", b.flags},
          {"compiler", b.compiler}, {"build_type", b.build_type},
          {"mpi", b.mpi},           {"render", b.render},
          {"dart", b.dart}};
}

// what decides the MuJoCo servo step's cost and rounding (servo_step.h); a DART run's servo is
// DART's own Joint::SERVO
nlohmann::json servo_solver_json(const mjModel* m) {
  const ServoSolverSettings s = servo_solver_settings(m, find_servo(m, find_hexapod_layout(m)));
  return {{"engine", "mujoco"},       {"warm_start", s.warm_start ? "commands" : "MuJoCo's"},
          {"solver", s.solver},       {"iterations", s.iterations},
          {"tolerance", s.tolerance}, {"jacobian", s.jacobian},
          {"collision", s.collision}, {"cone", s.cone}};
}

// what resume keeps of progress.csv, its first `bytes`, checked before anything is cut: a
// regular file holding whole lines (LF, no CR) of the header's width, one per iteration the
// checkpoint has done; returns the header line (its line break included), throws a one-line
// reason otherwise
std::string check_kept_progress(const fs::path& progress, std::uintmax_t bytes, int iterations) {
  const std::string name = progress.string();
  std::ifstream in(progress, std::ios::binary);
  std::string kept(bytes, '\0');
  if (!fs::is_regular_file(progress) ||
      !in.read(kept.data(), static_cast<std::streamsize>(bytes))) {
    throw std::runtime_error(name + " is shorter than its checkpoint says");
  }
  if (kept.empty() || kept.back() != '\n') {
    throw std::runtime_error(name + " does not end a line at byte " + std::to_string(bytes) +
                             ", where its checkpoint says: not resumed, nothing changed");
  }
  if (kept.find('\r') != std::string::npos) {
    throw std::runtime_error(name + " has CR line ends (edited elsewhere?): not resumed, " +
                             "nothing changed");
  }
  std::size_t fields = 0, line = 0, rows = 0;
  for (std::size_t at = 0; at < kept.size(); ++line) {
    const std::size_t end = kept.find('\n', at);
    const std::size_t n = std::count(kept.begin() + at, kept.begin() + end, ',') + 1;
    if (line == 0) fields = n;
    if (n != fields) {
      throw std::runtime_error(name + " line " + std::to_string(line + 1) + " has " +
                               std::to_string(n) + " fields, its header " + std::to_string(fields) +
                               ": not resumed, nothing changed");
    }
    rows += line > 0;
    at = end + 1;
  }
  if (rows != static_cast<std::size_t>(iterations)) {
    throw std::runtime_error(name + " holds " + std::to_string(rows) +
                             " iterations before its checkpoint's byte, the checkpoint " +
                             std::to_string(iterations) + ": not resumed, nothing changed");
  }
  return kept.substr(0, kept.find('\n') + 1);
}

nlohmann::json number_or_null(double x) {
  return std::isnan(x) ? nlohmann::json() : nlohmann::json(x);
}

// progress.csv's header: run_folder.h's columns, then the standard QD metrics'
// (hexapod_qd_metrics.h)
const std::string& progress_header_with_qd_metrics() {
  static const std::string h = [] {
    std::string line = progress_header();
    line.pop_back();
    for (const char* c : kQdMetricColumns) line += std::string(",") + c;
    return line + "\n";
  }();
  return h;
}

// summary.json's "qd_metrics": the definitions and the final archive's values on each grid
nlohmann::json qd_metrics_json(TaskKind task, const ArchiveQdMetrics& m) {
  nlohmann::json grids;
  for (HandCodedSpace space : {HandCodedSpace::kDutyFactor, HandCodedSpace::kBodyOrientation}) {
    const QdMetrics& g = m.on(space);
    grids[space_name(space)] = {{"cells", g.cells},
                                {"filled_cells", g.filled_cells},
                                {"coverage", g.coverage},
                                {"qd_score", g.qd_score},
                                {"norm_qd_score", g.norm_qd_score}};
  }
  return {{"definition",
           "pyribs ArchiveStats and QDax default_qd_metrics on a stated grid: each elite goes to "
           "its cell, a cell keeps its best fitness; qd_score = sum over filled cells of (best "
           "fitness - offset); coverage = 100 * filled_cells / cells (%); norm_qd_score = "
           "qd_score / cells; max_fitness and mean_fitness over every elite"},
          {"fitness", qd_fitness_description(task)},
          {"offset", qd_score_offset(task)},
          {"offset_reason", qd_offset_description(task)},
          {"grid",
           "the hand-coded Duty-Factor and Body-Orientation spaces (tasks/hexapod/"
           "hand_coded_grids.h): six coordinates in [0, 1], each to the nearest of 5 levels, "
           "5^6 = 15625 cells"},
          {"elites", m.duty_factor.elites},
          {"max_fitness", number_or_null(m.duty_factor.max_fitness)},
          {"mean_fitness", number_or_null(m.duty_factor.mean_fitness)},
          {"grids", grids}};
}

// MuJoCo: local threads or MPI workers (make_evaluator.h); DART: local threads only, since the
// workers' evaluator is MuJoCo's
std::unique_ptr<Evaluator> make_run_evaluator(const RunConfig& c, const mjModel* m) {
  if (!c.on_dart()) return make_evaluator(m, c.model, c.threads);
  if (mpi_has_workers()) {
    throw std::runtime_error(
        "engine 'dart' runs on one process's threads (MPI workers simulate with MuJoCo): start it "
        "without mpirun");
  }
  return std::make_unique<DartEvaluator>(m, make_dart_model(m, c.dart_options()), c.threads);
}

}  // namespace

Experiment::Experiment(RunConfig config, std::string dir)
    : config_(std::move(config)),
      folder_(std::move(dir)),
      variant_(config_.variant_kind()),
      qd_task_(make_qd_task(config_.task_kind())) {
  config_.validate();
  if (config_.model.empty()) config_.model = default_model_path();
  model_ = load_model(config_.model);
  evaluator_ = make_run_evaluator(config_, model_.get());

  // the task's fitness for the variants that have one; the hand-coded descriptor for HC
  FitnessFunction fitness = variant_has_fitness(variant_) ? qd_task_.fitness : FitnessFunction{};
  DescriptorFunction descriptor = variant_traits(variant_).descriptor == DescriptorKind::kHandCoded
                                      ? qd_task_.descriptor
                                      : DescriptorFunction{};
  scorer_ = std::make_unique<HexapodScorer>(*evaluator_, fitness, descriptor);

  Rng init(mix_seed(config_.seed ^ 0xae));  // the encoder's own initialisation stream
  parts_ = make_variant(config_.variant_config(), init);
  task_ = make_downstream_task(config_.task_kind());
  loop_ = make_variant_loop(parts_, *scorer_, *task_);
  session_start_ = now_s();
}

Experiment::~Experiment() = default;

void Experiment::start() {
  folder_.write(RunFolder::kConfig, config_.to_json().dump(2) + "\n");
  folder_.write(RunFolder::kProgress, progress_header_with_qd_metrics());
}

void Experiment::resume() {
  const fs::path ckpt = folder_.checkpoint();
  const fs::path progress = folder_.progress();
  if (!fs::exists(ckpt)) {
    // killed before the first checkpoint: start over with the saved config
    folder_.write(RunFolder::kProgress, progress_header_with_qd_metrics());
    return;
  }
  CheckpointData d = decode_checkpoint(read_file(ckpt.string()), ckpt.string());
  // every parameter but the thread count, which never changes results, must agree
  nlohmann::json saved = nlohmann::json::parse(d.config_json), current = config_.to_json();
  complete_earlier_run_config(saved);
  saved.erase("threads");
  current.erase("threads");
  if (saved != current) {
    // name the first key that differs: an earlier build's run lacks robot_revision
    std::string key;
    for (const auto& [k, v] : current.items()) {
      if (!saved.contains(k) || saved[k] != v) {
        key = k;
        break;
      }
    }
    for (const auto& [k, v] : saved.items()) {
      if (key.empty() && !current.contains(k)) key = k;
    }
    const std::string was = saved.contains(key) ? saved[key].dump() : "absent";
    const std::string now = current.contains(key) ? current[key].dump() : "absent";
    throw std::runtime_error(ckpt.string() + " belongs to another configuration (" + key + ": " +
                             was + " in the checkpoint, " + now + " now)");
  }
  loop_->restore(d.counters);
  loop_->rng().set_state(d.rng_state);
  loop_->archive().restore(std::move(d.elites), std::move(d.descriptors));
  loop_->archive().set_threshold(d.threshold);
  parts_.buffer->restore(std::move(d.buffer_members), std::move(d.buffer_descriptors),
                         d.buffer_next);
  if (parts_.learned) {
    parts_.learned->set_ready(d.encoder_trained);
    if (d.encoder) parts_.encoder->set_state(std::move(*d.encoder));
  }
  task_score_ = d.task_score;
  container_score_ = d.container_score;
  wall_before_ = d.wall_s;
  evaluation_s_ = d.evaluation_s;

  // progress.csv back to what the checkpoint had seen, once what it keeps is checked
  const std::string header =
      check_kept_progress(progress, d.progress_bytes, loop_->next_iteration());
  fs::resize_file(progress, d.progress_bytes);
  // a run begun by a ruda without the QD metrics' columns goes on without them
  progress_has_qd_metrics_ = header != progress_header();
}

void Experiment::checkpoint() {
  CheckpointData d;
  d.config_json = config_.to_json().dump();
  d.counters = loop_->counters();
  d.rng_state = loop_->rng().state();
  d.threshold = loop_->archive().threshold();
  d.elites = loop_->archive().elites();
  d.descriptors = loop_->archive().descriptors();
  d.buffer_next = parts_.buffer->next();
  d.buffer_members = parts_.buffer->members();
  d.buffer_descriptors = parts_.buffer->descriptors();
  if (parts_.learned) {
    d.encoder_trained = parts_.learned->ready();
    d.encoder = parts_.encoder->state();
  }
  d.progress_bytes = fs::file_size(folder_.progress());
  d.task_score = task_score_;
  d.container_score = container_score_;
  d.wall_s = wall_before_ + (now_s() - session_start_);
  d.evaluation_s = evaluation_s_;
  folder_.write(RunFolder::kCheckpoint, encode_checkpoint(d));
}

void Experiment::append_progress(const IterationStats& s, bool scored) {
  std::string row =
      std::to_string(s.iteration) + "," + std::to_string(s.archive_size) + "," +
      csv_number(s.threshold) + "," + std::to_string(s.evaluated) + "," +
      std::to_string(s.invalid) + "," + std::to_string(s.added) + "," + std::to_string(s.replaced) +
      "," + std::to_string(s.rejected) + "," + csv_number(s.offspring_novelty_mean) + "," +
      csv_number(s.offspring_novelty_max) + "," + csv_number(s.fitness_mean) + "," +
      csv_number(s.fitness_max) + "," + std::to_string(s.encoder_updated ? 1 : 0) + "," +
      csv_number(s.encoder_updated ? s.training.train_loss : NAN) + "," +
      csv_number(s.encoder_updated ? s.training.validation_loss : NAN) + "," +
      (s.encoder_updated ? std::to_string(s.training.epochs) : "") + "," +
      std::to_string(s.refilled ? 1 : 0) + "," + std::to_string(s.lost_at_refill) + "," +
      (s.relevant >= 0 ? std::to_string(s.relevant) : "") + "," +
      std::to_string(parts_.buffer->size()) + "," + csv_number(scored ? task_score_ : NAN) + "," +
      csv_number(scored ? container_score_ : NAN) + "," + csv_number(s.evals_per_s) + "," +
      csv_number(s.seconds) + "," + csv_number(s.evaluation_seconds) + "," +
      csv_number(s.archive_seconds) + "," + csv_number(s.encoder_seconds);
  if (progress_has_qd_metrics_) {
    // appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
    for (double v :
         qd_metric_values(archive_qd_metrics(qd_task_.kind, loop_->archive().elites()))) {
      row += ',';
      row += csv_number(v);
    }
  }
  row += "\n";
  // one write per line: a reader (or a kill) never sees a partial row in the middle of the file
  std::ofstream out(folder_.progress(), std::ios::app | std::ios::binary);
  out << row;
  out.flush();
  if (!out) throw std::runtime_error("cannot append to " + folder_.progress().string());
}

bool Experiment::run(const std::function<void(const RunProgress&)>& on_iteration,
                     const std::atomic<bool>* stop) {
  double last_checkpoint = now_s();
  while (loop_->next_iteration() < config_.iterations) {
    IterationStats s = loop_->step();
    evaluation_s_ += s.evaluation_seconds;
    const bool last = s.iteration + 1 == config_.iterations;
    const bool scored = s.iteration % config_.task_period == 0 || last;
    if (scored) {
      task_score_ = task_->task_score(loop_->archive());
      container_score_ = task_->container_score(loop_->archive());
    }
    append_progress(s, scored);
    if (on_iteration) {
      on_iteration({&s, config_.iterations, task_score_, container_score_,
                    wall_before_ + now_s() - session_start_});
    }
    const bool interrupted = stop && stop->load();
    if (interrupted || (s.iteration + 1) % config_.checkpoint_iterations == 0 ||
        now_s() - last_checkpoint > 60 * config_.checkpoint_minutes) {
      checkpoint();
      last_checkpoint = now_s();
    }
    if (interrupted && !last) return false;
  }
  finish();
  return true;
}

void Experiment::finish() {
  checkpoint();
  write_archive_folder(folder_.path().string(), loop_->archive(),
                       variant_uses_relevance(variant_) ? parts_.buffer.get() : nullptr);
  const double wall = wall_before_ + now_s() - session_start_;
  nlohmann::json summary = {
      {"task", config_.task},
      {"variant", config_.variant},
      {"seed", config_.seed},
      {"engine", config_.engine},
      {"iterations", loop_->next_iteration()},
      {"task_score", number_or_null(task_score_)},
      {"container_score", number_or_null(container_score_)},
      {"archive_size", loop_->archive().size()},
      {"threshold", loop_->archive().threshold()},
      {"buffer_size", parts_.buffer->size()},
      {"evaluations", loop_->evaluations()},
      {"invalid_evaluations", loop_->invalid_evaluations()},
      {"evals_per_s", loop_->evaluations() / std::max(wall, 1e-9)},
      {"simulation_evals_per_s", loop_->evaluations() / std::max(evaluation_s_, 1e-9)},
      {"wall_s", wall},
      {"threads", evaluator_->concurrency()},
      {"mpi_ranks", mpi_world().size},
      {"ruda_version", RUDA_VERSION},
      {"mujoco_version", mujoco_version()},
      // what the engine made of the robot: its revision and the leg the model chose
      {"robot",
       {{"revision", kRobotRevision},
        {"leg_joint_signs", find_hexapod_layout(model_.get()).joint_sign}}},
      {"servo", config_.engine == "dart" ? nlohmann::json{{"engine", "dart"}}
                                         : servo_solver_json(model_.get())},
      {"build", build_json()},
      {"qd_metrics", qd_metrics_json(qd_task_.kind,
                                     archive_qd_metrics(qd_task_.kind, loop_->archive().elites()))},
  };
  if (config_.navigation_resimulate && config_.task_kind() == TaskKind::kNavigation) {
    const auto& nav = static_cast<const NavigationTask&>(*task_);
    ResimulationReport r = resimulate_navigation(nav, loop_->archive(), model_.get());
    summary["task_score_resimulated"] = r.task_score;
    summary["resimulated_actions"] = r.actions;
    summary["resimulated_goals_reached"] = r.reached;
    summary["resimulated_invalid_actions"] = r.invalid_actions;
    summary["navigation_prediction_error_mean_m"] = r.prediction_error_mean;
    summary["navigation_prediction_error_max_m"] = r.prediction_error_max;
  }
  folder_.write(RunFolder::kSummary, summary.dump(2) + "\n");
}

std::string default_run_folder(const RunConfig& c) {
  return timestamped_folder(c.task + "-" + c.variant + "-s" + std::to_string(c.seed));
}

}  // namespace ruda
