#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace groundhog::io {

/// Writes a file so that a reader, or a crash at any moment, sees either the old file or the whole new one:
/// the bytes go to a temporary file beside the target, are flushed to disk on commit(), and the temporary is
/// renamed over the target. Without commit() (an error, an interrupted run) the temporary is removed and the
/// target is left as it was. Failures throw std::runtime_error naming the file.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends bytes; they are buffered and written in large blocks.
  void write(std::string_view bytes);
  /// Flushes, syncs and renames over the target.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush();

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  std::string buffer_;
  bool committed_ = false;
};

/// A whole file written with AtomicFileWriter.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file; throws InputError naming it when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace groundhog::io
