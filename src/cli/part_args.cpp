// The shared part options: one place for their names, help and limits.
#include "part_args.h"

#include <filesystem>

#include "pinch/core/error.h"
#include "progress.h"

namespace pinch::cli {

geom::LoadOptions PartArgs::options(double opening_mm) const {
  geom::LoadOptions o;
  o.units = io::parse_units(units);
  o.opening_mm = opening_mm;
  o.repair.repair = !no_repair;
  o.repair.wrap_alpha = wrap_alpha;
  o.repair.wrap_offset = wrap_offset;
  return o;
}

namespace {
geom::Part load_announced(const std::string& path, const geom::LoadOptions& o) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes >= kLargePartBytes)
    announce_step(path, "loading " + std::to_string(bytes >> 20) + " MB (import, weld, repair" +
                            (o.repair.count_self_intersections ? ", self-intersections" : "") + ")");
  return geom::load_part(path, o);
}
}  // namespace

geom::Part PartArgs::load(const std::string& path, double opening_mm) const { return load_announced(path, options(opening_mm)); }

geom::Part PartArgs::load_online(const std::string& path, double opening_mm) const {
  geom::LoadOptions o = options(opening_mm);
  o.repair.count_self_intersections = false;
  return load_announced(path, o);
}

geom::Part PartArgs::load_recorded(const std::string& path, const std::string& sha256, const std::string& recorder,
                                   const std::string& field, const std::string& kind, double opening_mm) const {
  geom::Part part = load_online(path, opening_mm);
  if (!sha256.empty() && part.sha256 != sha256)
    throw core::InputError(recorder, field, "the part file " + path + " changed since the " + kind + " was made");
  return part;
}

const geom::Part& announce_pile_model(const geom::Part& part) {
  if (part.mesh.triangles.size() >= kLargePartTriangles)
    announce_step(part.file, "the pile model of " + std::to_string(part.mesh.triangles.size()) +
                                 " triangles (convex pieces, the part's tree)");
  return part;
}

void add_part_args(CLI::App* sub, PartArgs& a) {
  sub->add_option("--units", a.units, "units of the part file: mm, m, in or auto (guessed from its size and the gripper)")
      ->capture_default_str();
  sub->add_flag("--no-repair", a.no_repair, "keep the file's triangles as they are (welded only): no repair, no wrap");
  sub->add_option("--wrap-alpha", a.wrap_alpha,
                  "mm; alpha of the wrap that stands in for an open mesh's solid (0: chosen from the part's size)")
      ->check(CLI::Range(0.0, 1e5));
  sub->add_option("--wrap-offset", a.wrap_offset, "mm; offset of that wrap from the surface (0: alpha / 30)")
      ->check(CLI::Range(0.0, 1e5));
}

}  // namespace pinch::cli
