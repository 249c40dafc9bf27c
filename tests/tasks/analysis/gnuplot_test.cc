#include "tasks/analysis/gnuplot.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;

// the terminal analysis.cc and compare_report.cc draw with
const char* kTerminal = "set terminal pngcairo size 320,240\n";

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

int temporaries_in(const fs::path& dir) {
  int n = 0;
  for (const auto& name : names_in(dir)) n += name.find(".tmp-") != std::string::npos;
  return n;
}

bool is_png(const fs::path& p) { return read_all(p).rfind("\x89PNG\r\n", 0) == 0; }

// the message of the std::runtime_error f throws ("" when none)
TEST(GnuplotTest, OutputsAppearUnderTheirNamesAndNothingElseIsLeft) {
  const fs::path dir = fresh_folder("gnuplot-ok");
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
  const std::string script = std::string(kTerminal) + "set output " +
                             gnuplot_quoted(output_for(a)) + "\nplot x\nset output " +
                             gnuplot_quoted(output_for(b)) + "\nplot sin(x)\n";
  run_gnuplot(script, (dir / ".figures.gp").string(), {a, b});
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"a.png", "b.png"}));
  EXPECT_TRUE(is_png(a));
  EXPECT_TRUE(is_png(b));
  fs::remove_all(dir);
}

TEST(GnuplotTest, QuotedTextIsDataNeverCode) {
  // through gnuplot itself: a folder, a title and a data file named with commands, quotes and
  // line breaks; the figure is written under the hostile name and no command runs
  const fs::path dir = fresh_folder("gnuplot-hostile");
  const fs::path marker = dir / "MARK";
  const std::string hostile =
      "a`touch " + marker.string() + "`$(touch " + marker.string() + ")'\"\n\r\xe2\x80\xa8%";
  fs::create_directories(dir / hostile);
  const std::string png = (dir / hostile / "figure.png").string();
  const std::string data = (dir / hostile / "data.txt").string();
  std::ofstream(data) << "1 2\n2 3\n";
  const std::string script = std::string(kTerminal) + "set output " +
                             gnuplot_quoted(output_for(png)) + "\nset title " +
                             gnuplot_quoted(hostile) + "\nplot " + gnuplot_quoted(data) +
                             " using 1:2 with lines title " + gnuplot_quoted(hostile) + "\n";
  run_gnuplot(script, (dir / ".figures.gp").string(), {png});
  EXPECT_TRUE(is_png(png));
  EXPECT_FALSE(fs::exists(marker));
  fs::remove_all(dir);
}

TEST(GnuplotTest, OutputForIsATemporaryNameBesideThePath) {
  const std::string path = "/some/folder/figure.png";
  const std::string t = output_for(path);
  EXPECT_EQ(t.rfind(path + ".tmp-", 0), 0u) << t;
  EXPECT_EQ(output_for(path), t);  // a script can name it before it exists
  EXPECT_NE(output_for("/some/folder/other.png"), t);
}

TEST(GnuplotTest, AScriptErrorThrowsAndLeavesNoOutputOrTemporary) {
  const fs::path dir = fresh_folder("gnuplot-error");
  const std::string a = (dir / "a.png").string();
  std::ofstream(a) << "the figure of an earlier analysis";
  const std::string script_path = (dir / ".figures.gp").string();
  const std::string script = std::string(kTerminal) + "set output " +
                             gnuplot_quoted(output_for(a)) + "\nplot no_such_function(x)\n";
  const std::string message =
      testing::error_message<std::runtime_error>([&] { run_gnuplot(script, script_path, {a}); });
  EXPECT_NE(message.find("gnuplot failed on " + script_path + ": "), std::string::npos) << message;
  // gnuplot's own complaint comes with it
  EXPECT_NE(message.find("no_such_function"), std::string::npos) << message;
  EXPECT_EQ(temporaries_in(dir), 0);
  EXPECT_EQ(names_in(dir), std::set<std::string>{"a.png"});
  EXPECT_EQ(read_all(a), "the figure of an earlier analysis");  // not replaced
  fs::remove_all(dir);
}

TEST(GnuplotTest, AnOutputTheScriptDidNotWriteIsAnError) {
  const fs::path dir = fresh_folder("gnuplot-missing");
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
  // the script writes b only: a is missing, and b must not appear either
  const std::string script =
      std::string(kTerminal) + "set output " + gnuplot_quoted(output_for(b)) + "\nplot x\n";
  const std::string message = testing::error_message<std::runtime_error>([&] {
    run_gnuplot(script, (dir / ".figures.gp").string(), {a, b});
  });
  EXPECT_EQ(message, "gnuplot did not write " + a);
  EXPECT_TRUE(names_in(dir).empty());
  fs::remove_all(dir);
}

TEST(GnuplotTest, AnOutputWrittenBeforeAMissingOneDoesNotAppear) {
  const fs::path dir = fresh_folder("gnuplot-half");
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
  // a is written, b is not: all outputs appear or none does
  const std::string script =
      std::string(kTerminal) + "set output " + gnuplot_quoted(output_for(a)) + "\nplot x\n";
  const std::string message = testing::error_message<std::runtime_error>([&] {
    run_gnuplot(script, (dir / ".figures.gp").string(), {a, b});
  });
  EXPECT_EQ(message, "gnuplot did not write " + b);
  EXPECT_TRUE(names_in(dir).empty());
  fs::remove_all(dir);
}

TEST(GnuplotTest, AMissingGnuplotIsNamedWithItsPackage) {
  const fs::path dir = fresh_folder("gnuplot-absent");
  const fs::path empty = dir / "empty-path";
  fs::create_directories(empty);
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", empty.c_str(), 1);
  const std::string message = testing::error_message<std::runtime_error>(
      [&] { run_gnuplot("plot x\n", (dir / ".figures.gp").string(), {(dir / "a.png").string()}); });
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(message, "gnuplot not found on PATH (install it: apt-get install gnuplot-nox)");
  EXPECT_EQ(names_in(dir), std::set<std::string>{"empty-path"});
  fs::remove_all(dir);
}

TEST(GnuplotTest, QuotedTextIsSingleQuotedWithControlCharactersJoinedAsOctal) {
  EXPECT_EQ(gnuplot_quoted("plain"), "'plain'");
  EXPECT_EQ(gnuplot_quoted(""), "''");
  EXPECT_EQ(gnuplot_quoted("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quoted("say \"hi\" C:\\dir"), "'say \"hi\" C:\\dir'");
  EXPECT_EQ(gnuplot_quoted("two\nlines"), "'two'.\"\\012\".'lines'");
  EXPECT_EQ(gnuplot_quoted("`x` $(y)"), "'`x` $(y)'");
}

TEST(GnuplotTest, GnuplotReadsAQuotedStringBackAsTheText) {
  // the real reader: what gnuplot prints of the quoted string is the text itself
  const fs::path dir = fresh_folder("gnuplot-quoted");
  const std::string text =
      "a \"quote\", a 'single', a back\\slash, \\n and \\101 as typed, `echo run` $(echo run),"
      "\nand a second line\r\t";
  const std::string printed = (dir / "printed.txt").string();
  const std::string script = "set print " + gnuplot_quoted(printed) + "\nprint " +
                             gnuplot_quoted(text) + "\nunset print\n";
  run_gnuplot(script, (dir / ".print.gp").string(), {});
  EXPECT_EQ(read_all(printed), text + "\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ruda
