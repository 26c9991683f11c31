// λ: the analytic box and bar, gravity turned, scaling, rigid invariance, and the closed form against an LP (CLP).
#include <ClpSimplex.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pinch/grasp/load_resistance.h"

using namespace pinch;
using grasp::BindingLimit;
using grasp::LoadModel;

namespace {

constexpr double kG = 9.81;

// a 40 mm wide part pinched along x at z = ±5 mm on both faces, gripper frame = part frame, approach +z
std::vector<core::Contact> faces_at_x(double half_width) {
  std::vector<core::Contact> c;
  for (double z : {-5.0, 5.0}) {
    c.push_back({Eigen::Vector3d(-half_width, 0, z), Eigen::Vector3d::UnitX(), 1});
    c.push_back({Eigen::Vector3d(half_width, 0, z), -Eigen::Vector3d::UnitX(), 2});
  }
  return c;
}

LoadModel model(double mass) {
  LoadModel m;
  m.grip_force = 40.0;
  m.mu = 0.5;
  m.pad_radius = 8.0;
  m.mass = mass;
  m.gravity = kG;
  return m;
}

grasp::LoadResistance lambda_of(const std::vector<core::Contact>& c, const Eigen::Vector3d& gravity, const LoadModel& m,
                                const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) {
  return grasp::load_resistance(c.data(), c.size(), pose, {}, gravity, m);
}

}  // namespace

TEST(LoadResistance, BoxGrippedThroughItsCentreOfMassHoldsTwoMuFOverItsWeight) {
  const LoadModel m = model(1.5);
  const auto r = lambda_of(faces_at_x(20.0), grasp::straight_down_gravity(Eigen::Isometry3d::Identity()), m);
  EXPECT_NEAR(r.lambda, 2.0 * 0.5 * 40.0 / (1.5 * kG), 1e-12);
  EXPECT_EQ(r.binding, BindingLimit::kFrictionCone);
}

TEST(LoadResistance, BarGrippedOffItsCentreOfMassIsHeldByTorsionAlone) {
  for (double d : {10.0, 40.0, 120.0}) {
    LoadModel m = model(0.8);
    m.centre_of_mass = Eigen::Vector3d(0, d, 0);  // across the gripper plane: gravity twists it about the pinching axis
    const auto r = lambda_of(faces_at_x(10.0), Eigen::Vector3d::UnitZ(), m);
    const double torsion_limit = 2.0 * (2.0 / 3.0) * m.mu * m.pad_radius * m.grip_force;  // N·mm, both pads
    EXPECT_NEAR(r.lambda, torsion_limit / (m.mass * kG * d), 1e-12) << d;
    EXPECT_EQ(r.binding, BindingLimit::kTorsion) << d;
  }
}

TEST(LoadResistance, GravityTurnedTowardsThePinchingAxisFollowsTheClosedForm) {
  const LoadModel m = model(2.0);
  const double W = m.mass * kG, F = m.grip_force, mu = m.mu;
  for (double beta : {0.0, 0.3, 0.8, 1.2, M_PI / 2}) {
    const Eigen::Vector3d g(std::sin(beta), 0, std::cos(beta));
    const auto r = lambda_of(faces_at_x(20.0), g, m);
    // friction: λ W cos β <= μ (2F - λ W sin β); the pad the load pushes away from must keep N >= 0: λ W sin β <= F
    double expected = 2.0 * mu * F / (W * (std::cos(beta) + mu * std::sin(beta)));
    if (std::sin(beta) > 1e-12) expected = std::min(expected, F / (W * std::sin(beta)));
    EXPECT_NEAR(r.lambda, expected, 1e-9 * expected) << beta;
  }
  EXPECT_EQ(lambda_of(faces_at_x(20.0), Eigen::Vector3d::UnitX(), m).binding, BindingLimit::kGripForce);
}

TEST(LoadResistance, ScalesWithTheGripForceAndInverselyWithTheMass) {
  LoadModel m = model(1.0);
  m.centre_of_mass = Eigen::Vector3d(3, 7, -2);
  const auto c = faces_at_x(15.0);
  const Eigen::Vector3d g = Eigen::Vector3d(0.2, -0.1, 1).normalized();
  const double base = lambda_of(c, g, m).lambda;
  LoadModel twice_force = m, twice_mass = m;
  twice_force.grip_force *= 2;
  twice_mass.mass *= 2;
  EXPECT_NEAR(lambda_of(c, g, twice_force).lambda, 2.0 * base, 1e-12 * base);
  EXPECT_NEAR(lambda_of(c, g, twice_mass).lambda, 0.5 * base, 1e-12 * base);
  LoadModel lifting = m;
  lifting.lift_acceleration = kG;  // the load doubles
  EXPECT_NEAR(lambda_of(c, g, lifting).lambda, 0.5 * base, 1e-12 * base);
}

TEST(LoadResistance, MovingTheWholeGraspRigidlyChangesNothing) {
  LoadModel m = model(0.7);
  m.centre_of_mass = Eigen::Vector3d(4, -9, 1);
  const auto c = faces_at_x(12.0);
  const Eigen::Vector3d g = Eigen::Vector3d(0.3, 0.4, 1).normalized();
  const double base = lambda_of(c, g, m).lambda;
  const Eigen::Isometry3d T = Eigen::Translation3d(10, -20, 5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  auto moved = c;
  for (auto& k : moved) k.point = T * k.point, k.normal = T.linear() * k.normal;
  LoadModel mm = m;
  mm.centre_of_mass = T * m.centre_of_mass;
  EXPECT_NEAR(lambda_of(moved, T.linear() * g, mm, T).lambda, base, 1e-12 * base);
  EXPECT_EQ(lambda_of({c.begin(), c.begin() + 1}, g, m).binding, BindingLimit::kNone);  // one finger only
}

namespace {

// The same model as an LP over the pads' forces, with each disc limit replaced by a regular K-gon: inscribed
// (inner) or circumscribed (outer). Variables: λ, N1, N2, t1(2), t2(2), τ1, τ2, m1(2), m2(2). Pad j's patch has
// torsion radius b_j and tilt radius c_j.
double lp_lambda(const Eigen::Vector3d& f, const Eigen::Vector3d& M, const Eigen::Vector3d& x, const LoadModel& m,
                 const std::array<core::PadPatch, 2>& pads, int K, bool outer) {
  Eigen::Vector3d e1 = x.unitOrthogonal(), e2 = x.cross(e1);
  enum { L, N1, N2, T1, T2 = T1 + 2, TAU1 = T2 + 2, TAU2, M1, M2 = M1 + 2, kVars = M2 + 2 };
  const double shrink = outer ? 1.0 : std::cos(M_PI / K);
  std::vector<std::vector<std::pair<int, double>>> rows;
  std::vector<double> lo, hi;
  auto row = [&](std::vector<std::pair<int, double>> r, double l, double h) { rows.push_back(std::move(r)), lo.push_back(l), hi.push_back(h); };
  // equilibrium, in the basis (x, e1, e2)
  row({{N1, 1}, {N2, -1}, {L, f.dot(x)}}, 0, 0);
  row({{T1, 1}, {T2, 1}, {L, f.dot(e1)}}, 0, 0);
  row({{T1 + 1, 1}, {T2 + 1, 1}, {L, f.dot(e2)}}, 0, 0);
  row({{TAU1, 1}, {TAU2, 1}, {L, M.dot(x)}}, 0, 0);
  row({{M1, 1}, {M2, 1}, {L, M.dot(e1)}}, 0, 0);
  row({{M1 + 1, 1}, {M2 + 1, 1}, {L, M.dot(e2)}}, 0, 0);
  // the discs as K-gons: u_k · v <= c N for v = t_j (c = μ) and v = m_j (c = a)
  for (int j = 0; j < 2; ++j) {
    const int n = j == 0 ? N1 : N2;
    for (int k = 0; k < K; ++k) {
      const double cs = std::cos(2 * M_PI * k / K), sn = std::sin(2 * M_PI * k / K);
      row({{(j == 0 ? T1 : T2), cs}, {(j == 0 ? T1 : T2) + 1, sn}, {n, -m.mu * shrink}}, -COIN_DBL_MAX, 0);
      row({{(j == 0 ? M1 : M2), cs}, {(j == 0 ? M1 : M2) + 1, sn}, {n, -pads[j].tilt_radius * shrink}}, -COIN_DBL_MAX, 0);
    }
    const int tau = j == 0 ? TAU1 : TAU2;
    const double mu_t = m.mu * pads[j].torsion_radius;
    row({{tau, 1}, {n, -mu_t}}, -COIN_DBL_MAX, 0);
    row({{tau, -1}, {n, -mu_t}}, -COIN_DBL_MAX, 0);
  }
  std::vector<int> starts{0}, index;
  std::vector<double> values;
  // CLP takes columns: transpose the rows
  std::vector<std::vector<std::pair<int, double>>> cols(kVars);
  for (int r = 0; r < static_cast<int>(rows.size()); ++r)
    for (auto [c, v] : rows[r]) cols[c].push_back({r, v});
  for (const auto& c : cols) {
    for (auto [r, v] : c) index.push_back(r), values.push_back(v);
    starts.push_back(static_cast<int>(index.size()));
  }
  std::vector<double> col_lo(kVars, -COIN_DBL_MAX), col_hi(kVars, COIN_DBL_MAX), obj(kVars, 0.0);
  col_lo[L] = 0, col_lo[N1] = col_lo[N2] = 0, col_hi[N1] = col_hi[N2] = m.grip_force;
  obj[L] = -1.0;  // minimise -λ
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(kVars, static_cast<int>(rows.size()), starts.data(), index.data(), values.data(), col_lo.data(),
                 col_hi.data(), obj.data(), lo.data(), hi.data());
  lp.initialSolve();
  EXPECT_TRUE(lp.isProvenOptimal()) << "CLP status " << lp.status();
  return lp.getColSolution()[L];
}

}  // namespace

TEST(LoadResistance, ClosedFormLiesBetweenTheInnerAndOuterLinearProgramsOnRandomTwoPatchGrasps) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 1.0);
  constexpr int K = 512;
  const double gap = 1.0 / std::cos(M_PI / K) - 1.0;  // how far apart the two polygon LPs can be, relative
  for (int trial = 0; trial < 40; ++trial) {
    LoadModel m = model(pos(rng) * 3.0);
    m.grip_force = 80.0 * pos(rng);
    m.mu = pos(rng);
    // two patches of their own sizes: a pad on a narrow rib beside one on a broad face
    std::array<core::PadPatch, 2> pads;
    for (auto& p : pads) p = {1.0, 8.0 * pos(rng), 10.0 * pos(rng)};
    const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d f = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d M = 300.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double closed = grasp::load_resistance_closed_form(f, M, x, pads, m).lambda;
    const double inner = lp_lambda(f, M, x, m, pads, K, false), outer = lp_lambda(f, M, x, m, pads, K, true);
    EXPECT_LE(inner, closed * (1 + 1e-7)) << trial;
    EXPECT_GE(outer, closed * (1 - 1e-7)) << trial;
    EXPECT_NEAR(inner, closed, 2.0 * gap * closed) << trial;
  }
}
