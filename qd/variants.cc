#include "qd/variants.h"

#include <stdexcept>

#include "engine/util/enum_names.h"
#include "qd/descriptor_normalisation.h"

namespace ruda {
namespace {

const EnumNames<Variant, 5> kVariantNames = {{{Variant::kRuda, "ruda"},
                                              {Variant::kAurora, "aurora"},
                                              {Variant::kRmes, "rmes"},
                                              {Variant::kMes, "mes"},
                                              {Variant::kHc, "hc"}}};

std::unique_ptr<DescriptorSource> raw_source(const VariantConfig& c, Rng& encoder_init,
                                             VariantParts& parts) {
  switch (variant_traits(c.variant).descriptor) {
    case DescriptorKind::kLearned: {
      auto encoder = std::make_unique<ConvAutoEncoder>(c.encoder, encoder_init);
      parts.encoder = encoder.get();
      auto learned = std::make_unique<LearnedDescriptors>(std::move(encoder));
      parts.learned = learned.get();
      return learned;
    }
    case DescriptorKind::kMeanStreams:
      if (c.streams <= 0 || c.samples <= 0)
        throw std::invalid_argument("a mean-stream variant needs the observation's shape");
      return std::make_unique<MeanStreamDescriptors>(c.streams, c.samples);
    case DescriptorKind::kHandCoded:
      if (c.hand_coded_dimension <= 0)
        throw std::invalid_argument("HC needs the task's hand-coded descriptor dimension");
      return std::make_unique<HandCodedDescriptors>(c.hand_coded_dimension);
  }
  throw std::invalid_argument("unknown variant");
}

}  // namespace

Variant parse_variant(const std::string& name) {
  return parse_enum(kVariantNames, name, "variant");
}

const char* variant_name(Variant v) { return enum_name(kVariantNames, v); }

std::vector<std::string> variant_names() { return enum_name_list(kVariantNames); }

VariantTraits variant_traits(Variant v) {
  switch (v) {
    case Variant::kRuda:
      return {DescriptorKind::kLearned, false, true};
    case Variant::kAurora:
      return {DescriptorKind::kLearned, true, false};
    case Variant::kRmes:
      return {DescriptorKind::kMeanStreams, false, true};
    case Variant::kMes:
      return {DescriptorKind::kMeanStreams, true, false};
    case Variant::kHc:
      return {DescriptorKind::kHandCoded, true, false};
  }
  throw std::invalid_argument("unknown variant");
}

bool variant_has_fitness(Variant v) { return variant_traits(v).fitness; }
bool variant_uses_relevance(Variant v) { return variant_traits(v).relevance; }
bool variant_learns(Variant v) { return variant_traits(v).descriptor == DescriptorKind::kLearned; }

VariantParts make_variant(const VariantConfig& c, Rng& encoder_init) {
  VariantParts parts;
  parts.variant = c.variant;
  parts.source = raw_source(c, encoder_init, parts);
  const bool normalised =
      c.normalise_descriptors && variant_traits(c.variant).descriptor != DescriptorKind::kHandCoded;
  if (normalised) parts.source = std::make_unique<NormalisedDescriptors>(std::move(parts.source));
  parts.buffer = std::make_unique<RelevanceBuffer>(static_cast<std::size_t>(c.buffer_size));
  if (variant_uses_relevance(c.variant)) {
    parts.metric = std::make_unique<RelevanceMetric>(*parts.buffer, c.relevance_k);
  } else {
    parts.metric = std::make_unique<EuclideanMetric>();
  }
  parts.loop = c.loop;
  // raw latents change scale at every encoder update, so the threshold follows them; z-scored
  // ones keep their scale, and the lab's runs do not rescale them (docs/qd-core.md)
  parts.loop.rescale_threshold_at_encoder_update = !c.normalise_descriptors;
  parts.task_period = c.task_period;
  return parts;
}

std::unique_ptr<QdLoop> make_variant_loop(VariantParts& parts, Scorer& scorer,
                                          const TaskSolver& solver) {
  auto loop = std::make_unique<QdLoop>(parts.loop, scorer, *parts.source, *parts.metric);
  if (variant_uses_relevance(parts.variant))
    loop->use_relevance(solver, *parts.buffer, parts.task_period);
  return loop;
}

}  // namespace ruda
