// Con-rod solid as a signed distance function, meshed by marching tetrahedra; plus its skeleton and nominal grasps.
#include "pinch/geom/conrod.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "pinch/geom/mesh_repair.h"
#include "pinch/geom/sdf_mesher.h"

namespace pinch::geom {

namespace {
constexpr double kEdgeRadius = 1.5;   // cast parts have no knife edges; also keeps the mesh free of facet sawtooth
constexpr double kFilletRadius = 4.0; // blend where the shank runs into the eyes
constexpr double kPocketFillet = 1.5;

// signed distance of a profile (2-D distance d2) extruded to |z| <= h (height distance dz), edges rounded by r
double extrude(double d2, double dz, double r = kEdgeRadius) {
  const double qx = d2 + r, qz = dz + r;
  return std::hypot(std::max(qx, 0.0), std::max(qz, 0.0)) + std::min(std::max(qx, qz), 0.0) - r;
}

// polynomial smooth minimum / maximum with blend width k (a fillet of about k/4 between the two surfaces)
double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
double smooth_max(double a, double b, double k) { return -smooth_min(-a, -b, k); }

double ring(const Eigen::Vector3d& p, double cy, double outer, double bore, double half_thickness) {
  const double r = std::hypot(p.x(), p.y() - cy);
  return extrude(std::max(r - outer, bore - r), std::abs(p.z()) - half_thickness);
}

double shank(const ConrodSpec& s, const Eigen::Vector3d& p) {
  const double y0 = s.big_outer - 3.0, y1 = s.centre_distance - s.small_outer + 3.0;
  const double u = std::clamp((p.y() - y0) / (y1 - y0), 0.0, 1.0);
  const double hw = s.shank_half_width_big + u * (s.shank_half_width_small - s.shank_half_width_big);
  const double dx = std::abs(p.x()) - hw, dy = std::max(y0 - p.y(), p.y() - y1);
  const double outer = extrude(std::max(dx, dy), std::abs(p.z()) - s.flange_half_thickness);
  // the I-beam: pockets above and below the web, between the flanges, away from the eyes
  const double yr0 = s.big_outer + 2.0, yr1 = s.centre_distance - s.small_outer - 2.0;
  const double rx = (hw - s.flange_width) - std::abs(p.x());
  const double rz = std::abs(p.z()) - s.web_half_thickness;
  const double ry = std::min(p.y() - yr0, yr1 - p.y());
  // > 0 inside the pocket. The pocket's own edges are rounded too (a box shrunk by the fillet, then grown by it): left
  // sharp they are creases of the zero set, where the mesher's projection folds triangles into each other
  const double qx = kPocketFillet - rx, qy = kPocketFillet - ry, qz = kPocketFillet - rz;
  const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0), oz = std::max(qz, 0.0);
  const double pocket_inside = kPocketFillet - std::min(std::max({qx, qy, qz}), 0.0) - std::sqrt(ox * ox + oy * oy + oz * oz);
  return smooth_max(outer, pocket_inside, kPocketFillet);
}

Eigen::Vector3d mesh_lo(const ConrodSpec& s) {
  // an odd offset keeps the flat faces off the grid planes
  return {-s.big_outer - 2.37, -s.big_outer - 2.29, -std::max(s.big_half_thickness, s.small_half_thickness) - 1.83};
}
Eigen::Vector3d mesh_hi(const ConrodSpec& s) {
  return {s.big_outer + 2.0, s.centre_distance + s.small_outer + 2.0, std::max(s.big_half_thickness, s.small_half_thickness) + 2.0};
}
}  // namespace

double conrod_sdf(const ConrodSpec& s, const Eigen::Vector3d& p) {
  const double eyes = std::min(ring(p, 0.0, s.big_outer, s.big_bore, s.big_half_thickness),
                               ring(p, s.centre_distance, s.small_outer, s.small_bore, s.small_half_thickness));
  return smooth_min(eyes, shank(s, p), kFilletRadius);
}

core::Mesh make_scanned_conrod_mesh(const ConrodSpec& spec, const ScanEffects& scan) {
  std::mt19937 rng(scan.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  struct Wave { Eigen::Vector3d k; double phase; };
  std::vector<Wave> waves;
  for (int i = 0; i < 6; ++i) {
    // one draw per statement: the order in which a call's arguments are evaluated is the compiler's (gcc goes right
    // to left, clang left to right), and the bundled file was made with gcc's
    const double dz = uni(rng) - 0.5, dy = uni(rng) - 0.5, dx = uni(rng) - 0.5;
    Eigen::Vector3d dir(dx, dy, dz);
    dir.normalize();
    const double wavelength = 3.0 + 9.0 * uni(rng);
    waves.push_back({dir * (2.0 * M_PI / wavelength), 2.0 * M_PI * uni(rng)});
  }
  const double amp = scan.noise_amplitude / 2.5;
  auto f = [&](const Eigen::Vector3d& p) {
    // asymmetry: the +x side slightly wider, and a faint shear of the rod axis
    Eigen::Vector3d q = p;
    if (q.x() > 0.0) q.x() /= (1.0 + scan.asymmetry);
    q.x() -= 0.5 * scan.asymmetry * 0.1 * q.y();
    double noise = 0.0;
    for (const auto& w : waves) noise += amp * std::sin(w.k.dot(p) + w.phase);
    return conrod_sdf(spec, q) + noise;
  };
  return mesh_sdf(f, mesh_lo(spec), mesh_hi(spec), spec.mesh_spacing, self_intersecting_faces);
}

core::Skeleton conrod_skeleton(const ConrodSpec& s) {
  core::Skeleton k;
  const double big_mid = 0.5 * (s.big_outer + s.big_bore), small_mid = 0.5 * (s.small_outer + s.small_bore);
  k.nodes.emplace_back(0.0, big_mid, 0.0);
  k.nodes.emplace_back(0.0, s.centre_distance - small_mid, 0.0);
  k.segments.push_back({0, 1});
  // three 65-degree chords of the big-end wall, symmetric about the rod axis, around the far side of the bore
  for (double deg : {172.5, 237.5, 302.5, 367.5}) {
    const double a = deg * M_PI / 180.0;
    k.nodes.emplace_back(big_mid * std::cos(a), big_mid * std::sin(a), 0.0);
  }
  k.segments.push_back({2, 3});
  k.segments.push_back({3, 4});
  k.segments.push_back({4, 5});
  // the crown chord stays well inside the eye's wall: 70% of the half chord at the wall's mid radius
  const double half_chord = 0.7 * std::sqrt(s.small_outer * s.small_outer - small_mid * small_mid);
  k.nodes.emplace_back(-half_chord, s.centre_distance + small_mid, 0.0);
  k.nodes.emplace_back(half_chord, s.centre_distance + small_mid, 0.0);
  k.segments.push_back({6, 7});
  return k;
}

std::vector<NominalGrasp> conrod_nominal_grasps(const ConrodSpec& s) {
  const Eigen::Vector3d down(0, 0, -1), across(1, 0, 0), along(0, 1, 0);
  const double big_mid = 0.5 * (s.big_outer + s.big_bore), small_mid = 0.5 * (s.small_outer + s.small_bore);
  const double y0 = s.big_outer, y1 = s.centre_distance - s.small_outer;
  return {
      {"shank-middle", {0.0, 0.5 * (y0 + y1), 0.0}, down, across},
      {"shank-near-big-end", {0.0, y0 + 0.2 * (y1 - y0), 0.0}, down, across},
      {"shank-near-small-end", {0.0, y0 + 0.8 * (y1 - y0), 0.0}, down, across},
      {"big-end-left-wall", {-big_mid, 0.0, 0.0}, down, across},
      {"big-end-right-wall", {big_mid, 0.0, 0.0}, down, across},
      {"small-end-crown", {0.0, s.centre_distance + small_mid, 0.0}, down, along},
  };
}

}  // namespace pinch::geom
