#include "tasks/run/run_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "engine/controller.h"
#include "engine/evaluation.h"
#include "engine/json_text.h"
#include "engine/util/enum_names.h"
#include "engine/util/file_read.h"

namespace ruda {
namespace {

const EnumNames<EarlyStopping, 2> kEarlyStoppingNames = {
    {{EarlyStopping::kRisingWindow, "window"}, {EarlyStopping::kPatience, "patience"}}};

using nlohmann::json;

// one configurable field: how to read it from JSON, write it, and its range
struct Field {
  const char* name;
  std::function<void(RunConfig&, const json&, const std::string&)> read;
  std::function<json(const RunConfig&)> write;
};

std::string where(const std::string& source, const char* key) { return source + ": '" + key + "'"; }

template <typename T>
Field integer(const char* name, T RunConfig::*member, long long lo, long long hi) {
  return {name,
          [=](RunConfig& c, const json& v, const std::string& src) {
            if (!v.is_number_integer()) {
              throw std::invalid_argument(where(src, name) + " must be an integer");
            }
            const long long x = v.get<long long>();
            if (x < lo || x > hi) {
              throw std::invalid_argument(where(src, name) + " must be in [" + std::to_string(lo) +
                                          ", " + std::to_string(hi) + "], got " +
                                          std::to_string(x));
            }
            c.*member = static_cast<T>(x);
          },
          [=](const RunConfig& c) { return json(c.*member); }};
}

Field unsigned_integer(const char* name, std::uint64_t RunConfig::*member) {
  return {name,
          [=](RunConfig& c, const json& v, const std::string& src) {
            if (!v.is_number_unsigned()) {
              throw std::invalid_argument(where(src, name) + " must be a non-negative integer");
            }
            c.*member = v.get<std::uint64_t>();
          },
          [=](const RunConfig& c) { return json(c.*member); }};
}

// lo_open / hi_open: the bound itself is excluded
Field real(const char* name, double RunConfig::*member, double lo, double hi, bool lo_open = false,
           bool hi_open = false) {
  return {name,
          [=](RunConfig& c, const json& v, const std::string& src) {
            if (!v.is_number()) throw std::invalid_argument(where(src, name) + " must be a number");
            const double x = v.get<double>();
            const bool ok =
                std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
            if (!ok) {
              std::ostringstream msg;
              msg << where(src, name) << " must be in " << (lo_open ? "(" : "[") << lo << ", " << hi
                  << (hi_open ? ")" : "]") << ", got " << x;
              throw std::invalid_argument(msg.str());
            }
            c.*member = x;
          },
          [=](const RunConfig& c) { return json(c.*member); }};
}

Field text(const char* name, std::string RunConfig::*member,
           std::function<void(const std::string&)> check = {}) {
  return {name,
          [=](RunConfig& c, const json& v, const std::string& src) {
            if (!v.is_string()) throw std::invalid_argument(where(src, name) + " must be a string");
            try {
              if (check) check(v.get<std::string>());
            } catch (const std::invalid_argument& e) {
              throw std::invalid_argument(where(src, name) + ": " + e.what());
            }
            c.*member = v.get<std::string>();
          },
          [=](const RunConfig& c) { return json(c.*member); }};
}

Field boolean(const char* name, bool RunConfig::*member) {
  return {name,
          [=](RunConfig& c, const json& v, const std::string& src) {
            if (!v.is_boolean())
              throw std::invalid_argument(where(src, name) + " must be true or false");
            c.*member = v.get<bool>();
          },
          [=](const RunConfig& c) { return json(c.*member); }};
}

const std::vector<Field>& fields() {
  constexpr long long kBig = 1'000'000'000;
  static const std::vector<Field> f = {
      text("task", &RunConfig::task, [](const std::string& s) { parse_task(s); }),
      text("variant", &RunConfig::variant, [](const std::string& s) { parse_variant(s); }),
      integer("iterations", &RunConfig::iterations, 1, kBig),
      unsigned_integer("seed", &RunConfig::seed),
      integer("threads", &RunConfig::threads, 0, 1024),
      text("model", &RunConfig::model),
      text("engine", &RunConfig::engine, [](const std::string& s) { check_engine_name(s); }),
      text("dart_collision", &RunConfig::dart_collision,
           [](const std::string& s) { check_dart_collision(s); }),
      text("dart_floor", &RunConfig::dart_floor, [](const std::string& s) { check_dart_floor(s); }),
      integer("robot_revision", &RunConfig::robot_revision, kRobotRevision, kRobotRevision),
      integer("batch_size", &RunConfig::batch_size, 1, 1'000'000),
      integer("initial_batches", &RunConfig::initial_batches, 1, 1000),
      integer("target_size", &RunConfig::target_size, 0, 10'000'000),
      real("target_scale", &RunConfig::target_scale, 0, 1, true),
      real("alpha", &RunConfig::alpha, 0, 1, true),
      integer("refill_period", &RunConfig::refill_period, 1, kBig),
      real("epsilon", &RunConfig::epsilon, 0, 1, true, true),
      integer("novelty_k", &RunConfig::novelty_k, 1, 10000),
      real("mutation_eta", &RunConfig::mutation_eta, 0, 1e6, true),
      real("mutation_rate", &RunConfig::mutation_rate, 0, 1),
      boolean("normalise_descriptors", &RunConfig::normalise_descriptors),
      integer("buffer_size", &RunConfig::buffer_size, 1, 1'000'000),
      integer("relevance_k", &RunConfig::relevance_k, 1, 10000),
      integer("task_period", &RunConfig::task_period, 1, kBig),
      integer("latent_dimension", &RunConfig::latent_dimension, 1, 540),
      real("learning_rate", &RunConfig::learning_rate, 0, 1, true),
      integer("encoder_batch_size", &RunConfig::encoder_batch_size, 1, 1'000'000),
      integer("encoder_max_epochs", &RunConfig::encoder_max_epochs, 1, 1'000'000),
      text("encoder_stopping", &RunConfig::encoder_stopping,
           [](const std::string& s) { parse_early_stopping(s); }),
      integer("encoder_window", &RunConfig::encoder_window, 1, 100000),
      integer("encoder_patience", &RunConfig::encoder_patience, 1, 100000),
      boolean("encoder_reset_adam", &RunConfig::encoder_reset_adam),
      integer("encoder_max_rows", &RunConfig::encoder_max_rows, 2, 10'000'000),
      integer("encoder_first_gap", &RunConfig::encoder_first_gap, 1, kBig),
      boolean("navigation_resimulate", &RunConfig::navigation_resimulate),
      integer("checkpoint_iterations", &RunConfig::checkpoint_iterations, 1, kBig),
      real("checkpoint_minutes", &RunConfig::checkpoint_minutes, 0, 1e6, true),
  };
  return f;
}

}  // namespace

EarlyStopping parse_early_stopping(const std::string& name) {
  return parse_enum(kEarlyStoppingNames, name, "early stopping");
}

const char* early_stopping_name(EarlyStopping stopping) {
  return enum_name(kEarlyStoppingNames, stopping);
}

const VariantConfig& qd_defaults() {
  static const VariantConfig defaults;
  return defaults;
}

std::vector<std::string> engine_names() { return {"mujoco", "dart"}; }

void check_engine_name(const std::string& name) {
  const std::vector<std::string> names = engine_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw std::invalid_argument("unknown engine '" + name + "' (" + names[0] + " or " + names[1] +
                                ")");
  }
}

void RunConfig::apply_json(const json& j, const std::string& source) {
  if (!j.is_object()) throw std::invalid_argument(source + ": expected a JSON object");
  for (const auto& [key, value] : j.items()) {
    const Field* field = nullptr;
    for (const auto& f : fields()) {
      if (key == f.name) field = &f;
    }
    if (!field) throw std::invalid_argument(source + ": unknown key '" + key + "'");
    field->read(*this, value, source);
  }
}

void RunConfig::validate() const {
  RunConfig(*this).apply_json(to_json(), "configuration");
  if (on_dart() && navigation_resimulate) {
    throw std::invalid_argument(
        "configuration: 'navigation_resimulate' re-simulates with MuJoCo; it cannot check a DART "
        "run");
  }
}

json RunConfig::to_json() const {
  json j = json::object();
  for (const auto& f : fields()) j[f.name] = f.write(*this);
  return j;
}

std::size_t RunConfig::resolved_target() const {
  if (target_size > 0) return static_cast<std::size_t>(target_size);
  const double scaled = std::round(target_scale * make_qd_task(task_kind()).default_target);
  return static_cast<std::size_t>(std::max(1.0, scaled));
}

VariantConfig RunConfig::variant_config() const {
  VariantConfig v;
  v.variant = variant_kind();
  LoopConfig& c = v.loop;
  c.batch_size = batch_size;
  c.initial_batches = initial_batches;
  c.genome_size = kGenomeSize;
  c.encoder_first_gap = encoder_first_gap;
  c.archive = {epsilon, novelty_k};
  c.size_control = {resolved_target(), alpha, refill_period};
  c.mutation = {mutation_eta, mutation_rate, kGenomeLower, kGenomeUpper};
  c.seed = seed;
  AutoEncoderConfig& ae = v.encoder;
  ae.shape.latent = latent_dimension;
  ae.learning_rate = learning_rate;
  ae.batch_size = encoder_batch_size;
  ae.max_epochs = encoder_max_epochs;
  ae.stopping = parse_early_stopping(encoder_stopping);
  ae.window = encoder_window;
  ae.patience = encoder_patience;
  ae.reset_optimiser = encoder_reset_adam;
  ae.max_rows = encoder_max_rows;
  ae.threads = threads;
  v.normalise_descriptors = normalise_descriptors;
  v.buffer_size = buffer_size;
  v.relevance_k = relevance_k;
  v.task_period = task_period;
  v.hand_coded_dimension = make_qd_task(task_kind()).descriptor_dimension;
  v.streams = kStreams;
  v.samples = kSamples;
  return v;
}

void read_config_file(const std::string& path, RunConfig& config) {
  parse_config_text(read_file(path, "config file", kMaxTextFileBytes), path, config);
}

void complete_earlier_run_config(json& j) {
  if (!j.is_object() || j.contains("dart_floor")) return;
  const bool dart = j.contains("engine") && j["engine"] == "dart";
  j["dart_floor"] = dart ? "plane" : kDefaultDartFloor;
}

void read_run_config_file(const std::string& path, RunConfig& config) {
  json j = parse_json_unique_keys(read_file(path, "config file", kMaxTextFileBytes), path);
  complete_earlier_run_config(j);
  config.apply_json(j, path);
}

int config_file_robot_revision(const std::string& path) {
  const json j = parse_json_unique_keys(read_file(path, "config file", kMaxTextFileBytes), path);
  if (!j.is_object() || !j.contains("robot_revision")) return 1;
  if (!j["robot_revision"].is_number_integer()) {
    throw std::invalid_argument(path + ": robot_revision must be an integer");
  }
  return j["robot_revision"].get<int>();
}

void parse_config_text(const std::string& text, const std::string& source, RunConfig& config) {
  config.apply_json(parse_json_unique_keys(text, source), source);
}

}  // namespace ruda
