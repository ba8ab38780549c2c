#include <cassert>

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
};

Header read_header(std::string_view text, const std::string& source) {
  detail::TextReader in(text, source);
  const auto& words = in.next("the header");
  if (words[0] != kModelMagic) return {};  // parse_memory says what is wrong with anything else
  in.expect_words(words, 3, "groundhog-model NAME VERSION");
  const std::optional<ModelKind> kind = conditioning::parse_model_name(words[1]);
  if (!kind || *kind == ModelKind::kRescorlaWagner || *kind == ModelKind::kNone)
    in.fail("unknown model '" + std::string(words[1]) + "' in the header");
  return {*kind, in.number<int>(words[2], "the format version")};
}

}  // namespace

std::string format_model(const LearningModel& model) {
  switch (model.kind()) {
    case ModelKind::kRescorlaWagner:
      return format_memory(static_cast<const conditioning::RescorlaWagnerModel&>(model).memory());
    case ModelKind::kCompound:
      return detail::format_compound(static_cast<const conditioning::CompoundModel&>(model));
    case ModelKind::kPearceHall:
      return detail::format_pearce_hall(static_cast<const conditioning::PearceHallModel&>(model));
    case ModelKind::kNone:  // a run without learning holds the thesis's rule, untouched
    case ModelKind::kDecay:
    case ModelKind::kPermanent:
    case ModelKind::kFrequency:
    case ModelKind::kFremen:
    case ModelKind::kOracle:
      break;
  }
  assert(false && "every model has a format");
  return {};
}

std::unique_ptr<LearningModel> parse_model(std::string_view text, const std::string& source,
                                           const conditioning::LearningConfig& learning,
                                           const conditioning::ConditioningConfig& config,
                                           const conditioning::Grid& grid) {
  const Header header = read_header(text, source);
  const std::string wanted(conditioning::model_name(learning.model));
  const std::string name(conditioning::model_name(header.kind));
  // A run that learns nothing carries any model's memory through unchanged.
  if (header.kind != learning.model && learning.model != ModelKind::kNone) {
    throw InputError::at(source, 1,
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
    case ModelKind::kCompound:
      // A run that learns nothing keeps cues its own saliences would not present.
      return detail::parse_compound(in, learning, config, grid, learning.model == ModelKind::kCompound);
    case ModelKind::kPearceHall:
      return detail::parse_pearce_hall(in, source, learning, config, grid);
    case ModelKind::kNone:
    case ModelKind::kRescorlaWagner:
    case ModelKind::kDecay:
    case ModelKind::kPermanent:
    case ModelKind::kFrequency:
    case ModelKind::kFremen:
    case ModelKind::kOracle:
      break;
  }
  in.fail("this build cannot read a memory of model " + name);
}

void save_model(const LearningModel& model, const std::filesystem::path& path) {
  write_file_atomically(path, format_model(model));
}

std::unique_ptr<LearningModel> load_model(const std::filesystem::path& path,
                                          const conditioning::LearningConfig& learning,
                                          const conditioning::ConditioningConfig& config,
                                          const conditioning::Grid& grid) {
  return parse_model(read_file(path), path.string(), learning, config, grid);
}

}  // namespace groundhog::io
