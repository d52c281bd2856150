// SPDX-License-Identifier: GPL-3.0-or-later
// All-or-nothing output files for the orient_points example.
//
// Every file the program writes (OUTPUT, MESH, PICTURE) is first written to a
// temporary file beside its target, and renamed onto its target (std::rename,
// atomic on POSIX within one folder) once the stage that wrote it has
// succeeded. On any failure, or on SIGINT/SIGTERM/SIGHUP, the temporaries not
// yet renamed are removed, so no target is ever half written and a run that
// fails before a stage's end leaves that stage's target untouched.

#ifndef ORIENT_POINTS_STAGED_FILES_H
#define ORIENT_POINTS_STAGED_FILES_H

#include "options.h" // Error

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orient_points {

namespace internal {

// Paths the signal handler removes: fixed storage, unlink() is async-signal-safe.
constexpr int max_staged = 8;
inline char staged_paths[max_staged][4096];
inline volatile std::sig_atomic_t staged_count = 0;

extern "C" inline void remove_staged_and_exit(int sig)
{
  for (int i = 0; i < staged_count; ++i)
    if (staged_paths[i][0] != '\0')
      ::unlink(staged_paths[i]);
  ::_exit(128 + sig);
}

} // namespace internal

class Staged_files
{
public:
  Staged_files()
  {
    std::signal(SIGINT, internal::remove_staged_and_exit);
    std::signal(SIGTERM, internal::remove_staged_and_exit);
    std::signal(SIGHUP, internal::remove_staged_and_exit);
  }
  Staged_files(const Staged_files&) = delete;
  Staged_files& operator=(const Staged_files&) = delete;

  ~Staged_files() { discard(); }

  /// Creates an empty temporary file beside `target` and returns its path.
  /// `what` names the target in error messages ("OUTPUT", "MESH", ...).
  std::string add(const std::string& target, const std::string& what)
  {
    for (const Item& item : items_)
      if (item.target == target)
        throw Error(what + " '" + target + "' is also the " + item.what);
    struct stat st;
    if (::stat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw Error(what + " '" + target + "' is a folder");
    if (items_.size() >= std::size_t(internal::max_staged) || target.size() + 32 >= 4096)
      throw Error(what + " '" + target + "': path too long");

    const std::size_t slash = target.find_last_of('/');
    const std::string folder = slash == std::string::npos ? std::string() : target.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
    std::string temp = folder + "." + base + ".tmp-XXXXXX";
    std::vector<char> buffer(temp.begin(), temp.end());
    buffer.push_back('\0');
    const int fd = ::mkstemp(buffer.data());
    if (fd < 0)
      throw Error("cannot write " + what + " '" + target + "': " + std::strerror(errno));
    // mkstemp() makes the file private (0600); give it the usual permissions.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    ::close(fd);
    temp.assign(buffer.data());

    std::strcpy(internal::staged_paths[internal::staged_count], temp.c_str());
    internal::staged_count = internal::staged_count + 1;
    items_.push_back(Item{target, temp, what});
    return temp;
  }

  /// Renames the temporary of `target` (as given to add()) onto it.
  void commit(const std::string& target)
  {
    for (std::size_t i = 0; i < items_.size(); ++i)
      if (items_[i].target == target && !items_[i].temp.empty())
      {
        if (std::rename(items_[i].temp.c_str(), items_[i].target.c_str()) != 0)
          throw Error("cannot write " + items_[i].what + " '" + items_[i].target + "': " + std::strerror(errno));
        items_[i].temp.clear();
        internal::staged_paths[i][0] = '\0';
        committed_ += (committed_.empty() ? "" : ", ") + items_[i].what + " '" + items_[i].target + "'";
      }
  }

  /// The targets renamed so far, for the error line of a later failure
  /// ("OUTPUT 'a.ply', PICTURE 'a.png'"); empty when none.
  const std::string& committed() const { return committed_; }

  /// Removes the temporaries not yet renamed.
  void discard()
  {
    for (std::size_t i = 0; i < items_.size(); ++i)
      if (!items_[i].temp.empty())
      {
        std::remove(items_[i].temp.c_str());
        items_[i].temp.clear();
        internal::staged_paths[i][0] = '\0';
      }
  }

private:
  struct Item
  {
    std::string target, temp, what;
  };
  std::vector<Item> items_;
  std::string committed_;
};

/// Refuses a target that is INPUT, by the same or another path: writing it would lose the input.
inline void check_not_input(const std::string& target, const std::string& what, const std::string& input)
{
  struct stat target_status, input_status;
  const bool same_file = ::stat(target.c_str(), &target_status) == 0 && ::stat(input.c_str(), &input_status) == 0 &&
                         target_status.st_dev == input_status.st_dev && target_status.st_ino == input_status.st_ino;
  if (target == input || same_file)
    throw Error(what + " '" + target + "' is INPUT; nothing was written");
}

} // namespace orient_points

#endif // ORIENT_POINTS_STAGED_FILES_H
