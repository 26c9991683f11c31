// pinch info: the mesh report of a part (units, topology, mass properties, radii).
#include <nlohmann/json.hpp>
#include <iostream>

#include "pinch/bin_picking/pieces_fit.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/geom/average_radius.h"
#include "pinch/geom/part.h"
#include "pinch/io/json_files.h"
#include "part_args.h"
#include "verbs.h"

namespace pinch::cli {

void add_info(CLI::App& app) {
  struct Opts { std::string part, skeleton; PartArgs part_args; bool json = false; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("info", "Report a part mesh: units, shells, closedness, volume, centre of mass, radii");
  sub->add_option("part", o->part, "mesh file (STL, OBJ, PLY, OFF, DAE, glTF)")->required();
  add_part_args(sub, o->part_args);
  sub->add_option("--skeleton", o->skeleton,
                  "also report R, the mean surface distance to this skeleton, and the convex pieces it gives the physics");
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->callback([o] {
    const geom::Part p = o->part_args.load(o->part);
    const auto& r = p.report;
    double R = -1.0;
    bin_picking::PiecesFit fit;
    if (!o->skeleton.empty()) {
      const core::Skeleton skeleton = io::read_skeleton(o->skeleton);
      R = geom::mean_surface_distance(p.mesh, skeleton);
      if (p.has_solid()) fit = bin_picking::fit_of_pieces(p.solid(), bin_picking::skeleton_convex_pieces(p.solid(), skeleton));
    }
    if (o->json) {
      nlohmann::json j{{"file", p.file}, {"sha256", p.sha256}, {"units", io::units_name(p.units)},
                       {"units_guessed", p.units_guessed}, {"vertices", r.vertices}, {"triangles", r.triangles},
                       {"shells", r.shells}, {"closed", r.closed}, {"boundary_edges", r.boundary_edges},
                       {"non_manifold_edges", r.non_manifold_edges}, {"inconsistent_edges", r.inconsistent_edges},
                       {"bbox_min_mm", {r.bounds.min.x(), r.bounds.min.y(), r.bounds.min.z()}},
                       {"bbox_max_mm", {r.bounds.max.x(), r.bounds.max.y(), r.bounds.max.z()}},
                       {"surface_area_mm2", r.surface_area}, {"volume_mm3", r.volume},
                       {"centre_of_mass_mm", {r.centre_of_mass.x(), r.centre_of_mass.y(), r.centre_of_mass.z()}},
                       {"mass_method", r.mass_method}, {"max_radius_mm", r.max_radius},
                       {"mean_radius_com_mm", r.mean_radius_com}, {"repair", nlohmann::json::parse(p.repair.to_json())},
                       {"warnings", p.warnings}};
      if (R >= 0) j["average_radius_skeleton_mm"] = R;
      if (fit.pieces > 0)
        j["convex_pieces"] = {{"count", fit.pieces}, {"hull_volume_mm3", fit.hull_volume}, {"deepest_outside_mm", fit.deepest_outside}};
      std::cout << j.dump(2) << "\n";
      return;
    }
    for (const auto& w : p.warnings)
      if (w.rfind("repair: ", 0) != 0) std::cerr << "pinch: warning: " << p.file << ": " << w << "\n";
    const auto s = r.bounds.size();
    std::printf("part            %s\n", p.file.c_str());
    std::printf("sha256          %s\n", p.sha256.c_str());
    std::printf("units           %s%s (all figures below in mm)\n", io::units_name(p.units), p.units_guessed ? " (guessed)" : "");
    std::printf("triangles       %d (%d vertices, %d shell%s)\n", r.triangles, r.vertices, r.shells, r.shells == 1 ? "" : "s");
    const auto lines = p.repair.lines();
    std::printf("welded          %d duplicate vertices merged\n", p.repair.merged_vertices);
    std::printf("repair          %s\n", !p.repair.enabled ? "off (--no-repair)" : lines.empty() ? "nothing to repair" : "");
    for (const auto& l : lines) std::printf("                %s\n", l.c_str());
    std::printf("closed          %s (%d boundary, %d non-manifold, %d inconsistent edges)\n", r.closed ? "yes" : "no",
                r.boundary_edges, r.non_manifold_edges, r.inconsistent_edges);
    std::printf("bounding box    %.3f x %.3f x %.3f  from (%.3f, %.3f, %.3f)\n", s.x(), s.y(), s.z(), r.bounds.min.x(),
                r.bounds.min.y(), r.bounds.min.z());
    std::printf("surface area    %.2f mm^2\n", r.surface_area);
    std::printf("volume          %.2f mm^3 (%s)\n", r.volume, r.mass_method.c_str());
    std::printf("centre of mass  (%.3f, %.3f, %.3f)\n", r.centre_of_mass.x(), r.centre_of_mass.y(), r.centre_of_mass.z());
    std::printf("max radius      %.3f mm (largest centre-of-mass to vertex distance)\n", r.max_radius);
    std::printf("mean radius     %.3f mm (surface to centre of mass)\n", r.mean_radius_com);
    if (R >= 0) std::printf("average radius  %.3f mm (surface to skeleton: the R of dtheta = dd / R)\n", R);
    if (fit.pieces > 0)
      std::printf("physics         %d convex pieces, hulls %.2f x the solid's volume, reaching up to %.1f mm outside it "
                  "(pads closing there close on air)\n", fit.pieces, fit.hull_volume / r.volume, fit.deepest_outside);
  });
}

}  // namespace pinch::cli
