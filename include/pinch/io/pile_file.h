// Pile files: how a pile was made and every part's resting pose (world frame z up, mm, quaternions w x y z).
#pragma once
#include <string>

#include "pinch/core/pile.h"

namespace pinch::io {

void write_pile(const std::string& path, const core::Pile& pile);
/// Strict reader; throws InputError(path, field, why).
core::Pile read_pile(const std::string& path);

}  // namespace pinch::io
