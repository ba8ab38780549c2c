#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/map_server.h>
#include <groundhog/sim/static_geometry.h>

namespace groundhog::io {
namespace {

namespace fs = std::filesystem;

const fs::path kMaps = fs::path(GROUNDHOG_TEST_DATA_DIR) / "maps";
const fs::path kDepot = fs::path(GROUNDHOG_SOURCE_DIR) / "assets" / "maps" / "depot.yaml";

// One image row, counted from the top as the image stores it, one letter a cell: F free, O occupied,
// ? unknown.
std::string image_row(const OccupancyGrid& grid, int row_from_top) {
  std::string letters;
  for (int i = 0; i < grid.width(); ++i) {
    switch (grid.at(i, grid.height() - 1 - row_from_top)) {
      case Occupancy::kFree:
        letters += 'F';
        break;
      case Occupancy::kOccupied:
        letters += 'O';
        break;
      case Occupancy::kUnknown:
        letters += '?';
        break;
    }
  }
  return letters;
}

// The InputError message `load` throws, or "accepted".
std::string error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

OccupancyGrid decode_file(const fs::path& path, const MapMetadata& metadata = {}) {
  return decode_map_image(read_file(path), metadata, path.string());
}

MapMetadata with_mode(MapMode mode, bool negate = false) {
  MapMetadata metadata;
  metadata.mode = mode;
  metadata.negate = negate;
  return metadata;
}

// The depot map loads with the size and resolution of its files.
TEST(MapServer, LoadsTheDepotMapSize) {
  const OccupancyGrid grid = load_map_server(kDepot);
  EXPECT_EQ(grid.width(), 604);
  EXPECT_EQ(grid.height(), 307);
  EXPECT_EQ(grid.resolution(), 0.05);
  EXPECT_EQ(grid.origin(), Eigen::Vector2d(0.0, 0.0));
}

// Every depot cell has the class that map_server's rule gives its pixel, computed here from the raw bytes.
TEST(MapServer, DepotCellsFollowMapServersRule) {
  const std::string bytes = read_file(kDepot.parent_path() / "depot.pgm");
  std::istringstream header(bytes);
  std::string magic;
  int width = 0;
  int height = 0;
  int maxval = 0;
  header >> magic >> width >> height >> maxval;
  ASSERT_EQ(magic, "P5");
  ASSERT_EQ(maxval, 255);
  const auto raster = static_cast<std::size_t>(header.tellg()) + 1;  // one blank after maxval
  ASSERT_EQ(bytes.size() - raster, static_cast<std::size_t>(width) * height);

  const double occupied_thresh = 0.65;  // depot.yaml
  const double free_thresh = 0.25;
  std::array<std::int64_t, 3> expected{};  // by Occupancy
  const OccupancyGrid grid = load_map_server(kDepot);
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      const int p =
          static_cast<unsigned char>(bytes[raster + static_cast<std::size_t>(row) * width + column]);
      const double occ = (255.0 - p) / 255.0;
      const Occupancy want = occ > occupied_thresh ? Occupancy::kOccupied
                             : occ < free_thresh   ? Occupancy::kFree
                                                   : Occupancy::kUnknown;
      ++expected[static_cast<std::size_t>(want)];
      ASSERT_EQ(grid.at(column, height - 1 - row), want) << "image row " << row << ", column " << column;
    }
  }
  EXPECT_EQ(grid.count(Occupancy::kFree), expected[static_cast<std::size_t>(Occupancy::kFree)]);
  EXPECT_EQ(grid.count(Occupancy::kOccupied), expected[static_cast<std::size_t>(Occupancy::kOccupied)]);
  EXPECT_EQ(grid.count(Occupancy::kUnknown), expected[static_cast<std::size_t>(Occupancy::kUnknown)]);
  const auto percent = [&](Occupancy value) {
    return 100.0 * static_cast<double>(grid.count(value)) / (static_cast<double>(width) * height);
  };
  std::cout << "depot: " << percent(Occupancy::kFree) << " % free, " << percent(Occupancy::kOccupied)
            << " % occupied, " << percent(Occupancy::kUnknown) << " % unknown\n";
}

// The depot's grey 205 pixels (map_saver's "unknown") read as free: their occupancy 50/255 = 0.196 is below
// the file's free_thresh of 0.25, so map_server itself makes them free.
TEST(MapServer, DepotGrey205IsFreeUnderItsThresholds) {
  const OccupancyGrid grid = load_map_server(kDepot);
  EXPECT_EQ(grid.count(Occupancy::kOccupied), 5947);
  EXPECT_EQ(grid.count(Occupancy::kFree), 170587 + 8894);
  EXPECT_EQ(grid.count(Occupancy::kUnknown), 0);
}

// Blocked depot cells merge into far fewer rectangles than pixels, covering exactly their area.
TEST(MapServer, DepotMergesIntoFewRectangles) {
  const auto start = std::chrono::steady_clock::now();
  const OccupancyGrid grid = load_map_server(kDepot);
  const std::vector<sim::Rect> rects = sim::merge_blocked_cells(grid);
  const auto stop = std::chrono::steady_clock::now();
  const std::int64_t blocked = grid.count(Occupancy::kOccupied) + grid.count(Occupancy::kUnknown);
  double area = 0.0;
  for (const sim::Rect& rect : rects) area += (rect.max - rect.min).prod();
  std::cout << "depot: " << blocked << " blocked cells in " << rects.size() << " rectangles, load + merge "
            << std::chrono::duration<double, std::milli>(stop - start).count() << " ms\n";
  EXPECT_LT(rects.size() * 4, static_cast<std::size_t>(blocked));
  EXPECT_NEAR(area, static_cast<double>(blocked) * 0.05 * 0.05, 1e-6);
}

// A PGM with '#' comment lines between its header fields and 16 grey levels gets map_server's classes.
TEST(MapServer, ReadsCommentedPgmWithGreyLevels) {
  const OccupancyGrid grid = load_map_server(kMaps / "grey_comments.yaml");
  ASSERT_EQ(grid.width(), 16);
  ASSERT_EQ(grid.height(), 2);
  EXPECT_EQ(grid.resolution(), 0.1);
  EXPECT_EQ(grid.origin(), Eigen::Vector2d(-1.5, 2.0));
  // Levels 0, 17, ..., 255: occupancy 1 - k/15 is above 0.65 for k <= 5 and below 0.196 for k >= 13.
  EXPECT_EQ(image_row(grid, 0), "OOOOOO???????FFF");
  EXPECT_EQ(image_row(grid, 1), "FFF???????OOOOOO");
}

// The image's top row is the map's top: its first pixel (black) is the cell at the highest y.
TEST(MapServer, TopImageRowIsAtTheHighestY) {
  const OccupancyGrid grid = load_map_server(kMaps / "grey_comments.yaml");
  const Eigen::Vector2d top_left(-1.45, 2.15);     // inside the top-left cell, origin (-1.5, 2.0), 0.1 m
  const Eigen::Vector2d bottom_left(-1.45, 2.05);  // inside the bottom-left cell
  ASSERT_EQ(grid.cell_of(top_left), Eigen::Vector2i(0, 1));
  EXPECT_EQ(grid.at(0, 1), Occupancy::kOccupied);
  ASSERT_EQ(grid.cell_of(bottom_left), Eigen::Vector2i(0, 0));
  EXPECT_EQ(grid.at(0, 0), Occupancy::kFree);
}

// The image path is taken relative to the YAML file's folder; negate and mode default to 0 and trinary.
TEST(MapServer, MetadataResolvesTheImageAndDefaults) {
  const MapMetadata metadata = read_map_metadata(kMaps / "grey_png.yaml");
  EXPECT_EQ(metadata.image, kMaps / "grey.png");
  EXPECT_EQ(metadata.resolution, 0.05);
  EXPECT_FALSE(metadata.negate);
  EXPECT_EQ(metadata.mode, MapMode::kTrinary);
  EXPECT_EQ(metadata.occupied_thresh, 0.65);
  EXPECT_EQ(metadata.free_thresh, 0.196);
}

// negate is read as map_server writes it (0 or 1) and as nav2 also reads it (false or true).
TEST(MapServer, NegateIsZeroOneFalseOrTrue) {
  const fs::path dir = fs::path(::testing::TempDir()) / "groundhog_negate";
  fs::create_directories(dir);
  for (const auto& [text, negate] : std::vector<std::pair<std::string, bool>>{
           {"0", false}, {"1", true}, {"false", false}, {"true", true}}) {
    SCOPED_TRACE(text);
    const fs::path yaml = dir / "map.yaml";
    std::ofstream(yaml) << "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: " << text
                        << "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    EXPECT_EQ(read_map_metadata(yaml).negate, negate);
  }
}

// negate reads dark pixels as free and light ones as occupied.
TEST(MapServer, NegateSwapsDarkAndLight) {
  const OccupancyGrid grid = decode_file(kMaps / "grey_comments.pgm", with_mode(MapMode::kTrinary, true));
  EXPECT_EQ(image_row(grid, 0), "FFF???????OOOOOO");
}

// Scale mode keeps the three classes: what lies between the thresholds is not traversable.
TEST(MapServer, ScaleModeGivesTheThreeClasses) {
  const OccupancyGrid grid = decode_file(kMaps / "grey_comments.pgm", with_mode(MapMode::kScale));
  EXPECT_EQ(image_row(grid, 0), "OOOOOO???????FFF");
}

// Raw mode reads a pixel as occupancy in percent; above 100 is unknown.
TEST(MapServer, RawModeReadsPercent) {
  MapMetadata metadata = with_mode(MapMode::kRaw);
  metadata.occupied_thresh = 0.65;
  metadata.free_thresh = 0.25;
  const std::string pgm = std::string("P5\n8 1\n255\n") + '\0' + "\x19\x1a\x40\x41\x64\x65\xff";
  // 0, 25, 26, 64, 65, 100, 101, 255
  EXPECT_EQ(image_row(decode_map_image(pgm, metadata, "raw.pgm"), 0), "FF??OO??");
}

// Raw mode ignores negate, as nav2's map_server does.
TEST(MapServer, RawModeIgnoresNegate) {
  const std::string pgm = std::string("P5\n3 1\n255\n") + '\0' + "\x64\xff";  // 0, 100, 255
  EXPECT_EQ(image_row(decode_map_image(pgm, with_mode(MapMode::kRaw, true), "raw.pgm"), 0), "FO?");
}

// A plain (ASCII) PGM reads like a binary one, with comments and any whitespace in its raster.
TEST(MapServer, ReadsPlainPgm) {
  const OccupancyGrid grid = decode_file(kMaps / "plain.pgm");
  ASSERT_EQ(grid.width(), 4);
  ASSERT_EQ(grid.height(), 3);
  // maxval 15: 7 is occupancy 0.53 (unknown), 8 is 0.47 (unknown).
  EXPECT_EQ(image_row(grid, 0), "OF??");
  EXPECT_EQ(image_row(grid, 1), "FFFF");
  EXPECT_EQ(image_row(grid, 2), "OOFO");
}

// A 16-bit PGM is read big-endian and scaled by its maxval.
TEST(MapServer, ReadsSixteenBitPgmBigEndian) {
  const OccupancyGrid grid = decode_file(kMaps / "deep16.pgm");
  // 0x0000 black, 0x00FF nearly black, 0xFF00 nearly white, 0x8000 mid-grey.
  EXPECT_EQ(image_row(grid, 0), "OOF?");
}

// Any netpbm whitespace separates header fields, and a comment may end the header right after maxval.
TEST(MapServer, HeaderAcceptsAllBlanksAndATrailingComment) {
  const std::string pgm =
      std::string("P5\t3\r\n\v1\f255# the raster follows this line\n") + '\0' + "\x80\xff";
  EXPECT_EQ(image_row(decode_map_image(pgm, {}, "blanks.pgm"), 0), "O?F");
}

// A greyscale PNG, decoded by OpenCV, gets the same rule.
TEST(MapServer, ReadsGreyPng) {
  const OccupancyGrid grid = load_map_server(kMaps / "grey_png.yaml");
  ASSERT_EQ(grid.width(), 3);
  ASSERT_EQ(grid.height(), 2);
  EXPECT_EQ(image_row(grid, 0), "O?F");
  EXPECT_EQ(image_row(grid, 1), "FFO");
}

// In trinary mode alpha is averaged in with the colours, as nav2 reads it: opaque white, transparent white
// (shade 0.75) and half-transparent black (shade 0.125).
TEST(MapServer, TrinaryModeAveragesAlphaIn) {
  EXPECT_EQ(image_row(decode_file(kMaps / "rgba.png"), 0), "F?O");
}

// In scale mode a pixel that is not fully opaque is unknown, whatever its colour.
TEST(MapServer, ScaleModeTransparentPixelsAreUnknown) {
  EXPECT_EQ(image_row(decode_file(kMaps / "rgba.png", with_mode(MapMode::kScale)), 0), "F??");
}

// Raw mode does not look at alpha: half-transparent black is 0 %, free (white is 255 %, unknown).
TEST(MapServer, RawModeIgnoresAlpha) {
  EXPECT_EQ(image_row(decode_file(kMaps / "rgba.png", with_mode(MapMode::kRaw)), 0), "??F");
}

// Scale mode's grades at its ends are occupied and free: with the thresholds at 1 and 0 (those of the nav2
// masks groundhog writes), black is occupied and white free, the greys between unknown (level 1 grades to
// 100, levels 2 and 3 to 99).
TEST(MapServer, ScaleModeGradesItsEndsAsOccupiedAndFree) {
  MapMetadata metadata = with_mode(MapMode::kScale);
  metadata.occupied_thresh = 1.0;
  metadata.free_thresh = 0.0;
  const std::string pgm = std::string("P5\n4 1\n255\n") + '\0' + "\x03\x80\xff";  // 0, 3, 128, 255
  EXPECT_EQ(image_row(decode_map_image(pgm, metadata, "scale.pgm"), 0), "O??F");
}

// A colour pixel is read as the mean of its channels.
TEST(MapServer, ColourPixelsAreTheMeanOfTheirChannels) {
  // Pure red has mean 85 (occupancy 0.667, occupied); (220, 250, 220) has mean 230 (0.098, free).
  EXPECT_EQ(image_row(decode_file(kMaps / "rgb.png"), 0), "OF");
}

// Each broken image is refused with its own message, naming the file.
TEST(MapServer, ReadsSixteenBitPng) {
  EXPECT_EQ(image_row(decode_file(kMaps / "images" / "grey16.png"), 0), "FO?");
}

TEST(MapServer, ReadsPalettePngWithItsTransparency) {
  EXPECT_EQ(image_row(decode_file(kMaps / "images" / "palette_trns.png"), 0), "FO?");
}

TEST(MapServer, ReadsOneBitGreyPng) {
  EXPECT_EQ(image_row(decode_file(kMaps / "images" / "grey1bit.png"), 0), "FOFFOOOO");
}

// Opaque black, and white at half opacity: in trinary mode a grey level counts as three channels beside
// alpha (shade 0.875, free); in scale mode the second is unknown.
TEST(MapServer, ReadsGreyAndAlphaPng) {
  EXPECT_EQ(image_row(decode_file(kMaps / "images" / "grey_alpha.png"), 0), "OF");
  EXPECT_EQ(image_row(decode_file(kMaps / "images" / "grey_alpha.png", with_mode(MapMode::kScale)), 0), "O?");
}

TEST(MapServer, RefusesEachBrokenImageWithItsOwnMessage) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"lying_header.pgm", "PGM header promises 100 x 100 pixels of 1 byte (10000 bytes) but only 10 follow"},
      {"lying_16bit.pgm", "PGM header promises 2 x 2 pixels of 2 bytes (8 bytes) but only 6 follow"},
      {"truncated_header.pgm", "truncated PGM header: the file ends before the height"},
      {"maxval_zero.pgm", "PGM maxval must be in 1..65535, not 0"},
      {"zero_width.pgm", "PGM width and height must be at least 1, not 0 x 5"},
      {"too_large.pgm", "map too large: 20000 x 20000 pixels (at most 100000000)"},
      {"huge.png", "map too large: 50000 x 50000 pixels (at most 100000000)"},
      {"over_maxval.pgm", "PGM pixel value 16 at image row 1, column 2 exceeds maxval 15"},
      {"plain_short.pgm", "PGM data ends after 5 of 6 pixels"},
      {"plain_bad_number.pgm", "PGM pixel at image row 1, column 2 is not a decimal number"},
      {"not_an_image.png", "not an image map_server can read (groundhog reads PGM and PNG)"},
      {"empty.png", "not an image map_server can read (groundhog reads PGM and PNG)"},
      {"truncated.png", "not an image map_server can read (groundhog reads PGM and PNG)"},
  };
  for (const auto& [name, message] : cases) {
    SCOPED_TRACE(name);
    const fs::path path = kMaps / "images" / name;
    EXPECT_EQ(error_of([&] { decode_file(path); }), path.string() + ": " + message);
  }
}

// A broken image found through a YAML file is told at the YAML file's image key, and named by its path next
// to the YAML file.
TEST(MapServer, BrokenImageErrorNamesTheResolvedImage) {
  EXPECT_EQ(error_of([] { load_map_server(kMaps / "broken_image.yaml"); }),
            (kMaps / "broken_image.yaml").string() +
                ":1:8: image: " + (kMaps / "images" / "lying_header.pgm").string() +
                ": PGM header promises 100 x 100 pixels of 1 byte (10000 bytes) but only 10 follow");
}

// An image path that names a folder is told at the image key.
TEST(MapServer, ImageThatIsAFolderIsToldAtItsKey) {
  const fs::path dir = fs::path(::testing::TempDir()) / "groundhog_image_folder";
  fs::create_directories(dir / "folder.pgm");
  std::ofstream(dir / "map.yaml") << "image: folder.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  EXPECT_EQ(error_of([&] { load_map_server(dir / "map.yaml"); }),
            (dir / "map.yaml").string() + ":1:8: image: " + (dir / "folder.pgm").string() +
                ": is a directory, not a file");
}

// A missing image file is named, at the place of the YAML file that names it.
TEST(MapServer, MissingImageFileIsNamed) {
  EXPECT_EQ(error_of([] { load_map_server(kMaps / "image_not_found.yaml"); }),
            (kMaps / "image_not_found.yaml").string() +
                ":1:8: image: no such image file: " + (kMaps / "images" / "nowhere.pgm").string());
}

// A missing YAML file is named.
TEST(MapServer, MissingYamlFileIsNamed) {
  EXPECT_THAT(error_of([] { load_map_server("no/such/map.yaml"); }),
              ::testing::StartsWith("no/such/map.yaml: cannot open"));
}

// Every file in tests/data/maps/invalid is refused with the message its first line gives, $FILE standing
// for its path.
TEST(MapServer, RefusesEachInvalidYamlWithItsOwnMessage) {
  const std::string prefix = "# error: $FILE";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kMaps / "invalid")) {
    SCOPED_TRACE(entry.path().filename().string());
    const std::string text = read_file(entry.path());
    const std::string first_line = text.substr(0, text.find('\n'));
    ASSERT_TRUE(first_line.starts_with(prefix)) << "the file must name its expected error";
    const std::string expected = entry.path().string() + first_line.substr(prefix.size());
    EXPECT_EQ(error_of([&] { read_map_metadata(entry.path()); }), expected);
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

}  // namespace
}  // namespace groundhog::io
