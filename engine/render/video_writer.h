// H.264 MP4 video written by ffmpeg, fed raw RGB frames through a pipe.
//
// The video appears under its final name only when finish() succeeds: ffmpeg writes a temporary
// file beside it, renamed at the end. A writer destroyed before finish() (an error, an interrupt)
// stops ffmpeg and removes the temporary file, so no half-written video is left behind. One
// thread only. The process ignores SIGPIPE from the first writer on, so that an ffmpeg that dies
// becomes an error here rather than killing the process.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace ruda {

class ChildProcess;

class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VideoWriter {
 public:
  // starts ffmpeg writing width x height (even) frames at fps to a temporary beside path;
  // throws VideoError when ffmpeg is not on PATH or cannot start
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // one frame: width x height x 3 bytes of RGB, top row first; throws VideoError if ffmpeg died
  void write_frame(const unsigned char* rgb);
  // waits for ffmpeg and moves the video to its final name; throws VideoError (with ffmpeg's
  // message) when encoding failed, leaving no file under path
  void finish();

  int frames() const { return frames_; }

 private:
  std::string ffmpeg_message() const;   // the last line ffmpeg logged
  std::string path_, temporary_, log_;  // both temporaries (atomic_file.h) until finish()
  int width_, height_;
  std::unique_ptr<ChildProcess> ffmpeg_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace ruda
