// A progress line for long work: shown on a terminal, silent when stderr is a log file.
#pragma once

#include <chrono>
#include <string>

namespace ruda {

// redraws "label  done/total  rate unit/s  ETA" on stderr at most ~10 times a second when stderr
// is a terminal; does nothing otherwise. one thread only
class Progress {
 public:
  Progress(std::string label, double total, std::string unit);
  ~Progress();  // ends the line

  void update(double done);

 private:
  std::string label_, unit_;
  double total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace ruda
