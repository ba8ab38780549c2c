#include <cassert>

#include <groundhog/conditioning/compound_model.h>
#include <groundhog/conditioning/models.h>
#include <groundhog/conditioning/pearce_hall_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

namespace groundhog::conditioning {

bool model_available(ModelKind kind) {
  return kind == ModelKind::kRescorlaWagner || kind == ModelKind::kCompound ||
         kind == ModelKind::kPearceHall || kind == ModelKind::kNone;
}

std::unique_ptr<LearningModel> make_model(const LearningConfig& learning, const ConditioningConfig& config,
                                          const Grid& grid) {
  assert(!find_problem(learning) && !find_problem(config));
  switch (learning.model) {
    case ModelKind::kRescorlaWagner:
    case ModelKind::kNone:
      return std::make_unique<RescorlaWagnerModel>(config, Memory(grid, config.keying),
                                                   learning.refractory_s);
    case ModelKind::kCompound:
      return std::make_unique<CompoundModel>(learning.compound, config, grid);
    case ModelKind::kPearceHall:
      return std::make_unique<PearceHallModel>(learning.pearce_hall, config, grid);
    case ModelKind::kDecay:
    case ModelKind::kPermanent:
    case ModelKind::kFrequency:
    case ModelKind::kFremen:
    case ModelKind::kOracle:
      break;
  }
  assert(false && "find_problem(RunConfig) refuses a model this build does not have");
  return nullptr;
}

}  // namespace groundhog::conditioning
