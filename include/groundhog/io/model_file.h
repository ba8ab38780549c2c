#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::io {

/// What a model has learned as text, in its model's own format (docs/memory-format.md): the thesis's
/// rule writes format_memory's text; every other model a header "groundhog-model NAME VERSION", the grid,
/// its own lines and an end line. Saving, loading and saving again gives the same bytes.
std::string format_model(const conditioning::LearningModel& model);

/// Reads what format_model wrote (the oracle, which learns nothing, is built on `truth`), for a run
/// configured with `learning` and `config` on `grid`: a file of another model, of another version of this
/// one, of another grid or keying is refused. Every problem throws InputError "source:line: what is wrong"
/// (or "source: what" for a whole file that does not fit).
std::unique_ptr<conditioning::LearningModel> parse_model(
    std::string_view text, const std::string& source, const conditioning::LearningConfig& learning,
    const conditioning::ConditioningConfig& config, const conditioning::Grid& grid,
    std::shared_ptr<const conditioning::GroundTruth> truth = nullptr);

/// The model whose memory a file holds, from its header: the thesis's rule when it names none.
conditioning::ModelKind model_in(std::string_view text, const std::string& source);

/// The grid a memory file was learned on, from its grid line (any model's).
conditioning::Grid grid_in(std::string_view text, const std::string& source);

/// format_model written atomically to a file.
void save_model(const conditioning::LearningModel& model, const std::filesystem::path& path);
/// parse_model of a file; a missing or unreadable file is an InputError too.
std::unique_ptr<conditioning::LearningModel> load_model(
    const std::filesystem::path& path, const conditioning::LearningConfig& learning,
    const conditioning::ConditioningConfig& config, const conditioning::Grid& grid,
    std::shared_ptr<const conditioning::GroundTruth> truth = nullptr);

}  // namespace groundhog::io
