#include <cassert>

#include <groundhog/conditioning/compound_model.h>
#include <groundhog/conditioning/decay_model.h>
#include <groundhog/conditioning/frequency_model.h>
#include <groundhog/conditioning/models.h>
#include <groundhog/conditioning/oracle_model.h>
#include <groundhog/conditioning/pearce_hall_model.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

namespace groundhog::conditioning {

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
      return std::make_unique<CompoundModel>(learning.compound, config, grid);
    case ModelKind::kPearceHall:
      return std::make_unique<PearceHallModel>(learning.pearce_hall, config, grid);
    case ModelKind::kOracle:
      assert(truth != nullptr && truth->grid() == grid);
      return std::make_unique<OracleModel>(std::move(truth), config.lambda_present);
  }
  assert(false && "every kind of model is made above");
  return nullptr;
}

}  // namespace groundhog::conditioning
