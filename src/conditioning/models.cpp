#include <cassert>

#include <groundhog/conditioning/models.h>
#include <groundhog/conditioning/oracle_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

namespace groundhog::conditioning {

bool model_available(ModelKind kind) {
  return kind == ModelKind::kRescorlaWagner || kind == ModelKind::kNone || kind == ModelKind::kOracle;
}

std::unique_ptr<LearningModel> make_model(const LearningConfig& learning, const ConditioningConfig& config,
                                          const Grid& grid, std::shared_ptr<const GroundTruth> truth) {
  assert(!find_problem(learning) && !find_problem(config));
  switch (learning.model) {
    case ModelKind::kRescorlaWagner:
    case ModelKind::kNone:
      return std::make_unique<RescorlaWagnerModel>(config, Memory(grid, config.keying),
                                                   learning.refractory_s);
    case ModelKind::kCompound:
    case ModelKind::kPearceHall:
    case ModelKind::kDecay:
    case ModelKind::kPermanent:
    case ModelKind::kFrequency:
    case ModelKind::kFremen:
      break;
    case ModelKind::kOracle:
      assert(truth != nullptr && truth->grid() == grid);
      return std::make_unique<OracleModel>(std::move(truth), config.lambda_present);
  }
  assert(false && "find_problem(RunConfig) refuses a model this build does not have");
  return nullptr;
}

}  // namespace groundhog::conditioning
