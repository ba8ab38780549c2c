#include <cassert>

#include <groundhog/conditioning/oracle_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/io/text_format.h>

#include "model_formats.h"
#include "text_reader.h"

namespace groundhog::io {
namespace {

using conditioning::LearningModel;
using conditioning::ModelKind;

// The model a file holds, from its first line: the thesis's rule when it names none.
struct Header {
  ModelKind kind = ModelKind::kRescorlaWagner;
  int version = kMemoryFormatVersion;
  int line = 1;
};

Header read_header(std::string_view text, const std::string& source) {
  detail::TextReader in(text, source);
  const auto& words = in.next("the header");
  if (words[0] != kModelMagic) return {.line = in.line()};  // parse_memory says what else is wrong
  in.expect_words(words, 3, "groundhog-model NAME VERSION");
  const std::optional<ModelKind> kind = conditioning::parse_model_name(words[1]);
  if (kind == ModelKind::kRescorlaWagner)
    in.fail("the thesis's rule (rescorla_wagner) has the header 'groundhog-memory 1', not this one");
  if (kind == ModelKind::kNone)
    in.fail("the model none has no memory of its own: a run of it keeps the memory it is given as it is");
  if (!kind) in.fail("unknown model '" + std::string(words[1]) + "' in the header");
  return {*kind, in.number<int>(words[2], "the format version"), in.line()};
}

}  // namespace

ModelKind model_in(std::string_view text, const std::string& source) {
  return read_header(text, source).kind;
}

conditioning::Grid grid_in(std::string_view text, const std::string& source) {
  detail::TextReader in(text, source);
  in.next("the header");
  return in.grid();
}

std::string format_model(const LearningModel& model) {
  switch (model.kind()) {
    case ModelKind::kRescorlaWagner:
      return format_memory(static_cast<const conditioning::RescorlaWagnerModel&>(model).memory());
    case ModelKind::kDecay:
      return detail::format_decay(static_cast<const conditioning::DecayModel&>(model));
    case ModelKind::kPermanent:
      return detail::format_permanent(static_cast<const conditioning::PermanentModel&>(model));
    case ModelKind::kFrequency:
      return detail::format_frequency(static_cast<const conditioning::FrequencyModel&>(model));
    case ModelKind::kFremen:
      return detail::format_fremen(static_cast<const conditioning::FremenModel&>(model));
    case ModelKind::kCompound:
      return detail::format_compound(static_cast<const conditioning::CompoundModel&>(model));
    case ModelKind::kPearceHall:
      return detail::format_pearce_hall(static_cast<const conditioning::PearceHallModel&>(model));
    case ModelKind::kOracle:  // learns nothing: its truth is the scenario's
      return detail::model_header(model) + "end 0\n";
    case ModelKind::kNone:  // no model is of this kind: a run without learning holds the thesis's rule
      break;
  }
  assert(false && "every model has a format");
  return {};
}

std::unique_ptr<LearningModel> parse_model(std::string_view text, const std::string& source,
                                           const conditioning::LearningConfig& learning,
                                           const conditioning::ConditioningConfig& config,
                                           const conditioning::Grid& grid,
                                           std::shared_ptr<const conditioning::GroundTruth> truth) {
  const Header header = read_header(text, source);
  const std::string wanted(conditioning::model_name(learning.model));
  const std::string name(conditioning::model_name(header.kind));
  // A run that learns nothing carries any model's memory through unchanged.
  if (header.kind != learning.model && learning.model != ModelKind::kNone) {
    throw InputError::at(source, header.line,
                         "a memory of model " + name + ", but the scenario's learning.model is " + wanted);
  }
  if (header.kind == ModelKind::kRescorlaWagner) {
    conditioning::Memory memory = parse_memory(text, source);
    const std::string mismatch = conditioning::find_mismatch(memory, grid, config.keying);
    if (!mismatch.empty()) throw InputError(source + ": " + mismatch);
    return std::make_unique<conditioning::RescorlaWagnerModel>(config, std::move(memory),
                                                               learning.refractory_s);
  }
  detail::TextReader in(text, source);
  const int version = detail::model_format_version(header.kind);
  in.next("the header");
  if (header.version != version) {
    in.fail("unsupported " + name + " format version " + std::to_string(header.version) +
            " (this build reads version " + std::to_string(version) + ")");
  }
  const conditioning::Grid held = in.grid();
  const std::string mismatch = conditioning::find_mismatch(held, grid);
  if (!mismatch.empty()) throw InputError(source + ": " + mismatch);
  switch (header.kind) {
    case ModelKind::kDecay:
      return detail::parse_decay(in, learning, config, grid);
    case ModelKind::kPermanent:
      return detail::parse_permanent(in, config, grid);
    case ModelKind::kFrequency:
      return detail::parse_frequency(in, learning, config, grid);
    case ModelKind::kFremen:
      return detail::parse_fremen(in, learning, config, grid);
    case ModelKind::kCompound:
      // A run that learns nothing keeps cues its own saliences would not present.
      return detail::parse_compound(in, learning, config, grid, learning.model == ModelKind::kCompound);
    case ModelKind::kPearceHall:
      return detail::parse_pearce_hall(in, learning, config, grid);
    case ModelKind::kNone:
    case ModelKind::kRescorlaWagner:
      break;
    case ModelKind::kOracle: {
      in.end(in.next("'end 0'"), 0, "0");
      // Carried through a run that learns nothing, it would carry nothing: the oracle is the scenario's.
      if (truth == nullptr)
        throw InputError::at(source, header.line, "an oracle's memory holds nothing to carry through");
      return std::make_unique<conditioning::OracleModel>(std::move(truth), config.lambda_present);
    }
  }
  in.fail("this build cannot read a memory of model " + name);
}

void save_model(const LearningModel& model, const std::filesystem::path& path) {
  write_file_atomically(path, format_model(model));
}

std::unique_ptr<LearningModel> load_model(const std::filesystem::path& path,
                                          const conditioning::LearningConfig& learning,
                                          const conditioning::ConditioningConfig& config,
                                          const conditioning::Grid& grid,
                                          std::shared_ptr<const conditioning::GroundTruth> truth) {
  return parse_model(read_file(path), path.string(), learning, config, grid, std::move(truth));
}

}  // namespace groundhog::io
