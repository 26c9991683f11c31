// pinch suggest-skeleton: a starting skeleton from CGAL's mean-curvature-flow curve skeleton, to edit in the studio.
#include <iostream>

#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/io/json_files.h"
#include "part_args.h"
#include "verbs.h"

namespace pinch::cli {

void add_suggest_skeleton(CLI::App& app) {
  struct Opts { std::string part, out; PartArgs part_args; geom::SuggestOptions suggest; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("suggest-skeleton",
                                     "Suggest a skeleton for a closed part (mean-curvature flow, straightened)");
  sub->add_option("part", o->part, "mesh file (STL, OBJ, PLY, OFF, DAE, glTF)")->required();
  add_part_args(sub, o->part_args);
  sub->add_option("-o,--output", o->out, "skeleton JSON to write")->required();
  sub->add_option("--tolerance", o->suggest.tolerance,
                  "mm a straight segment may stray from the curve skeleton (0: half the median local radius)")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_option("--delta-d", o->suggest.delta_d,
                  "mm; the delta_d generation will use: a compact part's axis is a whole number of steps")
      ->check(CLI::Range(0.01, 1e4))
      ->capture_default_str();
  sub->add_option("--opening", o->suggest.opening_mm,
                  "mm; the gripper's opening: a part no larger fits between the fingers and gets a principal axis")
      ->check(CLI::Range(0.0, 1e5))
      ->capture_default_str();
  sub->add_option("--triangles", o->suggest.triangles, "remesh to about this many triangles first")
      ->check(CLI::Range(100, 10'000'000))
      ->capture_default_str();
  sub->callback([o] {
    const geom::Part p = o->part_args.load(o->part);
    for (const auto& w : p.warnings) std::cerr << "pinch: warning: " << p.file << ": " << w << "\n";
    const geom::SkeletonSuggestion s = geom::suggest_skeleton(p, o->suggest);
    for (const auto& w : s.warnings) std::cerr << "pinch: warning: " << o->out << ": " << w << "\n";
    io::write_skeleton(o->out, s.skeleton);
    std::printf("suggested %zu nodes, %zu segments, %.1f mm in all", s.skeleton.nodes.size(), s.skeleton.segments.size(),
                s.skeleton.total_length());
    if (s.method == "principal axis") std::printf("\n");
    else std::printf(" (tolerance %.2f mm, median radius %.2f mm)\n", s.tolerance, s.median_radius);
    if (s.method == "principal axis")
      std::printf("along a principal axis through the centre of mass; wrote %s\n", o->out.c_str());
    else
      std::printf("from a curve skeleton of %d vertices on %d triangles; %d corner spur%s pruned, %d straight-run node%s "
                  "merged; wrote %s\n", s.curve_vertices, s.remeshed_to, s.pruned_branches, s.pruned_branches == 1 ? "" : "s",
                  s.merged_nodes, s.merged_nodes == 1 ? "" : "s", o->out.c_str());
  });
}

}  // namespace pinch::cli
