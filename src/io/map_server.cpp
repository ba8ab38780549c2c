#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <optional>
#include <png.h>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/map_server.h>
#include <groundhog/io/strict_yaml.h>

namespace groundhog::io {
namespace {

// An image's pixels as cells, row-major from the bottom row.
template <typename T>
struct Raster {
  int width = 0;
  int height = 0;
  std::vector<T> cells;
};

// Maps beyond this many pixels are refused as implausible: at 0.05 m a pixel that is 250 km^2, and the
// decoded grid alone would take 100 MB.
constexpr std::int64_t kMaxPixels = 100'000'000;
// The netpbm limit: two bytes a sample.
constexpr int kMaxPgmMaxval = 65535;
// In raw mode a pixel is occupancy in percent; anything above is unknown.
constexpr double kRawPercentMax = 100.0;

// ---------------------------------------------------------------------------------------------------------
// The YAML part.

struct ParsedMetadata {
  MapMetadata metadata;
  StrictNode image;  // the image key's value, for the message when the file is missing
};

// [x, y, yaw]: groundhog's grids are not rotated.
Eigen::Vector2d read_origin(const StrictNode& node) {
  if (!node.is_sequence() || node.node().size() != 3) node.fail("must be [x, y, yaw], three numbers");
  const std::vector<StrictNode> xyz = node.items();
  const double x = xyz[0].as_double();
  const double y = xyz[1].as_double();
  if (xyz[2].as_double() != 0.0) {
    xyz[2].fail("rotated maps are not supported: yaw must be 0, not " + xyz[2].node().Scalar());
  }
  return {x, y};
}

ParsedMetadata parse_metadata(const std::filesystem::path& yaml_path) {
  const StrictNode root = StrictNode::parse(read_file(yaml_path), yaml_path.string());
  if (!root.is_map()) {
    root.fail(
        "a map_server file must be a mapping of keys (image, resolution, origin, occupied_thresh, "
        "free_thresh, ...)");
  }
  MapMetadata m;
  const StrictNode image = root["image"];
  const std::string image_name = image.as_string();
  if (image_name.empty()) image.fail("must name the image file");
  m.image = yaml_path.parent_path() / image_name;
  m.resolution = root["resolution"].as_double(kMinMapResolution, kMaxMapResolution);
  m.origin = read_origin(root["origin"]);
  // map_server reads negate as an integer, nav2 also as a boolean.
  if (const auto negate = root.optional("negate")) m.negate = negate->as_flag();
  const StrictNode occupied = root["occupied_thresh"];
  m.occupied_thresh = occupied.as_double(0.0, 1.0);
  const StrictNode free = root["free_thresh"];
  m.free_thresh = free.as_double(0.0, 1.0);
  if (!(m.free_thresh < m.occupied_thresh)) {
    free.fail("must be below occupied_thresh (" + occupied.node().Scalar() + "), not " +
              free.node().Scalar());
  }
  if (const auto mode = root.optional("mode")) {
    m.mode = mode->as_choice<MapMode>(
        {{"trinary", MapMode::kTrinary}, {"scale", MapMode::kScale}, {"raw", MapMode::kRaw}});
  }
  root.finish();
  return {m, image};
}

// ---------------------------------------------------------------------------------------------------------
// Pixels to occupancy.

// The value nav2's map_server gives a level 0..maxval in its OccupancyGrid message, 0..100 or -1: a grey
// level, or a sum of the channels a pixel's shade is the mean of, maxval then their count times the image's.
std::int8_t nav2_value(int level, int maxval, const MapMetadata& m) {
  if (m.mode == MapMode::kRaw) {
    // As nav2: the pixel scaled to 0..255 is the occupancy in percent, and negate does not apply.
    const double percent = std::round(level * 255.0 / maxval);
    return percent > kRawPercentMax ? std::int8_t{-1} : static_cast<std::int8_t>(percent);
  }
  // (maxval - p) / maxval is map_server's (255 - p) / 255 for 8-bit images, to the last bit.
  const double occupancy =
      m.negate ? static_cast<double>(level) / maxval : static_cast<double>(maxval - level) / maxval;
  if (occupancy > m.occupied_thresh) return 100;
  if (occupancy < m.free_thresh) return 0;
  if (m.mode == MapMode::kTrinary) return -1;
  return static_cast<std::int8_t>(
      std::rint((occupancy - m.free_thresh) / (m.occupied_thresh - m.free_thresh) * 100.0));
}

// The class of a level, as nav2_value's: raw percent by the thresholds; otherwise 100 occupied and 0 free,
// as nav2's costmap reads scale mode's ends. groundhog has no cost between, so the rest stay unknown, for
// world.unknown_space to settle.
Occupancy classify(int level, int maxval, const MapMetadata& m) {
  const int value = nav2_value(level, maxval, m);
  if (value < 0) return Occupancy::kUnknown;
  if (m.mode == MapMode::kRaw) {
    if (value >= m.occupied_thresh * 100.0) return Occupancy::kOccupied;
    if (value <= m.free_thresh * 100.0) return Occupancy::kFree;
    return Occupancy::kUnknown;
  }
  return value == 100 ? Occupancy::kOccupied : value == 0 ? Occupancy::kFree : Occupancy::kUnknown;
}

// What each grey level of an image becomes, computed once; and what a pixel not fully opaque becomes.
template <typename T>
struct LevelTable {
  std::vector<T> of_level;
  T not_opaque;
};

LevelTable<Occupancy> class_table(int maxval, const MapMetadata& m) {
  LevelTable<Occupancy> table{std::vector<Occupancy>(static_cast<std::size_t>(maxval) + 1),
                              Occupancy::kUnknown};
  for (int level = 0; level <= maxval; ++level)
    table.of_level[static_cast<std::size_t>(level)] = classify(level, maxval, m);
  return table;
}

LevelTable<std::int8_t> value_table(int maxval, const MapMetadata& m) {
  LevelTable<std::int8_t> table{std::vector<std::int8_t>(static_cast<std::size_t>(maxval) + 1), -1};
  for (int level = 0; level <= maxval; ++level)
    table.of_level[static_cast<std::size_t>(level)] = nav2_value(level, maxval, m);
  return table;
}

// Cells in the grid's order (row-major from the bottom row) for image pixels in top-row-first order.
template <typename T>
class CellWriter {
 public:
  CellWriter(int width, int height)
      : width_(width), height_(height), cells_(static_cast<std::size_t>(width) * height) {}

  void set(int column, int image_row, T value) {
    cells_[static_cast<std::size_t>(height_ - 1 - image_row) * width_ + column] = value;
  }
  Raster<T> raster() && { return {width_, height_, std::move(cells_)}; }

 private:
  int width_;
  int height_;
  std::vector<T> cells_;
};

[[noreturn]] void fail_too_large(const std::string& source, std::string_view width, std::string_view height) {
  throw InputError(source + ": map too large: " + std::string(width) + " x " + std::string(height) +
                   " pixels (at most " + std::to_string(kMaxPixels) + ")");
}

// ---------------------------------------------------------------------------------------------------------
// PGM, binary (P5) and plain (P2), per the netpbm specification.

class PgmReader {
 public:
  PgmReader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  // `make_table(maxval)` gives what each grey level becomes.
  template <typename T, typename MakeTable>
  Raster<T> read(const MakeTable& make_table) {
    const bool plain = bytes_[1] == '2';
    pos_ = 2;
    if (pos_ < bytes_.size() && !is_space(bytes_[pos_]) && bytes_[pos_] != '#')
      fail("bad PGM header: no whitespace after the magic number");
    const Number width = header_number("width");
    const Number height = header_number("height");
    if (width.value < 1 || height.value < 1) {
      fail("PGM width and height must be at least 1, not " + std::string(width.text) + " x " +
           std::string(height.text));
    }
    if (width.value > kMaxPixels || height.value > kMaxPixels || width.value * height.value > kMaxPixels)
      fail_too_large(source_, width.text, height.text);
    const Number maxval = header_number("maxval");
    if (maxval.value < 1 || maxval.value > kMaxPgmMaxval)
      fail("PGM maxval must be in 1..65535, not " + std::string(maxval.text));
    width_ = static_cast<int>(width.value);
    height_ = static_cast<int>(height.value);
    maxval_ = static_cast<int>(maxval.value);

    const LevelTable<T> table = make_table(maxval_);
    CellWriter<T> cells(width_, height_);
    if (plain) {
      read_plain_raster(table.of_level, cells);
    } else {
      read_binary_raster(table.of_level, cells);
    }
    return std::move(cells).raster();
  }

 private:
  struct Number {
    std::string_view text;
    std::int64_t value = 0;  // saturates above kMaxPixels, so that absurd headers cannot overflow
  };

  [[noreturn]] void fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }

  // From '#' through the next newline or carriage return, which it consumes.
  void skip_comment() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
    if (pos_ < bytes_.size()) ++pos_;
  }

  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        skip_comment();
      } else if (is_space(bytes_[pos_])) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  // A decimal number that ends at whitespace, a comment or the end of the data; nothing if there is none.
  std::optional<Number> number() {
    skip_space_and_comments();
    const std::size_t start = pos_;
    Number n;
    while (pos_ < bytes_.size() && is_digit(bytes_[pos_])) {
      n.value = std::min<std::int64_t>(n.value * 10 + (bytes_[pos_] - '0'), kMaxPixels + 1);
      ++pos_;
    }
    if (pos_ == start || (pos_ < bytes_.size() && !is_space(bytes_[pos_]) && bytes_[pos_] != '#'))
      return std::nullopt;
    n.text = bytes_.substr(start, pos_ - start);
    return n;
  }

  Number header_number(const char* what) {
    skip_space_and_comments();
    if (pos_ == bytes_.size()) fail(std::string("truncated PGM header: the file ends before the ") + what);
    const std::optional<Number> n = number();
    if (!n) fail(std::string("bad PGM header: the ") + what + " is not a decimal number");
    return *n;
  }

  [[noreturn]] void fail_level(std::int64_t level, std::int64_t index) const {
    fail("PGM pixel value " + std::to_string(level) + " at image row " + std::to_string(index / width_ + 1) +
         ", column " + std::to_string(index % width_ + 1) + " exceeds maxval " + std::to_string(maxval_));
  }

  template <typename T>
  void read_binary_raster(const std::vector<T>& table, CellWriter<T>& cells) {
    // Exactly one whitespace character ends the header; a comment there ends with its newline.
    if (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        skip_comment();
      } else {
        ++pos_;
      }
    }
    const std::int64_t sample_bytes = maxval_ < 256 ? 1 : 2;
    const std::int64_t pixels = static_cast<std::int64_t>(width_) * height_;
    const std::int64_t needed = pixels * sample_bytes;
    const auto available = static_cast<std::int64_t>(bytes_.size() - pos_);
    if (available < needed) {
      fail("PGM header promises " + std::to_string(width_) + " x " + std::to_string(height_) + " pixels of " +
           std::to_string(sample_bytes) + (sample_bytes == 1 ? " byte" : " bytes") + " (" +
           std::to_string(needed) + " bytes) but only " + std::to_string(available) + " follow");
    }
    // Data beyond the raster is the next image of a multi-image file, which map_server ignores too.
    const auto* data = reinterpret_cast<const unsigned char*>(bytes_.data() + pos_);
    std::int64_t index = 0;
    for (int row = 0; row < height_; ++row) {
      for (int column = 0; column < width_; ++column, ++index) {
        const int level =
            sample_bytes == 1 ? data[index] : (data[2 * index] << 8) | data[2 * index + 1];  // big-endian
        if (level > maxval_) fail_level(level, index);
        cells.set(column, row, table[static_cast<std::size_t>(level)]);
      }
    }
  }

  template <typename T>
  void read_plain_raster(const std::vector<T>& table, CellWriter<T>& cells) {
    const std::int64_t pixels = static_cast<std::int64_t>(width_) * height_;
    std::int64_t index = 0;
    for (int row = 0; row < height_; ++row) {
      for (int column = 0; column < width_; ++column, ++index) {
        skip_space_and_comments();
        if (pos_ == bytes_.size()) {
          fail("PGM data ends after " + std::to_string(index) + " of " + std::to_string(pixels) + " pixels");
        }
        const std::optional<Number> level = number();
        if (!level) {
          fail("PGM pixel at image row " + std::to_string(row + 1) + ", column " +
               std::to_string(column + 1) + " is not a decimal number");
        }
        if (level->value > maxval_) fail_level(level->value, index);
        cells.set(column, row, table[static_cast<std::size_t>(level->value)]);
      }
    }
  }

  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int width_ = 0;
  int height_ = 0;
  int maxval_ = 0;
};

// ---------------------------------------------------------------------------------------------------------
// PNG, through libpng.

[[noreturn]] void fail_unreadable(const std::string& source) {
  throw InputError(source + ": not an image map_server can read (groundhog reads PGM and PNG)");
}

constexpr std::string_view kPngSignature("\x89PNG\r\n\x1a\n", 8);

bool is_png(std::string_view bytes) { return bytes.starts_with(kPngSignature); }

// What libpng reads from and decodes into. libpng reports errors by longjmp, which must not skip the
// destructor of any C++ object: everything that owns memory lives here, in the caller's frame.
struct PngDecode {
  std::string_view bytes;
  std::size_t read = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int channels = 0;
  int bit_depth = 0;
  std::vector<unsigned char> samples;  // rows top first; 16-bit samples big-endian, as in the file
  std::vector<unsigned char*> rows;
};

void read_png_bytes(png_structp png, png_bytep out, std::size_t length) {
  auto* decode = static_cast<PngDecode*>(png_get_io_ptr(png));
  if (length > decode->bytes.size() - decode->read) png_error(png, "the file ends early");
  std::memcpy(out, decode->bytes.data() + decode->read, length);
  decode->read += length;
}

[[noreturn]] void on_png_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void on_png_warning(png_structp, png_const_charp) {}

enum class PngResult { kDecoded, kTooLarge, kBroken };

// Decodes the raster with its samples as they are: palettes expanded to colour, transparency to alpha,
// grey below 8 bits to 8, and no gamma applied (map_server compares the stored values with its thresholds).
PngResult decode_png(PngDecode& d) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, on_png_error, on_png_warning);
  if (png == nullptr) return PngResult::kBroken;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return PngResult::kBroken;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return PngResult::kBroken;
  }
  png_set_read_fn(png, &d, read_png_bytes);
  png_read_info(png, info);
  d.width = png_get_image_width(png, info);
  d.height = png_get_image_height(png, info);
  if (static_cast<std::uint64_t>(d.width) * d.height > static_cast<std::uint64_t>(kMaxPixels)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return PngResult::kTooLarge;
  }
  const int colour_type = png_get_color_type(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  d.channels = png_get_channels(png, info);
  d.bit_depth = png_get_bit_depth(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  try {
    d.samples.resize(row_bytes * d.height);
    d.rows.resize(d.height);
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  for (std::uint32_t row = 0; row < d.height; ++row) d.rows[row] = d.samples.data() + row * row_bytes;
  png_read_image(png, d.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return PngResult::kDecoded;
}

// `make_table(full_scale)` gives what each level 0..full_scale becomes, a level being the sum of the channels
// that a pixel's shade is the mean of.
template <typename T, typename MakeTable>
Raster<T> decode_png_map(std::string_view bytes, MapMode mode, const MakeTable& make_table,
                         const std::string& source) {
  PngDecode d;
  d.bytes = bytes;
  const PngResult result = decode_png(d);
  if (result == PngResult::kTooLarge)
    fail_too_large(source, std::to_string(d.width), std::to_string(d.height));
  if (result == PngResult::kBroken || d.channels < 1 || d.channels > 4 ||
      (d.bit_depth != 8 && d.bit_depth != 16))
    fail_unreadable(source);

  const int maxval = d.bit_depth == 8 ? 255 : 65535;
  // Grey, grey and alpha, colour, colour and alpha.
  const int channels = d.channels;
  const bool has_alpha = channels == 2 || channels == 4;
  const int colours = has_alpha ? channels - 1 : channels;
  // As nav2's map_server: a pixel's shade is the mean of its red, green and blue (a grey pixel's three
  // equal), and in trinary mode of its alpha too, so that a transparent pixel reads darker than its colour.
  // In scale mode a pixel not fully opaque is unknown; raw mode does not look at alpha.
  const bool alpha_averaged = has_alpha && mode == MapMode::kTrinary;
  const bool opaque_only = has_alpha && mode == MapMode::kScale;
  const int divisor = alpha_averaged ? 4 : colours;
  const LevelTable<T> table = make_table(divisor * maxval);
  const int sample_bytes = d.bit_depth / 8;
  const auto sample = [&](const unsigned char* at) {
    return sample_bytes == 1 ? at[0] : (at[0] << 8) | at[1];
  };
  const int width = static_cast<int>(d.width);
  const int height = static_cast<int>(d.height);
  CellWriter<T> cells(width, height);
  for (int row = 0; row < height; ++row) {
    const unsigned char* pixel = d.rows[static_cast<std::size_t>(row)];
    for (int column = 0; column < width; ++column, pixel += channels * sample_bytes) {
      const int alpha = has_alpha ? sample(pixel + colours * sample_bytes) : maxval;
      if (opaque_only && alpha < maxval) {
        cells.set(column, row, table.not_opaque);
        continue;
      }
      int sum = 0;
      for (int c = 0; c < colours; ++c) sum += sample(pixel + c * sample_bytes);
      if (alpha_averaged) sum = (colours == 1 ? 3 * sum : sum) + alpha;  // a grey level is three channels
      cells.set(column, row, table.of_level[static_cast<std::size_t>(sum)]);
    }
  }
  return std::move(cells).raster();
}

template <typename T, typename MakeTable>
Raster<T> decode_image(const std::string& bytes, MapMode mode, const MakeTable& make_table,
                       const std::string& source) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2'))
    return PgmReader(bytes, source).read<T>(make_table);
  if (is_png(bytes)) return decode_png_map<T>(bytes, mode, make_table, source);
  fail_unreadable(source);
}

// decode(bytes of the image a map's YAML file names), its problems told at the YAML file's image key.
template <typename Decode>
auto decode_named_image(const ParsedMetadata& parsed, const Decode& decode) {
  const std::filesystem::path& image = parsed.metadata.image;
  std::error_code error;
  if (!std::filesystem::exists(image, error)) parsed.image.fail("no such image file: " + image.string());
  try {
    return decode(read_file(image));
  } catch (const InputError& e) {
    parsed.image.fail(e.what());  // "/resolved/depot.pgm: what"
  }
}

}  // namespace

OccupancyGrid decode_map_image(const std::string& bytes, const MapMetadata& metadata,
                               const std::string& source) {
  Raster<Occupancy> r = decode_image<Occupancy>(
      bytes, metadata.mode, [&](int full_scale) { return class_table(full_scale, metadata); }, source);
  return OccupancyGrid(r.width, r.height, metadata.resolution, metadata.origin, std::move(r.cells));
}

MapValues load_map_values(const std::filesystem::path& yaml_path) {
  const ParsedMetadata parsed = parse_metadata(yaml_path);
  const MapMetadata& m = parsed.metadata;
  Raster<std::int8_t> r = decode_named_image(parsed, [&](const std::string& bytes) {
    return decode_image<std::int8_t>(
        bytes, m.mode, [&](int full_scale) { return value_table(full_scale, m); }, m.image.string());
  });
  return {r.width, r.height, m.resolution, m.origin, std::move(r.cells)};
}

MapMetadata read_map_metadata(const std::filesystem::path& yaml_path) {
  return parse_metadata(yaml_path).metadata;
}

OccupancyGrid load_map_server(const std::filesystem::path& yaml_path) {
  const ParsedMetadata parsed = parse_metadata(yaml_path);
  return decode_named_image(parsed, [&](const std::string& bytes) {
    return decode_map_image(bytes, parsed.metadata, parsed.metadata.image.string());
  });
}

}  // namespace groundhog::io
