// Every supported mesh format loads the same box; units convert; bad files give one clear error.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "pinch/core/error.h"
#include "pinch/geom/part.h"
#include "pinch/io/mesh_import.h"
#include "pinch/io/stl_writer.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// the unit box [0,s]^3 as 12 triangles, in several text formats
const int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
Eigen::Vector3d corner(int k, double s) { return {(k & 1) * s, ((k >> 1) & 1) * s, ((k >> 2) & 1) * s}; }

std::string obj(double s) {
  std::string o;
  for (int k = 0; k < 8; ++k) o += "v " + std::to_string(corner(k, s).x()) + " " + std::to_string(corner(k, s).y()) + " " + std::to_string(corner(k, s).z()) + "\n";
  for (const auto& q : kQuads) o += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + "\n";
  return o;
}
std::string off(double s) {
  std::string o = "OFF\n8 6 0\n";
  for (int k = 0; k < 8; ++k) o += std::to_string(corner(k, s).x()) + " " + std::to_string(corner(k, s).y()) + " " + std::to_string(corner(k, s).z()) + "\n";
  for (const auto& q : kQuads) o += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
  return o;
}
std::string ply(double s) {
  std::string o = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (int k = 0; k < 8; ++k) o += std::to_string(corner(k, s).x()) + " " + std::to_string(corner(k, s).y()) + " " + std::to_string(corner(k, s).z()) + "\n";
  for (const auto& q : kQuads) o += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
  return o;
}
std::string ascii_stl(double s) {
  std::string o = "solid box\n";
  for (const auto& q : kQuads)
    for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      o += "facet normal 0 0 0\nouter loop\n";
      for (int k : t) o += "vertex " + std::to_string(corner(k, s).x()) + " " + std::to_string(corner(k, s).y()) + " " + std::to_string(corner(k, s).z()) + "\n";
      o += "endloop\nendfacet\n";
    }
  return o + "endsolid box\n";
}
std::string dae(double s) {
  std::string pos, idx;
  for (int k = 0; k < 8; ++k) pos += std::to_string(corner(k, s).x()) + " " + std::to_string(corner(k, s).y()) + " " + std::to_string(corner(k, s).z()) + " ";
  for (const auto& q : kQuads) idx += std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[0]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + " ";
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
<library_geometries><geometry id="box" name="box"><mesh>
<source id="box-pos"><float_array id="box-pos-array" count="24">)" + pos + R"(</float_array>
<technique_common><accessor source="#box-pos-array" count="8" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
<triangles count="12"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>)" + idx + R"(</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>
)";
}

// the box as glTF 2.0 with its buffer beside it (`stem`.bin): 8 float corners, 36 uint32 indices
std::string gltf(const std::string& dir, const std::string& stem, double s) {
  std::string bin;
  for (int k = 0; k < 8; ++k)
    for (int a = 0; a < 3; ++a) {
      const float f = static_cast<float>(corner(k, s)[a]);
      bin.append(reinterpret_cast<const char*>(&f), 4);
    }
  for (const auto& q : kQuads)
    for (int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) {
      const std::uint32_t i = static_cast<std::uint32_t>(k);
      bin.append(reinterpret_cast<const char*>(&i), 4);
    }
  write(dir + "/" + stem + ".bin", bin);
  const std::string hi = std::to_string(s);
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
"buffers": [{"byteLength": 240, "uri": ")" + stem + R"(.bin"}],
"bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96}, {"buffer": 0, "byteOffset": 96, "byteLength": 144}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [)" + hi +
         ", " + hi + ", " + hi + R"(]},
{"bufferView": 1, "componentType": 5125, "count": 36, "type": "SCALAR"}]})";
}
}  // namespace

TEST(MeshImport, EveryFormatGivesTheSameClosedBox) {
  const std::string dir = test::temp_dir();
  const double s = 30.0;
  const std::vector<std::pair<std::string, std::string>> files = {
      {"box.obj", obj(s)}, {"box.off", off(s)}, {"box.ply", ply(s)}, {"box_ascii.stl", ascii_stl(s)}, {"box.dae", dae(s)}};
  for (const auto& [name, text] : files) write(dir + "/" + name, text);
  // an ASCII STL in upper case (DEFORM-3D's "SOLID ... FACET NORMAL"), with CRLF line ends, and one in mixed case
  std::string upper, mixed = ascii_stl(s);
  for (char c : ascii_stl(s)) {
    if (c == '\n') upper += '\r';
    upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  for (const char* word : {"facet", "vertex"})
    for (std::size_t at = mixed.find(word); at != std::string::npos; at = mixed.find(word, at + 1))
      mixed[at] = static_cast<char>(std::toupper(static_cast<unsigned char>(mixed[at])));  // "Facet", "Vertex"
  write(dir + "/box_upper.STL", upper);
  write(dir + "/box_mixed.stl", "Solid" + mixed.substr(5));
  io::write_stl(dir + "/box_binary.stl", test::box_mesh({15, 15, 15}, {30, 30, 30}), "binary box");
  // a binary STL whose 80-byte header begins with "solid", as some exporters write: still binary
  {
    std::ifstream in(dir + "/box_binary.stl", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.replace(0, 10, "solid BOX ");
    write(dir + "/box_binary_solid.stl", bytes);
  }
  for (const std::string name : {"box.obj", "box.off", "box.ply", "box_ascii.stl", "box.dae", "box_binary.stl", "box_upper.STL",
                                  "box_mixed.stl", "box_binary_solid.stl"}) {
    SCOPED_TRACE(name);
    const geom::Part p = geom::load_part(dir + "/" + name, io::Units::kMillimetre);
    EXPECT_TRUE(p.report.closed);
    EXPECT_EQ(p.report.shells, 1);
    EXPECT_EQ(p.report.triangles, 12);
    // assimp may apply the DAE's own unit and up axis; volume and size do not depend on either
    EXPECT_NEAR(p.report.volume, s * s * s, 1e-3 * s * s * s);
    EXPECT_NEAR(p.report.bounds.size().maxCoeff(), s, 1e-3 * s);
  }
}

// An STL repeats every corner; the weld joins them all (assimp's own join is skipped there, a scan's seconds) and
// gives the very mesh, vertex order included, that the indexed OBJ of the same box gives.
TEST(MeshImport, AnStlsRepeatedCornersWeldToTheIndexedFilesMesh) {
  const std::string dir = test::temp_dir();
  write(dir + "/box.obj", obj(30.0));
  write(dir + "/box.stl", ascii_stl(30.0));
  const geom::Part indexed = geom::load_part(dir + "/box.obj", io::Units::kMillimetre);
  const geom::Part stl = geom::load_part(dir + "/box.stl", io::Units::kMillimetre);
  EXPECT_EQ(stl.repair.merged_vertices, 36 - 8);  // every corner past a vertex's first is counted
  ASSERT_EQ(stl.mesh.vertices.size(), 8u);
  ASSERT_EQ(stl.mesh.triangles.size(), indexed.mesh.triangles.size());
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(stl.mesh.vertices[k], indexed.mesh.vertices[k]) << k;
  for (std::size_t k = 0; k < stl.mesh.triangles.size(); ++k) EXPECT_EQ(stl.mesh.triangles[k], indexed.mesh.triangles[k]) << k;
}

TEST(MeshImport, UnitsAreConvertedAndGuessed) {
  const std::string dir = test::temp_dir();
  write(dir + "/m.obj", obj(0.03));  // a 30 mm box written in metres
  write(dir + "/in.obj", obj(1.5));  // 1.5 inch
  const auto m = io::import_mesh(dir + "/m.obj", io::Units::kAuto);
  EXPECT_EQ(m.units, io::Units::kMetre);
  EXPECT_TRUE(m.units_guessed);
  EXPECT_NEAR(core::bounds(m.mesh).size().x(), 30.0, 1e-4);  // assimp reads float32
  EXPECT_NE(m.warnings.back().find("guessed as m"), std::string::npos);
  const auto in = io::import_mesh(dir + "/in.obj", io::Units::kAuto);
  EXPECT_EQ(in.units, io::Units::kInch);
  EXPECT_NEAR(core::bounds(in.mesh).size().x(), 38.1, 1e-4);
  const auto forced = io::import_mesh(dir + "/in.obj", io::Units::kMillimetre);
  EXPECT_NEAR(core::bounds(forced.mesh).size().x(), 1.5, 1e-6);
  EXPECT_THROW(io::parse_units("cm"), core::InputError);
}

// glTF's unit is the metre by its specification: a 5 m box stays 5 m (a guess would call it 5 inches), and
// --units is refused with a warning, as for COLLADA
TEST(MeshImport, GltfIsReadInMetresWithoutAGuess) {
  const std::string dir = test::temp_dir();
  write(dir + "/box.gltf", gltf(dir, "box", 0.03));
  write(dir + "/big.gltf", gltf(dir, "big", 5.0));
  const auto box = io::import_mesh(dir + "/box.gltf", io::Units::kAuto);
  EXPECT_EQ(box.units, io::Units::kMetre);
  EXPECT_FALSE(box.units_guessed);
  EXPECT_NEAR(core::bounds(box.mesh).size().x(), 30.0, 1e-4);
  EXPECT_EQ(box.mesh.triangles.size(), 12u);
  const auto big = io::import_mesh(dir + "/big.gltf", io::Units::kAuto);
  EXPECT_NEAR(core::bounds(big.mesh).size().x(), 5000.0, 1e-3);
  const auto forced = io::import_mesh(dir + "/box.gltf", io::Units::kInch);
  EXPECT_EQ(forced.units, io::Units::kMetre);
  ASSERT_FALSE(forced.warnings.empty());
  EXPECT_NE(forced.warnings.front().find("ignored: glTF files declare their own unit"), std::string::npos);
}

TEST(MeshImport, BadFilesGiveAnErrorNamingTheFile) {
  const std::string dir = test::temp_dir();
  write(dir + "/empty.stl", "");
  write(dir + "/garbage.stl", std::string("\x01\x02\x03garbage\xff\xfe", 12));
  std::string truncated = ascii_stl(10.0);
  write(dir + "/truncated.obj", obj(10.0).substr(0, 20) + "\nf 1 2 99\n");
  write(dir + "/nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const std::string name : {"missing.stl", "empty.stl", "garbage.stl", "truncated.obj", "nan.obj"}) {
    SCOPED_TRACE(name);
    try {
      io::import_mesh(dir + "/" + name, io::Units::kMillimetre);
      ADD_FAILURE() << "no error";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
  }
}

// A part exported far from the origin is rounded to the 32-bit floats' step there: a 40 mm box at 1e9 mm comes in
// 64 mm across and is told so; at 1e5 mm (a step of 0.008 mm) it is not
// where assimp's own words mislead, the reason is a user's: a STEP file (which assimp's IFC reader claims), a glTF
// cut short ("no suitable reader" for a format it reads), a format no reader knows
TEST(MeshImport, AnUnreadableFileIsToldWhatKindOfProblemItHas) {
  const std::string dir = test::temp_dir();
  write(dir + "/part.step", "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n");
  write(dir + "/cut.gltf", gltf(dir, "cut", 0.03).substr(0, 120));
  write(dir + "/cut.3mf", std::string("PK\x03\x04", 4) + std::string(40, 'x'));
  write(dir + "/part.xyz123", "0 0 0\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"part.step", "a STEP or IGES CAD file, not a mesh"},
      {"cut.gltf", "not a readable .gltf file: cut short or broken"},
      {"cut.3mf", "not a readable .3mf file: cut short or broken"},
      {"part.xyz123", "no mesh reader for .xyz123 files"}};
  for (const auto& [name, reason] : cases) {
    SCOPED_TRACE(name);
    try {
      io::import_mesh(dir + "/" + name, io::Units::kMillimetre);
      ADD_FAILURE() << "no error";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir + "/" + name + ": mesh: " + reason), std::string::npos) << e.what();
    }
  }
}

TEST(MeshImport, APartFarFromTheOriginIsToldItsFloatStep) {
  const std::string dir = test::temp_dir();
  const auto shifted = [](double offset) {
    std::string o;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c = corner(k, 40.0) + Eigen::Vector3d::Constant(offset);
      o += "v " + std::to_string(c.x()) + " " + std::to_string(c.y()) + " " + std::to_string(c.z()) + "\n";
    }
    for (const auto& q : kQuads) o += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + "\n";
    return o;
  };
  write(dir + "/far.obj", shifted(1e9));
  write(dir + "/near.obj", shifted(1e5));
  const auto far = io::import_mesh(dir + "/far.obj", io::Units::kMillimetre);
  EXPECT_DOUBLE_EQ(core::bounds(far.mesh).size().x(), 64.0);  // 2^6: the floats' step at 1e9
  ASSERT_EQ(far.warnings.size(), 1u);
  EXPECT_NE(far.warnings[0].find("32-bit floats are 64 mm apart"), std::string::npos) << far.warnings[0];
  const auto near = io::import_mesh(dir + "/near.obj", io::Units::kMillimetre);
  EXPECT_NEAR(core::bounds(near.mesh).size().x(), 40.0, 1e-2);
  EXPECT_TRUE(near.warnings.empty()) << near.warnings[0];
}

// A point cloud (vertex-only PLY) or a wire frame (OBJ lines) is named for what it is, not by assimp's "No meshes
// remaining"; a single triangle beside the same points is a mesh
TEST(MeshImport, APointCloudOrAWireFrameIsRefusedAsNoSurface) {
  const std::string dir = test::temp_dir();
  const std::string points = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  write(dir + "/cloud.ply", points + "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  write(dir + "/wire.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n");
  for (const std::string name : {"cloud.ply", "wire.obj"}) {
    SCOPED_TRACE(name);
    try {
      io::import_mesh(dir + "/" + name, io::Units::kMillimetre);
      ADD_FAILURE() << "no error";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), dir + "/" + name);
      EXPECT_EQ(e.field(), "faces");
      EXPECT_NE(std::string(e.what()).find("only points or lines"), std::string::npos) << e.what();
    }
  }
  write(dir + "/one.ply", points + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(io::import_mesh(dir + "/one.ply", io::Units::kMillimetre).mesh.triangles.size(), 1u);
}

TEST(MeshImport, ACrashInsideAssimpIsARefusalAndTheProgramGoesOn) {
  // assimp 5.2.5's OFF reader dies with a SEGV on this file (found by fuzz_mesh); it reads in a child process
  const std::string path = test::source_path("tests/data/bad/mesh/off_assimp_segv.off");
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      io::import_mesh(path, io::Units::kMillimetre);
      ADD_FAILURE() << "no error";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.field(), "mesh");
      EXPECT_NE(std::string(e.what()).find("the importer (assimp) crashed"), std::string::npos) << e.what();
    }
  }
  // and a good file still reads afterwards, in full
  const auto conrod = io::import_mesh(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  EXPECT_EQ(conrod.mesh.triangles.size(), 2772u);
}

TEST(MeshImport, AnObjWithAMaterialLibraryReadsThroughAPathWithDotDot) {
  // assimp's OBJ reader failed ("File read error") on such a path when the file names a material library
  const std::string dir = test::temp_dir();
  std::filesystem::create_directories(dir + "/sub");
  std::ofstream(dir + "/sub/tetra.obj") << "mtllib not_there.mtl\nv 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\n"
                                           "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const auto direct = io::import_mesh(dir + "/sub/tetra.obj", io::Units::kMillimetre);
  const auto dotted = io::import_mesh(dir + "/sub/../sub/tetra.obj", io::Units::kMillimetre);
  EXPECT_EQ(direct.mesh.triangles.size(), 4u);
  EXPECT_EQ(dotted.mesh.triangles.size(), 4u);
  EXPECT_EQ(dotted.mesh.vertices, direct.mesh.vertices);
}
