// Sensing a pile: ideal frame, noise, estimates ordered by height, and their score against the true pile.
#include "pinch/sensing/sensed_pile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace pinch::sensing {

int SensedPile::visible() const {
  return static_cast<int>(std::count_if(truth.begin(), truth.end(), [](const TruePartView& t) { return t.visible; }));
}

int SensedPile::found() const {
  return static_cast<int>(std::count_if(truth.begin(), truth.end(), [](const TruePartView& t) { return t.visible && t.estimate >= 0; }));
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Sensor::Sensor(const DepthCamera& camera, const core::Mesh& part)
    : camera_(camera), part_(part), renderer_(std::make_unique<DepthRenderer>(camera.width, camera.height)) {
  const core::Bounds b = core::bounds(part);
  centroid_ = 0.5 * (b.min + b.max);
  symmetries_ = part_symmetries(part);
}

Sensor::~Sensor() = default;

DepthFrame Sensor::ideal(const core::Pile& pile) { return renderer_->render(camera_, {&part_, pile.poses, pile.spec.walls}); }

SensedPile Sensor::sense(const core::Pile& pile, const SensingOptions& options) {
  SensedPile out;
  auto t0 = std::chrono::steady_clock::now();
  const DepthFrame ideal_frame = ideal(pile);
  out.frame = ideal_frame;
  std::optional<DepthFrame> second;  // only the dropout's shadow needs the second viewpoint's frame
  if (options.noise == NoiseModel::kDropout) second = renderer_->render(camera_.second_viewpoint(), {&part_, pile.poses, pile.spec.walls});
  add_noise(out.frame, camera_, options.noise, options.seed, second ? &*second : nullptr, options.noise_params);
  const DepthConditioning cond = options.conditioning.value_or(conditioning_for(options.noise));
  out.floor_scale = condition_depth(out.frame, camera_, cond);
  out.seconds_render = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  EstimationParams ep = options.estimation;
  ep.seed = options.seed;
  ep.floor_margin_mm = std::max(ep.floor_margin_mm, cond.floor_margin_mm);
  out.estimation = estimate_poses(part_, out.frame, camera_, pile.spec.walls, ep);
  out.seconds_estimate = seconds_since(t0);
  for (std::size_t i = 0; i < out.estimation.estimates.size(); ++i)
    if (out.estimation.estimates[i].accepted) out.estimate_of.push_back(static_cast<int>(i));
  auto height = [&](int i) { return (out.estimation.estimates[i].world_T_part * centroid_).z(); };
  std::stable_sort(out.estimate_of.begin(), out.estimate_of.end(), [&](int a, int b) { return height(a) < height(b); });
  out.estimated.part_file = pile.part_file, out.estimated.part_sha256 = pile.part_sha256, out.estimated.spec = pile.spec;
  for (int i : out.estimate_of) out.estimated.poses.push_back(out.estimation.estimates[i].world_T_part);
  out.estimated.spec.count = static_cast<int>(out.estimated.poses.size());
  score(pile, ideal_frame, options, out);
  return out;
}

void Sensor::score(const core::Pile& pile, const DepthFrame& ideal_frame, const SensingOptions& options, SensedPile& out) {
  const int n = static_cast<int>(pile.poses.size());
  out.truth.assign(n, {});
  for (int p = 0; p < n; ++p) {  // the part alone, against the pile: where it is the nearest surface
    const DepthFrame alone = renderer_->render(camera_, {&part_, {pile.poses[p]}, {}, false});
    TruePartView& t = out.truth[p];
    for (std::size_t i = 0; i < alone.depth_mm.size(); ++i) {
      if (alone.depth_mm[i] <= 0 || alone.depth_mm[i] >= camera_.far_mm * 0.999) continue;
      ++t.alone_pixels;
      t.seen_pixels += std::abs(alone.depth_mm[i] - ideal_frame.depth_mm[i]) < 0.05f;
    }
    t.visible = t.alone_pixels > 0 && t.seen_pixels >= options.min_visible_share * t.alone_pixels;
  }
  // nearest centroids first, each true part named once
  struct Pair { double d; int e, t; };
  std::vector<Pair> pairs;
  const double reach = options.match_share * core::bounds(part_).diagonal();
  for (int e = 0; e < static_cast<int>(out.estimated.poses.size()); ++e)
    for (int t = 0; t < n; ++t)
      if (const double d = (out.estimated.poses[e] * centroid_ - pile.poses[t] * centroid_).norm(); d < reach) pairs.push_back({d, e, t});
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  out.truth_of.assign(out.estimated.poses.size(), -1);
  for (const Pair& p : pairs) {
    if (out.truth_of[p.e] >= 0 || out.truth[p.t].estimate >= 0) continue;
    out.truth_of[p.e] = p.t;
    out.truth[p.t].estimate = p.e;
    out.truth[p.t].error = pose_error(out.estimated.poses[p.e], pile.poses[p.t], symmetries_, centroid_);
  }
}

}  // namespace pinch::sensing
