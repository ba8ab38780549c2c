#include <groundhog/conditioning/update.h>

namespace groundhog::conditioning {

const char* update_kind_name(UpdateKind kind) {
  switch (kind) {
    case UpdateKind::kIncrease:
      return "increase";
    case UpdateKind::kDecrease:
      return "decrease";
    case UpdateKind::kErase:
      return "erase";
  }
  return "?";
}

}  // namespace groundhog::conditioning
