// Child processes, one launcher for every program ruda starts (ffmpeg, gnuplot, mpirun,
// mujoco-testspeed, the sweep's `ruda run` children): posix_spawn, no shell, so arguments are
// never re-parsed and nothing is quoted.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ruda {

class ChildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// where one of the child's standard streams goes
enum class ChildStream {
  kInherit,  // this process's own
  kNull,     // /dev/null
  kPipe,     // a pipe to this process (stdin: write_stdin; stdout: read_stdout; stderr: the
             // stdout pipe, interleaved)
  kLog,      // ChildOptions::log, truncated (stdout and stderr may share it)
};

struct ChildOptions {
  ChildStream in = ChildStream::kNull, out = ChildStream::kNull, err = ChildStream::kNull;
  std::string log;  // the file for kLog
  // shown after "install it: " when the program is not on PATH (e.g. "apt-get install ffmpeg")
  std::string install_hint;
};

// a started child; the destructor kills (SIGKILL) and reaps one that was not waited for
class ChildProcess {
 public:
  // argv[0] is looked up on PATH unless it holds a '/'. throws ChildError: "<program> not found
  // on PATH (install it: <hint>)", "could not start <program>: <reason>", "cannot write <log>"
  ChildProcess(std::vector<std::string> argv, const ChildOptions& options);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& program() const { return program_; }

  // writes all of bytes to the child's stdin (kPipe); false when the child has stopped reading
  bool write_stdin(const void* bytes, std::size_t size);
  void close_stdin();
  // all the child's stdout (kPipe) until it closes it
  std::string read_stdout();

  // waits for the child to end: its exit status, 128 + the signal when one ended it. repeated
  // calls return the same
  int wait();
  // records the status of a child another wait (wait_for_any) has reaped
  void set_exit_status(int raw_status);
  bool running() const { return pid_ > 0 && !reaped_; }

 private:
  std::string program_;
  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

// waits until one of the running children ends; returns its index in children (which must hold
// at least one running child) after recording its status. it reaps whichever child of this
// process ends first: use it where every child is in `children` (the sweep)
std::size_t wait_for_any(std::vector<ChildProcess>& children);

// runs argv to its end: its exit status and everything it wrote to stdout (stderr as options)
struct ChildOutput {
  int status = 0;
  std::string out;
};
ChildOutput run_capturing(std::vector<std::string> argv, ChildStream err = ChildStream::kNull,
                          const std::string& install_hint = "");

// a program on PATH: its full path, or "" when there is none
std::string find_on_path(const std::string& name);

// this executable's path (to start ruda itself)
std::string self_executable();

}  // namespace ruda
