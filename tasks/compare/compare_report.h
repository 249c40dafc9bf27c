// Writing ruda compare's results: compare.json, CSV tables, PNG plots (gnuplot) and compare.md.
//
//   compare.json               everything below, with versions and options
//   controllers-dtDT.csv       per controller: both engines' final pose and duty factor, the
//                              differences, same-cell flags
//   distributions.csv          per timestep and engine: means, spreads, grid coverage
//   speed.csv                  per timestep: steps/s and evaluations/s of each engine, ratio
//   reference.csv              the known-answer cases
//   final-positions-dtDT.png   final (x, y) of every controller on each engine
//   final-distance-dtDT.png    distribution (CDF) of the per-controller final distance
//   compare.md                 the human-readable summary (also printed)
#pragma once

#include <string>

#include "tasks/compare/engine_compare.h"

namespace ruda {

// the summary in Markdown
std::string compare_summary(const CompareReport& report);

// writes every file into dir (which must exist), each atomically; the plots need gnuplot (throws
// std::runtime_error naming what failed when it is missing or fails)
void write_compare_outputs(const std::string& dir, const CompareReport& report);

}  // namespace ruda
