// pinch make-test-parts: the project's own messy corpus: the hex nut and messy variants of it and of the con-rod.
#include <filesystem>
#include <iostream>

#include "pinch/geom/conrod.h"
#include "pinch/geom/hard_parts.h"
#include "pinch/geom/hex_nut.h"
#include "pinch/geom/messy_variants.h"
#include "pinch/geom/weld.h"
#include "pinch/io/stl_writer.h"
#include "verbs.h"

namespace pinch::cli {

void add_make_test_parts(CLI::App& app) {
  struct Opts { std::string dir = "out/test-parts"; unsigned seed = 1; bool dense = false; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("make-test-parts",
                                     "Write the hex nut (M6, mm), messy variants of it and of the CAD con-rod, and the hard parts (STL, COLLADA)");
  sub->add_option("--output-dir,-o", o->dir, "folder to write into")->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the random damage")->capture_default_str();
  sub->add_flag("--dense", o->dense, "also the scan-like con-rod as a fine scanner exports it: 1.15 million triangles, 57 MB");
  sub->callback([o] {
    namespace fs = std::filesystem;
    fs::create_directories(o->dir);
    const std::string nut_file = (fs::path(o->dir) / "hex_nut.stl").string();
    io::write_stl(nut_file, geom::make_hex_nut_mesh(), "pinch hex nut M6, mm, bore axis z");
    std::printf("%-44s the clean hex nut, mm\n", nut_file.c_str());
    const std::pair<const char*, core::Mesh> clean[] = {{"hex_nut", geom::make_hex_nut_mesh()},
                                                        {"conrod", geom::weld(geom::make_conrod_mesh({})).mesh}};
    for (const auto& [part, mesh] : clean)
      for (const auto& v : geom::messy_variants(mesh, o->seed)) {
        const std::string f = (fs::path(o->dir) / (std::string(part) + "_" + v.name + ".stl")).string();
        io::write_stl(f, v.mesh, std::string("pinch ") + part + " " + v.name + ", " + v.units);
        std::printf("%-44s %s (%s)\n", f.c_str(), v.what.c_str(), v.units.c_str());
      }
    for (const auto& h : geom::hard_parts(clean[1].second, clean[0].second, o->seed)) {
      const std::string f = geom::write_hard_part(h, o->dir);
      std::printf("%-44s %s (%s)\n", f.c_str(), h.what.c_str(), h.units.c_str());
    }
    if (o->dense) {
      const std::string f = (fs::path(o->dir) / "conrod_scan_dense.stl").string();
      io::write_stl(f, geom::subdivided(geom::make_scanned_conrod_mesh({}, {}), 2), "pinch scan-like con-rod, each triangle cut in 16, mm");
      std::printf("%-44s %s (mm)\n", f.c_str(), "the scan-like con-rod, each triangle cut in sixteen: 1.15 million triangles");
    }
  });
}

}  // namespace pinch::cli
