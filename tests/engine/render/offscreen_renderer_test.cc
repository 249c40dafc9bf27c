#include "engine/render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/random_genomes.h"
#include "engine/render/follow_camera.h"
#include "engine/replay.h"
#include "tests/engine/render/render_checks.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

using testing::hexapod_model;

class OffscreenRendererTest : public ::testing::Test {
 protected:
  static constexpr int kW = 160, kH = 120;
  const mjModel* m = hexapod_model();

  RgbImage draw(OffscreenRenderer& r, const double* qpos,
                std::span<const std::array<double, 3>> trace = {}, const Caption& caption = {}) {
    FollowCamera cam;
    const double torso[3] = {qpos[0], qpos[1], qpos[2]};
    cam.follow(torso, 0);
    RgbImage image(kW, kH);
    r.render(qpos, cam.camera(), trace, caption, kW, kH, image.pixels.data());
    return image;
  }
};

TEST_F(OffscreenRendererTest, TheRobotStandsOutFromTheFloor) {
  OffscreenRenderer r(m, kW, kH);
  const RgbImage image = draw(r, m->qpos0);
  // the blue torso fills part of the picture centre; the corners are floor
  EXPECT_GT(testing::torso_pixels(image), kW * kH / 200);
  EXPECT_GT(testing::colour_spread(image), 30);
}

TEST_F(OffscreenRendererTest, FramesFollowTheMotionAndAreDeterministic) {
  const EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  const Replay replay = replay_genome(m, plan, d.get(), random_genome(7, 3), kEpisodeSeconds);
  OffscreenRenderer r(m, kW, kH);
  const RgbImage first = draw(r, replay.state(0));
  const RgbImage last = draw(r, replay.state(replay.states() - 1));
  const RgbImage last_again = draw(r, replay.state(replay.states() - 1));
  EXPECT_GT(testing::mean_difference(first, last), 1.0);
  EXPECT_EQ(last.pixels, last_again.pixels);
}

TEST_F(OffscreenRendererTest, TheTraceAndCaptionAreDrawn) {
  OffscreenRenderer r(m, kW, kH);
  const RgbImage bare = draw(r, m->qpos0);
  std::vector<std::array<double, 3>> path = {{-0.6, -0.3, 0}, {-0.2, -0.1, 0}, {0.2, 0.1, 0}};
  const RgbImage traced = draw(r, m->qpos0, path);
  const RgbImage captioned = draw(r, m->qpos0, {}, Caption{"elite", "12"});
  EXPECT_GT(testing::mean_difference(bare, traced), 0.05);
  EXPECT_GT(testing::mean_difference(bare, captioned), 0.05);
}

TEST_F(OffscreenRendererTest, RejectsSizesOutsideItsBuffer) {
  EXPECT_THROW(OffscreenRenderer(m, 8, 8), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(m, kMaxRenderSize + 2, 100), std::invalid_argument);
  OffscreenRenderer r(m, kW, kH);
  std::vector<unsigned char> big(4 * kW * kH * 3);
  FollowCamera cam;
  EXPECT_THROW(r.render(m->qpos0, cam.camera(), {}, {}, 2 * kW, kH, big.data()),
               std::invalid_argument);
}

}  // namespace
}  // namespace ruda
