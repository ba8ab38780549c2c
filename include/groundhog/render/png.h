#pragma once

#include <string>
#include <string_view>

#include <groundhog/render/image.h>

namespace groundhog::render {

/// The picture as the bytes of a PNG file (lossless, 8-bit colour). The render module writes no files: hand
/// the bytes to groundhog::io::write_file_atomically, or to anything else that stores bytes.
std::string encode_png(const Image& image);

/// Decodes the bytes of a PNG file (or any other format OpenCV's imgcodecs reads) into a BGR picture.
/// Throws InputError naming `source` when the bytes are not such an image.
Image decode_png(std::string_view bytes, const std::string& source);

}  // namespace groundhog::render
