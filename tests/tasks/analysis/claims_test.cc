#include "tasks/analysis/claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tasks/analysis/statistics.h"
#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {
namespace {

// a finished run with the given final scores and one elite per (duty factor level, task score)
RunRecord run(const std::string& task, const std::string& variant, int seed, double task_score,
              double container_score) {
  RunRecord r;
  r.config.task = task;
  r.config.variant = variant;
  r.config.seed = static_cast<std::uint64_t>(seed);
  r.final_task_score = task_score;
  r.final_container_score = container_score;
  return r;
}

Claim forward_claim(const std::string& metric = "container_score") {
  Claim c;
  c.id = "T1";
  c.text = "ruda and rmes beat aurora";
  c.tasks = {"forward"};
  c.metrics = {parse_metric({{"name", metric}}, "test")};
  c.greater = {"ruda", "rmes"};
  c.lesser = {"aurora"};
  c.threshold = 2e-3;
  return c;
}

// eight seeds a variant; the container score is offset + seed / 100
std::vector<RunRecord> grid(const std::map<std::string, double>& offset) {
  std::vector<RunRecord> runs;
  for (const auto& [variant, o] : offset) {
    for (int seed = 1; seed <= 8; ++seed) {
      runs.push_back(run("forward", variant, seed, o, o + seed / 100.0));
    }
  }
  return runs;
}

std::string error_of(const std::string& text) {
  try {
    parse_claims(text, "c.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ClaimsTest, ThePapersClaimsAreCompiledInWithTheirThresholds) {
  std::map<std::string, const Claim*> by_id;
  for (const Claim& c : paper_claims()) by_id[c.id] = &c;
  for (const char* id :
       {"C1", "C2", "C3", "C4", "C5a", "C5b", "C6", "C7", "C8", "C9", "C10", "C11"}) {
    ASSERT_TRUE(by_id.count(id)) << id;
  }
  EXPECT_EQ(by_id["C1"]->threshold, 2e-3);
  EXPECT_EQ(by_id["C3"]->threshold, 5e-3);
  EXPECT_EQ(by_id["C6"]->threshold, 1e-2);
  EXPECT_EQ(by_id["C9"]->threshold, 1e-2);
  EXPECT_EQ(by_id["C10"]->threshold, 2e-3);
  EXPECT_EQ(by_id["C10"]->metrics[0].f_min, 1.4);
  EXPECT_FALSE(by_id["C7"]->threshold_reported);
  EXPECT_EQ(by_id["C8"]->metrics[0].fitness, EliteFitness::kOrientation);
  EXPECT_EQ(by_id["C1"]->tasks, (std::vector<std::string>{"forward", "halfroll"}));
}

TEST(ClaimsTest, MalformedClaimsAreNamed) {
  const std::string ok =
      R"("id": "X", "text": "t", "tasks": ["forward"], "metrics": [{"name": "task_score"}],
         "greater": ["ruda"], "lesser": ["aurora"], "threshold": 0.01)";
  EXPECT_EQ(error_of("{\"claims\": [{" + ok + "}]}"), "");
  EXPECT_EQ(error_of("{\"claims\": [{" + ok + ", \"colour\": 1}]}"),
            "c.json: claim X: unknown key 'colour'");
  EXPECT_EQ(error_of("{\"claims\": [{" + ok + "}, {" + ok + "}]}"),
            "c.json: claim id 'X' is repeated");
  EXPECT_NE(error_of(R"({"claims": [{"id": "Y", "text": "t", "tasks": ["walk"]}]})")
                .find("claim Y: 'tasks': unknown task 'walk'"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"claims": [{"id": "Y", "text": "t", "tasks": ["forward"],
      "metrics": [{"name": "task_score"}], "greater": ["ruda"], "lesser": ["ruda"],
      "threshold": 0.01}]})"),
            "c.json: claim Y: variant 'ruda' is both greater and lesser");
  EXPECT_EQ(error_of(R"({"claims": [{"id": "Y", "text": "t", "tasks": ["forward"],
      "metrics": [{"name": "coverage", "space": "gait"}], "greater": ["ruda"],
      "lesser": ["mes"], "threshold": 0.01}]})"),
            "c.json: claim Y: unknown space 'gait' (duty_factor or body_orientation)");
  EXPECT_EQ(error_of(R"({"claims": [{"id": "Y", "text": "t", "tasks": ["forward"],
      "metrics": [{"name": "task_score"}], "greater": ["ruda"], "lesser": ["mes"],
      "threshold": 2}]})"),
            "c.json: claim Y: 'threshold' must be in (0, 1]");
  EXPECT_NE(error_of("{\"claims\": [").find("c.json: malformed JSON"), std::string::npos);
}

TEST(ClaimsTest, SeparatedGroupsHoldReversedOnesAreContradicted) {
  const Claim c = forward_claim();
  // ruda and rmes above aurora with no overlap: each pair at the exact test's smallest p
  auto holds = check_claims({c}, grid({{"ruda", 1.0}, {"rmes", 2.0}, {"aurora", 0.0}}));
  ASSERT_EQ(holds.size(), 1u);
  EXPECT_EQ(holds[0].status, ClaimStatus::kHolds);
  EXPECT_EQ(holds[0].pairs.size(), 2u);
  EXPECT_EQ(holds[0].agreeing, 2);
  const double smallest = 2.0 / 12870;  // 2 / C(16, 8)
  EXPECT_NEAR(holds[0].p, smallest, 1e-12);
  EXPECT_NEAR(holds[0].p_adjusted, 2 * smallest, 1e-12);  // Holm over the claim's two pairs
  EXPECT_NEAR(holds[0].reachable_p, 2 * smallest, 1e-12);

  auto reversed = check_claims({c}, grid({{"ruda", -1.0}, {"rmes", -2.0}, {"aurora", 0.0}}));
  EXPECT_EQ(reversed[0].status, ClaimStatus::kContradicted);
  EXPECT_EQ(reversed[0].agreeing, 0);

  // interleaved: the medians differ a little, the test cannot tell
  auto mixed = check_claims({c}, grid({{"ruda", 0.005}, {"rmes", 0.0}, {"aurora", 0.0}}));
  EXPECT_EQ(mixed[0].status, ClaimStatus::kNotSignificant);
}

TEST(ClaimsTest, AdjustedPValuesAreHolmWithinTheClaim) {
  Claim c = forward_claim();
  c.lesser = {"aurora", "mes"};
  c.threshold = 0.05;
  std::vector<RunRecord> runs = grid({{"ruda", 0.03}, {"rmes", 0.05}, {"aurora", 0.0}});
  for (int seed = 1; seed <= 8; ++seed)
    runs.push_back(run("forward", "mes", seed, 0, seed % 3 / 10.0));
  const auto r = check_claims({c}, runs);
  std::vector<double> p;
  for (const auto& t : r[0].pairs) p.push_back(t.p);
  const auto adjusted = holm_bonferroni(p);
  ASSERT_EQ(r[0].pairs.size(), 4u);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(r[0].pairs[k].p_adjusted, adjusted[k]);
  // every pair's test is the rank-sum test of the two groups' values
  std::vector<double> ruda, aurora;
  for (const auto& run : runs) {
    if (run.config.variant == "ruda") ruda.push_back(run.final_container_score);
    if (run.config.variant == "aurora") aurora.push_back(run.final_container_score);
  }
  EXPECT_EQ(r[0].pairs[0].greater, "ruda");
  EXPECT_EQ(r[0].pairs[0].lesser, "aurora");
  EXPECT_EQ(r[0].pairs[0].p, wilcoxon_rank_sum(ruda, aurora).p);
}

TEST(ClaimsTest, AMissingGroupLeavesItsPairsOutAndSaysWhich) {
  // rmes not run: ruda > aurora is tested alone, and the claim says it is incomplete
  const auto part = check_claims({forward_claim()}, grid({{"ruda", 1.0}, {"aurora", 0.0}}));
  EXPECT_EQ(part[0].status, ClaimStatus::kHolds);
  EXPECT_FALSE(part[0].complete);
  EXPECT_EQ(part[0].missing, (std::vector<std::string>{"forward/rmes"}));
  ASSERT_EQ(part[0].pairs.size(), 1u);
  EXPECT_EQ(part[0].pairs[0].p_adjusted, part[0].pairs[0].p);  // Holm over one pair
  EXPECT_EQ(claims_json(part)[0]["complete"], false);

  // aurora not run: no pair is left, nothing is tested
  const auto none = check_claims({forward_claim()}, grid({{"ruda", 1.0}, {"rmes", 0.0}}));
  EXPECT_EQ(none[0].status, ClaimStatus::kNotTested);
  EXPECT_EQ(none[0].missing, (std::vector<std::string>{"forward/aurora"}));
  EXPECT_TRUE(std::isnan(none[0].p));
  const nlohmann::json j = claims_json(none);
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j[0]["status"], "not tested");
  EXPECT_TRUE(j[0]["p"].is_null());
  EXPECT_EQ(j[0]["id"], "T1");

  // every group run: complete
  EXPECT_TRUE(
      check_claims({forward_claim()}, grid({{"ruda", 1.0}, {"rmes", 2.0}, {"aurora", 0.0}}))[0]
          .complete);
}

TEST(ClaimsTest, ClaimsJsonCarriesEveryGroupsMedian) {
  const auto r =
      check_claims({forward_claim()}, grid({{"ruda", 1.0}, {"rmes", 2.0}, {"aurora", 0.0}}));
  const nlohmann::json j = claims_json(r)[0];
  for (const char* key :
       {"id", "status", "p", "p_adjusted", "threshold", "groups", "pairs", "seeds_needed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  std::map<std::string, double> medians;
  for (const auto& g : j["groups"]) medians[g["variant"]] = g["median"];
  EXPECT_NEAR(medians["ruda"], 1.045, 1e-12);  // median of 1.01 ... 1.08
  EXPECT_NEAR(medians["aurora"], 0.045, 1e-12);
  EXPECT_EQ(j["status"], "holds");
}

TEST(ClaimsTest, SeedsNeededFollowTheExactTestsSmallestP) {
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(5, 5), 2.0 / 252);
  EXPECT_DOUBLE_EQ(smallest_rank_sum_p(3, 4), 2.0 / 35);
  // one pair at 0.05: 4 seeds a side (2/70); 10 pairs under Holm: 5 a side can never do it
  EXPECT_EQ(seeds_needed(1, 0.05), 4);
  EXPECT_GT(10 * smallest_rank_sum_p(5, 5), 0.05);
  EXPECT_EQ(seeds_needed(10, 0.05), 6);
  // C1: 8 pairs at 2e-3 need 8 seeds a side (7 give 8 x 2/3432 = 4.7e-3)
  EXPECT_EQ(seeds_needed(8, 2e-3), 8);
}

// elites with chosen duty factors, task scores (final x) and descriptors
RunRecord run_with_elites(const std::vector<std::array<double, 3>>& duty_x_descriptor) {
  RunRecord r = run("forward", "ruda", 1, 0, 0);
  r.archive.descriptors.resize(static_cast<Eigen::Index>(duty_x_descriptor.size()), 1);
  for (std::size_t i = 0; i < duty_x_descriptor.size(); ++i) {
    Individual e;
    e.features.assign(kFeatureCount, 0.0);
    for (int l = 0; l < 6; ++l) e.features[kFeatureDutyFactor + l] = duty_x_descriptor[i][0];
    e.features[kFeatureFinalPose] = duty_x_descriptor[i][1];
    r.archive.elites.push_back(e);
    r.elite_scores.push_back(duty_x_descriptor[i][1]);
    r.archive.descriptors(static_cast<Eigen::Index>(i), 0) = duty_x_descriptor[i][2];
  }
  return r;
}

TEST(RunMetricsTest, CoverageGivenAMinimumFitnessCountsCellsWithAnEliteAboveIt) {
  // three cells: duty factors 0, 0.5, 1 on every leg; best x 1.5, 1.0, 2.0
  const RunRecord r =
      run_with_elites({{0, 1.5, 0}, {0, 0.2, 0}, {0.5, 1.0, 0}, {1.0, 2.0, 0}, {1.0, 0.1, 0}});
  const MetricSpec all = parse_metric({{"name", "coverage"}, {"space", "duty_factor"}}, "t");
  const MetricSpec fast =
      parse_metric({{"name", "coverage"}, {"space", "duty_factor"}, {"f_min", 1.4}}, "t");
  EXPECT_DOUBLE_EQ(run_metric(r, all), 100.0 * 3 / 15625);
  EXPECT_DOUBLE_EQ(run_metric(r, fast), 100.0 * 2 / 15625);
  EXPECT_EQ(metric_id(fast), "coverage_duty_factor_fmin_1.4");
  EXPECT_EQ(metric_json(fast)["f_min"], 1.4);
}

TEST(RunMetricsTest, RelevantShareCountsElitesNearTheTasksTenBest) {
  // 10 best (x = 10 ... 19) at descriptor 0; 10 more near them, 20 far away
  std::vector<std::array<double, 3>> elites;
  for (int i = 0; i < 10; ++i) elites.push_back({0, 10.0 + i, 0.0});
  for (int i = 0; i < 10; ++i) elites.push_back({0, 1.0, 0.01 * i});
  for (int i = 0; i < 20; ++i) elites.push_back({0, 0.0, 100.0 + i});
  const MetricSpec share = parse_metric({{"name", "relevant_share"}}, "t");
  EXPECT_DOUBLE_EQ(run_metric(run_with_elites(elites), share), 50.0);
  // one elite: no distances, no share
  EXPECT_TRUE(std::isnan(run_metric(run_with_elites({{0, 1, 0}}), share)));
}

TEST(RunMetricsTest, OrientationFitnessIsComputedForEveryElite) {
  RunRecord r = run_with_elites({{0, 1, 0}, {0, 1, 0}});
  // straight ahead, heading unchanged: on the circle's tangent, no error; turned by 1 rad: 1
  r.archive.elites[0].features[kFeatureFinalPoseInitial + 0] = 1.0;
  r.archive.elites[1].features[kFeatureFinalPoseInitial + 0] = 1.0;
  r.archive.elites[1].features[kFeatureFinalPoseInitial + 5] = 1.0;
  const auto f = elite_fitness(r, EliteFitness::kOrientation);
  EXPECT_NEAR(f[0], 0.0, 1e-12);
  EXPECT_NEAR(f[1], -1.0, 1e-12);
}

}  // namespace
}  // namespace ruda
