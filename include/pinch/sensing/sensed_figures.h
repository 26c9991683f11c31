// What a sensed pile looks like, as draw lists for the renderer: the estimates over the true parts, and the cloud.
#pragma once
#include <vector>

#include "pinch/core/pile.h"
#include "pinch/render/draw_list.h"
#include "pinch/sensing/sensed_pile.h"

namespace pinch::sensing {

/// Colours of the overlay: an estimate within 2 mm and 2° of the part it names, a worse one, a false one.
inline const Eigen::Vector4f kEstimateGood{0.15f, 0.7f, 0.3f, 0.55f};
inline const Eigen::Vector4f kEstimatePoor{0.95f, 0.55f, 0.1f, 0.55f};
inline const Eigen::Vector4f kEstimateFalse{0.85f, 0.15f, 0.15f, 0.55f};

/// The view of a pile from the front and above, framing its parts.
render::Camera pile_view(const core::Mesh& part, const core::Pile& pile);

/// The true parts in grey, each accepted estimate over them see-through in its colour, the ground shaded.
render::DrawList overlay_draw_list(const core::Mesh& part, const core::Pile& truth, const SensedPile& sensed);

/// The cloud (world frame, mm) as 1.2 mm cubes coloured by height, every `stride`-th point, the part's points only
/// (those above `floor_mm`), with the ground.
render::DrawList cloud_draw_list(const std::vector<Eigen::Vector3d>& cloud, const render::Camera& view, double floor_mm = 1.0,
                                 int stride = 2);

/// Renders `list` headless at width × height (multisampled, shadows) into a PNG. Throws InputError naming `path`.
void render_png(const render::DrawList& list, int width, int height, const std::string& path);

}  // namespace pinch::sensing
