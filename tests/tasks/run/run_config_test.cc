#include "tasks/run/run_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

std::string error_of(const std::string& text) {
  RunConfig c;
  try {
    c.apply_json(nlohmann::json::parse(text), "c.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfigTest, DefaultsAreThePapers) {
  RunConfig c;
  EXPECT_EQ(c.iterations, 15000);
  EXPECT_EQ(c.batch_size, 128);
  EXPECT_EQ(c.buffer_size, 200);
  EXPECT_EQ(c.task_period, 10);
  EXPECT_TRUE(c.normalise_descriptors);  // the lab's AURORA pipeline
  EXPECT_EQ(c.to_json()["normalise_descriptors"], true);
  EXPECT_EQ(c.resolved_target(), 5000u);
  c.task = "navigation";
  EXPECT_EQ(c.resolved_target(), 1500u);
  const VariantConfig v = c.variant_config();
  EXPECT_EQ(v.loop.mutation.eta, 10);
  EXPECT_EQ(v.loop.mutation.rate, 0.3);
  EXPECT_EQ(v.loop.archive.k, 15);
  EXPECT_EQ(v.loop.size_control.target, 1500u);
  EXPECT_EQ(v.hand_coded_dimension, 2);  // navigation's final (x, y)
  EXPECT_EQ(v.encoder.shape.latent, 10);
  EXPECT_EQ(parse_variant(c.variant), Variant::kRuda);
}

TEST(RunConfigTest, TargetScaleScalesEachTasksTarget) {
  // a reduced grid keeps the paper's ratio of the tasks' targets (5000 : 1500)
  RunConfig c;
  c.target_scale = 0.05;
  EXPECT_EQ(c.resolved_target(), 250u);
  c.task = "navigation";
  EXPECT_EQ(c.resolved_target(), 75u);
  EXPECT_EQ(c.variant_config().loop.size_control.target, 75u);
  c.target_scale = 1e-9;  // never an empty target
  EXPECT_EQ(c.resolved_target(), 1u);
  c.target_size = 40;  // an explicit size wins
  EXPECT_EQ(c.resolved_target(), 40u);
  EXPECT_EQ(RunConfig().to_json()["target_scale"], 1.0);
  EXPECT_EQ(error_of(R"({"target_scale": 0})"), "c.json: 'target_scale' must be in (0, 1], got 0");
  EXPECT_EQ(error_of(R"({"target_scale": 1.5})"),
            "c.json: 'target_scale' must be in (0, 1], got 1.5");
}

TEST(RunConfigTest, EncoderTrainingDefaultsToTheLabs) {
  // AURORA's params_hexapod.hpp and network_loader_pytorch.hpp (qd/nn/conv_autoencoder.h)
  const RunConfig c;
  EXPECT_EQ(c.encoder_batch_size, 20000);
  EXPECT_EQ(c.encoder_max_epochs, 10000);
  EXPECT_EQ(parse_early_stopping(c.encoder_stopping), EarlyStopping::kRisingWindow);
  EXPECT_EQ(c.encoder_window, 5);
  EXPECT_TRUE(c.encoder_reset_adam);
  EXPECT_EQ(c.encoder_max_rows, 10000);
  EXPECT_EQ(parse_early_stopping("patience"), EarlyStopping::kPatience);
  EXPECT_NE(error_of(R"({"encoder_stopping": "loss"})")
                .find("'encoder_stopping': unknown early stopping 'loss' (window or patience)"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"encoder_window": 0})"),
            "c.json: 'encoder_window' must be in [1, 100000], got 0");
  EXPECT_EQ(error_of(R"({"encoder_max_rows": 1})"),
            "c.json: 'encoder_max_rows' must be in [2, 10000000], got 1");
  EXPECT_EQ(error_of(R"({"encoder_reset_adam": "yes"})"),
            "c.json: 'encoder_reset_adam' must be true or false");
}

TEST(RunConfigTest, ErrorsNameTheKey) {
  EXPECT_EQ(error_of(R"({"iteration": 5})"), "c.json: unknown key 'iteration'");
  EXPECT_EQ(error_of(R"({"iterations": "5"})"), "c.json: 'iterations' must be an integer");
  EXPECT_EQ(error_of(R"({"iterations": 2.5})"), "c.json: 'iterations' must be an integer");
  EXPECT_EQ(error_of(R"({"iterations": 0})"),
            "c.json: 'iterations' must be in [1, 1000000000], got 0");
  EXPECT_EQ(error_of(R"({"epsilon": 1.0})"), "c.json: 'epsilon' must be in (0, 1), got 1");
  EXPECT_EQ(error_of(R"({"alpha": "x"})"), "c.json: 'alpha' must be a number");
  EXPECT_EQ(error_of(R"({"normalise_descriptors": 1})"),
            "c.json: 'normalise_descriptors' must be true or false");
  EXPECT_EQ(error_of(R"({"seed": -1})"), "c.json: 'seed' must be a non-negative integer");
  EXPECT_NE(
      error_of(R"({"variant": "map-elites"})").find("'variant': unknown variant 'map-elites'"),
      std::string::npos);
  EXPECT_EQ(error_of(R"([1, 2])"), "c.json: expected a JSON object");
}

TEST(RunConfigTest, AKeyGivenTwiceIsRefusedNamingIt) {
  // nlohmann's parser alone keeps the last: the larger batch would run
  RunConfig c;
  EXPECT_EQ(testing::error_message([&] {
              parse_config_text(R"({"batch_size": 8, "batch_size": 1000000})", "c.json", c);
            }),
            "c.json: key 'batch_size' appears twice in one object");
  EXPECT_EQ(c.batch_size, RunConfig{}.batch_size);
  EXPECT_NO_THROW(parse_config_text(R"({"batch_size": 8, "iterations": 3})", "c.json", c));
  EXPECT_EQ(c.batch_size, 8);
}

TEST(RunConfigTest, EngineIsMujocoOrDart) {
  RunConfig c;
  EXPECT_EQ(c.engine, "mujoco");  // older run folders, without the key, were MuJoCo's
  EXPECT_FALSE(c.on_dart());
  c.apply_json(nlohmann::json::parse(R"({"engine": "dart", "dart_collision": "bullet"})"), "x");
  EXPECT_TRUE(c.on_dart());
  EXPECT_EQ(c.to_json()["engine"], "dart");
  EXPECT_EQ(error_of(R"({"engine": "bullet"})"),
            "c.json: 'engine': unknown engine 'bullet' (mujoco or dart)");
  EXPECT_EQ(error_of(R"({"dart_collision": "havok"})"),
            "c.json: 'dart_collision': unknown collision detector 'havok' (ode, bullet, fcl or "
            "dart)");
  // navigation's re-simulation check is MuJoCo's: refused on DART rather than run on the wrong
  // engine
  c.navigation_resimulate = true;
  try {
    c.validate();
    ADD_FAILURE() << "validate accepted navigation_resimulate on DART";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("re-simulates with MuJoCo"), std::string::npos);
  }
}

// DART's floor is the lab's box; a DART run folder written before the key ran on the plane and
// reads back on it, while a config file a user writes (and a MuJoCo run) takes the default
TEST(RunConfigTest, DartFloorIsTheLabsBoxAndAnEarlierDartRunKeepsItsPlane) {
  EXPECT_EQ(RunConfig{}.dart_floor, "box");
  EXPECT_EQ(error_of(R"({"dart_floor": "carpet"})"),
            "c.json: 'dart_floor': unknown DART floor 'carpet' (box or plane)");
  nlohmann::json dart = {{"engine", "dart"}}, mujoco = {{"engine", "mujoco"}},
                 bare = nlohmann::json::object();
  nlohmann::json kept = {{"engine", "dart"}, {"dart_floor", "box"}};
  for (auto* j : {&dart, &mujoco, &bare, &kept}) complete_earlier_run_config(*j);
  EXPECT_EQ(dart["dart_floor"], "plane");
  EXPECT_EQ(mujoco["dart_floor"], "box");
  EXPECT_EQ(bare["dart_floor"], "box");
  EXPECT_EQ(kept["dart_floor"], "box");

  const auto dir = testing::fresh_folder("dart-floor");
  const std::string path = (dir / "config.json").string();
  std::ofstream(path) << R"({"engine": "dart", "robot_revision": 2})";
  RunConfig folder, user;
  read_run_config_file(path, folder);
  read_config_file(path, user);
  EXPECT_EQ(folder.dart_floor, "plane");
  EXPECT_EQ(user.dart_floor, "box");
  std::filesystem::remove_all(dir);
}

TEST(RunConfigTest, JsonRoundTripsEveryField) {
  RunConfig c;
  c.task = "halfroll";
  c.variant = "hc";
  c.seed = 42;
  c.alpha = 1e-5;
  c.encoder_patience = 7;
  RunConfig d;
  d.apply_json(c.to_json(), "x");
  EXPECT_EQ(d.to_json(), c.to_json());
  EXPECT_EQ(d.variant_kind(), Variant::kHc);
}

TEST(RunConfigTest, VariantsHaveThePapersProperties) {
  EXPECT_TRUE(variant_uses_relevance(Variant::kRuda));
  EXPECT_FALSE(variant_has_fitness(Variant::kRuda));
  EXPECT_TRUE(variant_has_fitness(Variant::kAurora));
  EXPECT_FALSE(variant_uses_relevance(Variant::kAurora));
  EXPECT_TRUE(variant_uses_relevance(Variant::kRmes));
  EXPECT_FALSE(variant_learns(Variant::kRmes));
  EXPECT_TRUE(variant_has_fitness(Variant::kMes));
  EXPECT_TRUE(variant_has_fitness(Variant::kHc));
  EXPECT_FALSE(variant_learns(Variant::kHc));
}

}  // namespace
}  // namespace ruda
