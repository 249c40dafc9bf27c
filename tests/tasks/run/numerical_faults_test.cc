// Evaluations that go wrong numerically (NaN or huge genes, a wrong length, contacts beyond the
// model's capacity) are marked invalid with their reason, counted, never put in the archive,
// and the run goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/mujoco_model.h"
#include "qd/qd_loop.h"
#include "tasks/hexapod/hexapod_scorer.h"
#include "tasks/hexapod/qd_tasks.h"
#include "tasks/run/experiment.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::read_all;

// hands the loop's genomes on with every third spoiled: NaN, a huge gene, one gene short
class SpoilingScorer : public Scorer {
 public:
  explicit SpoilingScorer(Scorer& inner) : inner_(inner) {}
  void submit(std::span<const Genome> genomes) override {
    std::vector<Genome> spoiled(genomes.begin(), genomes.end());
    for (std::size_t i = 0; i < spoiled.size(); i += 3) {
      switch ((i / 3) % 3) {
        case 0:
          spoiled[i][5] = std::nan("");
          break;
        case 1:
          spoiled[i][7] = 1e300;
          break;
        default:
          spoiled[i].pop_back();
      }
      ++spoiled_;
    }
    inner_.submit(spoiled);
  }
  bool next(Scored& s) override {
    if (!inner_.next(s)) return false;
    if (!s.valid) reasons_.push_back(s.reason);
    return true;
  }
  long spoiled_ = 0;
  std::vector<std::string> reasons_;

 private:
  Scorer& inner_;
};

TEST(NumericalFaultsTest, SpoiledGenomesAreCountedAndNeverArchived) {
  ModelPtr model = load_model(default_model_path());
  BatchEvaluator evaluator(model.get(), 2);
  const QdTask task = make_qd_task(TaskKind::kForward);
  HexapodScorer hexapod(evaluator, task.fitness, task.descriptor);
  SpoilingScorer scorer(hexapod);
  HandCodedDescriptors source(task.descriptor_dimension);
  EuclideanMetric metric;
  LoopConfig c;
  c.batch_size = 24;
  c.initial_batches = 1;
  c.genome_size = kGenomeSize;
  c.size_control.target = 40;
  c.seed = 3;
  QdLoop loop(c, scorer, source, metric);
  for (int i = 0; i < 4; ++i) loop.step();

  EXPECT_EQ(loop.evaluations(), 4 * 24);
  EXPECT_EQ(loop.invalid_evaluations(), scorer.spoiled_);
  ASSERT_EQ(static_cast<long>(scorer.reasons_.size()), scorer.spoiled_);
  int nan = 0, huge = 0, short_ = 0;
  for (const std::string& r : scorer.reasons_) {
    nan += r.find("is not finite") != std::string::npos;
    huge += r.find("outside the bounds") != std::string::npos;
    short_ += r.find("values, expected 308") != std::string::npos;
  }
  EXPECT_GT(nan, 0);
  EXPECT_GT(huge, 0);
  EXPECT_GT(short_, 0);
  EXPECT_EQ(nan + huge + short_, scorer.spoiled_);
  EXPECT_GT(loop.archive().size(), 0u);  // the run went on and archived the others
  for (const Individual& e : loop.archive().elites()) {
    ASSERT_EQ(e.genome.size(), static_cast<std::size_t>(kGenomeSize));
    for (double g : e.genome) EXPECT_TRUE(std::isfinite(g) && std::abs(g) <= 1);
  }
}

TEST(NumericalFaultsTest, ContactsBeyondCapacityAreCountedInTheSummaryAndTheRunFinishes) {
  // the hexapod with room for 3 contacts: a robot on more feet than that overflows
  std::string xml = read_all(default_model_path());
  const std::size_t at = xml.find("nconmax=\"64\"");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 12, "nconmax=\"3\"");
  const fs::path dir = testing::fresh_folder("capacity");
  fs::create_directories(dir / "run");
  const std::string model = (dir / "small.xml").string();
  std::ofstream(model) << xml;

  RunConfig c;
  c.task = "forward";
  c.variant = "hc";
  c.model = model;
  c.iterations = 4;
  c.batch_size = 24;
  c.initial_batches = 1;
  c.target_size = 40;
  c.threads = 2;
  c.seed = 4;
  {
    Experiment e(c, (dir / "run").string());
    e.start();
    ASSERT_TRUE(e.run());
    // every archived genome evaluates validly on this model
    ModelPtr m = load_model(model);
    BatchEvaluator check(m.get(), 2);
    std::vector<Genome> genomes;
    for (const Individual& i : e.loop().archive().elites()) genomes.push_back(i.genome);
    for (const EvaluationResult& r : check.evaluate(genomes)) EXPECT_TRUE(r.valid()) << r.reason;
  }
  const auto summary = nlohmann::json::parse(read_all(dir / "run" / "summary.json"));
  const long invalid = summary.at("invalid_evaluations").get<long>();
  EXPECT_GT(invalid, 0);
  EXPECT_LT(invalid, summary.at("evaluations").get<long>());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
