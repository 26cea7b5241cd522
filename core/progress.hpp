// One progress line on stderr for long runs (interface.md): rewritten in place on a
// terminal, printed every few seconds otherwise (logs, CI).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

namespace freecool {

// A duration for a progress line: "42 s", "12.5 min", "3.1 h"; "?" when unknown (infinite,
// negative or NaN, e.g. an ETA before any progress).
inline std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.1f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

class ProgressLine {
 public:
  explicit ProgressLine(double log_interval_seconds = 5.0)
      : terminal_(isatty(fileno(stderr)) != 0), interval_(log_interval_seconds) {}

  // Call as often as convenient; prints at most every 0.2 s (terminal) or interval (log).
  void update(const std::string& text) {
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < (terminal_ ? 0.2 : interval_)) return;
    last_ = now;
    print(text);
  }
  void finish(const std::string& text) {
    print(text);
    if (terminal_) std::fputc('\n', stderr);
  }

 private:
  void print(const std::string& text) {
    if (terminal_)
      std::fprintf(stderr, "\r\033[K%s", text.c_str());
    else
      std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
  }
  bool terminal_;
  double interval_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace freecool
