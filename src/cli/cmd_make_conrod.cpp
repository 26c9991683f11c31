// pinch make-conrod: rebuilds the bundled con-rod (ideal and scanned meshes, skeleton, nominal grasps).
#include <filesystem>
#include <iostream>

#include "pinch/geom/conrod.h"
#include "pinch/geom/part.h"
#include "pinch/geom/weld.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/sha256.h"
#include "pinch/io/stl_writer.h"
#include "verbs.h"

namespace pinch::cli {

void add_make_conrod(CLI::App& app) {
  struct Opts { std::string dir = "assets/parts/conrod"; double spacing = 1.5, noise = 0.15; unsigned seed = 7; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("make-conrod", "Generate the project's con-rod: conrod.stl, conrod_scan.stl, skeleton.json, nominal.json");
  sub->add_option("--output-dir,-o", o->dir, "folder to write into")->capture_default_str();
  sub->add_option("--spacing", o->spacing, "meshing grid spacing, mm")->check(CLI::Range(0.2, 5.0))->capture_default_str();
  sub->add_option("--noise", o->noise, "scan noise amplitude, mm")->check(CLI::Range(0.0, 2.0))->capture_default_str();
  sub->add_option("--seed", o->seed, "scan noise seed")->capture_default_str();
  sub->callback([o] {
    namespace fs = std::filesystem;
    fs::create_directories(o->dir);
    geom::ConrodSpec spec;
    spec.mesh_spacing = o->spacing;
    geom::ScanEffects scan;
    scan.noise_amplitude = o->noise;
    scan.seed = o->seed;
    const std::string ideal = (fs::path(o->dir) / "conrod.stl").string();
    const std::string scanned = (fs::path(o->dir) / "conrod_scan.stl").string();
    // welding drops the few sliver triangles that corefinement leaves
    io::write_stl(ideal, geom::weld(geom::make_conrod_mesh(spec)).mesh, "pinch con-rod (ideal), mm, part frame: bore axis z, rod axis y");
    io::write_stl(scanned, geom::make_scanned_conrod_mesh(spec, scan), "pinch con-rod (scan-like), mm, part frame as conrod.stl");
    core::Skeleton skel = geom::conrod_skeleton(spec);
    skel.part_file = "conrod.stl";
    skel.part_sha256 = io::sha256_file(ideal);
    io::write_skeleton((fs::path(o->dir) / "skeleton.json").string(), skel);
    std::vector<io::NominalGraspEntry> nominal;
    for (const auto& g : geom::conrod_nominal_grasps(spec)) nominal.push_back({g.name, g.point, g.approach, g.pinch});
    io::write_nominal_grasps((fs::path(o->dir) / "nominal.json").string(), nominal, "conrod.stl");
    for (const auto& f : {ideal, scanned}) {
      const geom::Part p = geom::load_part(f, io::Units::kMillimetre);
      std::printf("%-40s %7d triangles, %s, volume %.0f mm^3\n", f.c_str(), p.report.triangles,
                  p.report.closed ? "closed" : "OPEN", p.report.volume);
    }
  });
}

}  // namespace pinch::cli
