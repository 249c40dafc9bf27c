#include "tasks/run/slurm_array.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::error_message;
using testing::fresh_folder;
using testing::read_all;

using Args = std::vector<std::string>;

const std::string kRuda = "/opt/ruda/bin/ruda";  // never started by these tests but the last

// forward x {ruda, hc} x seeds {1, 2}: 4 runs, with the Slurm options' threads
SweepOptions four_runs(const fs::path& out, int threads) {
  SweepOptions o;
  o.tasks = {"forward"};
  o.variants = {"ruda", "hc"};
  o.seeds = {1, 2};
  o.iterations = 3;
  o.threads = threads;
  o.out = out.string();
  return o;
}

SlurmAnalysis analyze_only(const SweepPlan& plan) {
  SlurmAnalysis a;
  a.analyze = {kRuda, "analyze"};
  a.analyze.insert(a.analyze.end(), plan.run_dirs.begin(), plan.run_dirs.end());
  return a;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, '\t');) fields.push_back(f);
  return fields;
}

bool has_line(const std::string& text, const std::string& line) {
  for (const auto& l : lines_of(text)) {
    if (l == line) return true;
  }
  return false;
}

TEST(SlurmArrayTest, OneArrayTaskPerRunWithItsCpusAndTheFaultOptions) {
  const fs::path out = fresh_folder("slurm-array") / "sweep";
  const SweepPlan plan = plan_sweep(four_runs(out, 3), kRuda);
  SlurmOptions o;
  o.cpus_per_run = 3;
  o.partition = "batch";
  o.time = "04:00:00";
  const SlurmScripts s = write_slurm_scripts(plan, o, analyze_only(plan));
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.array_tasks, 4);
  EXPECT_EQ(s.cpus_per_task, 3);
  const std::string script = read_all(s.array_script);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --array=0-3", "#SBATCH --ntasks=1", "#SBATCH --cpus-per-task=3",
        "#SBATCH --partition=batch", "#SBATCH --time=04:00:00", "#SBATCH --requeue",
        "#SBATCH --signal=B:TERM@60", "#SBATCH --job-name=ruda-sweep", "per_task=1", "threads=3",
        "launch=()"}) {
    EXPECT_TRUE(has_line(script, line)) << line << "\n" << script;
  }
  const std::string logs = (fs::absolute(out) / "logs" / "slurm-%A_%a.out").string();
  EXPECT_TRUE(has_line(script, "#SBATCH --output=" + logs)) << script;
  EXPECT_TRUE(has_line(script, "#SBATCH --chdir=" + fs::current_path().string())) << script;
  EXPECT_TRUE(has_line(script, "tasks=" + s.tasks_file)) << script;
  EXPECT_EQ(fs::path(s.tasks_file).parent_path(), fs::absolute(out) / "slurm");
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, APercentInTheFolderIsDoubledWhereSlurmExpandsIt) {
  const fs::path out = fresh_folder("slurm-percent") / "sweep%j";
  const SweepPlan plan = plan_sweep(four_runs(out, 1), kRuda);
  const SlurmScripts s = write_slurm_scripts(plan, SlurmOptions{}, analyze_only(plan));
  const std::string logs = (fs::absolute(out).parent_path() / "sweep%%j" / "logs").string();
  EXPECT_TRUE(has_line(read_all(s.array_script), "#SBATCH --output=" + logs + "/slurm-%A_%a.out"));
  EXPECT_TRUE(
      has_line(read_all(s.analysis_script), "#SBATCH --output=" + logs + "/slurm-analysis-%j.out"));
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, AFolderWithWhiteSpaceIsRefusedBeforeAnythingIsCreated) {
  const fs::path parent = fresh_folder("slurm-space");
  const fs::path out = parent / "my sweep";
  EXPECT_NE(error_message([&] { check_folders_for_slurm(out.string()); }).find("white space"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NO_THROW(check_folders_for_slurm((parent / "sweep").string()));
  fs::remove_all(parent);
}

TEST(SlurmArrayTest, TheTasksFileHoldsTheLocalSweepsCommandsInGridOrder) {
  const fs::path out = fresh_folder("slurm-tasks") / "sweep";
  const SweepPlan plan = plan_sweep(four_runs(out, 2), kRuda);
  // the local sweep's runs on the same grid, 2 threads each
  SweepOptions local = four_runs(out, 0);
  local.jobs = 1;
  const SweepPlan local_plan = plan_sweep(local, kRuda);
  SlurmOptions o;
  o.cpus_per_run = 2;
  const std::vector<std::string> lines =
      lines_of(read_all(write_slurm_scripts(plan, o, analyze_only(plan)).tasks_file));
  ASSERT_EQ(lines.size(), 4u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string> f = fields_of(lines[i]);
    ASSERT_GT(f.size(), 2u);
    EXPECT_EQ(f[0], plan.run_dirs[i]);
    EXPECT_EQ(f[1], plan.jobs[i].log);
    EXPECT_EQ(Args(f.begin() + 2, f.end()), plan.jobs[i].args);
    // the local sweep's, but for its threads (which never change results)
    Args expected = local_plan.jobs[i].args;
    for (std::size_t a = 0; a + 1 < expected.size(); ++a) {
      if (expected[a] == "--threads") expected[a + 1].assign(1, '2');
    }
    EXPECT_EQ(Args(f.begin() + 2, f.end()), expected);
  }
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, RunsPerNodePacksRunsIntoFewerWiderTasks) {
  const fs::path out = fresh_folder("slurm-pack") / "sweep";
  const SweepPlan plan = plan_sweep(four_runs(out, 2), kRuda);
  SlurmOptions o;
  o.cpus_per_run = 2;
  o.runs_per_node = 3;
  const SlurmScripts s = write_slurm_scripts(plan, o, analyze_only(plan));
  EXPECT_EQ(s.array_tasks, 2);  // 3 runs, then 1
  EXPECT_EQ(s.cpus_per_task, 6);
  const std::string script = read_all(s.array_script);
  EXPECT_TRUE(has_line(script, "#SBATCH --array=0-1")) << script;
  EXPECT_TRUE(has_line(script, "#SBATCH --cpus-per-task=6")) << script;
  EXPECT_TRUE(has_line(script, "per_task=3")) << script;
  // more runs per node than runs: one task, as wide as the runs
  o.runs_per_node = 10;
  const SlurmScripts one = write_slurm_scripts(plan, o, analyze_only(plan));
  EXPECT_EQ(one.array_tasks, 1);
  EXPECT_EQ(one.cpus_per_task, 8);
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, MpiRanksRunEachRunUnderSrun) {
  const fs::path out = fresh_folder("slurm-mpi") / "sweep";
  const SweepPlan plan = plan_sweep(four_runs(out, 4), kRuda);
  SlurmOptions o;
  o.cpus_per_run = 4;
  o.mpi_ranks = 8;
  o.runs_per_node = 2;
  const SlurmScripts s = write_slurm_scripts(plan, o, analyze_only(plan));
  const std::string script = read_all(s.array_script);
  EXPECT_EQ(s.array_tasks, 2);
  EXPECT_TRUE(has_line(script, "#SBATCH --ntasks=16")) << script;
  EXPECT_TRUE(has_line(script, "#SBATCH --cpus-per-task=4")) << script;
  EXPECT_TRUE(has_line(script, "launch=(srun --mpi=pmix --kill-on-bad-exit=1 --exact -n 8 -c 4)"))
      << script;
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, TheAnalysisRunsTheClaimsOnlyWhenEveryRunHasFinished) {
  const fs::path out = fresh_folder("slurm-analysis") / "sweep";
  const SweepPlan plan = plan_sweep(four_runs(out, 1), kRuda);
  SlurmOptions o;
  SlurmAnalysis a = analyze_only(plan);
  std::string script = read_all(write_slurm_scripts(plan, o, a).analysis_script);
  std::string expected = "exec " + kRuda + " analyze";
  for (const auto& d : plan.run_dirs) expected += " " + d;
  EXPECT_TRUE(has_line(script, expected)) << script;
  EXPECT_TRUE(has_line(script, "#SBATCH --job-name=ruda-sweep-analysis")) << script;
  EXPECT_EQ(script.find("summary.json"), std::string::npos);
  a.complete = {kRuda, "reproduce", "--claims", "my claims.json"};
  script = read_all(write_slurm_scripts(plan, o, a).analysis_script);
  EXPECT_NE(script.find("[ -e \"$dir/summary.json\" ] || missing"), std::string::npos) << script;
  EXPECT_TRUE(has_line(script, "  exec " + kRuda + " reproduce --claims 'my claims.json'"))
      << script;
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, AFinishedGridHasNoArrayOnlyItsAnalysis) {
  const fs::path out = fresh_folder("slurm-done") / "sweep";
  SweepOptions opts = four_runs(out, 1);
  for (const auto& d : plan_sweep(opts, kRuda).run_dirs) {
    fs::create_directories(d);
    std::ofstream(fs::path(d) / "config.json") << R"({"robot_revision": 2})";
    std::ofstream(fs::path(d) / "summary.json") << "{}";
  }
  const SweepPlan plan = plan_sweep(opts, kRuda);
  const SlurmScripts s = write_slurm_scripts(plan, SlurmOptions{}, analyze_only(plan));
  EXPECT_EQ(s.runs, 0);
  EXPECT_TRUE(s.array_script.empty());
  EXPECT_TRUE(fs::exists(s.analysis_script));
  fs::remove_all(out.parent_path());
}

TEST(SlurmArrayTest, BadOptionsAreRefusedInOneLine) {
  auto refused = [](auto change) {
    SlurmOptions o;
    change(o);
    return error_message<std::invalid_argument>([&] { check_slurm_options(o); });
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {refused([](SlurmOptions& o) { o.cpus_per_run = 0; }), "--cpus-per-run must be at least 1"},
      {refused([](SlurmOptions& o) { o.runs_per_node = 0; }), "--runs-per-node must be at least 1"},
      {refused([](SlurmOptions& o) { o.mpi_ranks = 0; }), "--mpi-ranks must be at least 1"},
      {refused([](SlurmOptions& o) { o.time = "4h"; }), "--time must be HH:MM:SS"},
      {refused([](SlurmOptions& o) { o.time = "12:61:00"; }), "not '12:61:00'"},
      {refused([](SlurmOptions& o) { o.time = "1:00"; }), "--time must be"},
      {refused([](SlurmOptions& o) { o.time = "12:00:60"; }), "--time must be"},
      {refused([](SlurmOptions& o) { o.time = "12345:00:00"; }), "--time must be"},
      {refused([](SlurmOptions& o) { o.time = "-01:00:00"; }), "--time must be"},
      {refused([](SlurmOptions& o) { o.time = "1-2-03:00:00"; }), "--time must be"},
      {refused([](SlurmOptions& o) { o.time = "01:00:00:00"; }), "--time must be"},
      {refused([](SlurmOptions& o) { o.partition = "a b"; }), "is not a Slurm partition name"},
  };
  for (const auto& [message, expected] : cases) {
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  for (const char* good : {"04:00:00", "2-00:00:00", "100:00:00", "0:59:59", "9999:00:00"}) {
    SlurmOptions o;
    o.time = good;
    EXPECT_NO_THROW(check_slurm_options(o)) << good;
  }
  // a bad option writes nothing
  const fs::path out = fresh_folder("slurm-bad") / "sweep";
  const SweepPlan plan = plan_sweep(four_runs(out, 1), kRuda);
  SlurmOptions o;
  o.cpus_per_run = 0;
  EXPECT_THROW(write_slurm_scripts(plan, o, analyze_only(plan)), std::invalid_argument);
  EXPECT_FALSE(fs::exists(out / "slurm"));
  fs::remove_all(out.parent_path());
}

// the array script itself, run by bash as Slurm would (SLURM_ARRAY_TASK_ID set) with a ruda
// that only records its arguments: each task picks its lines, and a requeued task resumes a
// checkpointed run, skips a finished one and starts again one that has no checkpoint
TEST(SlurmArrayTest, AnArrayTaskRunsItsLinesAndARequeuedOneResumes) {
  const fs::path root = fresh_folder("slurm-run");
  const fs::path fake = root / "fake-ruda";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "dir=\n"  // the run folder: the argument after --out or --resume
                         "for a; do [ \"$prev\" = --out ] || [ \"$prev\" = --resume ] && "
                         "dir=$a; prev=$a; done\n"
                         "mkdir -p \"$dir\"\n"
                         "echo \"$*\" > \"$dir/args\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  SweepOptions opts = four_runs(root / "sweep", 2);
  const SweepPlan plan = plan_sweep(opts, fake.string());
  SlurmOptions o;
  o.cpus_per_run = 2;
  o.runs_per_node = 2;
  const SlurmScripts s = write_slurm_scripts(plan, o, analyze_only(plan));
  auto run_task = [&](int index) {
    const std::string command = "SLURM_ARRAY_TASK_ID=" + std::to_string(index) + " bash " +
                                s.array_script + " > " + (root / "task.out").string() + " 2>&1";
    return std::system(command.c_str());
  };
  ASSERT_EQ(run_task(1), 0) << read_all(root / "task.out");  // runs 3 and 4 (2 per task)
  EXPECT_FALSE(fs::exists(fs::path(plan.run_dirs[0]) / "args"));
  for (int i : {2, 3}) {
    const std::string args = read_all(fs::path(plan.run_dirs[i]) / "args");
    EXPECT_NE(args.find("run --task forward --variant hc --seed " + std::to_string(i - 1)),
              std::string::npos)
        << args;
    EXPECT_NE(args.find("--threads 2"), std::string::npos) << args;
  }
  // requeued: run 3 checkpointed, run 4 finished, run 1 killed before its first checkpoint
  std::ofstream(fs::path(plan.run_dirs[2]) / "checkpoint.bin") << "x";
  std::ofstream(fs::path(plan.run_dirs[3]) / "summary.json") << "{}";
  fs::remove(fs::path(plan.run_dirs[3]) / "args");
  ASSERT_EQ(run_task(1), 0) << read_all(root / "task.out");
  EXPECT_EQ(read_all(fs::path(plan.run_dirs[2]) / "args"),
            "run --resume " + plan.run_dirs[2] + " --threads 2\n");
  EXPECT_FALSE(fs::exists(fs::path(plan.run_dirs[3]) / "args"));
  fs::create_directories(plan.run_dirs[0]);
  std::ofstream(fs::path(plan.run_dirs[0]) / "config.json") << "{}";
  std::ofstream(fs::path(plan.run_dirs[0]) / "stale") << "x";
  ASSERT_EQ(run_task(0), 0) << read_all(root / "task.out");
  EXPECT_FALSE(fs::exists(fs::path(plan.run_dirs[0]) / "stale"));
  EXPECT_TRUE(fs::exists(fs::path(plan.run_dirs[0]) / "args"));
  // a folder that is not a run (no config.json) is never removed: ruda run decides (and refuses
  // a folder holding anything but its own temporaries)
  fs::remove_all(plan.run_dirs[1]);
  fs::create_directories(plan.run_dirs[1]);
  std::ofstream(fs::path(plan.run_dirs[1]) / "notes.txt") << "mine";
  ASSERT_EQ(run_task(0), 0) << read_all(root / "task.out");
  EXPECT_EQ(read_all(fs::path(plan.run_dirs[1]) / "notes.txt"), "mine");
  // each run's output goes to its log, as in a local sweep
  EXPECT_TRUE(fs::exists(plan.jobs[0].log));
  fs::remove_all(root);
}

}  // namespace
}  // namespace ruda
