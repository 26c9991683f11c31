// Names of grasp statuses, as written to databases and reports.
#include "pinch/core/grasp.h"

namespace pinch::core {

std::string_view to_string(GraspStatus s) {
  switch (s) {
    case GraspStatus::kContacts: return "contacts";
    case GraspStatus::kCollision: return "collision";
    case GraspStatus::kTooWide: return "too_wide";
    case GraspStatus::kEmpty: return "empty";
    case GraspStatus::kOneSided: return "one_sided";
  }
  return "unknown";
}

}  // namespace pinch::core
