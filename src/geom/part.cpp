// Part loading: import, weld, orient and analyse.
#include "pinch/geom/part.h"

#include "pinch/core/error.h"
#include "pinch/geom/weld.h"
#include "pinch/io/sha256.h"

namespace pinch::geom {

Part make_part(core::Mesh mesh, std::string name) {
  Part p;
  p.file = std::move(name);
  WeldResult w = weld(mesh);
  if (w.degenerate_triangles) p.warnings.push_back(std::to_string(w.degenerate_triangles) + " degenerate triangles dropped");
  if (w.duplicate_triangles) p.warnings.push_back(std::to_string(w.duplicate_triangles) + " duplicate triangles dropped");
  p.mesh = std::move(w.mesh);
  if (p.mesh.triangles.empty())
    throw core::InputError(p.file, "mesh", "no triangles with area" +
                                               (w.degenerate_triangles ? " (all " + std::to_string(w.degenerate_triangles) +
                                                                             " were degenerate)" : std::string()));
  p.report = analyse_mesh(p.mesh);
  if (p.report.inside_out) {
    for (auto& t : p.mesh.triangles) std::swap(t[1], t[2]);
    p.report = analyse_mesh(p.mesh);
    p.report.warnings.insert(p.report.warnings.begin(), "the mesh was inside out (negative volume); its winding was flipped");
  }
  p.warnings.insert(p.warnings.end(), p.report.warnings.begin(), p.report.warnings.end());
  return p;
}

Part load_part(const std::string& path, io::Units units) {
  io::ImportedMesh im = io::import_mesh(path, units);
  Part p = make_part(std::move(im.mesh), path);
  p.sha256 = io::sha256_file(path);
  p.units = im.units;
  p.units_guessed = im.units_guessed;
  p.warnings.insert(p.warnings.begin(), im.warnings.begin(), im.warnings.end());
  return p;
}

}  // namespace pinch::geom
