#include "engine/util/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;

// PATH set for one test and put back after it (find_on_path and posix_spawnp read it)
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path) {
    const char* old = std::getenv("PATH");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() {
    if (had_) {
      setenv("PATH", old_.c_str(), 1);
    } else {
      unsetenv("PATH");
    }
  }

 private:
  bool had_ = false;
  std::string old_;
};

TEST(ChildProcessTest, RunCapturingGivesTheExitStatusAndStdout) {
  const ChildOutput r = run_capturing({"sh", "-c", "echo hi; exit 3"});
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.out, "hi\n");
}

TEST(ChildProcessTest, ArgumentsReachTheProgramAsTheyAreWithNoShellParsing) {
  const ChildOutput r = run_capturing({"printf", "%s|", "a b", "$HOME", "'q'", "x;y", ""});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "a b|$HOME|'q'|x;y||");
}

TEST(ChildProcessTest, StderrIsDroppedByDefaultAndJoinsStdoutWhenPiped) {
  const std::vector<std::string> argv = {"sh", "-c", "echo out; echo err >&2; echo more"};
  EXPECT_EQ(run_capturing(argv).out, "out\nmore\n");
  // one pipe for both: the lines arrive in the order the child wrote them
  EXPECT_EQ(run_capturing(argv, ChildStream::kPipe).out, "out\nerr\nmore\n");
}

TEST(ChildProcessTest, OutputLargerThanAPipeBufferIsReadWhole) {
  const ChildOutput r = run_capturing({"head", "-c", "300000", "/dev/zero"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string(300000, '\0'));
}

TEST(ChildProcessTest, StderrCanJoinOnlyAPipedStdout) {
  ChildOptions o;
  o.err = ChildStream::kPipe;
  EXPECT_EQ(testing::error_message<ChildError>([&] { ChildProcess({"true"}, o); }),
            "a child's stderr can join only a piped stdout");
}

TEST(ChildProcessTest, LogReceivesStdoutAndStderrAndIsTruncated) {
  const fs::path dir = fresh_folder("child-log");
  const std::string log = (dir / "child.log").string();
  std::ofstream(log) << "an older, longer log that must not survive\n";
  ChildOptions o;
  o.out = o.err = ChildStream::kLog;
  o.log = log;
  ChildProcess child({"sh", "-c", "echo a; echo b >&2; echo c"}, o);
  EXPECT_EQ(child.wait(), 0);
  EXPECT_EQ(read_all(log), "a\nb\nc\n");
  fs::remove_all(dir);
}

TEST(ChildProcessTest, AnUnwritableLogIsRefusedBeforeStarting) {
  ChildOptions o;
  o.out = ChildStream::kLog;
  o.log = "/no/such/folder/child.log";
  const std::string message =
      testing::error_message<ChildError>([&] { ChildProcess({"true"}, o); });
  EXPECT_EQ(message.rfind("cannot write /no/such/folder/child.log: ", 0), 0u) << message;
}

TEST(ChildProcessTest, AMissingProgramNamesItselfAndTheInstallHint) {
  ChildOptions o;
  o.install_hint = "apt-get install ruda-nothing";
  EXPECT_EQ(testing::error_message<ChildError>([&] { ChildProcess({"ruda-no-such-program"}, o); }),
            "ruda-no-such-program not found on PATH (install it: apt-get install ruda-nothing)");
  // without a hint, no empty parenthesis
  EXPECT_EQ(testing::error_message<ChildError>(
                [] { ChildProcess({"ruda-no-such-program"}, ChildOptions{}); }),
            "ruda-no-such-program not found on PATH");
  EXPECT_EQ(testing::error_message<ChildError>([] {
              run_capturing({"ruda-no-such-program"}, ChildStream::kNull, "get it somewhere");
            }),
            "ruda-no-such-program not found on PATH (install it: get it somewhere)");
}

TEST(ChildProcessTest, WrittenStdinReachesTheChildByteForByte) {
  const fs::path dir = fresh_folder("child-stdin");
  ChildOptions o;
  o.in = ChildStream::kPipe;
  o.out = ChildStream::kLog;
  o.log = (dir / "cat.log").string();
  // more than a pipe holds, with NUL bytes: cat must be read from while we write
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += static_cast<char>(i % 251);
  ChildProcess cat({"cat"}, o);
  ASSERT_TRUE(cat.write_stdin(bytes.data(), bytes.size()));
  cat.close_stdin();
  EXPECT_EQ(cat.wait(), 0);
  EXPECT_EQ(read_all(o.log), bytes);
  fs::remove_all(dir);
}

TEST(ChildProcessTest, WritingToAChildThatEndedFailsInsteadOfKillingThisProcess) {
  ChildOptions o;
  o.in = ChildStream::kPipe;
  std::vector<ChildProcess> children;
  children.emplace_back(std::vector<std::string>{"true"}, o);
  // reaped without closing its stdin (wait() would close it): the pipe has no reader left
  ASSERT_EQ(wait_for_any(children), 0u);
  const std::string bytes(1 << 20, 'x');
  EXPECT_FALSE(children[0].write_stdin(bytes.data(), bytes.size()));
  EXPECT_EQ(children[0].wait(), 0);
}

TEST(ChildProcessTest, AChildEndedBySignalGives128PlusTheSignal) {
  EXPECT_EQ(run_capturing({"sh", "-c", "kill -TERM $$"}).status, 128 + SIGTERM);
  ChildOptions o;
  o.in = ChildStream::kPipe;
  ChildProcess cat({"cat"}, o);  // blocked on its stdin until killed
  ASSERT_EQ(kill(cat.pid(), SIGKILL), 0);
  EXPECT_EQ(cat.wait(), 128 + SIGKILL);
}

TEST(ChildProcessTest, WaitIsIdempotent) {
  ChildProcess child({"sh", "-c", "exit 7"}, ChildOptions{});
  EXPECT_TRUE(child.running());
  EXPECT_GT(child.pid(), 0);
  EXPECT_EQ(child.program(), "sh");
  EXPECT_EQ(child.wait(), 7);
  EXPECT_FALSE(child.running());
  EXPECT_EQ(child.wait(), 7);
  EXPECT_EQ(child.wait(), 7);
}

TEST(ChildProcessTest, WaitForAnyReturnsTheChildThatEnded) {
  ChildOptions blocked;
  blocked.in = ChildStream::kPipe;  // cat ends only once its stdin is closed
  std::vector<ChildProcess> children;
  children.reserve(3);
  children.emplace_back(std::vector<std::string>{"cat"}, blocked);
  children.emplace_back(std::vector<std::string>{"sh", "-c", "exit 4"}, ChildOptions{});
  children.emplace_back(std::vector<std::string>{"cat"}, blocked);
  EXPECT_EQ(wait_for_any(children), 1u);
  EXPECT_FALSE(children[1].running());
  EXPECT_EQ(children[1].wait(), 4);  // the status wait_for_any recorded
  EXPECT_TRUE(children[0].running());
  EXPECT_TRUE(children[2].running());

  children[2].close_stdin();
  EXPECT_EQ(wait_for_any(children), 2u);
  EXPECT_EQ(children[2].wait(), 0);
  EXPECT_TRUE(children[0].running());
  children[0].close_stdin();
  EXPECT_EQ(wait_for_any(children), 0u);
  EXPECT_EQ(children[0].wait(), 0);
}

TEST(ChildProcessTest, TheDestructorKillsAndReapsARunningChild) {
  pid_t pid = -1;
  {
    ChildOptions o;
    o.in = ChildStream::kPipe;
    ChildProcess cat({"cat"}, o);
    pid = cat.pid();
    ASSERT_EQ(kill(pid, 0), 0);
  }
  // reaped too: no zombie is left under that id
  errno = 0;
  EXPECT_EQ(kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST(ChildProcessTest, AMovedChildIsOwnedByItsNewObjectOnly) {
  ChildProcess a({"sh", "-c", "exit 5"}, ChildOptions{});
  const pid_t pid = a.pid();
  ChildProcess b(std::move(a));
  EXPECT_FALSE(a.running());  // NOLINT(bugprone-use-after-move): the moved-from state is tested
  EXPECT_TRUE(b.running());
  EXPECT_EQ(b.pid(), pid);
  EXPECT_EQ(b.wait(), 5);
}

TEST(ChildProcessTest, FindOnPathGivesTheFirstExecutableMatch) {
  const fs::path dir = fresh_folder("child-path");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "tool") << "not executable\n";
  std::ofstream(dir / "b" / "tool") << "#!/bin/sh\necho found\n";
  fs::permissions(dir / "b" / "tool", fs::perms::owner_all);
  {
    const ScopedPath path((dir / "missing").string() + ":" + (dir / "a").string() + ":" +
                          (dir / "b").string());
    EXPECT_EQ(find_on_path("tool"), (dir / "b" / "tool").string());
    EXPECT_EQ(find_on_path("ruda-no-such-program"), "");
    // and the launcher finds the same program
    EXPECT_EQ(run_capturing({"tool"}).out, "found\n");
  }
  const std::string sh = find_on_path("sh");
  ASSERT_FALSE(sh.empty());
  EXPECT_EQ(fs::path(sh).filename(), "sh");
  EXPECT_TRUE(fs::exists(sh));
  fs::remove_all(dir);
}

TEST(ChildProcessTest, SelfExecutableIsThisTestBinary) {
  const std::string self = self_executable();
  EXPECT_TRUE(fs::path(self).is_absolute());
  EXPECT_EQ(fs::path(self).filename(), "engine_tests");
  EXPECT_TRUE(fs::equivalent(self, "/proc/self/exe"));
}

}  // namespace
}  // namespace ruda
