// assimp-based mesh import with unit handling and finite-value checks.
#include "pinch/io/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <cctype>
#include <fstream>
#include <functional>

#include "pinch/core/error.h"

namespace pinch::io {

Units parse_units(const std::string& text, const std::string& field) {
  if (text == "mm") return Units::kMillimetre;
  if (text == "m") return Units::kMetre;
  if (text == "in") return Units::kInch;
  if (text == "auto") return Units::kAuto;
  throw core::InputError("", field, "unknown units '" + text + "' (expected mm, m, in or auto)");
}

const char* units_name(Units u) {
  switch (u) {
    case Units::kMillimetre: return "mm";
    case Units::kMetre: return "m";
    case Units::kInch: return "in";
    case Units::kAuto: return "auto";
  }
  return "?";
}

static double scale_of(Units u) {
  switch (u) {
    case Units::kMetre: return 1000.0;
    case Units::kInch: return 25.4;
    default: return 1.0;
  }
}

ImportedMesh import_mesh(const std::string& path, Units units) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw core::InputError(path, "", "no such file");
  if (fs::file_size(path, ec) == 0) throw core::InputError(path, "", "file is empty");

  // assimp's PLY reader never returns on a header without end_header (seen with a truncated file): check it first
  {
    std::ifstream f(path, std::ios::binary);
    std::string head(4096, '\0');
    f.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(f.gcount()));
    if (head.rfind("ply", 0) == 0 && head.find("end_header") == std::string::npos)
      throw core::InputError(path, "header", "a PLY header without end_header in its first 4 kB (truncated?)");
  }
  Assimp::Importer importer;
  // lines and points are removed rather than turned into degenerate triangles
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  // the part frame is the file's own axes: no Y-up rotation of COLLADA files
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // validation first: it turns a face with out-of-range indices (a truncated OFF, say) into an error, where the
  // later steps would abort the process
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "not a readable mesh";
    throw core::InputError(path, "mesh", why);
  }

  ImportedMesh out;
  core::Mesh& m = out.mesh;
  std::size_t dropped = 0;
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* am = scene->mMeshes[node->mMeshes[k]];
      const int base = static_cast<int>(m.vertices.size());
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        const aiVector3D p = T * am->mVertices[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw core::InputError(path, "vertices[" + std::to_string(v) + "]", "coordinate is NaN or infinite");
        m.vertices.emplace_back(p.x, p.y, p.z);
      }
      for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3) { ++dropped; continue; }
        m.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], T);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  if (dropped) out.warnings.push_back(std::to_string(dropped) + " non-triangle primitives (lines or points) ignored");
  if (m.triangles.empty()) throw core::InputError(path, "triangles", "the file holds no triangles");

  const double extent = core::bounds(m).size().maxCoeff();
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".dae") {
    // COLLADA declares its unit and assimp has already scaled the numbers to metres
    if (units != Units::kAuto && units != Units::kMetre)
      out.warnings.push_back(std::string("--units ") + units_name(units) + " ignored: COLLADA files declare their own unit");
    units = Units::kMetre;
  } else if (units == Units::kAuto) {
    units = extent < 1.0 ? Units::kMetre : extent < 20.0 ? Units::kInch : Units::kMillimetre;
    out.units_guessed = true;
    char buf[160];
    std::snprintf(buf, sizeof buf, "units guessed as %s from the largest extent %.4g (use --units to choose)",
                  units_name(units), extent);
    out.warnings.emplace_back(buf);
  }
  out.units = units;
  out.scale_to_mm = scale_of(units);
  for (auto& v : m.vertices) v *= out.scale_to_mm;
  return out;
}

}  // namespace pinch::io
