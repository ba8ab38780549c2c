#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/conditioning/decay_model.h>
#include <groundhog/conditioning/frequency_model.h>
#include <groundhog/conditioning/models.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/model_file.h>

namespace groundhog::io {
namespace {

using conditioning::CellIndex;
using conditioning::ConditioningConfig;
using conditioning::EventType;
using conditioning::Grid;
using conditioning::LearningConfig;
using conditioning::LearningModel;
using conditioning::ModelKind;

const Grid kGrid({-1.5, 0.25}, 0.4, 20, 12);

WeekTime at(std::int64_t day, int hour, double seconds = 0.0) {
  return {day, static_cast<Weekday>(day % kWeekdayCount), hour * kSecondsPerHour + seconds};
}

LearningConfig learning_of(ModelKind kind) {
  LearningConfig learning;
  learning.model = kind;
  return learning;
}

// Events and passes that leave something in every model: sums and shares that need all 17 digits.
std::unique_ptr<LearningModel> sample(ModelKind kind, const ConditioningConfig& config = {}) {
  auto model = conditioning::make_model(learning_of(kind), config, kGrid);
  const auto event = [&](const WeekTime& when, CellIndex cell) {
    model->on_event({EventType::kHitLeft, cell, when, Pose2{}, kGrid.center(cell), when});
  };
  event(at(0, 8, 17.0), {4, 5});
  event(at(0, 8, 17.0), {19, 11});
  event(at(1, 9, 3.0), {0, 0});
  model->on_pass({{4, 5}, at(1, 8, 20.0), Pose2{}});
  model->on_pass({{4, 5}, at(2, 8, 40.0), Pose2{}});
  event(at(1, 14, 1.0), {4, 5});
  return model;
}

constexpr std::array<ModelKind, 4> kKinds = {ModelKind::kDecay, ModelKind::kPermanent, ModelKind::kFrequency,
                                             ModelKind::kFremen};

// Saved, loaded and saved again, each model gives the same bytes and the same costs.
TEST(ModelFormats, RoundTripIsExact) {
  for (ModelKind kind : kKinds) {
    SCOPED_TRACE(std::string(conditioning::model_name(kind)));
    const auto model = sample(kind);
    const std::string text = format_model(*model);
    const auto loaded = parse_model(text, "memory", learning_of(kind), ConditioningConfig{}, kGrid);
    EXPECT_EQ(loaded->kind(), kind);
    EXPECT_EQ(format_model(*loaded), text);
    EXPECT_EQ(loaded->stored_count(), model->stored_count());
    for (const WeekTime& when : {at(2, 8), at(3, 9, 600.0), at(4, 14)}) {
      const auto a = model->cost_map(when);
      const auto b = loaded->cost_map(when);
      ASSERT_EQ(a.cells.size(), b.cells.size());
      for (std::size_t i = 0; i < a.cells.size(); ++i) {
        EXPECT_EQ(a.cells[i].cell, b.cells[i].cell);
        EXPECT_EQ(a.cells[i].v, b.cells[i].v);
      }
    }
  }
}

// Under weekday keying the frequency model's layers name their weekday, and round-trip.
TEST(ModelFormats, FrequencyWeekdayLayersRoundTrip) {
  ConditioningConfig config;
  config.keying = conditioning::LayerKeying::kWeekdayHour;
  const auto model = sample(ModelKind::kFrequency, config);
  const std::string text = format_model(*model);
  EXPECT_THAT(text, ::testing::HasSubstr("keying weekday_hour\nlayer Mon 8\n"));
  EXPECT_EQ(format_model(*parse_model(text, "memory", learning_of(ModelKind::kFrequency), config, kGrid)),
            text);
}

// The texts are the documented ones (docs/memory-format.md).
TEST(ModelFormats, WritesTheDocumentedFormats) {
  EXPECT_EQ(format_model(*sample(ModelKind::kDecay)),
            "# groundhog learning model: decay (docs/memory-format.md)\n"
            "groundhog-model decay 1\n"
            "grid -1.5 0.25 0.4 20 12\n"
            "cell 0 0 30 118803\n"
            "cell 4 5 41.24153083319583 136801\n"
            "cell 19 11 30 28817\n"
            "end 3\n");
  EXPECT_EQ(format_model(*sample(ModelKind::kPermanent)),
            "# groundhog learning model: permanent (docs/memory-format.md)\n"
            "groundhog-model permanent 1\n"
            "grid -1.5 0.25 0.4 20 12\n"
            "cell 0 0\n"
            "cell 4 5\n"
            "cell 19 11\n"
            "end 3\n");
  EXPECT_EQ(format_model(*sample(ModelKind::kFrequency)),
            "# groundhog learning model: frequency (docs/memory-format.md)\n"
            "groundhog-model frequency 1\n"
            "grid -1.5 0.25 0.4 20 12\n"
            "keying hour_of_day\n"
            "layer 8\n"
            "cell 4 5 1 2\n"
            "cell 19 11 1 0\n"
            "layer 9\n"
            "cell 0 0 1 0\n"
            "layer 14\n"
            "cell 4 5 1 0\n"
            "end 4\n");
  const std::string fremen = format_model(*sample(ModelKind::kFremen));
  EXPECT_THAT(fremen, ::testing::StartsWith("# groundhog learning model: fremen (docs/memory-format.md)\n"
                                            "groundhog-model fremen 1\n"
                                            "grid -1.5 0.25 0.4 20 12\n"
                                            "periods 86400 43200 28800 432000 216000 144000\n"
                                            "cell 0 0 1 1 "));
  EXPECT_THAT(fremen, ::testing::HasSubstr("\ncell 4 5 4 2 "));
  EXPECT_THAT(fremen, ::testing::EndsWith("\nend 3\n"));
}

// Empty models are valid files.
TEST(ModelFormats, EmptyModelsRoundTrip) {
  for (ModelKind kind : kKinds) {
    const auto model = conditioning::make_model(learning_of(kind), ConditioningConfig{}, kGrid);
    const std::string text = format_model(*model);
    EXPECT_EQ(parse_model(text, "m", learning_of(kind), ConditioningConfig{}, kGrid)->stored_count(), 0u);
  }
}

// A file of one model is refused by a run of another.
TEST(ModelFormats, RefusesAnotherModelsFile) {
  const std::string text = format_model(*sample(ModelKind::kDecay));
  try {
    parse_model(text, "memory", learning_of(ModelKind::kFremen), ConditioningConfig{}, kGrid);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "memory:2: a memory of model decay, but the scenario's learning.model is fremen");
  }
}

// Every file in tests/data/model_invalid is refused with the message its first line names; its second line
// names the model of the run that reads it.
TEST(ModelFormats, RefusesEachCorruptFileWithItsOwnMessage) {
  const std::filesystem::path dir = std::filesystem::path(GROUNDHOG_TEST_DATA_DIR) / "model_invalid";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().filename().string());
    const std::string text = read_file(entry.path());
    const std::string first_line = text.substr(0, text.find('\n'));
    ASSERT_TRUE(first_line.starts_with("# error: ")) << "the file must name its expected error";
    const std::string expected = first_line.substr(9);
    const std::size_t second = text.find('\n') + 1;
    const std::string model_line = text.substr(second, text.find('\n', second) - second);
    ASSERT_TRUE(model_line.starts_with("# model: ")) << "the file must name the run's model";
    const std::optional<ModelKind> kind = conditioning::parse_model_name(model_line.substr(9));
    ASSERT_TRUE(kind.has_value());
    try {
      parse_model(text, "memory", learning_of(*kind), ConditioningConfig{}, Grid({0.0, 0.0}, 0.4, 10, 10));
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// save_model then load_model through a real file.
TEST(ModelFormats, SavesAndLoadsFiles) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "groundhog_model_test.txt";
  for (ModelKind kind : kKinds) {
    const auto model = sample(kind);
    save_model(*model, path);
    EXPECT_EQ(format_model(*load_model(path, learning_of(kind), ConditioningConfig{}, kGrid)),
              format_model(*model));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace groundhog::io
