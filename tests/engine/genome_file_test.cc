#include "engine/genome_file.h"

#include <gtest/gtest.h>

#include <string>

namespace ruda {
namespace {

std::string numbers(int n, double v = 0.5) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    if (i) s += ",";
    s += std::to_string(v);
  }
  return s + "]";
}

// concatenation by append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string
std::string cat(std::initializer_list<std::string> parts) {
  std::string s;
  for (const auto& p : parts) s.append(p);
  return s;
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    parse_genomes(text, "g.json");
    FAIL() << "no error for " << text.substr(0, 40);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(GenomeFileTest, ReadsEveryAcceptedShape) {
  EXPECT_EQ(parse_genomes(numbers(308), "g").size(), 1u);
  EXPECT_EQ(parse_genomes(cat({"[", numbers(308), ",", numbers(308), "]"}), "g").size(), 2u);
  EXPECT_EQ(parse_genomes(cat({"{\"genome\": ", numbers(308), "}"}), "g").size(), 1u);
  auto many = parse_genomes(cat({"{\"genomes\": [", numbers(308, 0.25), "]}"}), "g");
  ASSERT_EQ(many.size(), 1u);
  EXPECT_EQ(many[0][307], 0.25);
}

TEST(GenomeFileTest, RejectsBadInputWithAClearMessage) {
  expect_error(numbers(307), "g.json: genome has 307 values, expected 308");
  expect_error("[1, 2,", "g.json: malformed JSON");
  expect_error(cat({"{\"genome\": ", numbers(308), ", \"genome\": ", numbers(308), "}"}),
               "g.json: key 'genome' appears twice in one object");
  expect_error(cat({"{\"genome\": ", numbers(308), ", \"colour\": 1}"}), "unknown key 'colour'");
  expect_error("{\"genome\": \"abc\"}", "a genome must be an array of numbers");
  expect_error("[\"a\",1]", "value 0 is not a number");
  expect_error("{}", "expected exactly one of 'genome' or 'genomes'");
  expect_error("42", "expected a JSON array or object");
  expect_error(cat({"[1e400,", numbers(307).substr(1)}), "number overflow");
  expect_error(cat({"[", numbers(308), ",", numbers(3), "]"}), "genome 1: genome has 3 values");
}

TEST(GenomeFileTest, MissingFileIsAnError) {
  EXPECT_THROW(read_genome_file("/no/such/file.json"), std::runtime_error);
}

}  // namespace
}  // namespace ruda
