#include "model_formats.h"

#include <groundhog/io/memory_file.h>
#include <groundhog/io/text_format.h>

namespace groundhog::io::detail {

int model_format_version(conditioning::ModelKind kind) {
  switch (kind) {
    case conditioning::ModelKind::kRescorlaWagner:
      return kMemoryFormatVersion;
    case conditioning::ModelKind::kCompound:
    case conditioning::ModelKind::kPearceHall:
    case conditioning::ModelKind::kDecay:
    case conditioning::ModelKind::kPermanent:
    case conditioning::ModelKind::kFrequency:
    case conditioning::ModelKind::kFremen:
    case conditioning::ModelKind::kNone:
    case conditioning::ModelKind::kOracle:
      return 1;
  }
  return 1;
}

std::string grid_line(const conditioning::Grid& grid) {
  return "grid " + format_number(grid.origin().x()) + " " + format_number(grid.origin().y()) + " " +
         format_number(grid.cell_size()) + " " + std::to_string(grid.cols()) + " " +
         std::to_string(grid.rows()) + "\n";
}

std::string model_header(const conditioning::LearningModel& model) {
  const std::string name(conditioning::model_name(model.kind()));
  return "# groundhog learning model: " + name + " (docs/memory-format.md)\n" + std::string(kModelMagic) +
         " " + name + " " + std::to_string(model_format_version(model.kind())) + "\n" +
         grid_line(model.grid());
}

}  // namespace groundhog::io::detail
