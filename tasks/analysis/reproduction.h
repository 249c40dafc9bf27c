// ruda reproduce's report: the paper's claims checked against a grid of finished runs.
//
//   claims.json       one object per claim: id, status, p, p_adjusted, threshold, the groups'
//                     medians and quartiles (claims.h)
//   reproduction.md   the scale the runs were made at (beside the paper's), how long the paper's
//                     evaluations would take at the runs' rate, a table of claims and
//                     statuses, and every pair's test
#pragma once

#include <string>
#include <vector>

#include "tasks/analysis/claims.h"

namespace ruda {

struct ReproductionSummary {
  int runs = 0;
  int holds = 0, contradicted = 0, not_significant = 0, not_tested = 0;
  std::string claims, report;  // paths of claims.json and reproduction.md
};

struct ReproductionContext {
  std::string command;          // how the runs were made, to repeat them
  std::string analysis_report;  // the ruda analyze report, relative to out ("" if none)
  int parallel_runs = 1;        // runs that shared the machine at a time
};

// checks the claims against finished runs (read_run_records) and writes claims.json and
// reproduction.md into out (atomically); throws std::invalid_argument for no runs
ReproductionSummary write_reproduction(const std::vector<RunRecord>& runs,
                                       const std::vector<Claim>& claims, const std::string& out,
                                       const ReproductionContext& context);

}  // namespace ruda
