// HDF5 grasp database, layout version 2 (reads 1): writer (atomic, timestamp-free) and validating reader.
#include "pinch/io/grasp_db.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "grasp_db_measures.h"
#include "hdf5_file.h"
#include "pinch/core/param_table.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/sha256.h"

namespace pinch::io {

namespace {
constexpr long kVersion = 2;  // 2: /inputs/volume, /inputs/pad_radius, /grasps/measures
constexpr hsize_t kMaxRows = 1ull << 31;
constexpr hsize_t kUserBlock = 512;  // bytes before HDF5's superblock (a power of two, at least 512)
constexpr const char* kChecksumTag = "pinch-grasp-db sha256 ";

// The writer's stages, one group of the layout each (docs/file-formats.md has the layout)
void write_inputs(h5::Writer& w, const core::GraspSet& set) {
  w.group("/inputs");
  for (const auto& [name, value] : {std::pair{"part_file", &set.part_file}, {"part_sha256", &set.part_sha256},
                                    {"part_units", &set.part_units}, {"skeleton", &set.skeleton_json},
                                    {"gripper", &set.gripper_json}, {"params", &set.params_json}})
    w.attr_string("/inputs", name, *value);
  if (!set.repair_json.empty()) w.attr_string("/inputs", "repair", set.repair_json);
  w.dataset("/inputs/centre_of_mass", H5T_NATIVE_DOUBLE, {3}, set.centre_of_mass.data());
  w.dataset("/inputs/max_radius", H5T_NATIVE_DOUBLE, {1}, &set.max_radius);

}

void write_grid(h5::Writer& w, const core::GraspSet& set) {
  const auto& g = set.grid;
  w.group("/grid");
  for (const auto& [name, value] : {std::pair{"delta_d", g.delta_d}, {"delta_theta", g.delta_theta},
                                    {"delta_phi", g.delta_phi}, {"average_radius", g.average_radius}})
    w.attr_double("/grid", name, value);
  w.attr_int("/grid", "n_theta", g.n_theta);
  w.attr_int("/grid", "n_phi", g.n_phi);
  std::vector<std::int32_t> n_d(g.n_d.begin(), g.n_d.end());
  w.dataset("/grid/n_d", H5T_NATIVE_INT32, {n_d.size()}, n_d.data());

}

void write_samples(h5::Writer& w, const core::GraspSet& set) {
  const std::size_t n = set.samples.size();
  std::vector<double> transforms(n * 16), params(n * 3);
  std::vector<std::int32_t> index(n * 4);
  std::vector<std::uint8_t> status(n);
  std::vector<std::uint32_t> range(n * 2);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = set.samples[i];
    const Eigen::Matrix4d m = s.pose.matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) transforms[i * 16 + r * 4 + c] = m(r, c);
    index[i * 4 + 0] = s.index.segment;
    index[i * 4 + 1] = s.index.i_d;
    index[i * 4 + 2] = s.index.i_theta;
    index[i * 4 + 3] = s.index.i_phi;
    params[i * 3 + 0] = s.d;
    params[i * 3 + 1] = s.theta;
    params[i * 3 + 2] = s.phi;
    status[i] = static_cast<std::uint8_t>(s.status);
    range[i * 2 + 0] = s.contact_begin;
    range[i * 2 + 1] = s.contact_count;
  }
  w.group("/grasps");
  w.dataset("/grasps/transforms", H5T_NATIVE_DOUBLE, {n, 4, 4}, transforms.data());
  w.dataset("/grasps/index", H5T_NATIVE_INT32, {n, 4}, index.data());
  w.dataset("/grasps/params", H5T_NATIVE_DOUBLE, {n, 3}, params.data());
  w.dataset("/grasps/status", H5T_NATIVE_UINT8, {n}, status.data());
  w.attr_string("/grasps/status", "names", "0 contacts, 1 collision, 2 too_wide, 3 empty, 4 one_sided");
  w.dataset("/grasps/contact_range", H5T_NATIVE_UINT32, {n, 2}, range.data());

}

void write_contacts(h5::Writer& w, const core::GraspSet& set) {
  const std::size_t m = set.contacts.size();
  std::vector<double> points(m * 3), normals(m * 3);
  std::vector<std::uint8_t> finger(m);
  for (std::size_t i = 0; i < m; ++i) {
    for (int k = 0; k < 3; ++k) {
      points[i * 3 + k] = set.contacts[i].point[k];
      normals[i * 3 + k] = set.contacts[i].normal[k];
    }
    finger[i] = set.contacts[i].finger;
  }
  w.group("/contacts");
  w.dataset("/contacts/points", H5T_NATIVE_DOUBLE, {m, 3}, points.data());
  w.dataset("/contacts/normals", H5T_NATIVE_DOUBLE, {m, 3}, normals.data());
  w.dataset("/contacts/finger", H5T_NATIVE_UINT8, {m}, finger.data());
}

void write_quality(h5::Writer& w, const core::GraspSet& set) {
  const std::size_t n = set.samples.size();
  const auto& sc = set.scores;
  w.group("/grasps/quality");
  w.attr_string("/grasps/quality", "convention",
                "GraspIt! epsilon (L1 Ferrari-Canny): pyramid edges f = n + mu (cos t1 + sin t2), not normalised, t1 = the "
                "approach direction a made tangent; "
                "wrench (f, (c - com) x f / torque_scale); q = distance from the origin to the nearest hull facet, "
                "0 when not force closure. r = 1 / sample std of q over rho (theta wraps, no crossing between "
                "segments), robust = all of rho feasible and stable; Q = (q/max q)^alpha (r/max r) over the robust set");
  w.attr_string("/grasps/quality", "method", std::string(core::to_string(sc.method)));
  w.attr_double("/grasps/quality", "mu", sc.mu);
  w.attr_int("/grasps/quality", "cone_edges", sc.cone_edges);
  w.attr_double("/grasps/quality", "torque_scale", sc.torque_scale);
  w.attr_double("/grasps/quality", "alpha", sc.alpha);
  std::vector<std::int32_t> rho(sc.rho.begin(), sc.rho.end());
  w.dataset("/grasps/quality/rho", H5T_NATIVE_INT32, {3}, rho.data());
  w.dataset("/grasps/quality/q", H5T_NATIVE_DOUBLE, {n}, sc.q.data());
  w.dataset("/grasps/quality/r", H5T_NATIVE_DOUBLE, {n}, sc.r.data());
  w.dataset("/grasps/quality/Q", H5T_NATIVE_DOUBLE, {n}, sc.Q.data());
  w.dataset("/grasps/quality/reason", H5T_NATIVE_UINT8, {n}, sc.reason.data());
  w.attr_string("/grasps/quality/reason", "names", "0 stable, 1 not_evaluated, 2 origin_outside, 3 flat_hull, 4 hull_error");
  w.dataset("/grasps/quality/flags", H5T_NATIVE_UINT8, {n}, sc.flags.data());
  w.attr_string("/grasps/quality/flags", "bits", "1 stable, 2 robust, 4 sigma_zero");
}

// The user block: a line with the SHA-256 of everything after it, so a truncated or damaged file is refused before
// libhdf5 parses it (libhdf5 can crash on corrupt metadata).
void write_checksum(const std::string& path, const core::AtomicOutput& out) {
  std::error_code ec;
  if (std::filesystem::file_size(out.temp_path(), ec) < kUserBlock || ec)
    throw core::InputError(path, "", "HDF5 wrote a file without its user block");
  const std::string line = std::string(kChecksumTag) + sha256_file(out.temp_path(), kUserBlock) + "\n";
  std::fstream f(out.temp_path(), std::ios::in | std::ios::out | std::ios::binary);
  f.write(line.data(), static_cast<std::streamsize>(line.size()));
  if (!f.flush()) throw core::InputError(path, "", "cannot write the checksum (disk full?)");
  f.close();
}

}  // namespace

void write_grasp_db(const std::string& path, const core::GraspSet& set) {
  // a set whose inputs were not recorded could not be read back as what made it
  if (set.gripper_json.empty() || set.params_json.empty() || set.skeleton_json.empty())
    throw std::logic_error(path + ": the grasp set records no inputs (io::record_inputs was not called)");
  h5::QuietErrors quiet;
  core::AtomicOutput out(path);
  {
    h5::Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    H5Pset_userblock(fcpl, kUserBlock);  // room for the checksum line, written once HDF5 has closed the file
    h5::Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
    h5::Handle file(H5Fcreate(out.temp_path().c_str(), H5F_ACC_TRUNC, fcpl, fapl), H5Fclose);
    if (!file.valid()) throw core::InputError(path, "", "cannot create the file (is the folder there and writable?)");
    h5::Writer w(file, path);
    w.attr_string("/", "format", "pinch-grasp-db");
    w.attr_int("/", "version", kVersion);
    w.attr_string("/", "conventions", core::kGraspConventions);
    w.attr_string("/", "generator", set.generator);
    write_inputs(w, set);
    write_grid(w, set);
    write_samples(w, set);
    write_contacts(w, set);
    if (set.scores.present()) write_quality(w, set);
    write_measures(w, set);
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw core::InputError(path, "", "HDF5 flush failed (disk full?)");
  }
  write_checksum(path, out);
  out.commit();
}

namespace {

// The reader's stages, in the order the file is checked: the checksum before libhdf5 sees the file, then each
// group, every value validated (a refusal names the dataset or attribute)
void check_checksum(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::InputError(path, "", "no such file");
  // the user block and the HDF5 signature after it, then the hash streamed (the file is not held in memory)
  std::string bytes(kUserBlock + 8, '\0');
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw core::InputError(path, "", "cannot open the file");
    f.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(f.gcount()));
  }
  const std::size_t tag = std::strlen(kChecksumTag);
  if (bytes.size() < kUserBlock || bytes.compare(0, tag, kChecksumTag) != 0) {
    if (bytes.compare(0, 8, std::string("\x89HDF\r\n\x1a\n", 8)) == 0)
      throw core::InputError(path, "", "an HDF5 file without Pinch's checksum (written by another tool or an older Pinch: regenerate it)");
    throw core::InputError(path, "", "not a pinch grasp database (no checksum line at the start)");
  }
  if (bytes.compare(tag, 64, sha256_file(path, kUserBlock)) != 0)
    throw core::InputError(path, "sha256", "checksum mismatch: the file is truncated or damaged");
  if (bytes.compare(kUserBlock, 8, std::string("\x89HDF\r\n\x1a\n", 8)) != 0)
    throw core::InputError(path, "", "no HDF5 data after the checksum line");
}

void read_inputs(h5::Reader& r, core::GraspSet& set) {
  set.generator = r.attr_string("/", "generator");
  set.part_file = r.attr_string("/inputs", "part_file");
  set.part_sha256 = r.attr_string("/inputs", "part_sha256");
  set.part_units = r.attr_string("/inputs", "part_units");
  set.skeleton_json = r.attr_string("/inputs", "skeleton");
  set.gripper_json = r.attr_string("/inputs", "gripper");
  set.params_json = r.attr_string("/inputs", "params");
  if (r.has_attr("/inputs", "repair")) set.repair_json = r.attr_string("/inputs", "repair");
  if (r.dims("/inputs/centre_of_mass", 1, 3)[0] != 3) r.fail("/inputs/centre_of_mass", "expected 3 values");
  r.read("/inputs/centre_of_mass", H5T_NATIVE_DOUBLE, set.centre_of_mass.data());
  if (r.dims("/inputs/max_radius", 1, 1)[0] != 1) r.fail("/inputs/max_radius", "expected 1 value");
  r.read("/inputs/max_radius", H5T_NATIVE_DOUBLE, &set.max_radius);
  if (!set.centre_of_mass.allFinite() || !(set.max_radius > 0.0)) r.fail("/inputs", "centre_of_mass or max_radius not finite");

}

void read_grid(h5::Reader& r, core::GridShape& g) {
  g.delta_d = r.attr_double("/grid", "delta_d");
  g.delta_theta = r.attr_double("/grid", "delta_theta");
  g.delta_phi = r.attr_double("/grid", "delta_phi");
  g.average_radius = r.attr_double("/grid", "average_radius");
  g.n_theta = static_cast<int>(r.attr_int("/grid", "n_theta"));
  g.n_phi = static_cast<int>(r.attr_int("/grid", "n_phi"));
  if (!(g.delta_d > 0) || !(g.delta_theta > 0) || !(g.delta_phi > 0) || g.n_theta < 1 || g.n_phi < 1 ||
      g.n_theta > 100000 || g.n_phi > 100000)
    r.fail("/grid", "steps or loop counts out of range");
  const auto sd = r.dims("/grid/n_d", 1, 1u << 20);
  std::vector<std::int32_t> n_d(sd[0]);
  r.read("/grid/n_d", H5T_NATIVE_INT32, n_d.data());
  for (auto k : n_d) {
    if (k < 1 || k > 10000000) r.fail("/grid/n_d", "count out of range");
    g.first.push_back(g.total);
    g.n_d.push_back(k);
    g.total += static_cast<std::size_t>(k) * g.n_theta * g.n_phi;
    if (g.total > kMaxRows) r.fail("/grid/n_d", "grid too large");
  }

}

void expect_rows(h5::Reader& r, const std::string& name, int rank, hsize_t rows, hsize_t cols) {
  const auto d = r.dims(name, rank, kMaxRows * 16);
  if (d[0] != rows || (rank > 1 && d[1] != cols) || (rank > 2 && d[2] != cols)) r.fail(name, "wrong shape");
}

// the per-sample and per-contact arrays as stored
struct Rows {
  hsize_t n = 0, m = 0;
  std::vector<double> transforms, params, points, normals;
  std::vector<std::int32_t> index;
  std::vector<std::uint8_t> status, finger;
  std::vector<std::uint32_t> range;
};

Rows read_rows(h5::Reader& r, const core::GridShape& g) {
  Rows rows;
  const hsize_t n = rows.n = r.dims("/grasps/transforms", 3, kMaxRows)[0];
  if (n != g.total) r.fail("/grasps/transforms", "row count " + std::to_string(n) + " differs from the grid's " + std::to_string(g.total));
  expect_rows(r, "/grasps/transforms", 3, n, 4);
  expect_rows(r, "/grasps/index", 2, n, 4);
  expect_rows(r, "/grasps/params", 2, n, 3);
  expect_rows(r, "/grasps/status", 1, n, 0);
  expect_rows(r, "/grasps/contact_range", 2, n, 2);
  rows.transforms.resize(n * 16), rows.params.resize(n * 3), rows.index.resize(n * 4), rows.status.resize(n), rows.range.resize(n * 2);
  r.read("/grasps/transforms", H5T_NATIVE_DOUBLE, rows.transforms.data());
  r.read("/grasps/index", H5T_NATIVE_INT32, rows.index.data());
  r.read("/grasps/params", H5T_NATIVE_DOUBLE, rows.params.data());
  r.read("/grasps/status", H5T_NATIVE_UINT8, rows.status.data());
  r.read("/grasps/contact_range", H5T_NATIVE_UINT32, rows.range.data());

  const hsize_t m = rows.m = r.dims("/contacts/points", 2, kMaxRows)[0];
  expect_rows(r, "/contacts/points", 2, m, 3);
  expect_rows(r, "/contacts/normals", 2, m, 3);
  expect_rows(r, "/contacts/finger", 1, m, 0);
  rows.points.resize(m * 3), rows.normals.resize(m * 3), rows.finger.resize(m);
  r.read("/contacts/points", H5T_NATIVE_DOUBLE, rows.points.data());
  r.read("/contacts/normals", H5T_NATIVE_DOUBLE, rows.normals.data());
  r.read("/contacts/finger", H5T_NATIVE_UINT8, rows.finger.data());

  return rows;
}

void fill_samples_and_contacts(h5::Reader& r, const core::GridShape& g, const Rows& rows, core::GraspSet& set) {
  const hsize_t n = rows.n, m = rows.m;
  set.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = set.samples[i];
    s.index = {rows.index[i * 4], rows.index[i * 4 + 1], rows.index[i * 4 + 2], rows.index[i * 4 + 3]};
    if (s.index.segment < 0 || s.index.segment >= static_cast<int>(g.n_d.size()) || s.index.i_d < 0 ||
        s.index.i_d >= g.n_d[s.index.segment] || s.index.i_theta < 0 || s.index.i_theta >= g.n_theta ||
        s.index.i_phi < 0 || s.index.i_phi >= g.n_phi || g.flat(s.index) != i)
      r.fail("/grasps/rows.index[" + std::to_string(i) + "]", "not the grid index of row " + std::to_string(i));
    Eigen::Matrix4d mat;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) mat(a, b) = rows.transforms[i * 16 + a * 4 + b];
    if (!mat.allFinite() || (mat.topLeftCorner<3, 3>().transpose() * mat.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm() > 1e-6)
      r.fail("/grasps/rows.transforms[" + std::to_string(i) + "]", "not a finite rigid transform");
    s.pose.matrix() = mat;
    s.d = rows.params[i * 3];
    s.theta = rows.params[i * 3 + 1];
    s.phi = rows.params[i * 3 + 2];
    if (rows.status[i] > 4) r.fail("/grasps/rows.status[" + std::to_string(i) + "]", "unknown status " + std::to_string(rows.status[i]));
    s.status = static_cast<core::GraspStatus>(rows.status[i]);
    s.contact_begin = rows.range[i * 2];
    s.contact_count = rows.range[i * 2 + 1];
    if (static_cast<std::uint64_t>(s.contact_begin) + s.contact_count > m)
      r.fail("/grasps/contact_range[" + std::to_string(i) + "]", "points past the end of /contacts");
  }
  set.contacts.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    auto& c = set.contacts[i];
    c.point = Eigen::Vector3d(rows.points[i * 3], rows.points[i * 3 + 1], rows.points[i * 3 + 2]);
    c.normal = Eigen::Vector3d(rows.normals[i * 3], rows.normals[i * 3 + 1], rows.normals[i * 3 + 2]);
    c.finger = rows.finger[i];
    if (!c.point.allFinite() || !c.normal.allFinite() || std::abs(c.normal.norm() - 1.0) > 1e-6 || (c.finger != 1 && c.finger != 2))
      r.fail("/contacts[" + std::to_string(i) + "]", "point, normal or finger out of range");
  }
}

void read_quality(h5::Reader& r, hsize_t n, core::GraspSet& set) {
  auto& sc = set.scores;
  const std::string method = r.attr_string("/grasps/quality", "method");
  const auto parsed = core::parse_quality_method(method);
  if (!parsed) r.fail("/grasps/quality/method", std::string("expected ") + core::kQualityMethodNames);
  sc.method = *parsed;
  sc.mu = r.attr_double("/grasps/quality", "mu");
  sc.cone_edges = static_cast<int>(r.attr_int("/grasps/quality", "cone_edges"));
  sc.torque_scale = r.attr_double("/grasps/quality", "torque_scale");
  sc.alpha = r.attr_double("/grasps/quality", "alpha");
  if (r.dims("/grasps/quality/rho", 1, 3)[0] != 3) r.fail("/grasps/quality/rho", "expected 3 sizes");
  std::int32_t rho[3];
  r.read("/grasps/quality/rho", H5T_NATIVE_INT32, rho);
  for (int k = 0; k < 3; ++k) sc.rho[k] = rho[k];
  for (const char* name : {"q", "r", "Q", "reason", "flags"}) expect_rows(r, std::string("/grasps/quality/") + name, 1, n, 0);
  sc.q.resize(n);
  sc.r.resize(n);
  sc.Q.resize(n);
  sc.reason.resize(n);
  sc.flags.resize(n);
  r.read("/grasps/quality/q", H5T_NATIVE_DOUBLE, sc.q.data());
  r.read("/grasps/quality/r", H5T_NATIVE_DOUBLE, sc.r.data());
  r.read("/grasps/quality/Q", H5T_NATIVE_DOUBLE, sc.Q.data());
  r.read("/grasps/quality/reason", H5T_NATIVE_UINT8, sc.reason.data());
  r.read("/grasps/quality/flags", H5T_NATIVE_UINT8, sc.flags.data());
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(sc.q[i]) || !std::isfinite(sc.r[i]) || !std::isfinite(sc.Q[i]) || sc.q[i] < 0 || sc.Q[i] < 0 ||
        sc.Q[i] > 1.0 + 1e-12 || sc.reason[i] > 4)
      r.fail("/grasps/quality[" + std::to_string(i) + "]", "q, r, Q or reason out of range");
}

}  // namespace

core::GraspSet read_grasp_db(const std::string& path) {
  h5::QuietErrors quiet;
  check_checksum(path);
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw core::InputError(path, "", "cannot open as HDF5 (truncated or damaged?)");
  h5::Reader r(file, path);
  if (r.attr_string("/", "format") != "pinch-grasp-db") r.fail("/@format", "not a pinch grasp database");
  const long version = r.attr_int("/", "version");
  if (version != 1 && version != kVersion)
    r.fail("/@version", "version " + std::to_string(version) + " is not supported (expected 1 or 2)");
  core::GraspSet set;
  read_inputs(r, set);
  read_grid(r, set.grid);
  const Rows rows = read_rows(r, set.grid);
  fill_samples_and_contacts(r, set.grid, rows, set);
  if (H5Lexists(file, "/grasps/quality", H5P_DEFAULT) > 0) read_quality(r, rows.n, set);
  read_measures(r, file, version, set);
  return set;
}

}  // namespace pinch::io
