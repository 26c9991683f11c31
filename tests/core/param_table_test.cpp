// The parameter table is the one source of limits: each row's default lies inside them, and the parameter file and
// the command line refuse exactly what lies outside.
#include <gtest/gtest.h>

#include <cmath>

#include "pinch/core/error.h"
#include "pinch/core/param_table.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
std::string params_with(const std::string& key, const std::string& value) {
  return R"({"format":"pinch-params","version":1,")" + key + "\":" + value + "}";
}
std::string error_of(const std::string& text) {
  try {
    io::parse_params(text, "p.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}
std::string number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

TEST(ParamTable, EveryDefaultLiesWithinItsLimits) {
  const core::Params d;
  for (const core::RealParam& r : core::kRealParams) {
    SCOPED_TRACE(r.key);
    EXPECT_FALSE(core::why_not(r, d.*r.field)) << d.*r.field;
    EXPECT_EQ(std::isnan(d.*r.field), r.derived) << "only derived parameters default to NaN";
    EXPECT_TRUE(core::why_not(r, NAN, false)) << "a command-line NaN is refused";
  }
  EXPECT_FALSE(core::why_not(core::kConeEdges, d.cone_edges));
  for (int n : d.rho) EXPECT_FALSE(core::why_not(core::kRho, n));
  EXPECT_TRUE(core::why_not(core::kRho, 4)) << "neighbourhood sizes are odd";
}

TEST(ParamTable, TheParameterFileTakesTheLimitsAndRefusesJustBeyondThem) {
  for (const core::RealParam& r : core::kRealParams) {
    SCOPED_TRACE(r.key);
    EXPECT_DOUBLE_EQ(io::parse_params(params_with(r.key, number(r.lo)), "p.json").*r.field, r.lo);
    EXPECT_DOUBLE_EQ(io::parse_params(params_with(r.key, number(r.hi)), "p.json").*r.field, r.hi);
    const double below = r.lo - std::max(1e-3, std::abs(r.lo) * 1e-3), above = r.hi * 1.001;
    EXPECT_EQ(error_of(params_with(r.key, number(below))).rfind(std::string("p.json: ") + r.key + ": value", 0), 0u);
    EXPECT_EQ(error_of(params_with(r.key, number(above))).rfind(std::string("p.json: ") + r.key + ": value", 0), 0u);
  }
  EXPECT_EQ(error_of(params_with("cone_edges", "65")), "p.json: cone_edges: value 65 outside [3, 64]");
  EXPECT_EQ(error_of(params_with("quality_method", "\"exact\"")), "p.json: quality_method: expected \"support\" or \"qhull\"");
  EXPECT_EQ(io::parse_params(params_with("quality_method", "\"qhull\""), "p.json").quality_method, core::QualityMethod::kQhull);
}

TEST(ParamTable, TheCommandLineRefusesWhatTheFileRefuses) {
  const std::string dir = test::temp_dir();
  const std::string base = test::pinch_binary() + " generate " + test::source_path("assets/parts/conrod/conrod.stl") +
                           " --units mm -s " + test::source_path("assets/parts/conrod/skeleton.json") + " -g " +
                           test::source_path("assets/grippers/parallel_jaw_50.json") + " -o " + dir + "/o.h5 ";
  // μ = 11 was taken on the command line and refused in files before the table
  for (const std::string args : {"--mu 11", "--alpha -1", "--delta-theta 4", "--radius 0"}) {
    SCOPED_TRACE(args);
    std::string out;
    EXPECT_NE(test::run(base + args, &out), 0);
    const std::string flag = args.substr(0, args.find(' '));
    EXPECT_NE(out.find(flag + ": must be a number from"), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  }
  std::string help;
  ASSERT_EQ(test::run(test::pinch_binary() + " generate --help", &help), 0);
  EXPECT_NE(help.find("Coulomb friction coefficient μ (default 0.5); 0 to 10"), std::string::npos) << help;
}
