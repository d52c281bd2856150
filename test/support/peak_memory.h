// SPDX-License-Identifier: GPL-3.0-or-later
// The extra peak resident memory of a piece of work, on Linux: free heap pages
// are released (malloc_trim), the peak (VmHWM) is reset to the current
// resident size by writing "5" to /proc/self/clear_refs, and the peak after
// the work minus the resident size before it is the memory the work needed.

#ifndef ORIENT_TEST_SUPPORT_PEAK_MEMORY_H
#define ORIENT_TEST_SUPPORT_PEAK_MEMORY_H

#include <malloc.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace peak_memory {

/// A "Name:   value kB" line of a /proc file (/proc/self/status, /proc/meminfo); -1 if absent.
inline long proc_kb(const char* file, const char* name)
{
  std::ifstream in(file);
  std::string line;
  const std::string key = std::string(name) + ":";
  while (std::getline(in, line))
    if (line.compare(0, key.size(), key) == 0)
      return std::atol(line.c_str() + key.size());
  return -1;
}

/// Starts a measurement; returns the resident size in kB, or -1 when the
/// peak cannot be reset (no /proc, or clear_refs not writable).
inline long start()
{
  malloc_trim(0);
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return clear ? proc_kb("/proc/self/status", "VmRSS") : -1;
}

/// The extra peak resident memory in kB since start() returned `base_kb`.
inline long extra_kb(long base_kb)
{
  const long peak_kb = proc_kb("/proc/self/status", "VmHWM");
  return peak_kb > base_kb ? peak_kb - base_kb : 0;
}

} // namespace peak_memory

#endif
