#include "tasks/analysis/scale_ladder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::error_message;
using testing::fresh_folder;
using testing::read_all;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

json pair(double u, double p, double median_greater, double median_lesser) {
  return {{"task", "forward"},
          {"metric", "task_score"},
          {"greater", "ruda"},
          {"lesser", "mes"},
          {"n_greater", 5},
          {"n_lesser", 5},
          {"u", u},
          {"p", p},
          {"p_adjusted", std::min(1.0, 2 * p)},
          {"median_greater", median_greater},
          {"median_lesser", median_lesser}};
}

// a finished grid of ruda reproduce as the ladder reads it: two runs and a claims.json
fs::path grid(const fs::path& root, const std::string& name, int iterations, double evaluations,
              const json& claims) {
  const fs::path g = root / name;
  for (int seed : {1, 2}) {
    const fs::path run = g / "runs" / ("forward-ruda-s" + std::to_string(seed));
    write(run / "config.json", json{{"seed", seed}}.dump());
    write(run / "summary.json",
          json{{"iterations", iterations}, {"evaluations", evaluations}}.dump());
  }
  write(g / "claims.json", claims.dump());
  return g;
}

json claim(const std::string& id, const std::string& status, const json& pairs) {
  return {
      {"id", id}, {"status", status}, {"threshold", 0.05}, {"seeds_needed", 5}, {"pairs", pairs}};
}

TEST(ScaleLadderTest, TheEffectAgainstScaleClaimByClaim) {
  const fs::path root = fresh_folder("ladder");
  // given largest first: the ladder orders the grids by evaluations a run
  const fs::path big =
      grid(root, "big", 320, 2568,
           json::array({claim("C1", "holds", json::array({pair(23, 0.01, 1.2, 0.4)})),
                        claim("C3", "not tested", json::array())}));
  const fs::path small =
      grid(root, "small", 80, 648,
           json::array({claim("C1", "not significant", json::array({pair(15, 0.4, 0.5, 0.45)})),
                        claim("C3", "not tested", json::array())}));
  const ScaleLadder l = read_scale_ladder({big.string(), small.string()}, {"C1"});
  ASSERT_EQ(l.rungs.size(), 2u);
  EXPECT_EQ(l.rungs[0].folder, small.string());
  EXPECT_EQ(l.rungs[0].evaluations, 648);
  EXPECT_EQ(l.rungs[0].iterations, std::vector<int>{80});
  EXPECT_EQ(l.rungs[1].seeds, (std::vector<int>{1, 2}));
  ASSERT_EQ(l.points.size(), 2u);
  EXPECT_DOUBLE_EQ(l.points[0].effect, 15.0 / 25);  // U / (n n')
  EXPECT_DOUBLE_EQ(l.points[1].effect, 23.0 / 25);
  EXPECT_EQ(l.points[1].rung, 1u);
  EXPECT_EQ(l.statuses.at("C1"), (std::vector<std::string>{"not significant", "holds"}));

  const fs::path out = root / "out";
  fs::create_directories(out);
  const auto files = write_scale_ladder(l, out.string());
  EXPECT_EQ(files.size(), 3u);  // ladder.md, ladder.csv, ladder-C1.png
  EXPECT_TRUE(fs::file_size(out / "ladder-C1.png") > 0);
  const std::string md = read_all(out / "ladder.md");
  EXPECT_NE(md.find("| forward task_score: ruda > mes | 0.5 vs 0.45, A 0.6, p 0.4 (Holm 0.8) | "
                    "1.2 vs 0.4, A 0.92, p 0.01 (Holm 0.02) | rising, ends as claimed | 8 |"),
            std::string::npos)
      << md;
  // 80 % power at A 0.92, alpha 0.05 over 1 pair: (1.96 + 0.84)^2 / (6 * 0.42^2) = 7.4
  EXPECT_EQ(l.points[1].seeds_for_power(), 8);
  EXPECT_EQ(l.points[0].seeds_for_power(), 131);  // A 0.6: 7.85 / 0.06
  EXPECT_NE(md.find("| claim's status | not significant | holds | | |"), std::string::npos);
  EXPECT_NE(md.find("A from 5 runs a side"), std::string::npos);
  const std::string csv = read_all(out / "ladder.csv");
  EXPECT_NE(
      csv.find("C1,holds,forward,task_score,ruda,mes,320,2568,5,5,1.2,0.4,0.92,0.01,0.02,8\n"),
      std::string::npos)
      << csv;
  // every claim of the first grid when none is named; a claim without pairs has its status
  const ScaleLadder all = read_scale_ladder({small.string(), big.string()}, {});
  EXPECT_EQ(all.claims, (std::vector<std::string>{"C1", "C3"}));
  EXPECT_EQ(all.statuses.at("C3"), (std::vector<std::string>{"not tested", "not tested"}));
  fs::remove_all(root);
}

TEST(ScaleLadderTest, AnEffectThatEndsNearEvenIsCalledSo) {
  const fs::path root = fresh_folder("ladder-even");
  // A 0.8 at the small grid, 0.52 at the large one: falling, and ending with no effect
  const fs::path small =
      grid(root, "small", 80, 648,
           json::array({claim("C3", "not significant", json::array({pair(20, 0.15, 0.6, 0.4)}))}));
  const fs::path big =
      grid(root, "big", 320, 2568,
           json::array({claim("C3", "not significant", json::array({pair(13, 1, 0.5, 0.49)}))}));
  const ScaleLadder l = read_scale_ladder({small.string(), big.string()}, {});
  const fs::path out = root / "out";
  fs::create_directories(out);
  write_scale_ladder(l, out.string());
  const std::string md = read_all(out / "ladder.md");
  EXPECT_NE(md.find("| falling, ends near even |"), std::string::npos) << md;
  fs::remove_all(root);
}

TEST(ScaleLadderTest, WhatIsNotAFinishedGridIsRefusedByName) {
  const fs::path root = fresh_folder("ladder-bad");
  const json claims = json::array({claim("C1", "holds", json::array({pair(20, 0.1, 1, 0)}))});
  const fs::path a = grid(root, "a", 80, 648, claims), b = grid(root, "b", 320, 2568, claims);
  EXPECT_EQ(error_message([&] { read_scale_ladder({a.string()}, {}); }),
            "a ladder needs two grids or more");
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), (root / "a/.").string()}, {});
            }),
            "grid " + (root / "a/.").string() + " is given twice (also as " + a.string() +
                "): each grid once");
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {"C9"});
            }),
            (a / "claims.json").string() + " has no claim C9");
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), (root / "none").string()}, {});
            }),
            (root / "none").string() + " is not a grid of ruda reproduce (no runs/)");
  write(b / "claims.json",
        "[{\"id\": \"C1\", \"status\": \"holds\", \"threshold\": 0.05, "
        "\"seeds_needed\": 5, \"pairs\": [{\"task\": 1}]}]");
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {});
            }),
            (b / "claims.json").string() + ": claim C1: 'task' must be a string");
  write(b / "claims.json", "[{\"id\": \"C1\", \"status\": \"holds\", \"pairs\": []}]");
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {});
            }),
            (b / "claims.json").string() + ": claim C1: no 'threshold'");
  json bad = claims;
  bad[0]["threshold"] = 2;
  write(b / "claims.json", bad.dump());
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {});
            }),
            (b / "claims.json").string() + ": claim C1: 'threshold' must be in (0, 1)");
  bad = claims;
  bad[0]["pairs"][0]["u"] = 26;  // above n_greater n_lesser = 25
  write(b / "claims.json", bad.dump());
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {});
            }),
            (b / "claims.json").string() + ": claim C1: 'u' must lie in [0, n_greater n_lesser]");
  write(b / "claims.json", "[{\"id\": \"../../x\", \"status\": \"holds\", \"pairs\": []}]");
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({b.string(), a.string()}, {});
            }),
            (b / "claims.json").string() +
                ": 'id' must be a plain name (letters, digits, '_', '.', '-')");
  write(b / "claims.json", "[{");
  EXPECT_NE(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {});
            }).find((b / "claims.json").string() + ": malformed JSON ("),
            std::string::npos);
  write(b / "claims.json", claims.dump());
  fs::remove(b / "runs" / "forward-ruda-s2" / "summary.json");  // a run still going
  EXPECT_EQ(error_message([&] {
              read_scale_ladder({a.string(), b.string()}, {});
            }),
            (b / "runs" / "forward-ruda-s2").string() + " has not finished (no summary.json)");
  fs::remove_all(root);
}

}  // namespace
}  // namespace ruda
