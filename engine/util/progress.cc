#include "engine/util/progress.h"

#include <unistd.h>

#include <cstdio>

namespace ruda {

void RateClock::update(double done) {
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    start_ = now;
    first_ = done;
  }
  done_ = done;
  elapsed_ = std::chrono::duration<double>(now - start_).count();
  rate_ = elapsed_ > 0 ? (done - first_) / elapsed_ : 0;
}

double RateClock::seconds_left(double total) const {
  return rate_ > 0 ? (total - done_) / rate_ : 0;
}

std::string format_duration(double seconds) {
  const long s = seconds > 0 ? static_cast<long>(seconds) : 0;
  char b[32];
  if (s >= 3600) {
    std::snprintf(b, sizeof b, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(b, sizeof b, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(b, sizeof b, "%lds", s);
  }
  return b;
}

Progress::Progress(std::string label, double total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(isatty(STDERR_FILENO)),
      last_draw_(std::chrono::steady_clock::now()) {
  clock_.update(0);
}

Progress::~Progress() {
  if (enabled_) std::fputs("\r\033[K", stderr);
}

void Progress::update(double done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  clock_.update(done);
  std::fprintf(stderr, "\r\033[K%s  %.0f/%.0f %s  %.1f %s/s  ETA %s", label_.c_str(), done, total_,
               unit_.c_str(), clock_.rate(), unit_.c_str(),
               format_duration(clock_.seconds_left(total_)).c_str());
  std::fflush(stderr);
}

}  // namespace ruda
