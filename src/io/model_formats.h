#pragma once

#include <string>

#include <groundhog/conditioning/learning_model.h>

namespace groundhog::io::detail {

/// The version of each model's file format (the thesis rule's is kMemoryFormatVersion).
int model_format_version(conditioning::ModelKind kind);

/// "grid ORIGIN_X ORIGIN_Y CELL_SIZE COLS ROWS\n", numbers in their shortest exact form.
std::string grid_line(const conditioning::Grid& grid);

/// "# groundhog learning model: NAME (docs/memory-format.md)", "groundhog-model NAME VERSION" and the
/// grid line, each ending in a newline.
std::string model_header(const conditioning::LearningModel& model);

}  // namespace groundhog::io::detail
