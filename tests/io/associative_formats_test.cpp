// The files of the models beyond the thesis's rule: rw_compound and pearce_hall.
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/conditioning/compound_model.h>
#include <groundhog/conditioning/pearce_hall_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/model_file.h>

namespace groundhog::io {
namespace {

using conditioning::CompoundModel;
using conditioning::ConditioningConfig;
using conditioning::Cue;
using conditioning::CueKind;
using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::LearningConfig;
using conditioning::ModelKind;
using conditioning::PearceHallModel;

const Grid kGrid({-1.5, 0.25}, 0.4, 20, 12);

LearningConfig learning(ModelKind kind, double alpha_weekday_hour = 1.0) {
  LearningConfig c;
  c.model = kind;
  c.compound.alpha_weekday_hour = alpha_weekday_hour;
  return c;
}

ConditioningConfig keyed(LayerKeying keying) {
  ConditioningConfig c;
  c.keying = keying;
  return c;
}

// Every kind of cue, a negative V among them, and values that need all 17 digits.
std::string sample_compound() {
  CompoundModel model(learning(ModelKind::kCompound).compound, ConditioningConfig{}, kGrid);
  model.set({CueKind::kHour, 10}, {4, 5}, -9.0);
  model.set({CueKind::kPlace, 0}, {4, 5}, 100.0 / 3.0);
  model.set({CueKind::kPlace, 0}, {0, 0}, 21.0);
  model.set({CueKind::kWeekdayHour, 8, Weekday::kFriday}, {19, 11}, 0.1 + 0.2);
  return format_model(model);
}

std::string sample_pearce_hall(LayerKeying keying) {
  PearceHallModel model({}, keyed(keying), kGrid);
  const auto layer = [&](Weekday day, int hour) { return model.layer_of(day, hour); };
  model.set(layer(Weekday::kTuesday, 12), {4, 5}, {100.0 / 3.0, 0.75});
  model.set(layer(Weekday::kFriday, 8), {19, 11}, {50.0, 1.0});
  model.set(layer(Weekday::kTuesday, 12), {0, 0}, {84.375, 0.1 + 0.2});
  return format_model(model);
}

std::string reformat(const std::string& text, const LearningConfig& l, const ConditioningConfig& c) {
  return format_model(*parse_model(text, "model.txt", l, c, kGrid));
}

// The rw_compound text is the documented one: the header, the place cues, the hour cues, the weekday-and-hour
// cues, each group row-major, and the count.
TEST(AssociativeFormats, WritesTheCompoundFormat) {
  EXPECT_EQ(sample_compound(),
            "# groundhog learning model: rw_compound (docs/memory-format.md)\n"
            "groundhog-model rw_compound 1\n"
            "grid -1.5 0.25 0.4 20 12\n"
            "place 0 0 21\n"
            "place 4 5 33.333333333333336\n"
            "hour 10 4 5 -9\n"
            "weekday_hour Fri 8 19 11 0.30000000000000004\n"
            "end 4\n");
}

// Saved, loaded and saved again, a compound model gives the same bytes.
TEST(AssociativeFormats, CompoundRoundTripIsExact) {
  const std::string text = sample_compound();
  EXPECT_EQ(reformat(text, learning(ModelKind::kCompound), {}), text);
  const auto model = parse_model(text, "m", learning(ModelKind::kCompound), {}, kGrid);
  EXPECT_EQ(static_cast<const CompoundModel&>(*model).v({CueKind::kHour, 10}, {4, 5}), -9.0);
}

// The pearce_hall text: the header, the keying, a layer's cues with V and associability.
TEST(AssociativeFormats, WritesThePearceHallFormat) {
  EXPECT_EQ(sample_pearce_hall(LayerKeying::kHourOfDay),
            "# groundhog learning model: pearce_hall (docs/memory-format.md)\n"
            "groundhog-model pearce_hall 1\n"
            "grid -1.5 0.25 0.4 20 12\n"
            "keying hour_of_day\n"
            "layer 8\n"
            "cue 19 11 50 1\n"
            "layer 12\n"
            "cue 0 0 84.375 0.30000000000000004\n"
            "cue 4 5 33.333333333333336 0.75\n"
            "end 3\n");
}

// Saved, loaded and saved again, a Pearce-Hall model gives the same bytes under both keyings.
TEST(AssociativeFormats, PearceHallRoundTripIsExact) {
  for (LayerKeying keying : {LayerKeying::kHourOfDay, LayerKeying::kWeekdayHour}) {
    const std::string text = sample_pearce_hall(keying);
    EXPECT_EQ(reformat(text, learning(ModelKind::kPearceHall), keyed(keying)), text);
  }
  EXPECT_THAT(sample_pearce_hall(LayerKeying::kWeekdayHour), ::testing::HasSubstr("layer Tue 12\ncue 0 0"));
}

// An empty model is a valid file.
TEST(AssociativeFormats, EmptyModelsRoundTrip) {
  const CompoundModel compound({}, {}, kGrid);
  EXPECT_EQ(reformat(format_model(compound), learning(ModelKind::kCompound), {}), format_model(compound));
  const PearceHallModel ph({}, {}, kGrid);
  EXPECT_EQ(reformat(format_model(ph), learning(ModelKind::kPearceHall), {}), format_model(ph));
}

// A run that learns nothing carries either model's memory through unchanged, cues its saliences would not
// present included.
TEST(AssociativeFormats, LearningNothingKeepsEveryCue) {
  const std::string text = sample_compound();
  EXPECT_EQ(reformat(text, learning(ModelKind::kNone, 0.0), {}), text);
}

// The message parse_model gives for a text, or "" when it accepts it.
std::string problem(const std::string& text, const LearningConfig& l, const ConditioningConfig& c = {}) {
  try {
    parse_model(text, "model.txt", l, c, kGrid);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kCompoundHead =
    "groundhog-model rw_compound 1\n"
    "grid -1.5 0.25 0.4 20 12\n";
const std::string kPearceHallHead =
    "groundhog-model pearce_hall 1\n"
    "grid -1.5 0.25 0.4 20 12\n"
    "keying hour_of_day\n";

// Each damage of an rw_compound file is refused with its own message, naming the line.
TEST(AssociativeFormats, RefusesEachDamagedCompoundFile) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"place 1 1 5\n", "model.txt:3: truncated: expected 'end' but the file ends"},
      {"place 1 1 5\nend 2\n", "model.txt:4: the end line counts 2 but the file holds 1"},
      {"place 1 1 5\nend 1\nplace 2 2 5\n", "model.txt:5: text after the end line"},
      {"cell 1 1 5\nend 1\n", "model.txt:3: unknown line 'cell' (expected place, hour, weekday_hour or end)"},
      {"place 1 1\nend 1\n", "model.txt:3: expected 'place X Y V'"},
      {"hour 24 1 1 5\nend 1\n", "model.txt:3: the cue's hour must be in 0..23, not 24"},
      {"weekday_hour Sat 8 1 1 5\nend 1\n", "model.txt:3: unknown weekday 'Sat' (expected Mon..Fri)"},
      {"place 20 1 5\nend 1\n", "model.txt:3: cell (20, 1) is outside the 20 x 12 grid"},
      {"place 1 1 nan\nend 1\n", "model.txt:3: V must be finite, not nan"},
      {"place 1 1 1e4\nend 1\n", "model.txt:3: V must be in -1000..1000, not 1e4"},
      {"hour 8 1 1 5\nhour 8 1 1 6\nend 2\n", "model.txt:4: cue 'hour 8' of cell (1, 1) appears twice"},
  };
  for (const auto& [body, message] : cases) {
    SCOPED_TRACE(body);
    EXPECT_EQ(problem(kCompoundHead + body, learning(ModelKind::kCompound)), message);
  }
}

// A cue the run's saliences would never present is refused: its V could neither be used nor change.
TEST(AssociativeFormats, RefusesACueWithoutSalience) {
  EXPECT_EQ(problem(kCompoundHead + "weekday_hour Mon 8 1 1 5\nend 1\n", learning(ModelKind::kCompound, 0.0)),
            "model.txt:3: a weekday_hour cue, but learning.rw_compound.alpha_weekday_hour is 0: no trial "
            "presents it");
}

// Each damage of a pearce_hall file is refused with its own message.
TEST(AssociativeFormats, RefusesEachDamagedPearceHallFile) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"cue 1 1 50 1\nend 1\n", "model.txt:4: a cue line before any layer line"},
      {"layer 8\ncue 1 1 50\nend 1\n", "model.txt:5: expected 'cue X Y V ALPHA'"},
      {"layer 8\ncue 1 1 150 1\nend 1\n", "model.txt:5: V must be in 0..100, not 150"},
      {"layer 8\ncue 1 1 50 1.5\nend 1\n", "model.txt:5: the associability must be in 0..1, not 1.5"},
      {"layer 8\ncue 1 1 50 1\ncue 1 1 40 1\nend 2\n",
       "model.txt:6: cell (1, 1) appears twice in this layer"},
      {"layer 8\nlayer 8\nend 0\n", "model.txt:5: layer appears twice"},
      {"layer 24\nend 0\n", "model.txt:4: layer hour must be in 0..23, not 24"},
      {"layer Mon 8\nend 0\n", "model.txt:4: expected 'layer HOUR'"},
      {"layer 8\ncue 1 1 50 1\nend 0\n", "model.txt:6: the end line counts 0 but the file holds 1"},
      {"place 1 1 5\nend 1\n", "model.txt:4: unknown line 'place' (expected layer, cue or end)"},
  };
  for (const auto& [body, message] : cases) {
    SCOPED_TRACE(body);
    EXPECT_EQ(problem(kPearceHallHead + body, learning(ModelKind::kPearceHall)), message);
  }
}

// A Pearce-Hall memory of the other keying does not fit the scenario.
TEST(AssociativeFormats, RefusesAnotherKeying) {
  EXPECT_EQ(
      problem(kPearceHallHead + "end 0\n", learning(ModelKind::kPearceHall),
              keyed(LayerKeying::kWeekdayHour)),
      "model.txt:3: the memory is keyed hour_of_day, the scenario's conditioning.keying is weekday_hour");
}

// Another model's file, another version or another grid is refused.
TEST(AssociativeFormats, RefusesAnotherModelsFile) {
  EXPECT_EQ(problem(sample_compound(), learning(ModelKind::kPearceHall)),
            "model.txt:2: a memory of model rw_compound, but the scenario's learning.model is pearce_hall");
  EXPECT_EQ(problem(sample_pearce_hall(LayerKeying::kHourOfDay), learning(ModelKind::kCompound)),
            "model.txt:2: a memory of model pearce_hall, but the scenario's learning.model is rw_compound");
  EXPECT_EQ(
      problem(sample_compound(), learning(ModelKind::kRescorlaWagner)),
      "model.txt:2: a memory of model rw_compound, but the scenario's learning.model is rescorla_wagner");
  EXPECT_EQ(problem("groundhog-model pearce_hall 2\n", learning(ModelKind::kPearceHall)),
            "model.txt:1: unsupported pearce_hall format version 2 (this build reads version 1)");
  EXPECT_THAT(
      problem("groundhog-model rw_compound 1\ngrid 0 0 0.4 20 12\nend 0\n", learning(ModelKind::kCompound)),
      ::testing::StartsWith("model.txt: the memory's grid has its origin at (0, 0)"));
}

}  // namespace
}  // namespace groundhog::io
