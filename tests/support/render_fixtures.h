// What the renderer's tests share: a camera straight down the -z axis and one headless frame of a list.
#pragma once
#include "pinch/render/renderer.h"

namespace pinch::test {

/// A camera 100 mm above the origin looking down -z with a 60° field: world +x to the right, +y up in the image.
inline render::DrawList top_view(const Eigen::Vector3f& background) {
  render::DrawList l;
  l.background = background;
  l.camera.eye = {0, 0, 100};
  l.camera.target = {0, 0, 0};
  l.camera.up = {0, 1, 0};
  l.camera.fov_deg = 60;
  return l;
}

/// `list` drawn headless (OSMesa) at w x h.
inline render::Image render_headless(const render::DrawList& list, int w, int h,
                                     render::Renderer::Quality quality = render::Renderer::Quality::kFull) {
  auto ctx = render::make_osmesa_context(w, h);
  render::Renderer r(*ctx);
  r.draw(list, quality);
  return r.read_pixels();
}

}  // namespace pinch::test
