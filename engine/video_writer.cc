#include "engine/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

extern char** environ;

namespace ruda {
namespace {

void ignore_sigpipe() {
  struct sigaction current {};
  sigaction(SIGPIPE, nullptr, &current);
  if (current.sa_handler == SIG_DFL) signal(SIGPIPE, SIG_IGN);
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw VideoError("video size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be positive and even (H.264 with 4:2:0 colour)");
  }
  if (fps <= 0) throw VideoError("frame rate must be positive");
  namespace fs = std::filesystem;
  const fs::path final_path(path);
  const fs::path folder = final_path.parent_path().empty() ? "." : final_path.parent_path();
  // built by appending: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
  std::string hidden = ".";
  hidden += final_path.filename().string();
  hidden += ".partial-" + std::to_string(getpid()) + ".mp4";
  temporary_ = (folder / hidden).string();
  log_ = temporary_ + ".log";
  ignore_sigpipe();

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
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // ffmpeg's messages go to a log beside the video; opening it here also finds an unwritable
  // folder before ffmpeg starts
  const int log_fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw VideoError("cannot write " + path + ": " + std::strerror(errno));
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    close(log_fd);
    throw VideoError(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  const int spawned = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(log_fd);
  if (spawned != 0) {
    close(fds[1]);
    pid_ = -1;
    std::error_code ignored;
    fs::remove(log_, ignored);
    if (spawned == ENOENT) {
      throw VideoError("ffmpeg not found on PATH (install it: apt-get install ffmpeg)");
    }
    throw VideoError(std::string("could not start ffmpeg: ") + std::strerror(spawned));
  }
  pipe_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (finished_) return;
  if (pid_ > 0) kill(pid_, SIGKILL);
  stop();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
  std::filesystem::remove(log_, ignored);
}

void VideoWriter::stop() {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  if (pid_ > 0) {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  pid_ = -1;
}

std::string VideoWriter::ffmpeg_message() const {
  std::ifstream in(log_);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last.empty() ? "no message" : last;
}

void VideoWriter::write_frame(const unsigned char* rgb) {
  if (pipe_ < 0) throw VideoError("video " + path_ + " is already finished");
  std::size_t left = static_cast<std::size_t>(width_) * height_ * 3;
  while (left > 0) {
    const ssize_t n = write(pipe_, rgb, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      stop();
      throw VideoError("ffmpeg stopped while writing " + path_ + ": " + ffmpeg_message());
    }
    rgb += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  stop();
  if (exit_status_ != 0) {
    throw VideoError("ffmpeg failed writing " + path_ + " (exit " + std::to_string(exit_status_) +
                     "): " + ffmpeg_message());
  }
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) throw VideoError("cannot write " + path_ + ": " + error.message());
  finished_ = true;
  std::filesystem::remove(log_, error);
}

}  // namespace ruda
