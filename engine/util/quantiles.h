// Medians and quantiles, one definition for every report: linear interpolation between the
// order statistics (type 7 of Hyndman and Fan, numpy's and R's default).
#pragma once

#include <vector>

namespace ruda {

// the q-quantile (q in [0, 1]) of values already sorted ascending; NaN when there are none
double quantile_of_sorted(const std::vector<double>& sorted, double q);

// the q-quantile of values in any order; NaN when there are none
double quantile(std::vector<double> values, double q);

// the median (quantile 0.5); NaN when there are none
double median(std::vector<double> values);

}  // namespace ruda
