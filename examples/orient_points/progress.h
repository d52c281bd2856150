// SPDX-License-Identifier: GPL-3.0-or-later
// Progress bar of the orient_points example, fed by the `callback` named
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
#include <ostream>
#include <condition_variable>
#include <string>
#include <thread>

#include <unistd.h>

namespace orient_points {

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
    if(!enabled_)
      return;
    stop_ = false;
    ticker_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(mutex_);
      while(!ticked_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; }))
      {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        if(elapsed < 0.5)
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
    if(!enabled_)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if(elapsed < 0.5 || (shown_ && std::chrono::duration<double>(now - last_).count() < 0.1))
      return;
    last_ = now;
    shown_ = true;
    fraction = std::clamp(fraction, 0., 1.);
    const int width = 30, filled = int(fraction * width + 0.5);
    char line[128];
    std::snprintf(line, sizeof(line), "\r%-11s [%s%s] %3d %%  %.1f s ", label_.c_str(),
                  std::string(std::size_t(filled), '#').c_str(), std::string(std::size_t(width - filled), '.').c_str(),
                  int(fraction * 100 + 0.5), elapsed);
    os_ << line << std::flush;
  }

  void finish()
  {
    if(ticker_.joinable())
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
      }
      ticked_.notify_all();
      ticker_.join();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if(shown_)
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
