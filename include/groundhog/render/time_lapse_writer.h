#pragma once

#include <filesystem>
#include <memory>

#include <groundhog/render/image.h>

namespace groundhog::render {

/// A time-lapse video: V-map frames appended one by one to an MPEG-4 file (fourcc mp4v, .mp4) through
/// OpenCV's videoio. The video is an optional extra: when no backend can write it, open() says so and the
/// caller goes on without it.
class TimeLapseWriter {
 public:
  TimeLapseWriter();
  ~TimeLapseWriter();  ///< closes the file
  TimeLapseWriter(TimeLapseWriter&&) noexcept;
  TimeLapseWriter& operator=(TimeLapseWriter&&) noexcept;

  /// Starts a video of width x height px frames (both >= 1; odd sizes are padded to even ones, which the
  /// codec needs) at `fps` frames a second > 0. Returns false, leaving the writer closed, when the file
  /// cannot be written: no FFmpeg backend, no mp4v encoder, or a folder that is not there.
  bool open(const std::filesystem::path& path, int width, int height, double fps = 2.0);
  bool is_open() const;
  /// Appends a frame; one of another size is scaled to fit and centred on white. False when not open.
  bool append(const Image& frame);
  /// Finishes the file. Safe to call twice.
  void close();
  /// Frames appended since open().
  int frame_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace groundhog::render
