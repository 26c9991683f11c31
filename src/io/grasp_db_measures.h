// The database's measures group (layout version 2), written and read beside q, r and Q by grasp_db.cpp.
#pragma once
#include "hdf5_file.h"
#include "pinch/core/grasp_set.h"

namespace pinch::io {

/// /inputs/volume, /inputs/pad_radius, and when scored /grasps/measures (λ, binding, the load, the columns).
void write_measures(h5::Writer& w, const core::GraspSet& set);
/// Reads what write_measures wrote; a version-1 file has none of it and is left as read.
void read_measures(const h5::Reader& r, hid_t file, long version, core::GraspSet& set);

}  // namespace pinch::io
