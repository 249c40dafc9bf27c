#include "engine/render/video_writer.h"

#include <filesystem>
#include <vector>

#include "engine/util/atomic_file.h"
#include "engine/util/child_process.h"
#include "engine/util/file_read.h"

namespace ruda {

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw VideoError("video size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be positive and even (H.264 with 4:2:0 colour)");
  }
  if (fps <= 0) throw VideoError("frame rate must be positive");
  try {
    temporary_ = reserve_temporary_for(path);
    log_ = reserve_temporary_for(path + ".log");  // ffmpeg's messages
  } catch (const std::runtime_error& e) {
    std::error_code ignored;
    if (!temporary_.empty()) std::filesystem::remove(temporary_, ignored);
    throw VideoError(e.what());
  }

  // bit-exact flags and no metadata: the same frames give the same file
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {"ffmpeg",    "-hide_banner", "-loglevel",  "error",
                                   "-y",        "-f",           "rawvideo",   "-pixel_format",
                                   "rgb24",     "-video_size",  size,         "-framerate",
                                   rate,        "-i",           "pipe:0",     "-c:v",
                                   "libx264",   "-preset",      "veryfast",   "-crf",
                                   "20",        "-pix_fmt",     "yuv420p",    "-fflags",
                                   "+bitexact", "-flags:v",     "+bitexact",  "-map_metadata",
                                   "-1",        "-movflags",    "+faststart", "-f",
                                   "mp4",       temporary_};
  try {
    ffmpeg_ = std::make_unique<ChildProcess>(
        args, ChildOptions{ChildStream::kPipe, ChildStream::kNull, ChildStream::kLog, log_,
                           "apt-get install ffmpeg"});
  } catch (const ChildError& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    std::filesystem::remove(log_, ignored);
    throw VideoError(e.what());
  }
}

VideoWriter::~VideoWriter() {
  if (finished_) return;
  ffmpeg_.reset();  // kills ffmpeg
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
  std::filesystem::remove(log_, ignored);
}

std::string VideoWriter::ffmpeg_message() const {
  const std::string last = last_line_of(log_);
  return last.empty() ? "no message" : last;
}

void VideoWriter::write_frame(const unsigned char* rgb) {
  if (finished_ || !ffmpeg_->running()) {
    throw VideoError("video " + path_ + " is already finished");
  }
  if (!ffmpeg_->write_stdin(rgb, static_cast<std::size_t>(width_) * height_ * 3)) {
    ffmpeg_->wait();
    throw VideoError("ffmpeg stopped while writing " + path_ + ": " + ffmpeg_message());
  }
  ++frames_;
}

void VideoWriter::finish() {
  const int status = ffmpeg_->wait();
  if (status != 0) {
    throw VideoError("ffmpeg failed writing " + path_ + " (exit " + std::to_string(status) +
                     "): " + ffmpeg_message());
  }
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) throw VideoError("cannot write " + path_ + ": " + error.message());
  finished_ = true;
  std::filesystem::remove(log_, error);
}

}  // namespace ruda
