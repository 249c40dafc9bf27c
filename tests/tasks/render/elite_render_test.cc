#include "tasks/render/elite_render.h"

#include <gtest/gtest.h>
#include <lodepng.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "engine/util/atomic_file.h"
#include "tasks/run/experiment.h"
#include "tasks/run/npy.h"
#include "tests/engine/render/render_checks.h"
#include "tests/engine/render/video_probe.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// one small run (R-MeS on forward: it keeps a relevance buffer) shared by the suite
class EliteRenderTest : public ::testing::Test {
 protected:
  static inline fs::path root;
  static inline std::string run;
  static inline ModelPtr model;

  static void SetUpTestSuite() {
    root = fs::temp_directory_path() / ("ruda-render-test-" + std::to_string(getpid()));
    fs::remove_all(root);
    run = (root / "run").string();
    fs::create_directories(run);
    RunConfig c;
    c.task = "forward";
    c.variant = "rmes";
    c.model = default_model_path();
    c.iterations = 4;
    c.batch_size = 16;
    c.initial_batches = 2;
    c.target_size = 40;
    c.task_period = 2;
    c.threads = 2;
    c.seed = 3;
    Experiment e(c, run);
    e.start();
    ASSERT_TRUE(e.run());
    model = load_model(c.model);
  }
  static void TearDownTestSuite() {
    fs::remove_all(root);
    model.reset();
  }

  // 1 s at 30 frames/s, small
  static RenderSettings clip() {
    RenderSettings s;
    s.width = 160;
    s.height = 120;
    s.fps = 30;
    s.seconds = 1.0;
    s.threads = 2;
    return s;
  }
};

TEST_F(EliteRenderTest, ClipsHaveEveryFrameShowTheRobotMovingAndComeWithAPoster) {
  const auto items = render_items_from_run(run, parse_elite_selection("top:2"), 0, nullptr);
  ASSERT_EQ(items.size(), 2u);
  const auto planned = plan_render_outputs((root / "clips").string(), items, false);
  const RenderOutputs out = render_elites(model.get(), items, clip(), planned);
  EXPECT_EQ(out.frames, 60);
  ASSERT_EQ(out.videos.size(), 2u);
  for (const auto& video : out.videos) {
    SCOPED_TRACE(video);
    EXPECT_EQ(testing::video_frame_count(video), 30);  // fps x seconds
    EXPECT_EQ(testing::video_size(video), "160x120");
    const RgbImage first = testing::video_frame(video, 0, 160, 120);
    const RgbImage last = testing::video_frame(video, 29, 160, 120);
    // the robot's blue stands out from the grey floor in both, and the picture changes
    EXPECT_GT(testing::torso_pixels(first), 160 * 120 / 400);
    EXPECT_GT(testing::torso_pixels(last), 160 * 120 / 400);
    EXPECT_GT(testing::colour_spread(first), 30);
    EXPECT_GT(testing::mean_difference(first, last), 1.0);
  }
  // two tiles of half size side by side, 4 pixels apart and around
  unsigned char* pixels = nullptr;
  unsigned w = 0, h = 0;
  ASSERT_EQ(0u, lodepng_decode24_file(&pixels, &w, &h, out.poster.c_str()));
  std::free(pixels);
  EXPECT_EQ(w, 2 * 80 + 3 * 4u);
  EXPECT_EQ(h, 60 + 2 * 4u);
  // only the files named
  EXPECT_EQ(std::distance(fs::directory_iterator(root / "clips"), fs::directory_iterator()), 3);
}

TEST_F(EliteRenderTest, AMontageHoldsTheBehavioursInTurn) {
  const auto items = render_items_from_run(run, parse_elite_selection("index:0,1,2"), 0, nullptr);
  RenderSettings s = clip();
  s.seconds = 0.5;
  s.fps = 10;
  s.montage = true;
  const auto planned = plan_render_outputs((root / "montage.mp4").string(), items, true);
  EXPECT_EQ(planned.poster, (root / "montage.png").string());
  const RenderOutputs out = render_elites(model.get(), items, s, planned);
  ASSERT_EQ(out.videos.size(), 1u);
  EXPECT_EQ(testing::video_frame_count(out.videos[0]), 3 * 5);
}

TEST_F(EliteRenderTest, AReplayThatDiffersFromTheStoredResultIsAnErrorAndWritesNothing) {
  // a copy of the run whose stored final x of every elite is off by one ulp
  const fs::path copy = root / "tampered";
  fs::remove_all(copy);
  fs::copy(run, copy, fs::copy_options::recursive);
  NpyArray pose = read_npy((copy / "archive" / "final_pose.npy").string());
  for (std::size_t r = 0; r < pose.rows(); ++r) {
    double& x = pose.values[r * 6];
    x = std::nextafter(x, 1e9);
  }
  write_file_atomically((copy / "archive" / "final_pose.npy").string(),
                        npy_bytes(pose.values, pose.shape));
  const auto items =
      render_items_from_run(copy.string(), parse_elite_selection("best"), 0, nullptr);
  const auto planned = plan_render_outputs((root / "tampered-out").string(), items, false);
  try {
    render_elites(model.get(), items, clip(), planned);
    FAIL() << "expected the replay check to fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not reproduce the stored result"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(root / "tampered-out"));
}

TEST_F(EliteRenderTest, RunsWithoutAnArchiveAndBadOutputsAreRefused) {
  const auto select = parse_elite_selection("best");
  EXPECT_THROW(render_items_from_run((root / "nothing").string(), select, 0, nullptr),
               std::runtime_error);
  const fs::path unfinished = root / "unfinished";
  fs::create_directories(unfinished);
  fs::copy_file(fs::path(run) / "config.json", unfinished / "config.json");
  try {
    render_items_from_run(unfinished.string(), select, 0, nullptr);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no archive"), std::string::npos) << e.what();
  }
  const auto items = render_items_from_run(run, parse_elite_selection("top:2"), 0, nullptr);
  EXPECT_THROW(plan_render_outputs((root / "one.mp4").string(), items, false),
               std::invalid_argument);
  EXPECT_THROW(plan_render_outputs("/dev/null/videos", items, false), std::runtime_error);
  EXPECT_THROW(plan_render_outputs((root / "x").string(), {}, false), std::invalid_argument);
  RenderSettings odd = clip();
  odd.width = 161;
  EXPECT_THROW(odd.validate(), std::invalid_argument);
}

TEST_F(EliteRenderTest, TheBufferSelectionRendersRelevantElites) {
  const auto items = render_items_from_run(run, parse_elite_selection("buffer"), 0, nullptr);
  ASSERT_FALSE(items.empty());
  for (const auto& item : items) {
    bool relevant = false;
    for (const auto& [title, value] : item.lines) relevant |= title == "buffer";
    EXPECT_TRUE(relevant) << item.name;
  }
}

}  // namespace
}  // namespace ruda
