#include "run_folder.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <signal.h>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <groundhog/core/input_error.h>

#include "run_files.h"

namespace groundhog::app {
namespace {

namespace fs = std::filesystem;

// The process id at the end of a name `<anything><marker><pid>`, if it ends so.
std::optional<pid_t> owner_of(std::string_view name, std::string_view marker) {
  const std::size_t at = name.rfind(marker);
  if (at == std::string_view::npos) return std::nullopt;
  const std::string_view digits = name.substr(at + marker.size());
  pid_t pid = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
  if (error != std::errc() || end != digits.data() + digits.size() || digits.empty() || pid <= 0)
    return std::nullopt;
  return pid;
}

bool is_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

// Left by a process that is gone, not by this one.
bool is_stale(std::string_view name, std::string_view marker) {
  const std::optional<pid_t> pid = owner_of(name, marker);
  return pid && *pid != ::getpid() && !is_alive(*pid);
}

bool is_temporary(std::string_view name) { return owner_of(name, ".tmp.").has_value(); }

bool is_time_lapse(std::string_view name) {
  using run_files::kTimeLapsePrefix;
  using run_files::kTimeLapseSuffix;
  if (!name.starts_with(kTimeLapsePrefix) || !name.ends_with(kTimeLapseSuffix) ||
      name.size() <= kTimeLapsePrefix.size() + kTimeLapseSuffix.size())
    return false;
  return name.substr(kTimeLapsePrefix.size(), name.size() - kTimeLapsePrefix.size() - kTimeLapseSuffix.size())
             .find_first_not_of("0123456789") == std::string_view::npos;
}

// "trace_cell_<x>_<y>[_h<hh>].csv" or ".png".
bool is_trace(std::string_view name) {
  using run_files::kTracePrefix;
  if (!name.starts_with(kTracePrefix) || !(name.ends_with(".csv") || name.ends_with(".png"))) return false;
  std::string_view rest = name.substr(kTracePrefix.size(), name.size() - kTracePrefix.size() - 4);
  const auto number = [&rest]() {
    const std::size_t digits = std::min(rest.find_first_not_of("0123456789"), rest.size());
    rest.remove_prefix(digits);
    return digits > 0;
  };
  const auto skip = [&rest](std::string_view text) {
    if (!rest.starts_with(text)) return false;
    rest.remove_prefix(text.size());
    return true;
  };
  if (!number() || !skip("_") || !number()) return false;
  return rest.empty() || (skip("_h") && rest.size() == 2 && number() && rest.empty());
}

// Whether an entry of an existing --out folder is something a run writes, so that replacing the folder
// cannot take anything else with it.
bool is_run_output(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  std::error_code error;
  if (is_temporary(name)) return entry.is_regular_file(error);
  if (name == run_files::kVMaps && entry.is_directory(error) && !entry.is_symlink(error)) {
    for (const fs::directory_entry& picture : fs::directory_iterator(entry.path(), error)) {
      const std::string file = picture.path().filename().string();
      if (!picture.is_regular_file(error) || (!file.ends_with(".png") && !is_temporary(file))) return false;
    }
    return !error;
  }
  if (!entry.is_regular_file(error) || entry.is_symlink(error)) return false;
  for (std::string_view known : run_files::kAll) {
    if (name == known) return true;
  }
  return is_time_lapse(name) || is_trace(name);
}

// 0 when a file can be created in `folder`, else the errno that says why not. The probe is removed at once.
int cannot_create_in(const fs::path& folder) {
  const fs::path probe = folder / (".groundhog.probe." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return errno;
  ::close(fd);
  ::unlink(probe.c_str());
  return 0;
}

// The absolute path with symbolic links resolved, and no trailing separator. `option` names it in the error.
fs::path resolved(const fs::path& path, const std::string& option) {
  std::error_code error;
  fs::path p = fs::weakly_canonical(fs::absolute(path, error), error);
  if (error) throw InputError(option + ": " + error.message());
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

[[noreturn]] void fail(const std::string& what, const fs::path& path) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + std::strerror(errno));
}

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void RunFolder::check(const fs::path& out) {
  const std::string option = "--out " + out.string();
  std::error_code error;
  const fs::path path = resolved(out, option);
  if (!path.has_filename() || path == path.root_path())
    throw InputError(option + ": a run needs a folder of its own, not the root");
  const fs::file_status status = fs::status(path, error);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw InputError(option + ": is a file, not a folder");
    for (const fs::directory_entry& entry : fs::directory_iterator(path, error)) {
      if (!is_run_output(entry)) {
        throw InputError(option + ": holds " + entry.path().filename().string() +
                         ", which no run writes; give a new folder, an empty one or a previous run's");
      }
    }
    if (error) throw InputError(option + ": cannot read the folder: " + error.message());
  }
  // The staging folder is made beside it: the first folder above that exists must take new entries.
  fs::path above = path.parent_path();
  while (!fs::exists(fs::symlink_status(above, error)) && above.has_relative_path())
    above = above.parent_path();
  if (!fs::is_directory(above, error))
    throw InputError(option + ": " + above.string() + " is a file, not a folder");
  if (const int why = cannot_create_in(above); why != 0)
    throw InputError(option + ": cannot write in " + above.string() + ": " + std::strerror(why));
}

void check_writable_file(const std::string& option, const fs::path& path) {
  const std::string name = option + " " + path.string();
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) throw InputError(name + ": is a folder, not a file");
  if (fs::exists(status) && !fs::is_regular_file(status)) throw InputError(name + ": not a regular file");
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, error))
    throw InputError(name + ": the folder " + folder.string() + " does not exist");
  if (const int why = cannot_create_in(folder); why != 0)
    throw InputError(name + ": cannot write in " + folder.string() + ": " + std::strerror(why));
}

void remove_stale_temporaries(const fs::path& path) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(prefix) && is_stale(name, ".tmp.")) fs::remove(entry.path(), error);
  }
}

RunFolder::RunFolder(const fs::path& out)
    : shown_(out.string()), out_(resolved(out, "--out " + out.string())) {
  const fs::path parent = out_.parent_path();
  fs::create_directories(parent);
  const std::string name = out_.filename().string();
  lock_file_ = parent / ("." + name + ".lock");
  staging_ = parent / ("." + name + ".staging." + std::to_string(::getpid()));
  old_ = parent / ("." + name + ".old." + std::to_string(::getpid()));
  lock();
  remove_stale();
  std::error_code error;
  fs::remove_all(staging_, error);  // a process of this id long ago
  fs::create_directory(staging_);
}

RunFolder::~RunFolder() {
  std::error_code error;
  fs::remove_all(staging_, error);
  if (lock_fd_ >= 0) {
    // Unlinked while still held, so that a run waiting on the old file sees it is gone and locks anew.
    ::unlink(lock_file_.c_str());
    ::close(lock_fd_);
  }
}

void RunFolder::lock() {
  for (;;) {
    const int fd = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) fail("create", lock_file_);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      char text[32] = {};
      const ssize_t read = ::pread(fd, text, sizeof text - 1, 0);
      ::close(fd);
      if (why != EWOULDBLOCK) {
        errno = why;
        fail("lock", lock_file_);
      }
      std::string holder = read > 0 ? std::string(text, static_cast<std::size_t>(read)) : "";
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      throw InputError("--out " + shown_ + ": another run" +
                       (holder.empty() ? std::string() : " (process " + holder + ")") +
                       " is writing there; wait for it to end, or give another folder");
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd, &held) == 0 && ::stat(lock_file_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino) {
      lock_fd_ = fd;
      break;
    }
    ::close(fd);  // its owner removed it as it ended: lock the one there now
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0)
    fail("write", lock_file_);
}

void RunFolder::remove_stale() const {
  const std::string name = out_.filename().string();
  const std::string staging = "." + name + ".staging.";
  const std::string old = "." + name + ".old.";
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(out_.parent_path(), error)) {
    const std::string entry_name = entry.path().filename().string();
    if (entry_name.starts_with(staging) && is_stale(entry_name, ".staging.")) {
      fs::remove_all(entry.path(), error);
    } else if (entry_name.starts_with(old) && is_stale(entry_name, ".old.")) {
      // A run killed between its two renames (see publish): the previous folder goes back.
      if (!fs::exists(out_, error))
        fs::rename(entry.path(), out_, error);
      else
        fs::remove_all(entry.path(), error);
    }
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(out_, error)) {
    const std::string entry_name = entry.path().filename().string();
    if (is_stale(entry_name, ".tmp.")) fs::remove(entry.path(), error);
  }
}

void RunFolder::publish() {
  sync_folder(staging_);
  const fs::path parent = out_.parent_path();
  // Swapped with the previous folder in one step; it is then under the staging name, and removed.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno == ENOENT) {
      if (::rename(staging_.c_str(), out_.c_str()) != 0) fail("publish the run in", out_);
    } else if (errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP) {
      // A file system that cannot swap: two renames, and a moment with no folder at all (never a mix).
      if (::rename(out_.c_str(), old_.c_str()) != 0) fail("move away", out_);
      if (::rename(staging_.c_str(), out_.c_str()) != 0) {
        const int why = errno;
        ::rename(old_.c_str(), out_.c_str());
        errno = why;
        fail("publish the run in", out_);
      }
      std::error_code error;
      fs::remove_all(old_, error);
    } else {
      fail("publish the run in", out_);
    }
  }
  sync_folder(parent);
  std::error_code error;
  fs::remove_all(staging_, error);
}

}  // namespace groundhog::app
