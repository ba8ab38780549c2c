// `groundhog render --preview`: a scenario drawn before anything runs.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli_support.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::groundhog;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using groundhog::testing::slurp;
using ::testing::HasSubstr;

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios";

TEST(Preview, DrawsTheScenarioIntoOnePictureAndRunsNothing) {
  const fs::path dir = scratch("preview");
  const Result r = groundhog("render --preview " + (kScenarios / "bench" / "office_change.yaml").string() +
                             " --out " + (dir / "pictures" / "office.png").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string png = slurp(dir / "pictures" / "office.png");
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(png.size(), 10'000u);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::recursive_directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2u);  // the folder and the picture: no run's outputs
}

TEST(Preview, IsRefusedWithAMemoryAndForABadScenario) {
  const fs::path dir = scratch("preview_bad");
  Result r = groundhog("render memory.txt --preview " + (kScenarios / "corridor.yaml").string() + " --out " +
                       (dir / "p.png").string());
  EXPECT_EQ(r.code, 2);
  r = groundhog("render --preview " + (dir / "none.yaml").string() + " --out " + (dir / "p.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("none.yaml"));
  EXPECT_FALSE(fs::exists(dir / "p.png"));
}

// The preview is one PNG picture: an --out that is a folder, or names another format, is refused before
// anything is made.
TEST(Preview, RefusesAnOutThatIsNoPngFile) {
  const fs::path dir = scratch("preview_out");
  const std::string scenario = (kScenarios / "corridor.yaml").string();
  for (const fs::path& out : {dir / "pictures/", dir, dir / "pictures" / "office.jpg"}) {
    const Result r = groundhog("render --preview " + scenario + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << out;
    EXPECT_THAT(r.err, HasSubstr("groundhog: error: --out " + out.string() + ": ")) << out;
  }
  EXPECT_FALSE(fs::exists(dir / "pictures"));
}

}  // namespace
