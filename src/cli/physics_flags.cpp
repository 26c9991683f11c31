// PhysicsFlags (physics_flags.h).
#include "physics_flags.h"

#include "pinch/bin_picking/pick_param_table.h"
#include "pinch/core/error.h"
#include "pinch/core/short_number.h"

namespace pinch::cli {

PhysicsFlags::PhysicsFlags(CLI::App* sub) : values_(std::size(bin_picking::kPickParams)) {
  const bin_picking::PickSpec defaults;
  for (std::size_t k = 0; k < values_.size(); ++k) {
    const bin_picking::PickParam& p = bin_picking::kPickParams[k];
    values_[k] = defaults.*p.field;
    if (p.flag) sub->add_option(p.flag, values_[k], std::string(p.help) + " (default " + core::short_number(values_[k]) + ")");
  }
}

bin_picking::PickSpec PhysicsFlags::spec() const {
  bin_picking::PickSpec s;
  for (std::size_t k = 0; k < values_.size(); ++k) {
    const bin_picking::PickParam& p = bin_picking::kPickParams[k];
    if (!(values_[k] >= p.lo && values_[k] <= p.hi))
      throw core::InputError("", p.flag ? p.flag : p.key, "must be a number from " + core::short_number(p.lo) + " to " + core::short_number(p.hi));
    s.*p.field = values_[k];
  }
  return s;
}

}  // namespace pinch::cli
