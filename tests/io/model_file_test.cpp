#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/conditioning/oracle_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/model_file.h>

namespace groundhog::io {
namespace {

using conditioning::ConditioningConfig;
using conditioning::Grid;
using conditioning::LearningConfig;
using conditioning::ModelKind;

const Grid kGrid({-1.5, 0.25}, 0.4, 20, 12);

conditioning::Memory one_hit() {
  conditioning::Memory memory(kGrid, conditioning::LayerKeying::kHourOfDay);
  memory.store(12, {4, 5}, conditioning::CellState(30.0, {conditioning::EventType::kHitFront}));
  return memory;
}

LearningConfig learning(ModelKind model) {
  LearningConfig c;
  c.model = model;
  return c;
}

std::shared_ptr<const conditioning::GroundTruth> no_harm() {
  return std::make_shared<const conditioning::GroundTruth>(kGrid, std::vector<conditioning::HarmRegion>{},
                                                           0.0);
}

std::string message_of(const std::string& text, ModelKind model) {
  try {
    parse_model(text, "m.txt", learning(model), ConditioningConfig{}, kGrid, no_harm());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The thesis rule's file is the memory file of before the models, naming no model.
TEST(ModelFile, TheThesisRulesFileIsTheMemoryFile) {
  const conditioning::RescorlaWagnerModel model(ConditioningConfig{}, one_hit());
  EXPECT_EQ(format_model(model), format_memory(one_hit()));
  EXPECT_THAT(format_model(model), ::testing::HasSubstr("groundhog-memory 1\n"));
}

// Another model's file names the model and its format's version, and reads back to the same bytes.
TEST(ModelFile, AnotherModelsFileNamesItAndRoundTrips) {
  const conditioning::OracleModel oracle(no_harm(), 100.0);
  const std::string text = format_model(oracle);
  EXPECT_THAT(text, ::testing::HasSubstr("\ngroundhog-model oracle 1\ngrid -1.5 0.25 0.4 20 12\nend 0\n"));
  const auto back =
      parse_model(text, "m.txt", learning(ModelKind::kOracle), ConditioningConfig{}, kGrid, no_harm());
  EXPECT_EQ(back->kind(), ModelKind::kOracle);
  EXPECT_EQ(format_model(*back), text);
}

// A memory of one model is refused by a run of another, in both directions.
TEST(ModelFile, AMemoryOfAnotherModelIsRefused) {
  EXPECT_EQ(message_of(format_memory(one_hit()), ModelKind::kOracle),
            "m.txt:2: a memory of model rescorla_wagner, but the scenario's learning.model is oracle");
  EXPECT_EQ(message_of(format_model(conditioning::OracleModel(no_harm(), 100.0)), ModelKind::kRescorlaWagner),
            "m.txt:2: a memory of model oracle, but the scenario's learning.model is rescorla_wagner");
}

// A run that learns nothing carries the thesis rule's memory through as it is.
TEST(ModelFile, ARunThatLearnsNothingCarriesAMemoryThrough) {
  const std::string text = format_memory(one_hit());
  const auto carried = parse_model(text, "m.txt", learning(ModelKind::kNone), ConditioningConfig{}, kGrid);
  EXPECT_EQ(carried->kind(), ModelKind::kRescorlaWagner);
  EXPECT_EQ(format_model(*carried), text);
}

// A header naming no model this build knows, or a version it does not read, is refused on its line.
TEST(ModelFile, AnUnknownModelOrVersionIsRefused) {
  EXPECT_EQ(message_of("groundhog-model hebbian 1\ngrid 0 0 0.4 1 1\nend 0\n", ModelKind::kOracle),
            "m.txt:1: unknown model 'hebbian' in the header");
  EXPECT_EQ(message_of("groundhog-model oracle 7\ngrid -1.5 0.25 0.4 20 12\nend 0\n", ModelKind::kOracle),
            "m.txt:1: unsupported oracle format version 7 (this build reads version 1)");
}

// A run of none carries any model's memory through but an oracle's, which holds nothing to carry: without
// the calendar's truth, which only an oracle's run has (mission::model_truth), it is refused.
TEST(ModelFile, NoneRefusesAnOraclesMemory) {
  EXPECT_THAT(
      [] {
        parse_model("groundhog-model oracle 1\ngrid -1.5 0.25 0.4 20 12\nend 0\n", "m.txt",
                    learning(ModelKind::kNone), ConditioningConfig{}, kGrid, nullptr);
      },
      ::testing::ThrowsMessage<InputError>(
          ::testing::StrEq("m.txt:1: an oracle's memory holds nothing to carry through")));
}

// The thesis's rule and none have no groundhog-model header: told so, not as models unknown.
TEST(ModelFile, TheHeaderOfTheThesisRuleOrNoneSaysWhy) {
  EXPECT_EQ(message_of("groundhog-model rescorla_wagner 1\ngrid 0 0 0.4 1 1\nend 0\n", ModelKind::kOracle),
            "m.txt:1: the thesis's rule (rescorla_wagner) has the header 'groundhog-memory 1', not this one");
  EXPECT_EQ(
      message_of("groundhog-model none 1\ngrid 0 0 0.4 1 1\nend 0\n", ModelKind::kOracle),
      "m.txt:1: the model none has no memory of its own: a run of it keeps the memory it is given as it "
      "is");
}

// Another model's memory on another grid is refused as the thesis rule's is.
TEST(ModelFile, AMemoryOfAnotherGridIsRefused) {
  EXPECT_EQ(message_of("groundhog-model oracle 1\ngrid 0 0 0.4 20 12\nend 0\n", ModelKind::kOracle),
            "m.txt: the memory's grid has its origin at (0, 0), the scenario's at (-1.5, 0.25)");
}

// The thesis rule's reader says what a model's file is.
TEST(MemoryFile, SaysAModelsFileIsNotTheThesisRules) {
  try {
    parse_memory("groundhog-model oracle 1\ngrid 0 0 0.4 1 1\nend 0\n", "m.txt");
    ADD_FAILURE() << "taken";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.txt:1: this is a memory of model oracle, not of the thesis's rescorla_wagner");
  }
}

}  // namespace
}  // namespace groundhog::io
