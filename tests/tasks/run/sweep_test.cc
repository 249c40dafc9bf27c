#include "tasks/run/sweep.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;

using Args = std::vector<std::string>;

const std::string kRuda = "/opt/ruda/bin/ruda";  // never started: plan_sweep only names it

SweepOptions small_grid(const fs::path& out) {
  SweepOptions o;
  o.tasks = {"forward", "halfroll"};
  o.variants = {"ruda", "hc"};
  o.seeds = {1, 2};
  o.iterations = 7;
  o.jobs = 1;
  o.out = out.string();
  return o;
}

std::string threads_of(const SweepPlan& plan) { return std::to_string(plan.threads_per_run); }

Args fresh_run_args(const SweepPlan& plan, const std::string& task, const std::string& variant,
                    int seed, const std::string& dir) {
  return {kRuda,          "run",   "--task",    task,
          "--variant",    variant, "--seed",    std::to_string(seed),
          "--iterations", "7",     "--threads", threads_of(plan),
          "--out",        dir};
}

// a job running `sh -c script` with its log in dir
SweepJob shell_job(const fs::path& dir, const std::string& name, const std::string& script) {
  return {{"sh", "-c", script}, (dir / (name + ".log")).string()};
}

TEST(SweepTest, AFreshFolderPlansEveryRunInGridOrder) {
  const fs::path out = fresh_folder("sweep-fresh") / "sweep";
  const SweepPlan plan = plan_sweep(small_grid(out), kRuda);
  EXPECT_EQ(plan.folder, out.string());
  EXPECT_TRUE(fs::is_directory(out / "runs"));
  EXPECT_TRUE(fs::is_directory(out / "logs"));
  EXPECT_GE(plan.threads_per_run, 1);
  // tasks outermost, then variants, then seeds
  const std::vector<std::string> names = {"forward-ruda-s1", "forward-ruda-s2",  "forward-hc-s1",
                                          "forward-hc-s2",   "halfroll-ruda-s1", "halfroll-ruda-s2",
                                          "halfroll-hc-s1",  "halfroll-hc-s2"};
  ASSERT_EQ(plan.run_dirs.size(), names.size());
  ASSERT_EQ(plan.jobs.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    const std::string dir = (out / "runs" / names[i]).string();
    EXPECT_EQ(plan.run_dirs[i], dir);
    const std::string task = names[i].substr(0, names[i].find('-'));
    const std::string variant = names[i].find("-ruda-") != std::string::npos ? "ruda" : "hc";
    const int seed = names[i].back() - '0';
    EXPECT_EQ(plan.jobs[i].args, fresh_run_args(plan, task, variant, seed, dir));
    EXPECT_EQ(plan.jobs[i].log, (out / "logs" / (names[i] + ".log")).string());
    EXPECT_FALSE(fs::exists(dir));  // the run creates its own folder
  }
  fs::remove_all(out.parent_path());
}

TEST(SweepTest, TheMachinesCoresAreSharedAmongTheRunsAtATime) {
  const fs::path out = fresh_folder("sweep-threads");
  SweepOptions o = small_grid(out);
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  o.jobs = 1;
  EXPECT_EQ(plan_sweep(o, kRuda).threads_per_run, std::max(1, cores));
  o.jobs = 1000;  // more runs at a time than cores: still one thread each
  EXPECT_EQ(plan_sweep(o, kRuda).threads_per_run, 1);
  fs::remove_all(out);
}

TEST(SweepTest, AConfigurationFileIsPassedToEveryNewRun) {
  const fs::path out = fresh_folder("sweep-config");
  const std::string config = (out / "tiny.json").string();
  std::ofstream(config) << "{\"batch_size\": 8}";
  SweepOptions o = small_grid(out / "sweep");
  o.tasks = {"forward"};
  o.variants = {"hc"};
  o.seeds = {3};
  o.config = config;
  const SweepPlan plan = plan_sweep(o, kRuda);
  ASSERT_EQ(plan.jobs.size(), 1u);
  const std::string dir = (out / "sweep" / "runs" / "forward-hc-s3").string();
  EXPECT_EQ(plan.jobs[0].args, (Args{kRuda, "run", "--task", "forward", "--variant", "hc", "--seed",
                                     "3", "--iterations", "7", "--threads", threads_of(plan),
                                     "--config", config, "--out", dir}));
  fs::remove_all(out);
}

TEST(SweepTest, AnEngineIsPassedToNewRunsAndARunOnAnotherIsRefused) {
  const fs::path out = fresh_folder("sweep-engine");
  SweepOptions o = small_grid(out);
  o.tasks = {"forward"};
  o.variants = {"hc"};
  o.seeds = {1};
  o.engine = "dart";
  const SweepPlan plan = plan_sweep(o, kRuda);
  ASSERT_EQ(plan.jobs.size(), 1u);
  Args expected = fresh_run_args(plan, "forward", "hc", 1, plan.run_dirs[0]);
  expected.insert(expected.end() - 2, {"--engine", "dart"});
  EXPECT_EQ(plan.jobs[0].args, expected);
  // a finished MuJoCo run in the folder: a DART grid cannot keep it
  fs::create_directories(plan.run_dirs[0]);
  std::ofstream(fs::path(plan.run_dirs[0]) / "config.json")
      << R"({"engine": "mujoco", "robot_revision": 2})";
  std::ofstream(fs::path(plan.run_dirs[0]) / "summary.json") << "{}";
  try {
    plan_sweep(o, kRuda);
    ADD_FAILURE() << "a MuJoCo run was kept in a DART sweep";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("was run on mujoco, not dart"), std::string::npos)
        << e.what();
  }
  // a finished DART run made before DART's floor was a key stood on the plane: a grid on the
  // lab's box floor cannot keep it, one whose configuration asks for the plane can
  std::ofstream(fs::path(plan.run_dirs[0]) / "config.json")
      << R"({"engine": "dart", "robot_revision": 2})";
  try {
    plan_sweep(o, kRuda);
    ADD_FAILURE() << "a run on the plane was kept in a sweep on the box floor";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("was run on DART's plane floor, not box"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(out / "plane.json") << R"({"dart_floor": "plane"})";
  o.config = (out / "plane.json").string();
  EXPECT_TRUE(plan_sweep(o, kRuda).jobs.empty());
  o.config.clear();
  std::ofstream(fs::path(plan.run_dirs[0]) / "config.json")
      << R"({"engine": "mujoco", "robot_revision": 2})";
  o.engine = "mujoco";
  EXPECT_TRUE(plan_sweep(o, kRuda).jobs.empty());
  // a run an earlier build finished (its config has no robot_revision): another robot's
  std::ofstream(fs::path(plan.run_dirs[0]) / "config.json") << R"({"engine": "mujoco"})";
  try {
    plan_sweep(o, kRuda);
    ADD_FAILURE() << "a run of the earlier robot was kept";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("was run on robot revision 1, not 2"), std::string::npos)
        << e.what();
  }
  fs::remove_all(out);
}

TEST(SweepTest, AFinishedRunIsKeptAnInterruptedOneResumedAnOtherRestarted) {
  const fs::path out = fresh_folder("sweep-resume");
  SweepOptions o = small_grid(out);
  o.tasks = {"forward"};
  o.variants = {"hc"};
  o.seeds = {1, 2, 3};
  const fs::path runs = out / "runs";
  // seed 1 finished, seed 2 checkpointed, seed 3 stopped before its first checkpoint
  for (const char* s : {"forward-hc-s1", "forward-hc-s2"}) {
    fs::create_directories(runs / s);
    std::ofstream(runs / s / "config.json") << R"({"robot_revision": 2})";
  }
  std::ofstream(runs / "forward-hc-s1" / "summary.json") << "{}";
  std::ofstream(runs / "forward-hc-s1" / "checkpoint.bin") << "final";
  std::ofstream(runs / "forward-hc-s2" / "checkpoint.bin") << "partial";
  std::ofstream(runs / "forward-hc-s2" / "progress.csv") << "iteration\n1\n";
  fs::create_directories(runs / "forward-hc-s3");
  std::ofstream(runs / "forward-hc-s3" / "config.json") << "{}";
  std::ofstream(runs / "forward-hc-s3" / "progress.csv") << "iteration\n";

  const SweepPlan plan = plan_sweep(o, kRuda);
  const std::string s1 = (runs / "forward-hc-s1").string(), s2 = (runs / "forward-hc-s2").string(),
                    s3 = (runs / "forward-hc-s3").string();
  EXPECT_EQ(plan.run_dirs, (std::vector<std::string>{s1, s2, s3}));  // finished runs included
  ASSERT_EQ(plan.jobs.size(), 2u);
  EXPECT_EQ(plan.jobs[0].args, (Args{kRuda, "run", "--resume", s2, "--threads", threads_of(plan)}));
  EXPECT_EQ(plan.jobs[0].log, (out / "logs" / "forward-hc-s2.log").string());
  EXPECT_EQ(plan.jobs[1].args, fresh_run_args(plan, "forward", "hc", 3, s3));
  // the finished and the resumed run are untouched; the other is gone, to start over
  EXPECT_EQ(read_all(runs / "forward-hc-s1" / "checkpoint.bin"), "final");
  EXPECT_EQ(read_all(runs / "forward-hc-s2" / "progress.csv"), "iteration\n1\n");
  EXPECT_FALSE(fs::exists(s3));
  fs::remove_all(out);
}

TEST(SweepTest, AFolderThatIsNotARunIsRefusedAndNothingIsRemoved) {
  const fs::path out = fresh_folder("sweep-not-a-run");
  SweepOptions o = small_grid(out);
  o.tasks = {"forward"};
  o.variants = {"hc"};
  o.seeds = {1, 2};
  const fs::path runs = out / "runs";
  // seed 1 stopped before its first checkpoint (it would start over); seed 2's folder holds a
  // user's file under the run's name
  fs::create_directories(runs / "forward-hc-s1");
  std::ofstream(runs / "forward-hc-s1" / "config.json") << "{}";
  fs::create_directories(runs / "forward-hc-s2");
  std::ofstream(runs / "forward-hc-s2" / "notes.txt") << "mine";
  try {
    plan_sweep(o, kRuda);
    FAIL() << "a folder that is not a run was planned over";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((runs / "forward-hc-s2").string()), std::string::npos) << message;
    EXPECT_NE(message.find("not a run"), std::string::npos) << message;
  }
  EXPECT_EQ(read_all(runs / "forward-hc-s2" / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(runs / "forward-hc-s1" / "config.json"));  // checked before removing
  fs::remove_all(out);
}

TEST(SweepTest, BadOptionsAreRefusedBeforeAnythingIsCreated) {
  const fs::path parent = fresh_folder("sweep-bad");
  const fs::path out = parent / "sweep";
  auto refused = [&](SweepOptions o, const std::string& expected) {
    try {
      plan_sweep(o, kRuda);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << expected;
  };
  SweepOptions o = small_grid(out);
  o.tasks = {"forward", "backflip"};
  refused(o, "unknown task 'backflip'");
  o = small_grid(out);
  o.variants = {"ruda", "nope"};
  refused(o, "unknown variant 'nope'");
  o = small_grid(out);
  o.iterations = 0;
  refused(o, "--iterations and --jobs must be at least 1");
  // a run named twice would be planned twice into one folder
  o = small_grid(out);
  o.seeds = {1, 2, 1};
  refused(o, "seed 1 is given twice");
  o = small_grid(out);
  o.variants = {"hc", "hc"};
  refused(o, "variant hc is given twice");
  o = small_grid(out);
  o.jobs = 0;
  refused(o, "--iterations and --jobs must be at least 1");
  o = small_grid(out);
  o.config = (parent / "no-such.json").string();
  refused(o, "cannot read config file " + o.config);
  o = small_grid(out);
  o.config = (parent / "bad.json").string();
  std::ofstream(o.config) << "{\"colour\": \"red\"}";
  refused(o, "unknown key 'colour'");
  fs::remove_all(parent);
}

TEST(SweepTest, RunSweepJobsCountsFailuresAndWritesEachLog) {
  const fs::path dir = fresh_folder("sweep-jobs");
  const std::vector<SweepJob> jobs = {
      shell_job(dir, "a", "echo a ran; exit 0"), shell_job(dir, "b", "echo b failed >&2; exit 1"),
      shell_job(dir, "c", "echo c ran; exit 0"),
      shell_job(dir, "d", "kill -KILL $$"),  // a run killed counts as failed too
  };
  std::vector<std::size_t> calls;
  const int failed = run_sweep_jobs(jobs, 1, [&](std::size_t done) { calls.push_back(done); });
  EXPECT_EQ(failed, 2);
  EXPECT_EQ(calls, (std::vector<std::size_t>{1, 2, 3, 4}));
  EXPECT_EQ(read_all(dir / "a.log"), "a ran\n");
  EXPECT_EQ(read_all(dir / "b.log"), "b failed\n");  // stderr goes to the log as well
  EXPECT_EQ(read_all(dir / "c.log"), "c ran\n");
  EXPECT_TRUE(fs::exists(dir / "d.log"));
  EXPECT_EQ(run_sweep_jobs({shell_job(dir, "ok", "exit 0")}, 3), 0);  // no progress callback
  EXPECT_EQ(run_sweep_jobs({}, 2), 0);
  fs::remove_all(dir);
}

TEST(SweepTest, OneAtATimeRunsTheJobsInOrderWithoutOverlap) {
  const fs::path dir = fresh_folder("sweep-serial");
  const std::string order = (dir / "order").string(), lock = (dir / "lock").string();
  // each job takes a lock (mkdir fails when it is held) and writes its name; a second job
  // running at the same time would find the lock taken
  std::vector<SweepJob> jobs;
  for (const char* name : {"1", "2", "3", "4"}) {
    jobs.push_back(shell_job(dir, name,
                             "mkdir '" + lock + "' || exit 1; echo " + name + " >> '" + order +
                                 "'; sleep 0.02; rmdir '" + lock + "'"));
  }
  EXPECT_EQ(run_sweep_jobs(jobs, 1), 0);
  EXPECT_EQ(read_all(order), "1\n2\n3\n4\n");
  fs::remove_all(dir);
}

TEST(SweepTest, AtOnceJobsRunTogetherButNeverMore) {
  const fs::path dir = fresh_folder("sweep-at-once");
  const std::string d = dir.string();
  // jobs 1 and 2 wait for each other (each ends only once both have started), so they pass
  // only when they run side by side; every job also counts the jobs running at its start
  // (markers are removed before a job ends, and a job starts only after one is reaped)
  auto job = [&](const std::string& name, const std::string& wait_for) {
    std::string s = "touch '" + d + "/running-" + name + "'; ls '" + d +
                    "' | grep -c '^running-' > '" + d + "/count-" + name + "'; ";
    if (!wait_for.empty()) {
      // bounded, so that a sweep that runs them one after the other fails instead of hanging
      s += "touch '" + d + "/started-" + name + "'; i=0; while [ ! -e '" + d + "/started-" +
           wait_for + "' ]; do i=$((i+1)); [ $i -gt 1000 ] && exit 9; sleep 0.01; done; ";
    }
    return shell_job(dir, name, s + "rm '" + d + "/running-" + name + "'");
  };
  const std::vector<SweepJob> jobs = {job("1", "2"), job("2", "1"), job("3", ""), job("4", ""),
                                      job("5", "")};
  std::vector<std::size_t> calls;
  EXPECT_EQ(run_sweep_jobs(jobs, 2, [&](std::size_t done) { calls.push_back(done); }), 0);
  EXPECT_EQ(calls, (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  for (const char* name : {"1", "2", "3", "4", "5"}) {
    const std::string count = read_all(dir / ("count-" + std::string(name)));
    ASSERT_FALSE(count.empty()) << name;
    EXPECT_LE(std::stoi(count), 2) << name;
  }
  fs::remove_all(dir);
}

TEST(SweepTest, TheFailureMessageSaysWhereTheLogsAreAndHowToResume) {
  SweepPlan plan;
  plan.folder = "/data/sweeps/grid";
  EXPECT_EQ(sweep_failure_message(2, plan),
            "2 run(s) failed: see /data/sweeps/grid/logs; run the sweep again to resume them");
}

}  // namespace
}  // namespace ruda
