// The epsilon quality: closed-form hulls, two-finger special cases, invariances, monotonicity in μ, an independent
// support-function estimate, and agreement of the exact support method with the qhull reference.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <random>

#include "pinch/grasp/quality.h"

#include "support/test_paths.h"

using namespace pinch;
using grasp::Wrench;

namespace {
std::vector<Wrench> cross_polytope(const Wrench& shift) {
  std::vector<Wrench> w;
  for (int k = 0; k < 6; ++k)
    for (double s : {1.0, -1.0}) w.push_back(s * Wrench::Unit(k) + shift);
  return w;
}

// a cube of side 2a gripped on its +-x faces with contacts at the four corners of a square of half-size b
std::vector<core::Contact> cube_grasp(double a, double b) {
  std::vector<core::Contact> c;
  for (double y : {-b, b})
    for (double z : {-b, b}) {
      c.push_back({{-a, y, z}, {1, 0, 0}, 1});
      c.push_back({{a, y, z}, {-1, 0, 0}, 2});
    }
  return c;
}

double both(const std::vector<Wrench>& w) {
  const auto a = grasp::epsilon_qhull(w), b = grasp::epsilon_support(w);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_NEAR(a.q, b.q, 1e-9 * std::max(1.0, a.q));
  return a.q;
}

// min over unit u of max_i u.w_i, by random directions then random-restart hill climbing: an upper bound of q that
// converges to it from above, computed without any hull
double support_estimate(const std::vector<Wrench>& w, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  auto h = [&](const Wrench& u) {
    double m = -1e300;
    for (const auto& x : w) m = std::max(m, u.dot(x));
    return m;
  };
  std::vector<std::pair<double, Wrench>> starts;
  for (int i = 0; i < 20000; ++i) {
    Wrench u;
    for (int k = 0; k < 6; ++k) u[k] = n(rng);
    u.normalize();
    starts.emplace_back(h(u), u);
  }
  std::partial_sort(starts.begin(), starts.begin() + 10, starts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double overall = starts[0].first;
  for (int s = 0; s < 10; ++s) {  // random-direction descent from the ten best samples
    auto [hb, best] = starts[s];
    for (double step = 0.2; step > 1e-6; step *= 0.8)
      for (int i = 0; i < 400; ++i) {
        Wrench u = best;
        for (int k = 0; k < 6; ++k) u[k] += step * n(rng);
        u.normalize();
        const double v = h(u);
        if (v < hb) { hb = v; best = u; }
      }
    overall = std::min(overall, hb);
  }
  return overall;
}
}  // namespace

TEST(Quality, ClosedFormHulls) {
  // cross-polytope: facets (±1,...,±1)/√6 at 1/√6; shifted by c the nearest is at (1 - Σ|c_k|)/√6
  EXPECT_NEAR(both(cross_polytope(Wrench::Zero())), 1.0 / std::sqrt(6.0), 1e-12);
  Wrench c;
  c << 0.1, -0.05, 0.02, 0.0, 0.03, -0.01;
  EXPECT_NEAR(both(cross_polytope(c)), (1.0 - c.cwiseAbs().sum()) / std::sqrt(6.0), 1e-12);
  // the hypercube [-1, 1]^6: q = 1
  std::vector<Wrench> cube;
  for (int m = 0; m < 64; ++m) {
    Wrench w;
    for (int k = 0; k < 6; ++k) w[k] = (m >> k) & 1 ? 1.0 : -1.0;
    cube.push_back(w);
  }
  EXPECT_NEAR(both(cube), 1.0, 1e-12);
  // shifted past a facet: the origin is outside
  EXPECT_EQ(grasp::epsilon_support(cross_polytope(Wrench::Constant(0.3))).reason, grasp::QualityReason::kOriginOutside);
  EXPECT_EQ(grasp::epsilon_qhull(cross_polytope(Wrench::Constant(0.3))).reason, grasp::QualityReason::kOriginOutside);
}

TEST(Quality, TwoFingerSpecialCases) {
  grasp::QualityModel m;
  m.torque_scale = 20.0;
  // frictionless: forces only along the pinch axis can never resist everything
  m.mu = 0.0;
  const auto c = cube_grasp(10, 5);
  auto frictionless = grasp::epsilon_support(grasp::contact_wrenches(c.data(), c.size(), m));
  EXPECT_EQ(frictionless.q, 0.0);
  EXPECT_NE(frictionless.reason, grasp::QualityReason::kStable);
  EXPECT_EQ(grasp::epsilon_qhull(grasp::contact_wrenches(c.data(), c.size(), m)).q, 0.0);
  // one point per finger: the wrenches are flat (no torque about the line through the points)
  m.mu = 0.5;
  const std::vector<core::Contact> two = {{{-10, 0, 0}, {1, 0, 0}, 1}, {{10, 0, 0}, {-1, 0, 0}, 2}};
  EXPECT_EQ(grasp::epsilon_support(grasp::contact_wrenches(two.data(), 2, m)).reason, grasp::QualityReason::kFlatHull);
  EXPECT_EQ(grasp::epsilon_qhull(grasp::contact_wrenches(two.data(), 2, m)).reason, grasp::QualityReason::kFlatHull);
  // a face of contacts on each side with friction: force closure
  EXPECT_GT(both(grasp::contact_wrenches(c.data(), c.size(), m)), 0.0);
}

TEST(Quality, NonDecreasingInFriction) {
  grasp::QualityModel m;
  m.torque_scale = 20.0;
  const auto c = cube_grasp(10, 5);
  double last = 0.0;
  for (double mu = 0.05; mu <= 1.5; mu += 0.05) {
    m.mu = mu;
    const double q = both(grasp::contact_wrenches(c.data(), c.size(), m));
    EXPECT_GE(q, last - 1e-12) << "mu " << mu;
    last = q;
  }
  EXPECT_GT(last, 0.0);
}

TEST(Quality, InvariantUnderRigidMotions) {
  grasp::QualityModel m;
  m.torque_scale = 20.0;
  m.centre_of_mass = Eigen::Vector3d(1, -2, 0.5);
  m.tangent_reference = Eigen::Vector3d(0.2, 0.1, 1.0);  // as the approach direction does in scoring
  std::vector<core::Contact> c = cube_grasp(10, 5);
  c.push_back({{-10, 3, -1}, {1, 0, 0}, 1});
  const double q0 = both(grasp::contact_wrenches(c.data(), c.size(), m));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond rot = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d t(50 * u(rng), 50 * u(rng), 50 * u(rng));
    auto moved = c;
    for (auto& k : moved) {
      k.point = rot * k.point + t;
      k.normal = rot * k.normal;
    }
    grasp::QualityModel mm = m;
    mm.centre_of_mass = rot * m.centre_of_mass + t;
    mm.tangent_reference = rot * m.tangent_reference;
    EXPECT_NEAR(both(grasp::contact_wrenches(moved.data(), moved.size(), mm)), q0, 1e-9 * q0);
  }
}

TEST(Quality, SupportFunctionEstimateConvergesFromAbove) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Wrench> w(40);
    for (auto& x : w)
      for (int k = 0; k < 6; ++k) x[k] = n(rng);
    const auto q = grasp::epsilon_support(w);
    if (q.reason != grasp::QualityReason::kStable) continue;
    const double upper = support_estimate(w, rng);
    EXPECT_GE(upper, q.q * (1 - 1e-9));
    EXPECT_LT(upper, q.q * 1.01) << "the hull-free estimate should come within 1% from above";
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST(Quality, SupportMethodAgreesWithQhullOnTenThousandRandomSets) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_int_distribution<int> size(7, 60);
  int stable = 0, outside = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    std::vector<Wrench> w(size(rng));
    Wrench shift;
    for (int k = 0; k < 6; ++k) shift[k] = 0.4 * n(rng);
    for (auto& x : w)
      for (int k = 0; k < 6; ++k) x[k] = n(rng) + shift[k];
    const auto a = grasp::epsilon_qhull(w), b = grasp::epsilon_support(w);
    ASSERT_EQ(a.reason, b.reason) << "trial " << trial << " q " << a.q << " " << b.q << " n " << w.size();
    ASSERT_NEAR(a.q, b.q, 1e-9 * std::max(a.q, 1e-300)) << "trial " << trial;
    stable += a.reason == grasp::QualityReason::kStable;
    outside += a.reason == grasp::QualityReason::kOriginOutside;
  }
  EXPECT_GT(stable, 1000);  // both kinds of set are well represented
  EXPECT_GT(outside, 1000);
}

std::vector<std::vector<Wrench>> read_sets(const std::string& file) {
  std::ifstream in(test::source_path("tests/data/epsilon/" + file));
  std::vector<std::vector<Wrench>> sets;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("set", 0) == 0) { sets.emplace_back(); continue; }
    std::istringstream row(line);
    Wrench w;
    for (int k = 0; k < 6; ++k) row >> w[k];
    sets.back().push_back(w);
  }
  return sets;
}

TEST(Quality, DegenerateSetsOfFlatFacesMostlyNeedNoQhull) {
  // wrench sets of the hammer's box faces (tests/data/epsilon/): coplanar contacts put the wrenches in common
  // hyperplanes, the expanding polytope's degenerate case. Put in general position, most no longer go to qhull, and
  // every one agrees with qhull to 1e-9.
  const auto sets = read_sets("hammer_degenerate_sets.txt");
  ASSERT_EQ(sets.size(), 20u);
  const std::size_t before = grasp::epsilon_support_counts().fallbacks;
  for (const auto& w : sets) both(w);
  EXPECT_LE(grasp::epsilon_support_counts().fallbacks - before, sets.size() / 4);
}

TEST(Quality, AFinelyFacetedRodsDegenerateSetsNeedNoQhull) {
  // a 6 mm rod's band contacts, 6 facets a finger: still degenerate moved by 1e-10 of their scale, each went to
  // qhull (a second apiece). Moved up to 100 times as far they no longer do, and ε moves by at most that much.
  const auto sets = read_sets("rod_degenerate_sets.txt");
  ASSERT_EQ(sets.size(), 3u);
  const std::size_t before = grasp::epsilon_support_counts().fallbacks;
  for (const auto& w : sets) {
    const auto a = grasp::epsilon_qhull(w), b = grasp::epsilon_support(w);
    ASSERT_EQ(a.reason, grasp::QualityReason::kStable);
    EXPECT_EQ(b.reason, a.reason);
    double scale = 0.0;
    for (const auto& x : w) scale = std::max(scale, x.norm());
    EXPECT_NEAR(b.q, a.q, 1e-8 * std::sqrt(6.0) / 2 * scale);  // the farthest move: 1e-8 of the scale per coordinate
  }
  EXPECT_EQ(grasp::epsilon_support_counts().fallbacks - before, 0u);
}
