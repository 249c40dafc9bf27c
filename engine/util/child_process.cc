#include "engine/util/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace ruda {
namespace {

int decode_status(int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw); }

// a child that has exited must not end this process with SIGPIPE while we write to it (a
// handler someone installed is left alone)
void ignore_sigpipe() {
  struct sigaction current {};
  sigaction(SIGPIPE, nullptr, &current);
  if (current.sa_handler == SIG_DFL) signal(SIGPIPE, SIG_IGN);
}

void close_if_open(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

}  // namespace

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::string self_executable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

ChildProcess::ChildProcess(std::vector<std::string> argv, const ChildOptions& o)
    : program_(argv.at(0)) {
  if (o.err == ChildStream::kPipe && o.out != ChildStream::kPipe) {
    throw ChildError("a child's stderr can join only a piped stdout");
  }
  if (o.in == ChildStream::kPipe) ignore_sigpipe();
  int log_fd = -1;
  if (o.out == ChildStream::kLog || o.err == ChildStream::kLog) {
    log_fd = open(o.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) throw ChildError("cannot write " + o.log + ": " + std::strerror(errno));
  }
  int in_pipe[2] = {-1, -1}, out_pipe[2] = {-1, -1};
  if ((o.in == ChildStream::kPipe && pipe2(in_pipe, O_CLOEXEC) != 0) ||
      (o.out == ChildStream::kPipe && pipe2(out_pipe, O_CLOEXEC) != 0)) {
    const int error = errno;
    for (int fd : {log_fd, in_pipe[0], in_pipe[1], out_pipe[0]}) {
      if (fd >= 0) close(fd);
    }
    throw ChildError(std::string("pipe: ") + std::strerror(error));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  auto route = [&](ChildStream s, int target, int pipe_end, int null_flags) {
    switch (s) {
      case ChildStream::kInherit:
        break;
      case ChildStream::kNull:
        posix_spawn_file_actions_addopen(&actions, target, "/dev/null", null_flags, 0);
        break;
      case ChildStream::kPipe:
        posix_spawn_file_actions_adddup2(&actions, pipe_end, target);
        break;
      case ChildStream::kLog:
        posix_spawn_file_actions_adddup2(&actions, log_fd, target);
        break;
    }
  };
  route(o.in, STDIN_FILENO, in_pipe[0], O_RDONLY);
  route(o.out, STDOUT_FILENO, out_pipe[1], O_WRONLY);
  route(o.err, STDERR_FILENO, out_pipe[1], O_WRONLY);  // kPipe: into stdout's pipe
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const int spawned = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  for (int fd : {log_fd, in_pipe[0], out_pipe[1]}) {
    if (fd >= 0) close(fd);
  }
  stdin_ = in_pipe[1];
  stdout_ = out_pipe[0];
  if (spawned != 0) {
    pid_ = -1;
    close_if_open(stdin_);
    close_if_open(stdout_);
    if (spawned == ENOENT && program_.find('/') != std::string::npos) {
      throw ChildError("could not start " + program_ + ": no such file");
    }
    if (spawned == ENOENT) {
      throw ChildError(program_ + " not found on PATH" +
                       (o.install_hint.empty() ? "" : " (install it: " + o.install_hint + ")"));
    }
    throw ChildError("could not start " + program_ + ": " + std::strerror(spawned));
  }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : program_(std::move(other.program_)),
      pid_(other.pid_),
      stdin_(other.stdin_),
      stdout_(other.stdout_),
      reaped_(other.reaped_),
      status_(other.status_) {
  other.pid_ = -1;
  other.stdin_ = other.stdout_ = -1;
}

ChildProcess::~ChildProcess() {
  close_if_open(stdin_);
  close_if_open(stdout_);
  if (running()) {
    kill(pid_, SIGKILL);
    wait();
  }
}

bool ChildProcess::write_stdin(const void* bytes, std::size_t size) {
  const char* p = static_cast<const char*>(bytes);
  while (size > 0) {
    const ssize_t n = write(stdin_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void ChildProcess::close_stdin() { close_if_open(stdin_); }

std::string ChildProcess::read_stdout() {
  std::string out;
  char buffer[4096];
  while (stdout_ >= 0) {
    const ssize_t n = read(stdout_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  close_if_open(stdout_);
  return out;
}

int ChildProcess::wait() {
  close_stdin();
  if (pid_ > 0 && !reaped_) {
    int raw = 0;
    while (waitpid(pid_, &raw, 0) < 0 && errno == EINTR) {
    }
    set_exit_status(raw);
  }
  return status_;
}

void ChildProcess::set_exit_status(int raw_status) {
  status_ = decode_status(raw_status);
  reaped_ = true;
}

std::size_t wait_for_any(std::vector<ChildProcess>& children) {
  for (;;) {
    int raw = 0;
    const pid_t pid = waitpid(-1, &raw, 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) throw ChildError(std::string("waitpid: ") + std::strerror(errno));
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (children[i].running() && children[i].pid() == pid) {
        children[i].set_exit_status(raw);
        return i;
      }
    }
  }
}

ChildOutput run_capturing(std::vector<std::string> argv, ChildStream err,
                          const std::string& install_hint) {
  ChildProcess child(std::move(argv),
                     {ChildStream::kNull, ChildStream::kPipe, err, "", install_hint});
  ChildOutput result;
  result.out = child.read_stdout();
  result.status = child.wait();
  return result;
}

}  // namespace ruda
