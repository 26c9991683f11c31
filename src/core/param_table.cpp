// Checks and help text for the parameter table (param_table.h), and the quality method's names.
#include "pinch/core/param_table.h"

#include <cmath>

#include "pinch/core/short_number.h"

namespace pinch::core {

namespace {
std::string number(double v) { return short_number(v); }
}  // namespace

std::optional<std::string> why_not(const ParamInfo& p, double v, bool allow_derived) {
  if (p.derived && allow_derived && std::isnan(v)) return std::nullopt;
  if (v >= p.lo && v <= p.hi) return std::nullopt;  // false for NaN
  return "must be a number from " + number(p.lo) + " to " + number(p.hi) + (*p.unit ? std::string(" ") + p.unit : "");
}

std::optional<std::string> why_not(const IntParam& p, long v) {
  if (v >= p.lo && v <= p.hi && (!p.odd || v % 2 == 1)) return std::nullopt;
  return std::string("must be ") + (p.odd ? "an odd" : "an") + " integer from " + std::to_string(p.lo) + " to " +
         std::to_string(p.hi);
}

std::string help_with_default(const ParamInfo& p, double d) {
  const std::string unit = *p.unit ? std::string(" ") + p.unit : "";
  std::string h = std::string(p.help) + (unit.empty() ? "" : "," + unit);
  if (!std::isnan(d)) h += " (default " + number(d) + unit + ")";
  return h + "; " + number(p.lo) + " to " + number(p.hi);
}

const RealParam* find_real_param(std::string_view key) {
  for (const RealParam& p : kRealParams)
    if (key == p.key) return &p;
  return nullptr;
}

std::string_view to_string(QualityMethod m) { return m == QualityMethod::kQhull ? "qhull" : "support"; }

std::optional<QualityMethod> parse_quality_method(std::string_view name) {
  if (name == "support") return QualityMethod::kSupport;
  if (name == "qhull") return QualityMethod::kQhull;
  return std::nullopt;
}

}  // namespace pinch::core
