#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

std::string_view model_name(ModelKind kind) {
  switch (kind) {
    case ModelKind::kRescorlaWagner:
      return "rescorla_wagner";
    case ModelKind::kCompound:
      return "rw_compound";
    case ModelKind::kPearceHall:
      return "pearce_hall";
    case ModelKind::kDecay:
      return "decay";
    case ModelKind::kPermanent:
      return "permanent";
    case ModelKind::kFrequency:
      return "frequency";
    case ModelKind::kFremen:
      return "fremen";
    case ModelKind::kNone:
      return "none";
    case ModelKind::kOracle:
      return "oracle";
  }
  return "?";
}

std::optional<ModelKind> parse_model_name(std::string_view name) {
  for (ModelKind kind : kAllModelKinds) {
    if (model_name(kind) == name) return kind;
  }
  return std::nullopt;
}

void LearningModel::report(Update update) {
  update.map_key = map_key(update.time);
  ++reported_[static_cast<std::size_t>(update.kind)];
  if (listener_ != nullptr) listener_->on_update(update);
}

}  // namespace groundhog::conditioning
