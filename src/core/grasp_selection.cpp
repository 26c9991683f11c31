// A grasp set closed under its part's symmetries.
#include "pinch/core/grasp_selection.h"

#include <string>

namespace pinch::core {

void close_under_symmetries(GraspSelection& set, const std::vector<Eigen::Isometry3d>& symmetries) {
  std::vector<Eigen::Isometry3d> turns;
  for (const auto& S : symmetries)
    if (!S.isApprox(Eigen::Isometry3d::Identity(), 1e-9)) turns.push_back(S);
  std::vector<SelectedGrasp> closed;
  closed.reserve(set.grasps.size() * (turns.size() + 1));
  for (const SelectedGrasp& g : set.grasps) {
    closed.push_back(g);
    for (std::size_t k = 0; k < turns.size(); ++k) {
      SelectedGrasp image = g;
      image.pose = turns[k] * g.pose;
      image.symmetry = static_cast<int>(set.symmetries.size() + k + 1);
      closed.push_back(image);
    }
  }
  set.grasps = std::move(closed);
  set.symmetries.insert(set.symmetries.end(), turns.begin(), turns.end());
  set.rule += turns.empty() ? ", no symmetry of the part found"
                            : ", closed under the part's " + std::to_string(turns.size()) + (turns.size() == 1 ? " turn" : " turns") +
                                  " onto itself";
}

}  // namespace pinch::core
