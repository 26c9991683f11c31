// Pose estimation through Open3D (the plugin libpinch_open3d.so): the bin's points removed, DBSCAN segments, FPFH
// features, our RANSAC over feature correspondences, point-to-plane ICP; each segment yields instances until none is
// found.
#include "pose_estimation_plugin.h"

#include <open3d/geometry/KDTreeFlann.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>

#include "pinch/core/parallel.h"
#include "pinch/geom/mesh_queries.h"
#include "point_pair_features.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <numeric>
#include <random>

// Open3D's OpenMP runtime (libgomp): one thread for its loops, whatever compiler built this file
extern "C" void omp_set_num_threads(int);

namespace pinch::sensing {

namespace o3g = open3d::geometry;
namespace o3r = open3d::pipelines::registration;

namespace {

// area-weighted samples of the part's surface with its face normals, then one point per voxel
std::shared_ptr<o3g::PointCloud> model_cloud(const core::Mesh& part, double voxel, unsigned seed) {
  std::vector<double> cumulative;
  double area = 0;
  for (int t = 0; t < static_cast<int>(part.triangles.size()); ++t) cumulative.push_back(area += core::face_area(part, t));
  const int n = static_cast<int>(std::clamp(4.0 * area / (voxel * voxel), 2000.0, 200000.0));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  o3g::PointCloud dense;
  for (int i = 0; i < n && area > 0; ++i) {
    const int t = static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), unit(rng) * area) - cumulative.begin());
    const auto& tri = part.triangles[std::min<std::size_t>(t, part.triangles.size() - 1)];
    double a = unit(rng), b = unit(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d& p0 = part.vertices[tri[0]];
    dense.points_.push_back(p0 + a * (part.vertices[tri[1]] - p0) + b * (part.vertices[tri[2]] - p0));
    dense.normals_.push_back(core::face_normal(part, t));
  }
  auto model = dense.VoxelDownSample(voxel);
  model->NormalizeNormals();
  return model;
}

// the cloud without the ground's and the walls' points
std::shared_ptr<o3g::PointCloud> part_points(const std::vector<Eigen::Vector3d>& cloud, const core::BinWalls& walls, double margin) {
  auto out = std::make_shared<o3g::PointCloud>();
  for (const auto& p : cloud) {
    if (p.z() < margin) continue;
    if (walls.present && (std::abs(p.x()) > walls.half_width - margin || std::abs(p.y()) > walls.half_width - margin)) continue;
    out->points_.push_back(p);
  }
  return out;
}

struct View {
  const DepthFrame& frame;
  const DepthCamera& camera;
};

struct Features {
  std::shared_ptr<o3g::PointCloud> model, scene;
  std::vector<int> match;  ///< per scene point: the model point of the nearest FPFH feature
  std::unique_ptr<o3g::KDTreeFlann> model_tree;
  double part_diagonal = 0.0;
  Eigen::Vector3d model_centre = Eigen::Vector3d::Zero();  ///< the model points' bounding-box centre (part frame)
  std::unique_ptr<PointPairModel> ppf;  ///< with EstimationParams::kPointPairs
  OrientedPoints oriented_scene;
};

// the scene's normals (towards the camera); with `correspondences`, each scene point's nearest model point in
// FPFH space, for RANSAC
Features features(std::shared_ptr<o3g::PointCloud> model, std::shared_ptr<o3g::PointCloud> scene, const Eigen::Vector3d& eye,
                  double voxel, bool correspondences) {
  Features f;
  f.model = model, f.scene = scene;
  scene->EstimateNormals(o3g::KDTreeSearchParamHybrid(2.5 * voxel, 30));
  scene->OrientNormalsTowardsCameraLocation(eye);
  f.model_tree = std::make_unique<o3g::KDTreeFlann>(*model);
  if (!correspondences) return f;
  const o3g::KDTreeSearchParamHybrid fpfh_radius(5.0 * voxel, 100);
  const auto model_fpfh = o3r::ComputeFPFHFeature(*model, fpfh_radius), scene_fpfh = o3r::ComputeFPFHFeature(*scene, fpfh_radius);
  const o3g::KDTreeFlann feature_tree(*model_fpfh);
  f.match.resize(scene->points_.size());
  std::vector<int> idx(1);
  std::vector<double> d2(1);
  for (std::size_t i = 0; i < scene->points_.size(); ++i) {
    feature_tree.SearchKNN(Eigen::VectorXd(scene_fpfh->data_.col(i)), 1, idx, d2);
    f.match[i] = idx[0];
  }
  return f;
}

// RANSAC over the feature correspondences of the `live` scene points: three at a time, kept when their edge
// lengths agree on both sides, voted for by the correspondences within 2 voxels. Returns the kKeep hypotheses with
// the most votes, best first: a flat face matches its model face in more than one way, and ICP tells them apart.
constexpr int kKeep = 32;
struct Hypothesis {
  Eigen::Matrix4d model_T_scene;  ///< maps scene points onto the model
  int votes;
};
std::vector<Hypothesis> ransac(const Features& f, const std::vector<int>& live, double voxel, const EstimationParams& p,
                               std::mt19937_64& rng) {
  std::vector<Hypothesis> best;
  if (live.size() < 3) return best;
  std::uniform_int_distribution<std::size_t> pick(0, live.size() - 1);
  const double tol2 = 4.0 * voxel * voxel, reach2 = f.part_diagonal * f.part_diagonal;
  long needed = p.ransac_iterations;
  for (long it = 0; it < needed && it < p.ransac_iterations; ++it) {
    Eigen::Matrix3d s, m;
    // the second and third point within a part's size of the first: in a segment of many touching parts, three
    // points drawn anywhere rarely lie on one part
    int k[3] = {live[pick(rng)], -1, -1};
    for (int c = 1; c < 3; ++c)
      for (int tries = 0; tries < 16 && k[c] < 0; ++tries)
        if (const int q = live[pick(rng)]; (f.scene->points_[q] - f.scene->points_[k[0]]).squaredNorm() < reach2) k[c] = q;
    if (k[1] < 0 || k[2] < 0 || k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;
    for (int c = 0; c < 3; ++c) s.col(c) = f.scene->points_[k[c]], m.col(c) = f.model->points_[f.match[k[c]]];
    bool consistent = true;
    for (int a = 0; a < 3 && consistent; ++a) {
      const double ls = (s.col(a) - s.col((a + 1) % 3)).norm(), lm = (m.col(a) - m.col((a + 1) % 3)).norm();
      consistent = ls > voxel && lm > voxel && std::min(ls, lm) > 0.9 * std::max(ls, lm);
    }
    if (!consistent) continue;
    const Eigen::Matrix4d T = Eigen::umeyama(s, m, false);
    const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
    const Eigen::Vector3d t = T.block<3, 1>(0, 3);
    int votes = 0;
    for (int i : live) votes += (R * f.scene->points_[i] + t - f.model->points_[f.match[i]]).squaredNorm() < tol2;
    if (best.size() == kKeep && votes <= best.back().votes) continue;
    if (best.size() == kKeep) best.pop_back();
    best.insert(std::upper_bound(best.begin(), best.end(), votes, [](int v, const Hypothesis& h) { return v > h.votes; }), {T, votes});
    const double w = double(best.front().votes) / live.size();
    needed = static_cast<long>(std::ceil(std::log(1 - 0.999) / std::log(std::max(1e-12, 1 - w * w * w))));
  }
  return best;
}

// the point-pair votes of the live points, as hypotheses
std::vector<Hypothesis> ppf_hypotheses(const Features& f, const std::vector<int>& live, int threads) {
  std::vector<Hypothesis> out;
  for (const PoseHypothesis& h : f.ppf->match(f.oriented_scene, live, 5, 0.1 * f.part_diagonal, threads)) {
    out.push_back({h.scene_T_model.inverse().matrix(), static_cast<int>(h.votes)});
    if (out.size() == 2 * kKeep) break;
  }
  return out;
}

// point-to-plane ICP onto the model, at 2 voxels then at 1, of the live points that can belong to the part at
// `init` (within its bounding sphere): the rest of a segment of many parts only costs nearest-neighbour searches
Eigen::Matrix4d refine(const Features& f, const std::vector<int>& live, const Eigen::Matrix4d& init, double voxel) {
  const Eigen::Vector3d centre = Eigen::Isometry3d(init).inverse() * f.model_centre;
  const double reach = 0.5 * f.part_diagonal + 2 * voxel;
  std::vector<std::size_t> idx;
  for (int i : live)
    if ((f.scene->points_[i] - centre).squaredNorm() < reach * reach) idx.push_back(static_cast<std::size_t>(i));
  if (idx.size() < 3) return init;
  const auto source = f.scene->SelectByIndex(idx);
  Eigen::Matrix4d T = init;
  for (double d : {2.0 * voxel, 1.0 * voxel})
    T = o3r::RegistrationICP(*source, *f.model, d, T, o3r::TransformationEstimationPointToPlane(),
                             o3r::ICPConvergenceCriteria(1e-6, 1e-6, 20)).transformation_;
  return T;
}

// What the depth image says of a pose: of the model points facing the camera there, those the image sees at
// their depth (support), those it sees through, beyond them (violation: the part cannot be there), and the rest
// hidden behind something nearer
struct Consistency {
  int facing = 0, support = 0, violation = 0;
  double score() const { return support - 3.0 * violation; }
};

Consistency consistency(const Features& f, const View& view, const Eigen::Isometry3d& world_T_part, double tol) {
  Consistency c;
  const Eigen::Vector3d eye = view.camera.world_T_camera.translation();
  for (std::size_t i = 0; i < f.model->points_.size(); ++i) {
    const Eigen::Vector3d p = world_T_part * f.model->points_[i];
    if ((world_T_part.linear() * f.model->normals_[i]).dot(eye - p) <= 0) continue;
    ++c.facing;
    const Eigen::Vector3d uvz = view.camera.project(p);
    const long u = std::lround(uvz.x()), v = std::lround(uvz.y());
    if (uvz.z() <= 0 || u < 0 || v < 0 || u >= view.frame.width || v >= view.frame.height) continue;
    // over the pixel and its 8 neighbours: a point on a silhouette or a bore's rim rounds to either side of it
    bool any = false, near = false, all_beyond = true;
    for (long dv = -1; dv <= 1; ++dv)
      for (long du = -1; du <= 1; ++du) {
        const long x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= view.frame.width || y >= view.frame.height) continue;
        const float seen = view.frame.at(int(x), int(y));
        if (seen <= 0) continue;
        any = true;
        near = near || std::abs(seen - uvz.z()) <= tol;
        all_beyond = all_beyond && seen > uvz.z() + tol;
      }
    if (!any) continue;
    if (near) ++c.support;
    else if (all_beyond) ++c.violation;
  }
  return c;
}

struct Segment {
  std::vector<int> live;  ///< scene points not yet explained
};

// the live points within 1.5 voxels of the model at T (model_T_scene), and the rest
void split_inliers(const Features& f, const std::vector<int>& live, const Eigen::Matrix4d& T, double voxel,
                   std::vector<int>& in, std::vector<int>& out, double& sum2) {
  std::vector<int> idx(1);
  std::vector<double> d2(1);
  const Eigen::Vector3d centre = Eigen::Isometry3d(T).inverse() * f.model_centre;
  const double reach = 0.5 * f.part_diagonal + 2 * voxel;
  in.clear(), out.clear(), sum2 = 0;
  for (int i : live) {
    if ((f.scene->points_[i] - centre).squaredNorm() > reach * reach) {
      out.push_back(i);
      continue;
    }
    const Eigen::Vector3d q = (T * f.scene->points_[i].homogeneous()).head<3>();
    if (f.model_tree->SearchKNN(q, 1, idx, d2) > 0 && d2[0] < 2.25 * voxel * voxel) in.push_back(i), sum2 += d2[0];
    else out.push_back(i);
  }
}

// the hypotheses ranked by the depth image's consistency, the best few refined by ICP, the best refined one kept
Eigen::Matrix4d best_hypothesis(const Features& f, const View& view, const std::vector<int>& live,
                                std::vector<Hypothesis> hypotheses, double voxel, Consistency& best) {
  const double tol = 1.5 * voxel;
  auto world_T_part = [](const Eigen::Matrix4d& T) { return Eigen::Isometry3d(T).inverse(); };
  std::vector<std::pair<double, int>> order;
  for (int k = 0; k < static_cast<int>(hypotheses.size()); ++k)
    order.push_back({-consistency(f, view, world_T_part(hypotheses[k].model_T_scene), tol).score(), k});
  std::stable_sort(order.begin(), order.end());
  Eigen::Matrix4d chosen = Eigen::Matrix4d::Identity();
  best = {};
  bool any = false;
  for (std::size_t r = 0; r < std::min<std::size_t>(4, order.size()); ++r) {
    const Eigen::Matrix4d T = refine(f, live, hypotheses[order[r].second].model_T_scene, voxel);
    const Consistency c = consistency(f, view, world_T_part(T), tol);
    if (!any || c.score() > best.score()) best = c, chosen = T, any = true;
  }
  return chosen;
}

// an estimate at T (model_T_scene) with the depth image's verdict `c` on it, and its inliers among the live points
PoseEstimate judged(const Features& f, const std::vector<int>& live, const Eigen::Matrix4d& T,
                    const Consistency& c, double voxel, const EstimationParams& p, int min_points,
                    std::vector<int>& hit, std::vector<int>& rest) {
  PoseEstimate e;
  e.world_T_part = Eigen::Isometry3d(T).inverse();
  double sum2 = 0;
  split_inliers(f, live, T, voxel, hit, rest, sum2);
  e.inliers = static_cast<int>(hit.size());
  e.inlier_rmse_mm = e.inliers ? std::sqrt(sum2 / e.inliers) : 0.0;
  e.fitness = c.facing ? double(c.support) / c.facing : 0.0;
  e.consistency = c.support + c.violation ? double(c.support) / (c.support + c.violation) : 0.0;
  e.accepted = e.fitness >= p.min_fitness && e.consistency >= p.min_consistency && e.inliers >= min_points;
  return e;
}

int min_points_of(const Features& f) { return std::max(10, static_cast<int>(0.03 * f.model->points_.size())); }

// RANSAC: one instance per search, until it finds too few correspondences or three in a row are refused
void ransac_segment(const Features& f, const View& view, Segment seg, double voxel, const EstimationParams& p,
                    std::mt19937_64& rng, std::vector<PoseEstimate>& out, std::vector<int>& owner) {
  const int min_points = min_points_of(f);
  int refused = 0;
  for (int n = 0; n < p.max_instances && static_cast<int>(seg.live.size()) >= min_points && refused < 3; ++n) {
    const std::vector<Hypothesis> hypotheses = ransac(f, seg.live, voxel, p, rng);
    if (hypotheses.empty() || hypotheses.front().votes < min_points / 3) break;
    Consistency c;
    const Eigen::Matrix4d T = best_hypothesis(f, view, seg.live, hypotheses, voxel, c);
    std::vector<int> hit, rest;
    const PoseEstimate e = judged(f, seg.live, T, c, voxel, p, min_points, hit, rest);
    refused = e.accepted ? 0 : refused + 1;
    if (e.accepted)
      for (int i : hit) owner[i] = static_cast<int>(out.size());
    out.push_back(e);
    seg.live = std::move(rest);  // a refused estimate's points too: RANSAC would find the same again
  }
}

// point pairs: one vote gives hypotheses for every instance in the segment; the best refined ones are accepted in
// turn, each only for the points no earlier one explains; a new vote over what is left while the last one found some
void ppf_segment(const Features& f, const View& view, Segment seg, double voxel, const EstimationParams& p,
                 std::vector<PoseEstimate>& out, std::vector<int>& owner) {
  const int min_points = min_points_of(f);
  const double tol = 1.5 * voxel;
  auto world_T_part = [](const Eigen::Matrix4d& T) { return Eigen::Isometry3d(T).inverse(); };
  for (int pass = 0, found = 1; found > 0 && static_cast<int>(seg.live.size()) >= min_points && pass < 8; ++pass) {
    found = 0;
    std::vector<Hypothesis> hypotheses = ppf_hypotheses(f, seg.live, p.threads);
    std::vector<std::pair<double, int>> order;
    for (int k = 0; k < static_cast<int>(hypotheses.size()); ++k)
      order.push_back({-consistency(f, view, world_T_part(hypotheses[k].model_T_scene), tol).score(), k});
    std::stable_sort(order.begin(), order.end());
    struct Refined { Eigen::Matrix4d T; Consistency c; };
    const std::size_t keep = std::min<std::size_t>(order.size(), 4 + seg.live.size() / std::max(1, 5 * min_points));
    std::vector<Refined> refined(keep);
    std::atomic<std::size_t> next{0};
    core::run_workers(p.threads, keep, [&] {  // each hypothesis into its own slot
      omp_set_num_threads(1);
      for (std::size_t r; (r = next++) < keep;) {
        const Eigen::Matrix4d T = refine(f, seg.live, hypotheses[order[r].second].model_T_scene, voxel);
        refined[r] = {T, consistency(f, view, world_T_part(T), tol)};
      }
    });
    std::stable_sort(refined.begin(), refined.end(), [](const Refined& a, const Refined& b) { return a.c.score() > b.c.score(); });
    for (const Refined& r : refined) {
      if (static_cast<int>(out.size()) >= p.max_instances * 4) break;
      std::vector<int> hit, rest;
      const PoseEstimate e = judged(f, seg.live, r.T, r.c, voxel, p, min_points, hit, rest);
      if (e.inliers < min_points) continue;  // what it explains is taken already: the same part again
      const Eigen::Vector3d centre = e.world_T_part * f.model_centre;
      if (std::any_of(out.begin(), out.end(), [&](const PoseEstimate& o) {
            return o.accepted && (o.world_T_part * f.model_centre - centre).norm() < 0.15 * f.part_diagonal;
          }))
        continue;  // the same part, shifted along itself
      out.push_back(e);
      if (!e.accepted) continue;
      for (int i : hit) owner[i] = static_cast<int>(out.size()) - 1;
      seg.live = std::move(rest);
      ++found;
    }
  }
}

}  // namespace

Estimation estimate_poses_open3d(const core::Mesh& part, const DepthFrame& frame, const DepthCamera& camera,
                                 const core::BinWalls& walls, const EstimationParams& p) {
  omp_set_num_threads(1);  // Open3D's parallel sums would make the bytes depend on the thread count
  Estimation est;
  const std::vector<Eigen::Vector3d> cloud = point_cloud(frame, camera);
  const Eigen::Vector3d eye = camera.world_T_camera.translation();
  est.cloud_points = static_cast<int>(cloud.size());
  const double voxel = est.voxel_mm = p.voxel_mm > 0 ? p.voxel_mm : core::bounds(part).diagonal() / 50.0;
  auto scene = part_points(cloud, walls, p.floor_margin_mm)->VoxelDownSample(voxel);
  est.part_points = static_cast<int>(scene->points_.size());
  if (scene->points_.size() < 10) return est;
  Features f = features(model_cloud(part, voxel, p.seed), scene, eye, voxel, p.method == EstimationParams::kFeatureRansac);
  f.part_diagonal = core::bounds(part).diagonal();
  f.model_centre = 0.5 * (core::bounds(part).min + core::bounds(part).max);
  if (p.method == EstimationParams::kPointPairs) {
    const auto coarse = model_cloud(part, 2 * voxel, p.seed);
    f.ppf = std::make_unique<PointPairModel>(OrientedPoints{coarse->points_, coarse->normals_}, 2 * voxel, 12.0 * M_PI / 180, f.part_diagonal);
    f.oriented_scene = {scene->points_, scene->normals_};
  }
  const std::vector<int> labels = scene->ClusterDBSCAN(2.5 * voxel, 5, false);
  const int segments = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<Segment> segs(segments);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) segs[labels[i]].live.push_back(static_cast<int>(i));
  est.segments = segments;
  std::vector<int> owner(scene->points_.size(), -1);
  const View view{frame, camera};
  for (std::size_t k = 0; k < segs.size(); ++k) {
    std::mt19937_64 rng(p.seed + 7919u * static_cast<unsigned>(k));
    if (p.method == EstimationParams::kPointPairs) ppf_segment(f, view, segs[k], voxel, p, est.estimates, owner);
    else ransac_segment(f, view, segs[k], voxel, p, rng, est.estimates, owner);
  }
  // a part that another lies across is seen in two segments, and found in each: the estimate with more inliers
  // stays, and owns the other's points
  std::vector<int> kept(est.estimates.size());
  std::iota(kept.begin(), kept.end(), 0);
  for (std::size_t a = 0; a < est.estimates.size(); ++a)
    for (std::size_t b = 0; b < a && est.estimates[a].accepted; ++b) {
      PoseEstimate &ea = est.estimates[a], &eb = est.estimates[b];
      if (!eb.accepted || (ea.world_T_part * f.model_centre - eb.world_T_part * f.model_centre).norm() >= 0.15 * f.part_diagonal)
        continue;
      const bool a_stays = ea.inliers > eb.inliers;
      (a_stays ? eb : ea).accepted = false;
      kept[a_stays ? b : a] = static_cast<int>(a_stays ? a : b);
    }
  est.points = scene->points_;
  est.owner = owner;
  for (int& o : est.owner)
    if (o >= 0) o = kept[o];
  return est;
}

}  // namespace pinch::sensing

namespace pinch::sensing {

namespace {

bool same_motion(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, a.translation().norm());
}

}  // namespace

std::vector<Eigen::Isometry3d> part_symmetries_open3d(const core::Mesh& part, double tolerance_mm) {
  const double diag = core::bounds(part).diagonal();
  const auto samples = model_cloud(part, diag / 100.0, 7);
  const geom::MeshQueries surface(part);
  // the surface's exact area moments, not the samples': a symmetric mesh gives its axes to rounding, and the turns
  // found close grasp sets, where a tenth of a degree off would move every image grasp
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& f : part.triangles) {
    const Eigen::Vector3d &a = part.vertices[f[0]], &b = part.vertices[f[1]], &c = part.vertices[f[2]];
    const double A = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    area += A, first += A / 3.0 * s;
    second += A / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const Eigen::Vector3d centroid = area > 0 ? Eigen::Vector3d(first / area) : Eigen::Vector3d::Zero();
  const Eigen::Matrix3d cov = second - area * centroid * centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(cov);
  // at most about 4,000 of the samples, and a turn given up once its sum of distances is past the tolerance: a
  // query far from the surface walks much of the tree, and a many-toothed gear's surface has 10^5 samples
  const std::size_t stride = std::max<std::size_t>(1, samples->points_.size() / 4000);
  const std::size_t used = (samples->points_.size() + stride - 1) / stride;
  auto fits = [&](const Eigen::Isometry3d& S) {
    double sum = 0;
    for (std::size_t i = 0; i < samples->points_.size(); i += stride)
      if ((sum += surface.distance(S * samples->points_[i])) >= tolerance_mm * used) return false;
    return used > 0;
  };
  std::vector<Eigen::Isometry3d> group{Eigen::Isometry3d::Identity()};
  auto add = [&](const Eigen::Isometry3d& S) {
    for (const auto& g : group)
      if (same_motion(g, S)) return false;
    group.push_back(S);
    return true;
  };
  for (int a = 0; a < 3; ++a)
    for (int k : {2, 3, 4, 6}) {
      const Eigen::Isometry3d S = Eigen::Translation3d(centroid) * Eigen::AngleAxisd(2 * M_PI / k, axes.eigenvectors().col(a)) *
                                  Eigen::Translation3d(-centroid);
      if (fits(S)) add(S);
    }
  for (bool grew = true; grew && group.size() < 48;) {  // closed under composition
    grew = false;
    const auto now = group;
    for (const auto& a : now)
      for (const auto& b : now) grew = add(a * b) || grew;
  }
  return group;
}

}  // namespace pinch::sensing

extern "C" __attribute__((visibility("default"))) void* pinch_plugin_estimate_poses() {
  return reinterpret_cast<void*>(&pinch::sensing::estimate_poses_open3d);
}
extern "C" __attribute__((visibility("default"))) void* pinch_plugin_part_symmetries() {
  return reinterpret_cast<void*>(&pinch::sensing::part_symmetries_open3d);
}
