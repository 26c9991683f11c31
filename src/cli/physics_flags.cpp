// PhysicsFlags (physics_flags.h).
#include "physics_flags.h"

#include "pinch/bin_picking/pick_param_table.h"
#include "pinch/core/error.h"
#include "pinch/core/short_number.h"

namespace pinch::cli {

PhysicsFlags::PhysicsFlags(CLI::App* sub, bool allow_both) : values_(std::size(bin_picking::kPickParams)) {
  std::vector<std::string> engines{"bullet", "mujoco"};
  if (allow_both) engines.push_back("both");
  sub->add_option("--engine", engine_, "physics engine of the picks: " + std::string(allow_both ? "bullet, mujoco or both" : "bullet or mujoco"))
      ->check(CLI::IsMember(engines))->capture_default_str();
  const bin_picking::PickSpec defaults;
  for (std::size_t k = 0; k < values_.size(); ++k) {
    const bin_picking::PickParam& p = bin_picking::kPickParams[k];
    values_[k] = defaults.*p.field;
    if (p.flag) sub->add_option(p.flag, values_[k], core::help_with_default(p));
  }
}

bin_picking::PickSpec PhysicsFlags::spec() const {
  bin_picking::PickSpec s;
  for (std::size_t k = 0; k < values_.size(); ++k) {
    const bin_picking::PickParam& p = bin_picking::kPickParams[k];
    if (const auto why = core::why_not(p, values_[k], false)) throw core::InputError("", p.flag ? p.flag : p.key, *why);
    s.*p.field = values_[k];
  }
  s.engine = engine_ == "mujoco" ? bin_picking::PickEngine::kMujoco : bin_picking::PickEngine::kBullet;
  return s;
}

}  // namespace pinch::cli
