// COLLADA 1.4.1 writer: one mesh, one node, the unit in the asset header.
#include "pinch/io/collada_writer.h"

#include <cstdio>

#include "pinch/core/atomic_file.h"

namespace pinch::io {

void write_collada(const std::string& path, const core::Mesh& mesh, const std::string& unit_name, double metres_per_unit) {
  std::string out;
  char buf[160];
  std::snprintf(buf, sizeof buf, "    <unit name=\"%s\" meter=\"%.10g\"/>\n", unit_name.c_str(), metres_per_unit);
  out += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "  <asset>\n    <contributor><authoring_tool>pinch make-test-parts</authoring_tool></contributor>\n";
  out += buf;
  out += "    <up_axis>Z_UP</up_axis>\n  </asset>\n"
         "  <library_geometries>\n    <geometry id=\"part\" name=\"part\">\n      <mesh>\n"
         "        <source id=\"part-positions\">\n";
  std::snprintf(buf, sizeof buf, "          <float_array id=\"part-positions-array\" count=\"%zu\">", 3 * mesh.vertices.size());
  out += buf;
  for (const auto& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g ", v.x(), v.y(), v.z());
    out += buf;
  }
  out += "</float_array>\n          <technique_common>\n";
  std::snprintf(buf, sizeof buf, "            <accessor source=\"#part-positions-array\" count=\"%zu\" stride=\"3\">\n",
                mesh.vertices.size());
  out += buf;
  out += "              <param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/>\n"
         "            </accessor>\n          </technique_common>\n        </source>\n"
         "        <vertices id=\"part-vertices\"><input semantic=\"POSITION\" source=\"#part-positions\"/></vertices>\n";
  std::snprintf(buf, sizeof buf, "        <triangles count=\"%zu\">\n", mesh.triangles.size());
  out += buf;
  out += "          <input semantic=\"VERTEX\" source=\"#part-vertices\" offset=\"0\"/>\n          <p>";
  for (const auto& t : mesh.triangles) {
    std::snprintf(buf, sizeof buf, "%d %d %d ", t[0], t[1], t[2]);
    out += buf;
  }
  out += "</p>\n        </triangles>\n      </mesh>\n    </geometry>\n  </library_geometries>\n"
         "  <library_visual_scenes>\n    <visual_scene id=\"scene\">\n"
         "      <node id=\"part-node\"><instance_geometry url=\"#part\"/></node>\n"
         "    </visual_scene>\n  </library_visual_scenes>\n"
         "  <scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
  core::write_file_atomically(path, out);
}

}  // namespace pinch::io
