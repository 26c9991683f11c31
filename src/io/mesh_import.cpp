// assimp-based mesh import with unit handling and finite-value checks.
#include "pinch/io/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <cctype>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <functional>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "child_process.h"
#include "pinch/core/error.h"
#include "pinch/core/short_number.h"

#if defined(PINCH_THREAD_SANITIZED)
#define PINCH_THREAD_SANITIZED_BUILD 1
#else
#define PINCH_THREAD_SANITIZED_BUILD 0
#endif
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
#define PINCH_SANITIZED_BUILD 1
#else
#define PINCH_SANITIZED_BUILD 0
#endif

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

double scale_of(Units u) {
  switch (u) {
    case Units::kMetre: return 1000.0;
    case Units::kInch: return 25.4;
    default: return 1.0;
  }
}

namespace {
// `text` in lower case, byte by byte (file extensions, magic words, STL keywords)
std::string lower_case(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The PLY header grammar: "ply", "format ascii|binary_little_endian|binary_big_endian 1.0", then comment, obj_info,
// "element NAME COUNT", "property TYPE NAME" and "property list TYPE TYPE NAME" lines, and "end_header". A vertex
// element with x, y and z comes first; counts are bounded by the file size.
void check_ply_header(const std::string& path, const std::string& head, std::uintmax_t size) {
  const std::size_t end = head.find("\nend_header");
  if (end == std::string::npos) throw core::InputError(path, "header", "a PLY header without end_header in its first 64 kB");
  static const char* const kTypes[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8",
                                       "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  auto is_type = [](const std::string& t) { return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes); };
  std::istringstream in(head.substr(0, end));
  std::string line;
  int number = 0, elements = 0;
  bool vertex = false, x = false, y = false, z = false;
  std::string element;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string w, a, b, c, extra;
    words >> w;
    auto fail = [&](const std::string& why) {
      throw core::InputError(path, "header line " + std::to_string(number), why + ": \"" + line.substr(0, 60) + "\"");
    };
    if (number == 1) {
      if (line != "ply") fail("expected ply (lower case)");
    } else if (number == 2) {
      words >> a >> b;
      if (w != "format" || (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian") || b != "1.0")
        fail("expected format ascii|binary_little_endian|binary_big_endian 1.0");
    } else if (w == "comment" || w == "obj_info") {
    } else if (w == "element") {
      long long count = -1;
      if (!(words >> element >> count) || count < 0 || (words >> extra)) fail("expected element NAME COUNT");
      if (static_cast<unsigned long long>(count) > size) fail("more elements than the file has bytes");
      if (++elements == 1) vertex = element == "vertex";
    } else if (w == "property") {
      if (elements == 0) fail("a property before any element");
      if (!(words >> a >> b)) fail("expected property TYPE NAME");
      if (a == "list") {
        std::string name;
        if (!(words >> c >> name) || !is_type(b) || !is_type(c) || (words >> extra)) fail("expected property list TYPE TYPE NAME");
      } else {
        if (!is_type(a) || (words >> extra)) fail("expected property TYPE NAME");
        if (elements == 1) x |= b == "x", y |= b == "y", z |= b == "z";
      }
    } else {
      fail("not a PLY header line");
    }
  }
  if (!vertex || !(x && y && z)) throw core::InputError(path, "header", "a PLY file whose first element is not vertex with x, y, z");
}
}  // namespace

namespace {
// the mesh as the file holds it (node transforms applied, not yet scaled to mm) and the primitives dropped
struct RawMesh {
  core::Mesh mesh;
  std::uint64_t dropped = 0;
};

// An ASCII STL's text in lower case when any of it is upper case, else nullopt. STL's keywords are lower case, and
// assimp's reader takes no other, but exporters write "SOLID ... FACET NORMAL ... VERTEX" (DEFORM-3D) or "Solid"
// (Unity): lower-casing changes only the keywords, the solid's name and exponents' E, none of which Pinch keeps.
std::optional<std::string> lowered_ascii_stl(const std::string& path) {
  if (lower_case(std::filesystem::path(path).extension().string()) != ".stl") return std::nullopt;
  // the file's head decides, so that a binary STL (a scan's hundreds of megabytes) is not read here as well
  std::ifstream f(path, std::ios::binary);
  std::string text(4096, '\0');
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(f.gcount()));
  const std::size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || text.size() < start + 5) return std::nullopt;
  if (lower_case(text.substr(start, 5)) != "solid") return std::nullopt;
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (text.size() >= 84) {  // a binary STL whose 80-byte header happens to begin with "solid"
    std::uint32_t n = 0;
    std::memcpy(&n, text.data() + 80, 4);
    if (!ec && bytes == 84 + 50ull * n) return std::nullopt;
  }
  text.append(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  if (std::none_of(text.begin(), text.end(), [](unsigned char c) { return std::isupper(c); })) return std::nullopt;
  return lower_case(std::move(text));
}

// assimp's reason a file did not read, in a user's words where assimp's own mislead: a CAD file that its IFC reader
// claims, or "no suitable reader" for a file of a format it reads but cut short
std::string why_unreadable(const std::string& path, const Assimp::Importer& importer) {
  const std::string ext = lower_case(std::filesystem::path(path).extension().string());
  if (ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs")
    return "a STEP or IGES CAD file, not a mesh: export the part from the CAD tool as STL, OBJ, PLY, 3MF or glTF";
  const std::string why = importer.GetErrorString();
  const bool known = !ext.empty() && importer.IsExtensionSupported(ext);
  // a zip-based format (3MF) that is cut short is a file assimp "failed to open"
  const bool no_reader = why.rfind("No suitable reader", 0) == 0, unopened = why.rfind("Failed to open file", 0) == 0;
  if (known && (no_reader || (unopened && std::filesystem::is_regular_file(path))))
    return "not a readable " + ext + " file: cut short or broken, or not the format its name says";
  if (no_reader)
    return (ext.empty() ? std::string("no mesh reader knows this file, which has no extension")
                        : "no mesh reader for " + ext + " files") +
           ": Pinch reads STL, OBJ, PLY, OFF, COLLADA, glTF, 3MF and assimp's other mesh formats";
  return why.empty() ? "not a readable mesh" : why;
}

// Everything that touches assimp. It runs in a child process (import_mesh), so it only throws InputError for a
// refusal; a crash, hang or runaway allocation inside assimp ends the child instead.
RawMesh read_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  // lines and points are removed rather than turned into degenerate triangles
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  // the part frame is the file's own axes: no Y-up rotation of COLLADA files
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // read without post-processing first and check every face's indices ourselves: assimp's post-processing steps
  // abort the process (an assertion) on a face index past the vertices, which a truncated OFF or PLY produces
  auto check = [&](const aiScene* scene) {
    if (scene && scene->mRootNode) return scene;
    throw core::InputError(path, "mesh", why_unreadable(path, importer));
  };
  // assimp's OBJ reader fails on a path with ".." in it ("File read error"): it gets the path with them resolved
  std::error_code ec;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
  const std::optional<std::string> lowered = lowered_ascii_stl(path);
  const aiScene* scene = check(lowered ? importer.ReadFileFromMemory(lowered->data(), lowered->size(), 0, "stl")
                                       : importer.ReadFile(ec ? path : resolved.string(), 0));
  std::size_t polygons = 0;  // faces of three corners or more: what is left once points and lines are removed
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* am = scene->mMeshes[k];
    if (!am || (am->mNumFaces && !am->mFaces) || (am->mNumVertices && !am->mVertices))
      throw core::InputError(path, "mesh", "a mesh without its faces or vertices");
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      if (am->mFaces[f].mNumIndices == 0)  // a PLY face count of 0: the post-processing asserts on it too
        throw core::InputError(path, "faces[" + std::to_string(f) + "]", "a face with no vertices");
      polygons += am->mFaces[f].mNumIndices >= 3;
      for (unsigned i = 0; i < am->mFaces[f].mNumIndices; ++i)
        if (!am->mFaces[f].mIndices || am->mFaces[f].mIndices[i] >= am->mNumVertices)
          throw core::InputError(path, "faces[" + std::to_string(f) + "]",
                                 "vertex index past the " + std::to_string(am->mNumVertices) + " vertices");
    }
  }
  // assimp's own words for this are "No meshes remaining", after the post-processing dropped the points and lines
  if (polygons == 0)
    throw core::InputError(path, "faces", "no triangles or polygons, only points or lines: a point cloud or a wire "
                                          "frame, where Pinch needs the part's surface as a mesh");
  // STL stores every corner on its own with its face's normal, so assimp's join of identical vertices finds almost
  // none there and costs a scan seconds; the weld joins them all by position anyway, keeping the same first-seen order
  const bool stl = lowered || lower_case(std::filesystem::path(path).extension().string()) == ".stl";
  scene = check(importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType |
                                             (stl ? 0u : unsigned{aiProcess_JoinIdenticalVertices})));

  RawMesh raw;
  core::Mesh& m = raw.mesh;
  std::function<void(const aiNode*, const aiMatrix4x4&, int)> visit = [&](const aiNode* node, const aiMatrix4x4& parent,
                                                                          int depth) {
    if (depth > 256) throw core::InputError(path, "nodes", "a node hierarchy deeper than 256 levels");
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= scene->mNumMeshes) throw core::InputError(path, "nodes", "a node names a mesh that is not in the file");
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
        if (face.mNumIndices != 3) { ++raw.dropped; continue; }
        m.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], T, depth + 1);
  };
  visit(scene->mRootNode, aiMatrix4x4(), 0);
  return raw;
}

// The child's answer on the pipe: 'M', the vertex and triangle counts, the coordinates, the indices and the dropped
// count; or 'E', the field and the reason of a refusal. Host byte order: both ends are this program.
template <class T>
void put(std::string& out, const T& value) { out.append(reinterpret_cast<const char*>(&value), sizeof value); }

[[maybe_unused]] std::string encode(const RawMesh& raw) {
  std::string out = "M";
  put(out, static_cast<std::uint64_t>(raw.mesh.vertices.size()));
  put(out, static_cast<std::uint64_t>(raw.mesh.triangles.size()));
  for (const auto& v : raw.mesh.vertices) put(out, v.x()), put(out, v.y()), put(out, v.z());
  for (const auto& t : raw.mesh.triangles) put(out, t.x()), put(out, t.y()), put(out, t.z());
  put(out, raw.dropped);
  return out;
}

[[maybe_unused]] std::string encode(const core::InputError& e) {
  // what() is "FILE: FIELD: reason"; the parent composes it again from its own path
  std::string why = e.what();
  const std::string prefix = e.file() + (e.field().empty() ? "" : ": " + e.field()) + ": ";
  if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
  std::string out = "E";
  put(out, static_cast<std::uint64_t>(e.field().size()));
  out += e.field();
  put(out, static_cast<std::uint64_t>(why.size()));
  out += why;
  return out;
}

struct Reader {
  const std::string& in;
  std::size_t at = 1;
  template <class T>
  T get() {
    T value{};
    if (in.size() - at < sizeof value) throw std::length_error("short");
    std::memcpy(&value, in.data() + at, sizeof value);
    at += sizeof value;
    return value;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    if (in.size() - at < n) throw std::length_error("short");
    at += n;
    return in.substr(at - n, n);
  }
};

[[maybe_unused]] RawMesh decode(const std::string& path, const std::string& in) {
  Reader r{in};
  try {
    if (!in.empty() && in[0] == 'E') {
      std::string field = r.text();
      std::string why = r.text();
      throw core::InputError(path, field, why);
    }
    if (in.empty() || in[0] != 'M') throw std::length_error("tag");
    RawMesh raw;
    const auto nv = r.get<std::uint64_t>(), nt = r.get<std::uint64_t>();
    if (nv > in.size() / 24 || nt > in.size() / 12) throw std::length_error("counts");
    raw.mesh.vertices.reserve(nv);
    raw.mesh.triangles.reserve(nt);
    for (std::uint64_t k = 0; k < nv; ++k) {
      const double x = r.get<double>(), y = r.get<double>(), z = r.get<double>();
      raw.mesh.vertices.emplace_back(x, y, z);
    }
    for (std::uint64_t k = 0; k < nt; ++k) {
      const int a = r.get<int>(), b = r.get<int>(), c = r.get<int>();
      raw.mesh.triangles.emplace_back(a, b, c);
    }
    raw.dropped = r.get<std::uint64_t>();
    if (r.at != in.size()) throw std::length_error("trailing");
    return raw;
  } catch (const std::length_error&) {
    throw core::InputError(path, "mesh", "the import process sent a malformed answer");
  }
}
}  // namespace

std::size_t count_boundary_edges(const core::Mesh& mesh) {
  // corners that a float file stores a rounding apart are one: positions on a grid of 1e-6 of the size. Sorted
  // keys, not maps: this runs on every import whose units are guessed, a million triangles among them
  const double cell = std::max(1e-6 * core::bounds(mesh).diagonal(), 1e-300);
  using Key = std::array<long long, 3>;
  std::vector<std::pair<Key, int>> corners(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    corners[i] = {{std::llround(p.x() / cell), std::llround(p.y() / cell), std::llround(p.z() / cell)}, static_cast<int>(i)};
  }
  std::sort(corners.begin(), corners.end());
  std::vector<int> id(mesh.vertices.size());
  int next = -1;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (k == 0 || corners[k].first != corners[k - 1].first) ++next;
    id[corners[k].second] = next;
  }
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = std::minmax(id[t[k]], id[t[(k + 1) % 3]]);
      edges.push_back(static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b));
    }
  std::sort(edges.begin(), edges.end());
  std::size_t open = 0;
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t j = k;
    while (j < edges.size() && edges[j] == edges[k]) ++j;
    open += j - k == 1;
    k = j;
  }
  return open;
}

Units guess_units(const Eigen::Vector3d& extent, double opening_mm, double thinnest_raw) {
  const double thinnest = thinnest_raw >= 0 ? thinnest_raw : extent.minCoeff();
  // millimetres first (the commonest CAD unit), then metres (robotics descriptions), then inches
  for (Units u : {Units::kMillimetre, Units::kMetre, Units::kInch}) {
    const double largest = extent.maxCoeff() * scale_of(u);
    if (largest >= kMinGuessedExtentMm && largest <= kMaxGuessedExtentMm && thinnest * scale_of(u) <= opening_mm) return u;
  }
  // nothing a gripper could hold in any unit: the plain size rule, but for a small part in mm (an M3 nut, a pin)
  // that the gripper closes on, which read as inches (a 5 mm cube: 127 mm) it would not
  const double e = extent.maxCoeff();
  if (e >= kMinHeldExtentMm && e < kMinGuessedExtentMm && thinnest <= opening_mm) return Units::kMillimetre;
  return e < 1.0 ? Units::kMetre : e < kMinGuessedExtentMm ? Units::kInch : Units::kMillimetre;
}

namespace {
// assimp's PLY reader can loop for ever on a malformed header (seen: no end_header, a broken property line), so
// PLY headers are checked line by line against the format's grammar before assimp sees the file
void check_header(const std::string& path, std::uintmax_t bytes) {
  std::ifstream f(path, std::ios::binary);
  std::string head(65536, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  // assimp takes "ply" in any case ("pLy" too), so the check does
  if (lower_case(head.substr(0, 3)) == "ply") check_ply_header(path, head, bytes);
  // an OFF header's counts make assimp reserve memory before it reads a vertex: bound them by the file size
  if (head.rfind("OFF", 0) == 0 || head.rfind("COFF", 0) == 0 || head.rfind("NOFF", 0) == 0) {
    std::istringstream in(head.substr(head.find('\n') == std::string::npos ? head.size() : head.find('\n')));
    long long vertices = -1, faces = -1;
    in >> vertices >> faces;
    const auto size = static_cast<long long>(bytes);
    if (vertices < 0 || faces < 0 || vertices > size || faces > size)
      throw core::InputError(path, "header", "OFF counts " + std::to_string(vertices) + " vertices, " + std::to_string(faces) +
                                                 " faces: more than a file of " + std::to_string(size) + " bytes can hold");
  }
}

// assimp runs in a child process: Debian's assimp 5.2.5 has crashed (SEGV, failed assertions) and looped for ever
// on malformed files found by fuzzing, and no amount of checking before it can rule out the next one. A child that
// crashes, hangs or runs away with memory becomes a one-line refusal. The limits scale with the file, since a large
// mesh needs seconds and gigabytes to read; the memory limit comes on top of what this process already maps, which
// the child starts with.
RawMesh read_protected(const std::string& path, std::uintmax_t bytes) {
  ChildLimits limits;
  limits.seconds = 60.0 + 2.0 * static_cast<double>(bytes) / 1e6;
#if !PINCH_SANITIZED_BUILD  // sanitizers reserve terabytes of shadow address space
  limits.address_space = address_space_in_use() + (std::size_t{4} << 30) + 64 * static_cast<std::size_t>(bytes);
#endif
  RawMesh raw;
#if PINCH_THREAD_SANITIZED_BUILD
  // ThreadSanitizer kills a child forked from a process with threads; its builds read in this process
  raw = read_with_assimp(path);
#else
  const ChildResult child = run_in_child(
      [&] {
        try {
          return encode(read_with_assimp(path));
        } catch (const core::InputError& e) {
          return encode(e);
        }
      },
      limits);
  if (child.outcome == ChildResult::Outcome::kNotStarted)
    raw = read_with_assimp(path);  // no process to spare: read here, unprotected, rather than not at all
  else if (child.outcome != ChildResult::Outcome::kFinished)
    throw core::InputError(path, "mesh", "not a readable mesh: the importer (assimp) " + describe_failure(child, limits));
  else
    raw = decode(path, child.output);
#endif

  return raw;
}

// the formats whose files say their unit: COLLADA declares it (assimp scales the numbers to metres), and glTF 2.0's
// specification fixes it ("the units for all linear distances are meters"); "" for the others
const char* declared_unit_format(const std::string& path) {
  const std::string ext = lower_case(std::filesystem::path(path).extension().string());
  return ext == ".dae" ? "COLLADA" : ext == ".gltf" || ext == ".glb" ? "glTF" : "";
}

// the file's units: its format's own, the one given, or a guess from the mesh's size that the gripper could hold
Units resolve_units(const std::string& path, Units units, double opening_mm, ImportedMesh& out) {
  const core::Mesh& m = out.mesh;
  if (const std::string format = declared_unit_format(path); !format.empty()) {
    if (units != Units::kAuto && units != Units::kMetre)
      out.warnings.push_back(std::string("--units ") + units_name(units) + " ignored: " + format +
                             " files declare their own unit");
    units = Units::kMetre;
  } else if (units == Units::kAuto) {
    // an open sheet has sections as thin as its own skin: what decides is its size, not its bounding box's depth
    units = guess_units(core::bounds(m).size(), opening_mm, count_boundary_edges(m) > 0 ? 0.0 : -1.0);
    out.units_guessed = true;
    const Eigen::Vector3d mm = core::bounds(m).size() * scale_of(units);
    char buf[200];
    std::snprintf(buf, sizeof buf, "units guessed as %s (%.4g x %.4g x %.4g mm; use --units to choose)",
                  units_name(units), mm.x(), mm.y(), mm.z());
    out.warnings.emplace_back(buf);
  }
  return units;
}
}  // namespace

namespace {
// The importer (assimp, and STL itself) holds coordinates as 32-bit floats, whose step grows with the distance from
// the origin: a part exported in a plant's coordinates, far from the origin, is rounded to that step. Past this
// share of the part's size the rounding is told.
constexpr double kFloatStepShare = 1e-3;
std::string float_step_warning(const core::Mesh& mesh, double scale_to_mm) {
  double far = 0.0;
  for (const auto& v : mesh.vertices) far = std::max(far, v.cwiseAbs().maxCoeff());
  const double size = core::bounds(mesh).diagonal();
  const float f = static_cast<float>(far);
  const double step = double(std::nextafter(f, std::numeric_limits<float>::infinity())) - double(f);
  if (!(step > kFloatStepShare * size)) return "";
  return "vertices lie up to " + core::short_number(far * scale_to_mm, 4) + " mm from the origin, where the file's 32-bit "
         "floats are " + core::short_number(step * scale_to_mm, 3) + " mm apart: the part (" +
         core::short_number(size * scale_to_mm, 4) + " mm across) is rounded to that step; export it near the origin";
}
}  // namespace

ImportedMesh import_mesh(const std::string& path, Units units, double opening_mm) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw core::InputError(path, "", "no such file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec || bytes == 0) throw core::InputError(path, "", ec ? "cannot read its size: " + ec.message() : "file is empty");
  check_header(path, bytes);
  RawMesh raw = read_protected(path, bytes);
  ImportedMesh out;
  out.mesh = std::move(raw.mesh);
  if (raw.dropped) out.warnings.push_back(std::to_string(raw.dropped) + " non-triangle primitives (lines or points) ignored");
  if (out.mesh.triangles.empty()) throw core::InputError(path, "triangles", "the file holds no triangles");
  out.units = resolve_units(path, units, opening_mm, out);
  out.scale_to_mm = scale_of(out.units);
  if (const std::string w = float_step_warning(out.mesh, out.scale_to_mm); !w.empty()) out.warnings.push_back(w);
  for (auto& v : out.mesh.vertices) v *= out.scale_to_mm;
  return out;
}

}  // namespace pinch::io
