// JSON reader and writer of piles.
#include "pinch/io/pile_file.h"

#include "pinch/core/pile_params.h"

#include "pinch/io/json_fields.h"
#include "pinch/core/atomic_file.h"

namespace pinch::io {

void write_pile(const std::string& path, const core::Pile& p) {
  nlohmann::json j{{"format", "pinch-pile"}, {"version", 1}, {"units", "mm"},
                   {"frame", "world: z up, ground plane z = 0; pose = world_T_part"}, {"quaternion_order", "w x y z"},
                   {"part", {{"file", p.part_file}, {"sha256", p.part_sha256}}}, {"seed", p.spec.seed},
                   {"count", p.spec.count}, {"drop_radius", p.spec.drop_radius}, {"drop_clearance", p.spec.drop_clearance},
                   {"bin", {{"present", p.spec.walls.present}, {"half_width", p.spec.walls.half_width}, {"height", p.spec.walls.height}}},
                   {"penetration", {{"max_mm", p.max_penetration}, {"touching_pairs", p.touching_pairs}}},
                   {"simulation", {{"engine", "Bullet, convex hulls per 30 mm skeleton piece, 120 Hz, 32-direction hulls, separating-axis contacts with Gauss-map pruning"},
                                   {"method", "parts dropped one at a time; each settles, then is frozen"},
                                   {"redrops", p.redrops}}}};
  j["parts"] = nlohmann::json::array();
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    const Eigen::Quaterniond q(p.poses[i].linear());
    const Eigen::Vector3d t = p.poses[i].translation();
    j["parts"].push_back({{"order", i}, {"position", {t.x(), t.y(), t.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}});
  }
  core::write_file_atomically(path, j.dump(1) + "\n");
}

core::Pile read_pile(const std::string& path) {
  const nlohmann::json j = parse_json(core::read_file(path), path);
  JsonFields f(j, path);
  f.expect_header("pinch-pile");
  if (f.string_or("units", "mm") != "mm") f.fail("units", "only \"mm\" is supported");
  f.string_or("frame", "");
  if (f.string_or("quaternion_order", "w x y z") != "w x y z") f.fail("quaternion_order", "only \"w x y z\" is supported");
  core::Pile p;
  {
    JsonFields part(f.raw("part"), path, "part");
    p.part_file = part.string_or("file", "");
    p.part_sha256 = part.string_or("sha256", "");
    part.finish();
  }
  p.spec.seed = static_cast<unsigned>(f.integer("seed", 0, 4294967295L));
  p.spec.count = static_cast<int>(f.integer(core::kPileCount.key, core::kPileCount.lo, core::kPileCount.hi));
  for (const auto& r : core::kPileParams) p.spec.*r.field = f.number_or(r.key, p.spec.*r.field, r.lo, r.hi);
  if (f.has("bin")) {
    JsonFields b(f.raw("bin"), path, "bin");
    p.spec.walls.present = b.boolean_or("present", p.spec.walls.present);
    for (const auto& r : core::kBinParams) p.spec.walls.*r.field = b.number_or(r.key, p.spec.walls.*r.field, r.lo, r.hi);
    b.finish();
  }
  if (f.has("penetration")) {
    JsonFields pen(f.raw("penetration"), path, "penetration");
    p.max_penetration = pen.number_or("max_mm", 0.0, 0.0, 1e5);
    p.touching_pairs = static_cast<int>(pen.has("touching_pairs") ? pen.integer("touching_pairs", 0, 100000000) : 0);
    pen.finish();
  }
  if (f.has("simulation")) {
    JsonFields sim(f.raw("simulation"), path, "simulation");
    sim.string_or("engine", "");
    sim.string_or("method", "");
    p.redrops = static_cast<int>(sim.has("redrops") ? sim.integer("redrops", 0, 100000000) : 0);
    sim.finish();
  }
  const auto& parts = f.raw("parts");
  if (!parts.is_array() || static_cast<int>(parts.size()) != p.spec.count) f.fail("parts", "expected one entry per part (count)");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string prefix = "parts[" + std::to_string(i) + "]";
    JsonFields e(parts[i], path, prefix);
    if (e.integer("order", 0, 100000) != static_cast<long>(i)) e.fail("order", "parts must be listed in the order of addition");
    const Eigen::Vector3d t = vec3(e.raw("position"), path, e.name("position"));
    const Eigen::Matrix3d R = quaternion_wxyz(e, "quaternion_wxyz");
    e.finish();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = t;
    p.poses.push_back(T);
  }
  f.finish();
  return p;
}

}  // namespace pinch::io
