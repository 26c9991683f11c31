// Pose estimation through Open3D: the bin's points removed, DBSCAN segments, FPFH features, our RANSAC over
// feature correspondences, point-to-plane ICP; each segment yields instances until none is found.
#include "pinch/sensing/pose_estimation.h"

#include <open3d/geometry/KDTreeFlann.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <omp.h>

#include "pinch/geom/mesh_queries.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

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

struct Features {
  std::shared_ptr<o3g::PointCloud> model, scene;
  std::vector<int> match;  ///< per scene point: the model point of the nearest FPFH feature
  std::unique_ptr<o3g::KDTreeFlann> model_tree;
};

Features features(std::shared_ptr<o3g::PointCloud> model, std::shared_ptr<o3g::PointCloud> scene, const Eigen::Vector3d& eye, double voxel) {
  Features f{model, scene, {}, nullptr};
  scene->EstimateNormals(o3g::KDTreeSearchParamHybrid(2.5 * voxel, 30));
  scene->OrientNormalsTowardsCameraLocation(eye);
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
  f.model_tree = std::make_unique<o3g::KDTreeFlann>(*model);
  return f;
}

// RANSAC over the feature correspondences of the `live` scene points: three at a time, kept when their edge
// lengths agree on both sides, voted for by the correspondences within 2 voxels. Returns the kKeep hypotheses with
// the most votes, best first: a flat face matches its model face in more than one way, and ICP tells them apart.
constexpr int kKeep = 8;
struct Hypothesis {
  Eigen::Matrix4d model_T_scene;  ///< maps scene points onto the model
  int votes;
};
std::vector<Hypothesis> ransac(const Features& f, const std::vector<int>& live, double voxel, const EstimationParams& p,
                               std::mt19937_64& rng) {
  std::vector<Hypothesis> best;
  if (live.size() < 3) return best;
  std::uniform_int_distribution<std::size_t> pick(0, live.size() - 1);
  const double tol2 = 4.0 * voxel * voxel;
  long needed = p.ransac_iterations;
  for (long it = 0; it < needed && it < p.ransac_iterations; ++it) {
    Eigen::Matrix3d s, m;
    int k[3] = {live[pick(rng)], live[pick(rng)], live[pick(rng)]};
    if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;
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

// point-to-plane ICP of the live points onto the model, at 2 voxels then at 1
Eigen::Matrix4d refine(const Features& f, const std::vector<int>& live, const Eigen::Matrix4d& init, double voxel) {
  std::vector<std::size_t> idx(live.begin(), live.end());
  const auto source = f.scene->SelectByIndex(idx);
  Eigen::Matrix4d T = init;
  for (double d : {2.0 * voxel, 1.0 * voxel})
    T = o3r::RegistrationICP(*source, *f.model, d, T, o3r::TransformationEstimationPointToPlane(),
                             o3r::ICPConvergenceCriteria(1e-7, 1e-7, 40)).transformation_;
  return T;
}

// fitness: of the model points that face the camera at the estimate, the share with a scene point near them
double fitness_of(const Features& f, const o3g::KDTreeFlann& scene_tree, const Eigen::Isometry3d& world_T_part,
                  const Eigen::Vector3d& eye, double radius) {
  int facing = 0, matched = 0;
  std::vector<int> idx(1);
  std::vector<double> d2(1);
  for (std::size_t i = 0; i < f.model->points_.size(); ++i) {
    const Eigen::Vector3d p = world_T_part * f.model->points_[i];
    if ((world_T_part.linear() * f.model->normals_[i]).dot(eye - p) <= 0) continue;
    ++facing;
    matched += scene_tree.SearchKNN(p, 1, idx, d2) > 0 && d2[0] < radius * radius;
  }
  return facing ? double(matched) / facing : 0.0;
}

struct Segment {
  std::vector<int> live;  ///< scene points not yet explained
};

// instances of the part in one segment, until RANSAC finds too few correspondences or two in a row are refused
void estimate_segment(const Features& f, const o3g::KDTreeFlann& scene_tree, Segment seg, const Eigen::Vector3d& eye,
                      double voxel, const EstimationParams& p, std::mt19937_64& rng, std::vector<PoseEstimate>& out,
                      std::vector<char>& explained) {
  const int min_points = std::max(10, static_cast<int>(0.03 * f.model->points_.size()));
  int refused = 0;
  std::vector<int> idx(1);
  std::vector<double> d2(1);
  for (int n = 0; n < p.max_instances && static_cast<int>(seg.live.size()) >= min_points && refused < 2; ++n) {
    const std::vector<Hypothesis> hypotheses = ransac(f, seg.live, voxel, p, rng);
    if (hypotheses.empty() || hypotheses.front().votes < min_points / 3) break;
    PoseEstimate e;
    std::vector<int> rest, hit;
    double sum2 = 0;
    for (const Hypothesis& h : hypotheses) {  // the refined hypothesis that explains the most points
      const Eigen::Matrix4d T = refine(f, seg.live, h.model_T_scene, voxel);
      std::vector<int> r, in;
      double s2 = 0;
      for (int i : seg.live) {
        const Eigen::Vector3d q = (T * f.scene->points_[i].homogeneous()).head<3>();
        if (f.model_tree->SearchKNN(q, 1, idx, d2) > 0 && d2[0] < 2.25 * voxel * voxel) in.push_back(i), s2 += d2[0];
        else r.push_back(i);
      }
      if (in.size() <= hit.size()) continue;
      hit = std::move(in), rest = std::move(r), sum2 = s2;
      e.world_T_part = Eigen::Isometry3d(T).inverse();
    }
    e.inliers = static_cast<int>(hit.size());
    e.inlier_rmse_mm = e.inliers ? std::sqrt(sum2 / e.inliers) : 0.0;
    e.fitness = fitness_of(f, scene_tree, e.world_T_part, eye, 1.5 * voxel);
    e.accepted = e.fitness >= p.min_fitness && e.inliers >= min_points;
    refused = e.accepted ? 0 : refused + 1;
    if (e.accepted)
      for (int i : hit) explained[i] = 1;
    out.push_back(e);
    seg.live = std::move(rest);
  }
}

}  // namespace

Estimation estimate_poses(const core::Mesh& part, const std::vector<Eigen::Vector3d>& cloud, const Eigen::Vector3d& eye,
                          const core::BinWalls& walls, const EstimationParams& p) {
  omp_set_num_threads(1);  // Open3D's parallel sums would make the bytes depend on the thread count
  Estimation est;
  est.cloud_points = static_cast<int>(cloud.size());
  const double voxel = est.voxel_mm = p.voxel_mm > 0 ? p.voxel_mm : core::bounds(part).diagonal() / 50.0;
  auto scene = part_points(cloud, walls, p.floor_margin_mm)->VoxelDownSample(voxel);
  est.part_points = static_cast<int>(scene->points_.size());
  if (scene->points_.size() < 10) return est;
  const Features f = features(model_cloud(part, voxel, p.seed), scene, eye, voxel);
  const o3g::KDTreeFlann scene_tree(*scene);
  const std::vector<int> labels = scene->ClusterDBSCAN(2.5 * voxel, 5, false);
  const int segments = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<Segment> segs(segments);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) segs[labels[i]].live.push_back(static_cast<int>(i));
  est.segments = segments;
  std::mt19937_64 rng(p.seed);
  std::vector<char> explained(scene->points_.size(), 0);
  for (const Segment& s : segs) estimate_segment(f, scene_tree, s, eye, voxel, p, rng, est.estimates, explained);
  for (std::size_t i = 0; i < scene->points_.size(); ++i)
    if (!explained[i]) est.unexplained.push_back(scene->points_[i]);
  return est;
}

}  // namespace pinch::sensing

namespace pinch::sensing {

namespace {

bool same_motion(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, a.translation().norm());
}

}  // namespace

std::vector<Eigen::Isometry3d> part_symmetries(const core::Mesh& part, double tolerance_mm) {
  const double diag = core::bounds(part).diagonal();
  const auto samples = model_cloud(part, diag / 100.0, 7);
  const geom::MeshQueries surface(part);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : samples->points_) centroid += p;
  centroid /= std::max<std::size_t>(1, samples->points_.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : samples->points_) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(cov);
  auto fits = [&](const Eigen::Isometry3d& S) {
    double sum = 0;
    for (const auto& p : samples->points_) sum += surface.distance(S * p);
    return sum / std::max<std::size_t>(1, samples->points_.size()) < tolerance_mm;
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

PoseError pose_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth,
                     const std::vector<Eigen::Isometry3d>& symmetries, const Eigen::Vector3d& centroid) {
  PoseError best{1e300, 1e300};
  for (const auto& S : symmetries) {
    const Eigen::Isometry3d t = truth * S;
    const double dt = (estimate * centroid - t * centroid).norm();
    const double dr = Eigen::AngleAxisd(t.linear().transpose() * estimate.linear()).angle() * 180.0 / M_PI;
    if (dr + dt < best.rotation_deg + best.translation_mm) best = {dt, dr};
  }
  return best;
}

}  // namespace pinch::sensing
