#pragma once

#include <filesystem>
#include <string>

namespace groundhog::app {

/// A run's output folder, written all or nothing (docs/outputs.md): the run writes into a staging folder
/// beside it, `.<name>.staging.<pid>`, and publish() swaps that in for the folder in one rename, so that a
/// reader sees the previous run's folder or the new one, never a mix. One run at a time: the folder is locked
/// (flock(2) on `.<name>.lock` beside it, which holds the owner's process id).
class RunFolder {
 public:
  /// Checks, writing nothing, that `out` can hold a run: a new folder, an empty one or a previous run's, in
  /// a folder that can be written. Bad input throws InputError naming --out.
  static void check(const std::filesystem::path& out);

  /// Creates the folders above `out`, takes the lock (InputError naming its holder when another run has it),
  /// removes what killed runs left beside it, and makes a fresh staging folder.
  explicit RunFolder(const std::filesystem::path& out);
  /// Removes the staging folder unless it was published, and releases the lock.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Where the run writes until publish().
  const std::filesystem::path& staging() const { return staging_; }

  /// Puts the staging folder in the place of the folder, in one step; the previous folder is then removed.
  void publish();

 private:
  void lock();
  void remove_stale() const;

  std::string shown_;          // as the user gave it
  std::filesystem::path out_;  // absolute, symbolic links resolved
  std::filesystem::path lock_file_;
  std::filesystem::path staging_;
  std::filesystem::path
      old_;  // the previous folder, between the two renames of a file system that cannot swap
  int lock_fd_ = -1;
};

/// Checks, writing nothing, that a file can be written at `path` (a file or nothing there, in a folder that
/// can be written). Bad input throws InputError naming `option`.
void check_writable_file(const std::string& option, const std::filesystem::path& path);

/// Removes the temporary files of dead processes beside `path` (`<name>.tmp.<pid>`, see AtomicFileWriter).
void remove_stale_temporaries(const std::filesystem::path& path);

}  // namespace groundhog::app
