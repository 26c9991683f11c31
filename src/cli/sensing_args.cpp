// The depth-camera options, and the sensed pile's JSON.
#include "sensing_args.h"

#include <algorithm>
#include <cmath>

#include "pinch/core/error.h"

namespace pinch::cli {

void add_sensing_args(CLI::App* sub, SensingArgs& a, bool required) {
  auto* c = sub->add_option(required ? "--camera" : "--sensed", a.camera,
                            "depth camera JSON (pinch-camera): rate from what it sees, not from the true poses");
  if (required) c->required();
  sub->add_option("--noise", a.noise, "depth noise: none, dexnet, nguyen or dropout")->capture_default_str();
  sub->add_option("--sensor-seed", a.seed, "seed of the noise and of the pose estimation's RANSAC")->capture_default_str();
}

sensing::DepthCamera SensingArgs::read_camera(const core::Pile& pile) const {
  const sensing::DepthCamera cam = sensing::read_camera(camera);
  sensing::check_camera(cam, pile.spec.walls, camera);
  return cam;
}

sensing::SensingOptions SensingArgs::options() const {
  sensing::SensingOptions o;
  try {
    o.noise = sensing::noise_model(noise);
  } catch (const std::invalid_argument& e) {
    throw core::InputError("--noise", "", e.what());
  }
  o.seed = seed;
  return o;
}

namespace {
nlohmann::json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d t = T.translation();
  return {{"position", {t.x(), t.y(), t.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}
nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json sensing_parameters_json(const SensingArgs& args) {
  const sensing::SensingOptions o = args.options();
  const sensing::DepthConditioning c = o.conditioning.value_or(sensing::conditioning_for(o.noise));
  const sensing::EstimationParams& e = o.estimation;
  return {{"conditioning", {{"floor_scale", c.floor_scale}, {"smoothing_radius_px", c.smoothing_radius_px},
                            {"smoothing_range_mm", c.smoothing_range_mm}}},
          {"estimation", {{"method", e.method == sensing::EstimationParams::kPointPairs ? "point pairs" : "FPFH + RANSAC"},
                          {"voxel_mm", e.voxel_mm > 0 ? nlohmann::json(e.voxel_mm) : nlohmann::json("part diagonal / 50")},
                          {"floor_margin_mm", std::max(e.floor_margin_mm, c.floor_margin_mm)}, {"min_fitness", e.min_fitness},
                          {"min_consistency", e.min_consistency}}},
          {"visibility", {{"min_visible_share", o.min_visible_share}, {"match_share", o.match_share}}},
          {"planning", {{"candidate_min_fitness", sensing::kPlanFitness}, {"candidate_min_consistency", sensing::kPlanConsistency},
                        {"clearance_mm", sensing::kSensedClearance}, {"height_map_cell_mm", sensing::kHeightMapCell}}}};
}

nlohmann::json sensed_json(const sensing::SensedPile& s, const SensingArgs& args, const sensing::DepthCamera& camera) {
  nlohmann::json est = nlohmann::json::array();
  for (std::size_t k = 0; k < s.estimation.estimates.size(); ++k) {
    const auto& e = s.estimation.estimates[k];
    nlohmann::json j = pose_json(e.world_T_part);
    j["fitness"] = e.fitness, j["consistency"] = e.consistency, j["inlier_rmse_mm"] = e.inlier_rmse_mm, j["inliers"] = e.inliers, j["accepted"] = e.accepted;
    est.push_back(j);
  }
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t k = 0; k < s.estimated.poses.size(); ++k)
    parts.push_back({{"estimate", s.estimate_of[k]}, {"true_part", s.truth_of[k]}});
  nlohmann::json truth = nlohmann::json::array();
  for (std::size_t t = 0; t < s.truth.size(); ++t) {
    const auto& v = s.truth[t];
    nlohmann::json j{{"part", t}, {"visible", v.visible}, {"seen_pixels", v.seen_pixels}, {"alone_pixels", v.alone_pixels},
                     {"estimated_part", v.estimate}};
    if (v.estimate >= 0) j["error"] = {{"translation_mm", v.error.translation_mm}, {"rotation_deg", v.error.rotation_deg}};
    truth.push_back(j);
  }
  return {{"format", "pinch-sensed-pile"}, {"version", 1}, {"units", "mm"},
          {"frame", "world: z up, ground plane z = 0; pose = world_T_part"}, {"quaternion_order", "w x y z"},
          {"camera", {{"file", args.camera}, {"model", camera.model}, {"width", camera.width}, {"height", camera.height}}},
          {"noise", args.noise}, {"seed", args.seed}, {"parameters", sensing_parameters_json(args)},
          {"estimation", {{"method", args.options().estimation.method == sensing::EstimationParams::kPointPairs
                                         ? "DBSCAN segments (Open3D); point-pair feature votes (ours); point-to-plane ICP (Open3D)"
                                         : "DBSCAN segments (Open3D); FPFH (Open3D) correspondences; RANSAC (ours, seeded); point-to-plane ICP (Open3D)"},
                          {"voxel_mm", s.estimation.voxel_mm}, {"cloud_points", s.estimation.cloud_points},
                          {"part_points", s.estimation.part_points}, {"segments", s.estimation.segments},
                          {"unexplained_points", s.estimation.unexplained()}}},
          {"estimates", est}, {"estimated_pile", parts},
          {"truth", {{"visible", s.visible()}, {"found", s.found()}, {"recall", number_or_null(s.visible() ? s.recall() : NAN)},
                     {"parts", truth}}}};
}

std::string no_part_visible(const sensing::SensedPile& s) {
  if (!s.estimated.poses.empty()) return "";
  if (s.estimation.part_points == 0) return "no part visible: the camera sees nothing above the bin's floor";
  return "no part visible: nothing the camera sees above the floor (" + std::to_string(s.estimation.part_points) +
         " points) matches the part";
}

nlohmann::json sensed_rating_json(const sensing::SensedRating& r) {
  nlohmann::json j{{"valid_options", r.sensed.valid_options()}, {"kendall_tau", number_or_null(r.kendall_tau)},
                   {"compared_candidates", r.compared}, {"best_estimated_part", r.best_estimate}, {"best_true_part", r.best_true_part}};
  if (r.best_estimate >= 0) {
    j["best_gripper"] = pose_json(r.best_gripper);
    j["best_in_truth"] = collide::name(r.best_in_truth.kind);
  }
  return j;
}

}  // namespace pinch::cli
