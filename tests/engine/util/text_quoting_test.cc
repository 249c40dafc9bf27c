#include "engine/util/text_quoting.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace ruda {
namespace {

// what /bin/sh makes of a word: printf's argument printed back
std::string through_the_shell(const std::string& word) {
  const std::string command = "printf '%s' " + word;
  FILE* p = popen(command.c_str(), "r");
  std::string out;
  for (int c; (c = std::fgetc(p)) != EOF;) out += static_cast<char>(c);
  pclose(p);
  return out;
}

TEST(TextQuotingTest, AShellWordIsTheTextItselfAndRunsNothing) {
  EXPECT_EQ(shell_quoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quoted("results/run-1"), "results/run-1");  // a plain path stays as it is
  EXPECT_EQ(shell_quoted("a b"), "'a b'");
  for (const std::string& text :
       {std::string("plain"), std::string("a b"), std::string("it's"), std::string("$(echo ran)"),
        std::string("`echo ran`"), std::string("a\nb"), std::string("\"q\" \\ ; | & * ~"),
        std::string("")}) {
    EXPECT_EQ(through_the_shell(shell_quoted(text)), text) << text;
  }
}

TEST(TextQuotingTest, ACsvCellIsQuotedOnlyWhenItMustBe) {
  EXPECT_EQ(csv_cell("results/run-1"), "results/run-1");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines\r"), "\"two\nlines\r\"");
}

TEST(TextQuotingTest, ASbatchFileNameDoublesItsPercents) {
  EXPECT_EQ(sbatch_filename("/scratch/100%/logs"), "/scratch/100%%/logs");
  EXPECT_EQ(sbatch_filename("/plain"), "/plain");
}

}  // namespace
}  // namespace ruda
