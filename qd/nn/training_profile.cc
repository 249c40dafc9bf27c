#include "qd/nn/training_profile.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace ruda::nn {

double TrainingProfile::lane_thread_s() const {
  double s = lane_other_s;
  for (const LayerProfile& l : layers) s += l.forward_s + l.backward_s;
  return s;
}

double TrainingProfile::flops_per_s() const {
  return total_s > 0 ? (training_flop + validation_flop) / total_s : 0;
}

std::string format_profile(const TrainingProfile& p) {
  const double epochs = p.epochs > 0 ? p.epochs : 1;
  const double thread_s = p.lane_thread_s();
  // thread-seconds in the lanes -> milliseconds of wall time per epoch
  const double lane_ms = thread_s > 0 ? 1e3 * p.lanes_s / thread_s / epochs : 0;
  // the name column as wide as the longest layer name ("ConvTranspose1d 128->128 k3 F(4,3)")
  int width = 28;
  for (const LayerProfile& l : p.layers) width = std::max(width, static_cast<int>(l.name.size()));
  std::string out;
  char line[200];
  auto row = [&](const char* name, double fwd_ms, double bwd_ms) {
    std::snprintf(line, sizeof line, "  %-*s %10.1f %10.1f %10.1f\n", width, name, fwd_ms, bwd_ms,
                  fwd_ms + bwd_ms);
    out += line;
  };
  std::snprintf(line, sizeof line,
                "training profile: %d epochs, %ld steps, %d threads; ms per epoch\n", p.epochs,
                p.steps, p.threads);
  out += line;
  std::snprintf(line, sizeof line, "  %-*s %10s %10s %10s\n", width, "part", "forward", "backward",
                "total");
  out += line;
  double fwd = 0, bwd = 0;
  for (const LayerProfile& l : p.layers) {
    row(l.name.c_str(), l.forward_s * lane_ms, l.backward_s * lane_ms);
    fwd += l.forward_s * lane_ms;
    bwd += l.backward_s * lane_ms;
  }
  row("layers", fwd, bwd);
  const double per_epoch = 1e3 / epochs;
  std::snprintf(line, sizeof line, "  %-*s %32.1f\n", width, "lanes: rows, loss",
                p.lane_other_s * lane_ms);
  out += line;
  for (auto [name, s] : {std::pair{"weight packing", p.packing_s},
                         {"lanes (wall)", p.lanes_s},
                         {"batch weight gradients", p.batch_gradient_s},
                         {"gradient sum", p.gradient_sum_s},
                         {"optimiser (Adam)", p.optimiser_s},
                         {"validation", p.validation_s},
                         {"other", p.other_s},
                         {"total", p.total_s}}) {
    std::snprintf(line, sizeof line, "  %-*s %32.1f\n", width, name, s * per_epoch);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "arithmetic of the products: %.1f GFLOP an epoch (%.1f training, %.1f "
                "validation), %.1f GFLOP/s\n",
                (p.training_flop + p.validation_flop) / epochs / 1e9,
                p.training_flop / epochs / 1e9, p.validation_flop / epochs / 1e9,
                p.flops_per_s() / 1e9);
  out += line;
  return out;
}

}  // namespace ruda::nn
