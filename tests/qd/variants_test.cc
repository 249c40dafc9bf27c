#include "qd/variants.h"

#include <gtest/gtest.h>

#include "qd/descriptor_normalisation.h"

namespace ruda {
namespace {

VariantConfig small(Variant v) {
  VariantConfig c;
  c.variant = v;
  c.encoder.shape.filters = 4;  // the parts, not the network, are under test
  c.encoder.shape.hidden = 8;
  c.hand_coded_dimension = 6;
  c.streams = 18;
  c.samples = 30;
  return c;
}

TEST(VariantsTest, NamesReadBothWays) {
  for (Variant v : {Variant::kRuda, Variant::kAurora, Variant::kRmes, Variant::kMes, Variant::kHc})
    EXPECT_EQ(parse_variant(variant_name(v)), v);
  EXPECT_STREQ(variant_name(Variant::kRmes), "rmes");
  try {
    parse_variant("nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown variant 'nope' (ruda, aurora, rmes, mes or hc)");
  }
}

TEST(VariantsTest, TraitsAreThePapersTable) {
  // Table 3: descriptor, fitness, relevance
  EXPECT_FALSE(variant_has_fitness(Variant::kRuda));
  EXPECT_TRUE(variant_uses_relevance(Variant::kRuda));
  EXPECT_TRUE(variant_learns(Variant::kRuda));
  EXPECT_TRUE(variant_has_fitness(Variant::kAurora));
  EXPECT_FALSE(variant_uses_relevance(Variant::kAurora));
  EXPECT_TRUE(variant_learns(Variant::kAurora));
  EXPECT_FALSE(variant_has_fitness(Variant::kRmes));
  EXPECT_TRUE(variant_uses_relevance(Variant::kRmes));
  EXPECT_EQ(variant_traits(Variant::kRmes).descriptor, DescriptorKind::kMeanStreams);
  EXPECT_TRUE(variant_has_fitness(Variant::kMes));
  EXPECT_FALSE(variant_uses_relevance(Variant::kMes));
  EXPECT_EQ(variant_traits(Variant::kMes).descriptor, DescriptorKind::kMeanStreams);
  EXPECT_TRUE(variant_has_fitness(Variant::kHc));
  EXPECT_EQ(variant_traits(Variant::kHc).descriptor, DescriptorKind::kHandCoded);
}

TEST(VariantsTest, FactoryBuildsEachVariantsParts) {
  for (Variant v :
       {Variant::kRuda, Variant::kAurora, Variant::kRmes, Variant::kMes, Variant::kHc}) {
    SCOPED_TRACE(variant_name(v));
    Rng init(1);
    VariantParts p = make_variant(small(v), init);
    ASSERT_TRUE(p.source && p.metric && p.buffer);
    EXPECT_EQ(p.buffer->capacity(), 200u);
    EXPECT_EQ(p.source->learns(), variant_learns(v));
    EXPECT_EQ(p.learned != nullptr, variant_learns(v));
    EXPECT_EQ(p.encoder != nullptr, variant_learns(v));
    EXPECT_EQ(p.source->dimension(), v == Variant::kHc ? 6 : variant_learns(v) ? 10 : 18);
    // normalised: all but HC's hand-coded descriptors
    const bool normalised = dynamic_cast<NormalisedDescriptors*>(p.source.get()) != nullptr;
    EXPECT_EQ(normalised, v != Variant::kHc);
    // relevance: the metric stretches by the buffer (revision follows its pushes)
    const auto before = p.metric->revision();
    p.buffer->push(Individual{}, Eigen::VectorXd::Zero(p.source->dimension()));
    EXPECT_EQ(p.metric->revision() != before, variant_uses_relevance(v));
  }
}

TEST(VariantsTest, NormalisationDecidesTheThresholdRescale) {
  // z-scored latents keep their scale at encoder updates; raw ones need the threshold rescaled
  Rng init(1);
  VariantConfig c = small(Variant::kAurora);
  EXPECT_FALSE(make_variant(c, init).loop.rescale_threshold_at_encoder_update);
  c.normalise_descriptors = false;
  VariantParts raw = make_variant(c, init);
  EXPECT_TRUE(raw.loop.rescale_threshold_at_encoder_update);
  EXPECT_EQ(dynamic_cast<NormalisedDescriptors*>(raw.source.get()), nullptr);
}

TEST(VariantsTest, MissingShapesAreRefused) {
  Rng init(1);
  VariantConfig hc = small(Variant::kHc);
  hc.hand_coded_dimension = 0;
  EXPECT_THROW(make_variant(hc, init), std::invalid_argument);
  VariantConfig mes = small(Variant::kMes);
  mes.streams = 0;
  EXPECT_THROW(make_variant(mes, init), std::invalid_argument);
}

}  // namespace
}  // namespace ruda
