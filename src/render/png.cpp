#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <groundhog/core/input_error.h>
#include <groundhog/render/png.h>

#include "canvas.h"

namespace groundhog::render {
namespace {

// zlib level 1: about four times faster than the default 6 on V-maps, for files a fifth larger.
constexpr int kPngCompression = 1;

}  // namespace

std::string encode_png(const Image& image) {
  // imencode only reads the pixels; the view needs a non-const pointer all the same.
  Image& pixels = const_cast<Image&>(image);
  std::vector<unsigned char> bytes;
  cv::imencode(".png", detail::as_mat(pixels), bytes, {cv::IMWRITE_PNG_COMPRESSION, kPngCompression});
  return std::string(bytes.begin(), bytes.end());
}

Image decode_png(std::string_view bytes, const std::string& source) {
  cv::Mat decoded;
  if (!bytes.empty()) {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
    try {
      decoded = cv::imdecode(buffer, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
      decoded.release();
    }
  }
  if (decoded.empty()) throw InputError(source + ": not an image (PNG or another format OpenCV reads)");
  Image image(decoded.cols, decoded.rows, {});
  decoded.copyTo(detail::as_mat(image));
  return image;
}

}  // namespace groundhog::render
