// Strict reading of one JSON object: typed fields, finite numbers, and an error for every unknown key.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "pinch/core/error.h"

namespace pinch::io {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string file, std::string prefix = "")
      : j_(j), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!j_.is_object()) fail("", "expected a JSON object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw core::InputError(file_, name(key), why);
  }
  std::string name(const std::string& key) const { return prefix_.empty() ? key : key.empty() ? prefix_ : prefix_ + "." + key; }
  bool has(const std::string& key) { seen_.insert(key); return j_.contains(key) && !j_.at(key).is_null(); }
  const nlohmann::json& raw(const std::string& key) {
    if (!has(key)) fail(key, "missing");
    return j_.at(key);
  }

  double number(const std::string& key, double lo, double hi) {
    const auto& v = raw(key);
    if (!v.is_number()) fail(key, "expected a number");
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) fail(key, "value " + std::to_string(x) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  double number_or(const std::string& key, double fallback, double lo, double hi) {
    return has(key) ? number(key, lo, hi) : fallback;
  }
  long integer(const std::string& key, long lo, long hi) {
    const auto& v = raw(key);
    if (!v.is_number_integer()) fail(key, "expected an integer");
    const long x = v.get<long>();
    if (x < lo || x > hi) fail(key, "value " + std::to_string(x) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  std::string string(const std::string& key) {
    const auto& v = raw(key);
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const std::string& key) {
    const auto& v = raw(key);
    if (!v.is_boolean()) fail(key, "expected true or false");
    return v.get<bool>();
  }
  bool boolean_or(const std::string& key, bool fallback) { return has(key) ? boolean(key) : fallback; }
  std::string string_or(const std::string& key, const std::string& fallback) { return has(key) ? string(key) : fallback; }
  void expect(const std::string& key, const std::string& value) {
    if (string(key) != value) fail(key, "expected \"" + value + "\"");
  }
  /// The header of every Pinch file: its format name and version 1.
  void expect_header(const std::string& format) {
    expect("format", format);
    integer("version", 1, 1);
  }
  /// The header of a part-frame file: its format name, version 1, units "mm" and frame "part" (both optional).
  void expect_part_frame_header(const std::string& format) {
    expect_header(format);
    if (string_or("units", "mm") != "mm") fail("units", "only \"mm\" is supported");
    if (string_or("frame", "part") != "part") fail("frame", "only \"part\" is supported");
  }
  /// Fails on any key that no accessor asked for: a typo must not be silently ignored.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) fail(it.key(), "unknown field");
  }

 private:
  const nlohmann::json& j_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
};

/// A length-3 array of finite numbers.
inline Eigen::Vector3d vec3(const nlohmann::json& v, const std::string& file, const std::string& field) {
  if (!v.is_array() || v.size() != 3) throw core::InputError(file, field, "expected [x, y, z]");
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number()) throw core::InputError(file, field, "expected numbers");
    out[k] = v[k].get<double>();
    if (!std::isfinite(out[k])) throw core::InputError(file, field, "NaN or infinite");
  }
  return out;
}

/// A unit quaternion given as [w, x, y, z] in field `key` of `f`, as a rotation. Throws InputError naming the field.
inline Eigen::Matrix3d quaternion_wxyz(JsonFields& f, const std::string& key) {
  const auto& q = f.raw(key);
  if (!q.is_array() || q.size() != 4) f.fail(key, "expected [w, x, y, z]");
  double v[4];
  for (int k = 0; k < 4; ++k) {
    if (!q[k].is_number()) f.fail(key, "expected numbers");
    v[k] = q[k].get<double>();
  }
  const Eigen::Quaterniond quat(v[0], v[1], v[2], v[3]);
  if (!std::isfinite(quat.norm()) || std::abs(quat.norm() - 1.0) > 1e-6) f.fail(key, "not a unit quaternion");
  return quat.normalized().toRotationMatrix();
}

/// Parses text as JSON, reporting the byte offset of a syntax error.
inline nlohmann::json parse_json(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw core::InputError(file, "", std::string("not valid JSON at byte ") + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {
    throw core::InputError(file, "", "a number is out of range (too large for a double)");
  }
}

}  // namespace pinch::io
