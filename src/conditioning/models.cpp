#include <cassert>

#include <groundhog/conditioning/decay_model.h>
#include <groundhog/conditioning/frequency_model.h>
#include <groundhog/conditioning/models.h>
#include <groundhog/conditioning/oracle_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

namespace groundhog::conditioning {

bool model_available(ModelKind kind) {
  return kind == ModelKind::kRescorlaWagner || kind == ModelKind::kNone || kind == ModelKind::kOracle ||
         kind == ModelKind::kDecay || kind == ModelKind::kPermanent || kind == ModelKind::kFrequency ||
         kind == ModelKind::kFremen;
}

std::unique_ptr<LearningModel> make_model(const LearningConfig& learning, const ConditioningConfig& config,
                                          const Grid& grid, std::shared_ptr<const GroundTruth> truth) {
  assert(!find_problem(learning) && !find_problem(config));
  switch (learning.model) {
    case ModelKind::kRescorlaWagner:
    case ModelKind::kNone:
      return std::make_unique<RescorlaWagnerModel>(config, Memory(grid, config.keying),
                                                   learning.refractory_s);
    case ModelKind::kDecay:
      return std::make_unique<DecayModel>(config, learning.decay, grid);
    case ModelKind::kPermanent:
      return std::make_unique<PermanentModel>(config, grid);
    case ModelKind::kFrequency:
      return std::make_unique<FrequencyModel>(config, learning.frequency, grid);
    case ModelKind::kFremen:
      return std::make_unique<FremenModel>(config, learning.fremen, grid);
    case ModelKind::kCompound:
    case ModelKind::kPearceHall:
      break;
    case ModelKind::kOracle:
      assert(truth != nullptr && truth->grid() == grid);
      return std::make_unique<OracleModel>(std::move(truth), config.lambda_present);
  }
  assert(false && "find_problem(RunConfig) refuses a model this build does not have");
  return nullptr;
}

}  // namespace groundhog::conditioning
