#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace hocbf::app {
namespace {
std::string clock_text(double seconds) {
  char buf[32];
  const long s = std::lround(seconds);
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}
}  // namespace

Progress::Progress(std::string what, long total, std::string noun, double silent_seconds)
    : what_(std::move(what)),
      total_(total),
      noun_(std::move(noun)),
      silent_seconds_(silent_seconds),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_line_(start_) {}

void Progress::update(long done) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < silent_seconds_) return;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double left = rate > 0 ? (total_ - done) / rate : 0.0;
  if (terminal_) {
    // Redrawn at most 10 times a second (planning reports every grid point).
    if (done != total_ && shown_ && now - last_line_ < std::chrono::milliseconds(100)) return;
    shown_ = true;
    last_line_ = now;
    const int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * done / total_) : width;
    std::fprintf(stderr, "\r%s [%s%s] %ld/%ld  %.1f/s  left %s ", what_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total_,
                 rate, clock_text(left).c_str());
    std::fflush(stderr);
    return;
  }
  const long decile = total_ > 0 ? 10 * done / total_ : 10;
  const bool slow = std::chrono::duration<double>(now - last_line_).count() >= 30.0;
  if (decile != last_decile_ || slow || done == total_) {
    shown_ = true;
    last_decile_ = decile;
    last_line_ = now;
    std::fprintf(stderr, "%s: %ld/%ld %s, %.1f/s, about %s left\n", what_.c_str(), done, total_,
                 noun_.c_str(), rate, clock_text(left).c_str());
  }
}

void Progress::finish() {
  if (terminal_ && shown_) std::fprintf(stderr, "\n");
}

}  // namespace hocbf::app
