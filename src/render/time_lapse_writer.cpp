#include <algorithm>
#include <cassert>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include <groundhog/render/time_lapse_writer.h>

#include "canvas.h"

namespace groundhog::render {

struct TimeLapseWriter::Impl {
  cv::VideoWriter writer;
  cv::Size size;  // of the video, even in both directions
  int frames = 0;
};

TimeLapseWriter::TimeLapseWriter() : impl_(std::make_unique<Impl>()) {}
TimeLapseWriter::~TimeLapseWriter() { close(); }
TimeLapseWriter::TimeLapseWriter(TimeLapseWriter&&) noexcept = default;
TimeLapseWriter& TimeLapseWriter::operator=(TimeLapseWriter&&) noexcept = default;

bool TimeLapseWriter::open(const std::filesystem::path& path, int width, int height, double fps) {
  assert(width >= 1 && height >= 1 && fps > 0.0);
  close();
  impl_->size = cv::Size(width + width % 2, height + height % 2);  // MPEG-4 works on 2 x 2 chroma blocks
  impl_->frames = 0;
  try {
    // FFmpeg when this OpenCV has it; asking every backend in turn only adds their complaints.
    const int backend = cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_ANY;
    impl_->writer.open(path.string(), backend, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, impl_->size,
                       true);
  } catch (const cv::Exception&) {
    impl_->writer.release();  // a backend that throws instead of failing quietly: the same outcome
  }
  return impl_->writer.isOpened();
}

bool TimeLapseWriter::is_open() const { return impl_ && impl_->writer.isOpened(); }

bool TimeLapseWriter::append(const Image& frame) {
  if (!is_open() || frame.empty()) return false;
  Image& pixels = const_cast<Image&>(frame);  // only read
  const cv::Mat source = detail::as_mat(pixels);
  cv::Mat out(impl_->size, CV_8UC3, detail::scalar(detail::kWhite));
  const double scale = std::min({1.0, static_cast<double>(impl_->size.width) / frame.width,
                                 static_cast<double>(impl_->size.height) / frame.height});
  cv::Mat fitted = source;
  if (scale < 1.0) {
    const cv::Size size(std::max(1, static_cast<int>(frame.width * scale)),
                        std::max(1, static_cast<int>(frame.height * scale)));
    cv::resize(source, fitted, size, 0.0, 0.0, cv::INTER_AREA);
  }
  const cv::Rect target((out.cols - fitted.cols) / 2, (out.rows - fitted.rows) / 2, fitted.cols, fitted.rows);
  fitted.copyTo(out(target));
  impl_->writer.write(out);
  ++impl_->frames;
  return true;
}

void TimeLapseWriter::close() {
  if (impl_) impl_->writer.release();
}

int TimeLapseWriter::frame_count() const { return impl_ ? impl_->frames : 0; }

}  // namespace groundhog::render
