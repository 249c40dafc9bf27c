#include "engine/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/random_genomes.h"

namespace ruda {
namespace {

TEST(ControllerTest, HasThreeHundredEightParameters) {
  EXPECT_EQ(kGenomeSize, 308);
  EXPECT_EQ(random_genome(0, 0).size(), 308u);
}

TEST(ControllerTest, ZeroGenomeGivesMidRangeTargets) {
  Genome g(kGenomeSize, 0.0);
  ControllerInputs in;
  in.fill(0.7);
  for (double y : controller_forward(g, in)) EXPECT_EQ(y, 0.0);
}

TEST(ControllerTest, MatchesHandComputedNetwork) {
  // one path: input 3 -> hidden 2 -> output 5, plus the biases of hidden 2 and output 5
  Genome g(kGenomeSize, 0.0);
  g[2 * 24 + 3] = 0.5;       // W1[2][3]
  g[192 + 2] = -0.25;        // b1[2]
  g[200 + 5 * 8 + 2] = 0.8;  // W2[5][2]
  g[296 + 5] = 0.1;          // b2[5]
  ControllerInputs in{};
  in[3] = 0.6;
  ControllerOutputs y = controller_forward(g, in);
  const double hidden = std::tanh(0.5 * 0.6 - 0.25);
  EXPECT_DOUBLE_EQ(y[5], std::tanh(0.8 * hidden + 0.1));
  for (int o = 0; o < kControllerOutputs; ++o) {
    if (o != 5) {
      EXPECT_EQ(y[o], 0.0) << "output " << o;
    }
  }
}

TEST(ControllerTest, OutputsStayWithinBoundsForExtremeGenomesAndInputs) {
  for (double w : {kGenomeLower, kGenomeUpper, 1e6, -1e6}) {
    Genome g(kGenomeSize, w);
    ControllerInputs in;
    in.fill(w > 0 ? 1.0 : -1.0);
    for (double y : controller_forward(g, in)) {
      EXPECT_GE(y, -1.0);
      EXPECT_LE(y, 1.0);
    }
  }
  for (int i = 0; i < 50; ++i) {
    Genome g = random_genome(7, i);
    ControllerInputs in;
    for (int k = 0; k < kControllerInputs; ++k) in[k] = std::sin(i * 31 + k);
    for (double y : controller_forward(g, in)) {
      EXPECT_GT(y, -1.0);
      EXPECT_LT(y, 1.0);
    }
  }
}

TEST(ControllerTest, RandomGenomesAreWithinBoundsAndReproducible) {
  Genome a = random_genome(42, 3), b = random_genome(42, 3), c = random_genome(42, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (double v : a) {
    EXPECT_GE(v, kGenomeLower);
    EXPECT_LT(v, kGenomeUpper);
  }
}

TEST(ControllerTest, RejectsGenomesOfWrongLengthWithNaNOrOutOfBounds) {
  std::string why;
  EXPECT_FALSE(genome_is_valid(Genome(307, 0.0), &why));
  EXPECT_EQ(why, "genome has 307 values, expected 308");
  Genome g(kGenomeSize, 0.0);
  g[11] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(genome_is_valid(g, &why));
  EXPECT_EQ(why, "genome value 11 is not finite");
  g[11] = 1e300;
  EXPECT_FALSE(genome_is_valid(g, &why));
  EXPECT_EQ(why, "genome value 11 is 1e+300, outside the bounds [-1, 1]");
  g[11] = -1.0000001;
  EXPECT_FALSE(genome_is_valid(g, &why));
  g[11] = 0.3;
  g[0] = kGenomeLower;
  g[1] = kGenomeUpper;
  EXPECT_TRUE(genome_is_valid(g, &why));
}

}  // namespace
}  // namespace ruda
