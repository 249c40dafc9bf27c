#include "tasks/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tasks/atomic_file.h"

extern char** environ;

namespace ruda {
namespace {

namespace fs = std::filesystem;

void remove_quietly(const std::string& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

}  // namespace

std::string output_for(const std::string& path) { return path + ".partial"; }

std::string gnuplot_quoted(const std::string& text) {
  // double quotes, so that a line break in text becomes one in the figure
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

void run_gnuplot(const std::string& script, const std::string& script_path,
                 const std::vector<std::string>& outputs) {
  auto clean = [&] {
    remove_quietly(script_path);
    remove_quietly(script_path + ".log");
    for (const auto& o : outputs) remove_quietly(output_for(o));
  };
  write_file_atomically(script_path, script + "\nunset output\n");
  const std::string log = script_path + ".log";
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    clean();
    throw std::runtime_error("cannot write " + log);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  std::string program = "gnuplot", path = script_path;
  char* argv[] = {program.data(), path.data(), nullptr};
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(log_fd);
  if (spawned != 0) {
    clean();
    throw std::runtime_error(
        spawned == ENOENT ? "gnuplot not found on PATH (install it: apt-get install gnuplot-nox)"
                          : "could not start gnuplot");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    clean();
    throw std::runtime_error("gnuplot failed on " + script_path + ": " + last);
  }
  for (const auto& o : outputs) {
    if (!fs::exists(output_for(o))) {
      clean();
      throw std::runtime_error("gnuplot did not write " + o);
    }
    fs::rename(output_for(o), o);
  }
  remove_quietly(script_path);
  remove_quietly(log);
}

}  // namespace ruda
