// Part loading: import, weld, repair, orient and analyse.
#include "pinch/geom/part.h"

#include <algorithm>

#include "pinch/core/error.h"
#include "pinch/geom/weld.h"
#include "pinch/io/sha256.h"

namespace pinch::geom {

namespace {
// a closed mesh wound inwards (negative volume) is turned outwards
void orient_outwards(core::Mesh& mesh, MeshReport& report) {
  if (!report.inside_out) return;
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  report = analyse_mesh(mesh);
  report.warnings.insert(report.warnings.begin(), "the mesh was inside out (negative volume); its winding was flipped");
}
}  // namespace

Part make_part(core::Mesh mesh, std::string name, const RepairOptions& repair) {
  Part p;
  p.file = std::move(name);
  WeldResult w = weld(mesh);
  if (w.mesh.triangles.empty())
    throw core::InputError(p.file, "mesh", "no triangles with area" +
                                               (w.degenerate_triangles ? " (all " + std::to_string(w.degenerate_triangles) +
                                                                             " were degenerate)" : std::string()));
  RepairResult r = repair_mesh(w.mesh, repair);
  r.report.merged_vertices += w.merged_vertices;
  r.report.degenerate_faces += w.degenerate_triangles;
  r.report.duplicate_faces += w.duplicate_triangles;
  p.mesh = std::move(r.surface);
  p.wrap = std::move(r.solid);
  p.repair = r.report;
  p.report = analyse_mesh(p.mesh);
  orient_outwards(p.mesh, p.report);
  if (p.repair.wrapped) {
    // mass properties from the closed wrap; the torque scale still from the real surface, where contacts are
    MeshReport solid = analyse_mesh(p.wrap);
    orient_outwards(p.wrap, solid);
    p.report.volume = solid.volume;
    p.report.centre_of_mass = solid.centre_of_mass;
    p.report.mass_method = "solid (alpha wrap)";
    p.report.max_radius = 0.0;
    for (const auto& v : p.mesh.vertices) p.report.max_radius = std::max(p.report.max_radius, (v - solid.centre_of_mass).norm());
    // the open surface's own estimates are no longer the ones used
    std::erase_if(p.report.warnings, [](const std::string& s) {
      return s.rfind("open or non-manifold", 0) == 0 || s.rfind("the part has no volume", 0) == 0;
    });
    p.report.warnings.push_back("open or non-manifold surface after repair: " + std::to_string(p.report.boundary_edges) +
                                " boundary, " + std::to_string(p.report.non_manifold_edges) + " non-manifold edges");
  }
  for (const auto& line : p.repair.lines()) p.warnings.push_back("repair: " + line);
  p.warnings.insert(p.warnings.end(), p.report.warnings.begin(), p.report.warnings.end());
  return p;
}

Part load_part(const std::string& path, const LoadOptions& options) {
  io::ImportedMesh im = io::import_mesh(path, options.units, options.opening_mm);
  Part p = make_part(std::move(im.mesh), path, options.repair);
  p.sha256 = io::sha256_file(path);
  p.units = im.units;
  p.units_guessed = im.units_guessed;
  p.warnings.insert(p.warnings.begin(), im.warnings.begin(), im.warnings.end());
  return p;
}

Part load_part(const std::string& path, io::Units units) {
  LoadOptions o;
  o.units = units;
  return load_part(path, o);
}

}  // namespace pinch::geom
