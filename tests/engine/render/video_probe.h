// Reading videos back in tests, through ffprobe and ffmpeg.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/render/image.h"

namespace ruda::testing {

// the bytes a shell command prints; empty on failure
inline std::string command_bytes(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, p)) > 0) out.append(buffer, n);
    pclose(p);
  }
  return out;
}

// what a shell command prints, trailing newline removed
inline std::string command_output(const std::string& command) {
  std::string out = command_bytes(command);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// the frames ffprobe decodes from the video's first stream, or -1
inline int video_frame_count(const std::string& path) {
  const std::string n = command_output(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 '" +
      path + "'");
  return n.empty() ? -1 : std::stoi(n);
}

// "WIDTHxHEIGHT" of the video's first stream
inline std::string video_size(const std::string& path) {
  return command_output(
      "ffprobe -v error -select_streams v:0 -show_entries stream=width,height "
      "-of csv=s=x:p=0 '" +
      path + "'");
}

// frame `index` decoded to RGB (w x h known to the caller)
inline RgbImage video_frame(const std::string& path, int index, int w, int h) {
  RgbImage image(w, h);
  const std::string raw =
      command_bytes("ffmpeg -v error -i '" + path + "' -vf 'select=eq(n\\," +
                    std::to_string(index) + ")' -vframes 1 -f rawvideo -pix_fmt rgb24 -");
  if (raw.size() >= image.pixels.size()) {
    std::copy_n(raw.begin(), image.pixels.size(), image.pixels.begin());
  }
  return image;
}

}  // namespace ruda::testing
