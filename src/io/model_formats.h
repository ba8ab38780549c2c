#pragma once

#include <memory>
#include <string>

#include <groundhog/conditioning/compound_model.h>
#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/decay_model.h>
#include <groundhog/conditioning/frequency_model.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/conditioning/pearce_hall_model.h>

#include "text_reader.h"

namespace groundhog::io::detail {

/// The version of each model's file format (the thesis rule's is kMemoryFormatVersion).
int model_format_version(conditioning::ModelKind kind);

/// "grid ORIGIN_X ORIGIN_Y CELL_SIZE COLS ROWS\n", numbers in their shortest exact form.
std::string grid_line(const conditioning::Grid& grid);

/// "# groundhog learning model: NAME (docs/memory-format.md)", "groundhog-model NAME VERSION" and the
/// grid line, each ending in a newline.
std::string model_header(const conditioning::LearningModel& model);

/// Each model's lines after model_header and its end line (docs/memory-format.md).
std::string format_decay(const conditioning::DecayModel& model);
std::string format_permanent(const conditioning::PermanentModel& model);
std::string format_frequency(const conditioning::FrequencyModel& model);
std::string format_fremen(const conditioning::FremenModel& model);

/// Each model read from the line after the grid line to its end line, for a run configured with
/// `learning` and `config` on `grid`; every problem an InputError "source:line: what".
std::unique_ptr<conditioning::LearningModel> parse_decay(TextReader& in,
                                                         const conditioning::LearningConfig& learning,
                                                         const conditioning::ConditioningConfig& config,
                                                         const conditioning::Grid& grid);
std::unique_ptr<conditioning::LearningModel> parse_permanent(TextReader& in,
                                                             const conditioning::ConditioningConfig& config,
                                                             const conditioning::Grid& grid);
std::unique_ptr<conditioning::LearningModel> parse_frequency(TextReader& in,
                                                             const conditioning::LearningConfig& learning,
                                                             const conditioning::ConditioningConfig& config,
                                                             const conditioning::Grid& grid);
std::unique_ptr<conditioning::LearningModel> parse_fremen(TextReader& in,
                                                          const conditioning::LearningConfig& learning,
                                                          const conditioning::ConditioningConfig& config,
                                                          const conditioning::Grid& grid);

/// An rw_compound model's file: its header, a line a stored cue, the end line.
std::string format_compound(const conditioning::CompoundModel& model);
/// The lines after the grid line of an rw_compound file, `in` just past it: every cue checked, and refused
/// when `check_saliences` and learning.rw_compound gives its kind no salience (no trial would present it).
std::unique_ptr<conditioning::CompoundModel> parse_compound(TextReader& in,
                                                            const conditioning::LearningConfig& learning,
                                                            const conditioning::ConditioningConfig& config,
                                                            const conditioning::Grid& grid,
                                                            bool check_saliences);

/// A pearce_hall model's file: its header, the keying, its layers' cues, the end line.
std::string format_pearce_hall(const conditioning::PearceHallModel& model);
/// The lines after the grid line of a pearce_hall file, `in` just past it; the keying must be the config's.
std::unique_ptr<conditioning::PearceHallModel> parse_pearce_hall(
    TextReader& in, const conditioning::LearningConfig& learning,
    const conditioning::ConditioningConfig& config, const conditioning::Grid& grid);

}  // namespace groundhog::io::detail
