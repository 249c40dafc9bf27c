// Progress of long work: the rate and time left, and a line that shows them on a terminal and
// stays quiet in a log. One definition for every command's display.
#pragma once

#include <chrono>
#include <string>

namespace ruda {

// the rate of work since the first update and the time the rest will take at that rate
class RateClock {
 public:
  // done and total in any unit; the first call starts the clock at its `done`
  void update(double done);
  double rate() const { return rate_; }     // units per second; 0 before two updates
  double seconds_left(double total) const;  // 0 while the rate is unknown
  double seconds_elapsed() const { return elapsed_; }

 private:
  bool started_ = false;
  double first_ = 0, done_ = 0, rate_ = 0, elapsed_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// a duration as a progress line shows it: "42s", "3m05s", "2h07m"
std::string format_duration(double seconds);

// redraws "label  done/total unit  rate unit/s  ETA 3m05s" on stderr at most ~10 times a second
// when stderr is a terminal; does nothing otherwise. one thread only
class Progress {
 public:
  Progress(std::string label, double total, std::string unit);
  ~Progress();  // clears the line

  void update(double done);

 private:
  std::string label_, unit_;
  double total_;
  bool enabled_;
  RateClock clock_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace ruda
