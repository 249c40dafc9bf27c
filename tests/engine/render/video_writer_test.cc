#include "engine/render/video_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/engine/render/video_probe.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

class VideoWriterTest : public ::testing::Test {
 protected:
  fs::path dir =
      fs::temp_directory_path() /
      ("ruda-video-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  // frames of a square moving across a grey background
  std::vector<unsigned char> frame(int w, int h, int k) {
    std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3, 128);
    for (int y = 10; y < 30; ++y)
      for (int x = 4 * k; x < 4 * k + 20 && x < w; ++x) rgb[(y * w + x) * 3] = 250;
    return rgb;
  }
  bool only_the_video_is_left(const fs::path& video) {
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path() != video) return false;
    return true;
  }
};

TEST_F(VideoWriterTest, WritesEveryFrameAndNothingElse) {
  const fs::path out = dir / "clip.mp4";
  VideoWriter v(out.string(), 64, 48, 10);
  for (int k = 0; k < 12; ++k) v.write_frame(frame(64, 48, k).data());
  EXPECT_FALSE(fs::exists(out));  // not under its name until finished
  v.finish();
  ASSERT_TRUE(fs::exists(out));
  EXPECT_EQ(testing::video_frame_count(out.string()), 12);
  EXPECT_EQ(testing::video_size(out.string()), "64x48");
  EXPECT_TRUE(only_the_video_is_left(out));
}

TEST_F(VideoWriterTest, AWriterDroppedBeforeFinishingLeavesNoFile) {
  const fs::path out = dir / "dropped.mp4";
  {
    VideoWriter v(out.string(), 64, 48, 10);
    v.write_frame(frame(64, 48, 0).data());
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(VideoWriterTest, AnUnwritableFolderIsAnErrorWithNoFileLeft) {
  try {
    VideoWriter v((dir / "missing" / "clip.mp4").string(), 64, 48, 10);
    FAIL() << "expected an error";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + (dir / "missing" / "clip.mp4").string()),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST_F(VideoWriterTest, OddSizesAndAMissingFfmpegAreErrors) {
  EXPECT_THROW(VideoWriter((dir / "a.mp4").string(), 63, 48, 10), VideoError);
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  setenv("PATH", dir.c_str(), 1);
  try {
    VideoWriter v((dir / "b.mp4").string(), 64, 48, 10);
    setenv("PATH", saved.c_str(), 1);
    FAIL() << "expected ffmpeg to be missing";
  } catch (const VideoError& e) {
    setenv("PATH", saved.c_str(), 1);
    EXPECT_NE(std::string(e.what()).find("ffmpeg not found"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace ruda
