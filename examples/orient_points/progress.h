// SPDX-License-Identifier: GPL-3.0-or-later
// What the orient_points example reports as it works: the summary line of
// each stage (Log), and the progress bar.
//
// The progress bar is fed by the `callback` named
// parameter of CGAL's functions (progress in [0, 1], possibly from several
// threads); for the stages whose CGAL function reports nothing (reading,
// Poisson), a line with the elapsed time that a thread refreshes. It appears
// only on a terminal and only once a stage has taken more than half a
// second, and is erased when the stage ends.

#ifndef ORIENT_POINTS_PROGRESS_H
#define ORIENT_POINTS_PROGRESS_H

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <iostream>
#include <ostream>
#include <condition_variable>
#include <string>
#include <thread>

#include <unistd.h>

namespace orient_points {

inline std::string format_number(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}

inline std::string format_fixed(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

inline std::string format_seconds(double s)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%8.2f s", s);
  return buffer;
}

/// Seconds since construction.
struct Stopwatch
{
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

/// Summary lines on stderr, one per stage as it ends (none with --quiet), and
/// notes on what the user must know about the data.
struct Log
{
  std::ostream& err;
  bool quiet;
  void stage(const std::string& name, double seconds, const std::string& text)
  {
    if (quiet)
      return;
    std::string padded = name;
    padded.resize(std::max<std::size_t>(padded.size(), 11), ' ');
    err << padded << format_seconds(seconds) << "   " << text << std::endl;
  }
  void note(const std::string& text)
  {
    if (!quiet)
      err << "note: " << text << std::endl;
  }
  /// A note that --quiet keeps: data the user would otherwise not know about.
  void warning(const std::string& text) { err << "note: " << text << std::endl; }
};

class Progress_bar
{
public:
  Progress_bar(std::ostream& os, bool wanted) : os_(os), enabled_(wanted && ::isatty(STDERR_FILENO) == 1) {}

  ~Progress_bar() { finish(); }

  /// A stage that calls update().
  void start(const std::string& label)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    label_ = label;
    start_ = last_ = Clock::now();
    shown_ = false;
  }

  /// A stage that cannot tell how far it is: the elapsed time, refreshed.
  void start_untold(const std::string& label)
  {
    start(label);
    if (!enabled_)
      return;
    stop_ = false;
    ticker_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!ticked_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; }))
      {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        if (elapsed < 0.5)
          continue;
        shown_ = true;
        char line[128];
        std::snprintf(line, sizeof(line), "\r%-11s [%s] %.1f s ", label_.c_str(), "working...", elapsed);
        os_ << line << std::flush;
      }
    });
  }

  void update(double fraction)
  {
    if (!enabled_)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 0.5 || (shown_ && std::chrono::duration<double>(now - last_).count() < 0.1))
      return;
    last_ = now;
    shown_ = true;
    fraction = std::clamp(fraction, 0., 1.);
    const int width = 30, filled = int(fraction * width + 0.5);
    char line[128];
    std::snprintf(line, sizeof(line), "\r%-11s [%s%s] %3d %%  %.1f s ", label_.c_str(),
                  std::string(std::size_t(filled), '#').c_str(),
                  std::string(std::size_t(width - filled), '.').c_str(), int(fraction * 100 + 0.5), elapsed);
    os_ << line << std::flush;
  }

  void finish()
  {
    if (ticker_.joinable())
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
      }
      ticked_.notify_all();
      ticker_.join();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (shown_)
      os_ << "\r" << std::string(64, ' ') << "\r" << std::flush;
    shown_ = false;
  }

private:
  typedef std::chrono::steady_clock Clock;
  std::ostream& os_;
  const bool enabled_;
  std::mutex mutex_;
  std::string label_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
  bool shown_ = false;
  std::thread ticker_;
  std::condition_variable ticked_;
  bool stop_ = false;
};

} // namespace orient_points

#endif // ORIENT_POINTS_PROGRESS_H
