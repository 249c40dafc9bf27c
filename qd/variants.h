// The paper's five algorithms (its Table 3) as one vocabulary of the QD core: which parts each
// variant has, and one factory that assembles them from a configuration. The experiment, the QD
// benchmark and the Python module name and build variants here; the task supplies only what it
// alone knows (its fitness, hand-coded descriptor and task solver).
//
//   variant  descriptor                 fitness  relevance (task solver, buffer, metric)
//   RUDA     learned (auto-encoder)     -        yes
//   AURORA   learned (auto-encoder)     task's   -
//   R-MeS    mean of each sensor stream -        yes
//   MeS      mean of each sensor stream task's   -
//   HC       the task's hand-coded one  task's   -
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "qd/descriptor_source.h"
#include "qd/distance_metric.h"
#include "qd/nn/conv_autoencoder.h"
#include "qd/qd_loop.h"
#include "qd/relevance.h"
#include "qd/task_solver.h"

namespace ruda {

enum class Variant { kRuda, kAurora, kRmes, kMes, kHc };

// "ruda", "aurora", "rmes", "mes" or "hc"; throws std::invalid_argument naming them otherwise
Variant parse_variant(const std::string& name);
const char* variant_name(Variant v);
// every variant's name, in the paper's order: ruda, aurora, rmes, mes, hc
std::vector<std::string> variant_names();

enum class DescriptorKind { kLearned, kMeanStreams, kHandCoded };

struct VariantTraits {
  DescriptorKind descriptor;
  bool fitness;    // the task's fitness decides between neighbours; without it, novelty alone
  bool relevance;  // a task solver fills a buffer that stretches the archive's distances
};
VariantTraits variant_traits(Variant v);
bool variant_has_fitness(Variant v);     // aurora, mes, hc
bool variant_uses_relevance(Variant v);  // ruda, rmes
bool variant_learns(Variant v);          // ruda, aurora

// every setting of a variant's parts, with the paper's defaults (the run configuration's
// defaults are these: tasks/run/run_config.h)
struct VariantConfig {
  Variant variant = Variant::kRuda;
  LoopConfig loop;            // batch, archive, size control, mutation, seed
  AutoEncoderConfig encoder;  // RUDA and AURORA
  // z-score learned and mean-stream descriptors over the container, as the lab's AURORA code
  // does (descriptor_normalisation.h); HC's hand-coded descriptors never are (nor the lab's)
  bool normalise_descriptors = true;
  int buffer_size = 200;  // RUDA and R-MeS: the relevance buffer's capacity
  int relevance_k = 15;   // nearest buffer members in a relevance score
  int task_period = 10;   // iterations between task-solver calls
  // what the task and the engine give: HC's descriptor size, MeS's observation shape
  int hand_coded_dimension = 0;
  int streams = 0, samples = 0;
};

// a variant's parts, owned together (the metric refers to the buffer, the loop to all)
struct VariantParts {
  Variant variant = Variant::kRuda;
  std::unique_ptr<DescriptorSource> source;
  LearnedDescriptors* learned = nullptr;    // within source, for RUDA and AURORA (checkpoints)
  ConvAutoEncoder* encoder = nullptr;       // learned's encoder
  std::unique_ptr<RelevanceBuffer> buffer;  // every variant's; only RUDA and R-MeS fill it
  std::unique_ptr<Metric> metric;           // relevance to the buffer, or Euclidean
  LoopConfig loop;  // config.loop with the settings the variant's parts decide
  int task_period = 10;
};

// the parts of config.variant; the encoder's weights are drawn from encoder_init
VariantParts make_variant(const VariantConfig& config, Rng& encoder_init);

// the QD loop over parts, which must outlive it with scorer and solver; solver is called every
// task_period iterations for the variants with relevance, never for the others
std::unique_ptr<QdLoop> make_variant_loop(VariantParts& parts, Scorer& scorer,
                                          const TaskSolver& solver);

}  // namespace ruda
