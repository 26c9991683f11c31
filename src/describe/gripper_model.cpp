// The fully opened hand from a description: links posed, solids gathered, pads found, the gripper frame G set.
#include "pinch/describe/gripper_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "pinch/core/error.h"
#include "pinch/io/mesh_import.h"

namespace pinch::describe {

namespace {

// a pad's face: the finger's triangles that face the other finger within this angle and lie within this distance
// of its innermost point along that direction
constexpr double kPadFacingCos = 0.9;  // about 25 degrees
constexpr double kPadDepthMm = 0.5;
// how finely the closing is sampled for the pad path, and the least travel along z that counts as a path
constexpr int kPadPathSteps = 32;
constexpr double kPadPathMinShiftMm = 0.05;
// a prismatic hand's pads may move this far along the approach over the stroke, and no further
constexpr double kPrismaticDriftMm = 0.5;
constexpr double kPi = 3.14159265358979323846;

void append(core::Mesh& out, const core::Mesh& m, const Eigen::Isometry3d& T) {
  const int base = static_cast<int>(out.vertices.size());
  for (const auto& v : m.vertices) out.vertices.push_back(T * v);
  for (const auto& t : m.triangles) out.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

core::Mesh box_mesh(const Eigen::Vector3d& size) {
  core::Mesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(0.5 * Eigen::Vector3d((k & 1) ? size.x() : -size.x(), (k & 2) ? size.y() : -size.y(), (k & 4) ? size.z() : -size.z()));
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

// a cylinder along z (radius, length) or a sphere (radius), as a closed outward-wound mesh of `n` sides
core::Mesh round_mesh(double radius, double length, bool sphere) {
  constexpr int n = 24, rings = 12;
  core::Mesh m;
  const int layers = sphere ? rings + 1 : 2;
  for (int r = 0; r < layers; ++r) {
    const double polar = sphere ? kPi * r / rings : 0.0;
    const double z = sphere ? radius * std::cos(polar) : (r == 0 ? 0.5 * length : -0.5 * length);
    const double rho = sphere ? radius * std::sin(polar) : radius;
    for (int k = 0; k < n; ++k) m.vertices.emplace_back(rho * std::cos(2 * kPi * k / n), rho * std::sin(2 * kPi * k / n), z);
  }
  for (int r = 0; r + 1 < layers; ++r)
    for (int k = 0; k < n; ++k) {
      const int a = r * n + k, b = r * n + (k + 1) % n, c = a + n, d = b + n;
      m.triangles.emplace_back(a, c, b);
      m.triangles.emplace_back(b, c, d);
    }
  if (!sphere) {  // caps
    const int top = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0, 0, 0.5 * length);
    m.vertices.emplace_back(0, 0, -0.5 * length);
    for (int k = 0; k < n; ++k) {
      m.triangles.emplace_back(top, k, (k + 1) % n);
      m.triangles.emplace_back(top + 1, n + (k + 1) % n, n + k);
    }
  }
  return m;
}

// one element of a link as a mesh in the link's frame, mm
core::Mesh element_mesh(const LinkGeometry& g, const std::string& desc, const std::string& where) {
  core::Mesh m;
  switch (g.kind) {
    case LinkGeometry::Kind::kMesh: {
      m = io::import_mesh(g.mesh, io::Units::kMetre).mesh;  // mesh units are metres times the description's scale
      for (auto& v : m.vertices) v = v.cwiseProduct(g.scale);
      break;
    }
    case LinkGeometry::Kind::kBox: m = box_mesh(g.size); break;
    case LinkGeometry::Kind::kCylinder: m = round_mesh(g.size.x(), g.size.y(), false); break;
    case LinkGeometry::Kind::kSphere: m = round_mesh(g.size.x(), 0.0, true); break;
  }
  const double extent = core::bounds(m).size().maxCoeff();
  if (!(extent <= kMaxHandSolidMm))
  {
    char size[64];  // printed as a double: a non-finite extent must not go through an integer
    std::snprintf(size, sizeof size, "is %.0f mm across, more than any hand's %.0f mm", extent, kMaxHandSolidMm);
    throw core::InputError(desc, where, std::string(size) + ": is the mesh in other units than the description's scale says?");
  }
  for (auto& v : m.vertices) v = g.link_T_geometry * v;
  return m;
}

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& x : v) c += x;
  return v.empty() ? c : Eigen::Vector3d(c / static_cast<double>(v.size()));
}

// the lowest and highest of some coordinates
struct Extent {
  double lo = 1e300, hi = -1e300;
  void add(double x) { lo = std::min(lo, x), hi = std::max(hi, x); }
};

struct PadFace {
  std::string link;
  std::vector<Eigen::Vector3d> local;  // the face's vertices in the pad link's frame
  Eigen::Vector3d normal;              // outward, towards the other finger, root frame at the open pose
};

using Poses = std::map<std::string, Eigen::Isometry3d>;
using JointValues = std::map<std::string, double>;

// Stage 1: the choices checked against the description; returns the palm's links (every link that is not a
// finger's, unless the file names them).
std::vector<std::string> check_choices(const GripperDescription& d, const GripperChoices& c, const std::string& file) {
  const auto need_link = [&](const std::string& name, const std::string& field) {
    if (!d.link(name)) throw core::InputError(file, field, "no link named \"" + name + "\" in " + d.file);
  };
  std::set<std::string> in_finger;
  for (int f = 0; f < 2; ++f) {
    if (c.fingers[f].empty()) throw core::InputError(file, "fingers[" + std::to_string(f) + "]", "names no link");
    for (const auto& l : c.fingers[f]) {
      need_link(l, "fingers[" + std::to_string(f) + "]");
      if (!in_finger.insert(l).second) throw core::InputError(file, "fingers", "link \"" + l + "\" is in both fingers");
    }
  }
  if (c.tcp) need_link(c.tcp->link, "tcp.link");
  std::vector<std::string> palm = c.palm;
  for (const auto& l : palm) {
    need_link(l, "palm");
    if (in_finger.count(l)) throw core::InputError(file, "palm", "link \"" + l + "\" is also a finger's");
  }
  if (palm.empty())
    for (const auto& l : d.links)
      if (!in_finger.count(l.name)) palm.push_back(l.name);
  if (c.joints.empty()) throw core::InputError(file, "joints", "names no joint that opens the hand");
  for (const auto& a : c.joints) {
    const DescribedJoint* j = d.joint(a.joint);
    if (!j) throw core::InputError(file, "joints", "no joint named \"" + a.joint + "\" in " + d.file);
    if (j->mimic) throw core::InputError(file, "joints", "\"" + a.joint + "\" mimics " + j->mimic->joint + ": name the joint it follows");
    if (c.closing == Closing::kPrismatic && j->type != DescribedJoint::Type::kPrismatic)
      throw core::InputError(d.file, "joint " + a.joint, "is not prismatic, and " + file +
                                                              " says the fingers slide (\"closing\": \"prismatic\"); a hand whose fingers swing is \"linkage\"");
    if (j->type != DescribedJoint::Type::kPrismatic && j->type != DescribedJoint::Type::kRevolute)
      throw core::InputError(d.file, "joint " + a.joint, "neither prismatic nor revolute: it cannot open the hand");
  }
  return palm;
}

// Every link's solids in its own frame, loaded once; per element too, for named pads.
struct LinkSolids {
  std::map<std::string, core::Mesh> local;
  std::map<std::string, std::vector<std::pair<std::string, core::Mesh>>> elements;
  // the links' solids posed and joined into one mesh
  core::Mesh group(const std::vector<std::string>& links, const Poses& poses) const {
    core::Mesh m;
    for (const auto& l : links)
      if (auto it = local.find(l); it != local.end()) append(m, it->second, poses.at(l));
    return m;
  }
};

// Stage 2: the solids of every link, as the file's choice of collision or visual elements.
LinkSolids load_link_solids(const GripperDescription& d, const GripperChoices& c, const std::string& file) {
  LinkSolids out;
  const std::string source(name(c.geometry));
  for (const auto& l : d.links) {
    const auto& list = c.geometry == SolidSource::kVisual ? l.visuals : l.collisions;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string where = "link " + l.name + " " + source + (list[k].kind == LinkGeometry::Kind::kMesh ? " mesh " + list[k].mesh : "");
      core::Mesh m = element_mesh(list[k], d.file, where);
      append(out.local[l.name], m, Eigen::Isometry3d::Identity());
      out.elements[l.name].emplace_back(list[k].name, std::move(m));
    }
  }
  for (int f = 0; f < 2; ++f)
    if (std::none_of(c.fingers[f].begin(), c.fingers[f].end(), [&](const std::string& l) { return out.local.count(l) > 0; }))
      throw core::InputError(file, "fingers[" + std::to_string(f) + "]", "its links have no " + source + " geometry");
  return out;
}

// Stage 3: the open and closed joint values: each joint's limit that moves the fingers apart, or together (unless
// the file gives them).
void joint_range(const GripperDescription& d, const GripperChoices& c, const LinkSolids& solids, JointValues& open, JointValues& closed) {
  const auto finger_gap = [&](const JointValues& q) {
    const auto poses = d.link_poses(q);
    return (centroid(solids.group(c.fingers[1], poses).vertices) - centroid(solids.group(c.fingers[0], poses).vertices)).norm();
  };
  for (const auto& a : c.joints) {
    const DescribedJoint& j = *d.joint(a.joint);
    JointValues lo = open, hi = open;
    lo[a.joint] = j.lower;
    hi[a.joint] = j.upper;
    const bool upper_opens = finger_gap(hi) > finger_gap(lo);
    open[a.joint] = a.open.value_or(upper_opens ? j.upper : j.lower);
    closed[a.joint] = a.closed.value_or(upper_opens ? j.lower : j.upper);
  }
}

// Stage 4: finger f's pad, the face nearest the other finger (`towards`), on its named pad link or element if one
// is given.
PadFace find_pad(const GripperChoices& c, const std::string& file, const LinkSolids& solids, const Poses& open_poses, int f,
                 const Eigen::Vector3d& towards) {
  const std::string field = "pads[" + std::to_string(f) + "]";
  std::vector<std::pair<std::string, const core::Mesh*>> candidates;  // (link, mesh in the link's frame)
  if (c.pads[f]) {
    const auto& pad = *c.pads[f];
    if (std::find(c.fingers[f].begin(), c.fingers[f].end(), pad.link) == c.fingers[f].end())
      throw core::InputError(file, field + ".link", "\"" + pad.link + "\" is not one of finger " + std::to_string(f + 1) + "'s links");
    if (auto it = solids.elements.find(pad.link); it != solids.elements.end())
      for (const auto& [element, m] : it->second)
        if (pad.element.empty() || element == pad.element) candidates.emplace_back(pad.link, &m);
    if (candidates.empty())
      throw core::InputError(file, field + ".element", "link \"" + pad.link + "\" has no " + std::string(name(c.geometry)) + " element named \"" + pad.element + "\"");
  } else {
    for (const auto& l : c.fingers[f])
      if (auto it = solids.local.find(l); it != solids.local.end()) candidates.emplace_back(l, &it->second);
  }
  double innermost = -1e300;
  struct Tri { std::string link; std::array<Eigen::Vector3d, 3> local, root; Eigen::Vector3d n; double area; };
  std::vector<Tri> facing;
  for (const auto& [link, m] : candidates) {
    const Eigen::Isometry3d& T = open_poses.at(link);
    for (std::size_t t = 0; t < m->triangles.size(); ++t) {
      Tri tri{link, {}, {}, {}, 0.0};
      for (int k = 0; k < 3; ++k) tri.local[k] = m->vertices[m->triangles[t][k]], tri.root[k] = T * tri.local[k];
      const Eigen::Vector3d cr = (tri.root[1] - tri.root[0]).cross(tri.root[2] - tri.root[0]);
      tri.area = 0.5 * cr.norm();
      if (tri.area < 1e-9) continue;
      tri.n = cr.normalized();
      if (tri.n.dot(towards) < kPadFacingCos) continue;
      for (const auto& v : tri.root) innermost = std::max(innermost, v.dot(towards));
      facing.push_back(std::move(tri));
    }
  }
  const auto on_face = [&](const Tri& tri) {
    return std::min({tri.root[0].dot(towards), tri.root[1].dot(towards), tri.root[2].dot(towards)}) >= innermost - kPadDepthMm;
  };
  PadFace pad;
  pad.normal = Eigen::Vector3d::Zero();
  for (const auto& tri : facing)
    if (on_face(tri)) {
      pad.link = tri.link;  // a pad face lies on one link: the last one found holds it
      pad.normal += tri.area * tri.n;
    }
  for (const auto& tri : facing)
    if (tri.link == pad.link && on_face(tri)) pad.local.insert(pad.local.end(), tri.local.begin(), tri.local.end());
  if (pad.local.empty()) throw core::InputError(file, field, "finger " + std::to_string(f + 1) + " has no face towards the other finger");
  pad.normal.normalize();
  return pad;
}

// The pads as the joints move from open to shut: their vertices in the root frame, and the gap along p and the
// overlap's centre along `along` a fraction t of the way.
struct PadKinematics {
  const GripperDescription& d;
  const std::array<PadFace, 2>& pads;
  const JointValues &open, &closed;
  JointValues q_at(double t) const {
    JointValues q;
    for (const auto& [joint, v] : open) q[joint] = v + t * (closed.at(joint) - v);
    return q;
  }
  std::vector<Eigen::Vector3d> root(int f, const Poses& poses) const {
    std::vector<Eigen::Vector3d> v;
    for (const auto& x : pads[f].local) v.push_back(poses.at(pads[f].link) * x);
    return v;
  }
  struct At {
    double gap, z_mid;
  };
  At at(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& along) const {
    const auto poses = d.link_poses(q_at(t));
    std::array<Extent, 2> gx, gz;
    for (int f = 0; f < 2; ++f)
      for (const auto& v : root(f, poses)) gx[f].add(v.dot(p)), gz[f].add(v.dot(along));
    return {gx[1].lo - gx[0].hi, 0.5 * (std::max(gz[0].lo, gz[1].lo) + std::min(gz[0].hi, gz[1].hi))};
  }
};

// Stage 5 (a pre-shaped hand only): the joints part-way to shut where the pads are `opening` apart along p (the gap
// falls as they close), by bisection.
JointValues preshape(const PadKinematics& k, const Eigen::Vector3d& p, double opening, const std::string& file) {
  const auto gap_at = [&](double t) { return k.at(t, p, p).gap; };
  const double widest = gap_at(0.0), narrowest = gap_at(1.0);
  if (!(opening <= widest && opening >= std::max(narrowest, 0.0)))
    throw core::InputError(file, "opening_mm", "outside the hand's " + std::to_string(std::max(narrowest, 0.0)) + " to " +
                                                   std::to_string(widest) + " mm");
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 60; ++i) ((gap_at(0.5 * (t0 + t1)) > opening) ? t0 : t1) = 0.5 * (t0 + t1);
  return k.q_at(0.5 * (t0 + t1));
}

// G's frame and Psi_g in the root frame at the open pose: x from pad 1 to pad 2, z the approach, y = z × x.
struct GripperFrame {
  Eigen::Vector3d p, y, a;
  std::array<Extent, 2> px, py, pz;  // each pad's extent along x, y, z
  double gap = 0.0, z_lo = 0.0, z_hi = 0.0, z_origin = 0.0;
  Eigen::Isometry3d root_T_gripper = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> root_T_tcp;
};

// Stage 6: the approach from the palm's box centre towards the pads (unless given), orthogonal to p; the pads'
// extents, their gap and overlap; G's origin at Psi_g's centre or the TCP's height.
GripperFrame place_frame(const GripperChoices& c, const std::string& file, const GripperDescription& d, const Eigen::Vector3d& p,
                         const std::array<std::vector<Eigen::Vector3d>, 2>& pad_open, const core::Bounds& palm_box,
                         const Poses& open_poses) {
  GripperFrame g;
  g.p = p;
  const Eigen::Vector3d pad_mid = 0.5 * (centroid(pad_open[0]) + centroid(pad_open[1]));
  Eigen::Vector3d a = c.approach ? *c.approach : Eigen::Vector3d(pad_mid - 0.5 * (palm_box.min + palm_box.max));
  a -= a.dot(p) * p;
  if (!(a.norm() > 1e-6)) throw core::InputError(file, "approach", "is along the pinching direction");
  g.a = a.normalized();
  g.y = g.a.cross(p);
  for (int f = 0; f < 2; ++f)
    for (const auto& v : pad_open[f]) g.px[f].add(v.dot(p)), g.py[f].add(v.dot(g.y)), g.pz[f].add(v.dot(g.a));
  g.gap = g.px[1].lo - g.px[0].hi;
  if (!(g.gap > 0.0)) throw core::InputError(file, "fingers", "the pads do not face each other across a gap in the opened hand (" + d.file + ")");
  g.z_lo = std::max(g.pz[0].lo, g.pz[1].lo), g.z_hi = std::min(g.pz[0].hi, g.pz[1].hi);
  if (!(g.z_hi - g.z_lo > 0.1)) throw core::InputError(file, "pads", "the two pads do not overlap along the approach");
  const double y_mid = 0.5 * (std::max(g.py[0].lo, g.py[1].lo) + std::min(g.py[0].hi, g.py[1].hi));
  if (c.tcp) {  // the TCP in the root frame at the open pose
    const Eigen::Vector3d& r = c.tcp->rpy;
    Eigen::Isometry3d link_T_tcp = Eigen::Isometry3d::Identity();
    link_T_tcp.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    link_T_tcp.translation() = c.tcp->xyz;
    g.root_T_tcp = open_poses.at(c.tcp->link) * link_T_tcp;
  }
  if (c.grasp_point == GraspPoint::kTcp && !g.root_T_tcp) throw core::InputError(file, "grasp_point", "\"tcp\" needs a \"tcp\"");
  g.z_origin = c.grasp_point == GraspPoint::kTcp ? g.root_T_tcp->translation().dot(g.a) : 0.5 * (g.z_lo + g.z_hi);
  Eigen::Matrix3d R;
  R << p, g.y, g.a;
  g.root_T_gripper.linear() = R;
  g.root_T_gripper.translation() = p * 0.5 * (g.px[0].hi + g.px[1].lo) + g.y * y_mid + g.a * g.z_origin;
  return g;
}

// Stage 7: the pads along the closing, sampled: their gap and Psi_g's shift along the approach (the pad path, kept
// for a linkage whose pads do travel along it). Returns the gap when shut.
double trace_pad_path(const GripperChoices& c, const GripperDescription& d, const PadKinematics& k, const GripperFrame& g,
                      core::GripperMeshes& meshes) {
  double min_gap = g.gap, drift = 0.0;
  const double z_open = 0.5 * (g.z_lo + g.z_hi);  // the pad path is Psi_g's centre's
  for (int s = 0; s <= kPadPathSteps; ++s) {
    const PadKinematics::At here = k.at(static_cast<double>(s) / kPadPathSteps, g.p, g.a);
    const double gap = here.gap, shift = here.z_mid - z_open;
    drift = std::max(drift, std::abs(shift));
    if (gap <= 0.0) {  // the pads meet before the stroke ends
      min_gap = 0.0;
      break;
    }
    min_gap = gap;
    if (meshes.pad_path.empty() || gap < meshes.pad_path.back()[0]) meshes.pad_path.push_back({gap, shift});
  }
  if (c.closing == Closing::kPrismatic) {
    if (drift > kPrismaticDriftMm)
      throw core::InputError(d.file, "joint " + c.joints.front().joint, "moves the pads " + std::to_string(drift) +
                                                                            " mm along the approach: its axis is not the pinching direction");
    meshes.pad_path.clear();
  } else if (drift < kPadPathMinShiftMm) {
    meshes.pad_path.clear();
  }
  return min_gap;
}

// Stage 8: the solids in G, and the box dimensions a GripperSpec carries beside them.
core::GripperSpec assemble(const GripperChoices& c, const std::string& file, const LinkSolids& solids, const std::vector<std::string>& palm,
                           const std::array<PadFace, 2>& pads, const Poses& open_poses, const GripperFrame& frame,
                           std::shared_ptr<core::GripperMeshes> meshes) {
  const Eigen::Isometry3d gripper_T_root = frame.root_T_gripper.inverse();
  const std::array<const std::vector<std::string>*, 3> groups{&c.fingers[0], &c.fingers[1], &palm};
  Poses in_g;  // every link in G
  for (const auto& [link, T] : open_poses) in_g[link] = gripper_T_root * T;
  for (int k = 0; k < 3; ++k) {
    meshes->solids[k] = solids.group(*groups[k], in_g);
    meshes->links[k] = *groups[k];
  }
  for (int f = 0; f < 2; ++f) append(meshes->pads[f], solids.local.at(pads[f].link), in_g.at(pads[f].link));
  if (meshes->solids[2].triangles.empty()) throw core::InputError(file, "palm", "its links have no " + std::string(name(c.geometry)) + " geometry");
  core::GripperSpec g;
  g.name = c.name;
  g.max_opening = frame.gap;
  g.pad_length = frame.z_hi - frame.z_lo;
  g.insertion_depth = frame.z_hi - frame.z_origin;  // Psi_g's top in G
  const core::Bounds f1 = core::bounds(meshes->solids[0]), pb = core::bounds(meshes->solids[2]);
  g.finger_thickness = std::max(f1.size().x(), 0.1);
  g.finger_width = std::max(f1.size().y(), 0.1);
  g.finger_length = std::max(f1.size().z(), g.pad_length);
  g.palm_width = std::max(pb.size().x(), 0.1);
  g.palm_depth = std::max(pb.size().y(), 0.1);
  g.palm_height = std::max(pb.size().z(), 0.1);
  g.meshes = std::move(meshes);
  return g;
}

}  // namespace

std::string_view name(SolidSource s) { return s == SolidSource::kVisual ? "visual" : "collision"; }
std::string_view name(Closing c) { return c == Closing::kLinkage ? "linkage" : "prismatic"; }
std::string_view name(GraspPoint g) { return g == GraspPoint::kTcp ? "tcp" : "pads"; }

core::GripperSpec build_gripper(const GripperDescription& d, const GripperChoices& c, const std::string& file,
                                GripperModelFacts* facts) {
  const std::vector<std::string> palm = check_choices(d, c, file);
  const LinkSolids solids = load_link_solids(d, c, file);
  JointValues open, closed;
  joint_range(d, c, solids, open, closed);
  Poses open_poses = d.link_poses(open);
  std::array<core::Mesh, 2> finger_root{solids.group(c.fingers[0], open_poses), solids.group(c.fingers[1], open_poses)};
  std::array<PadFace, 2> pads;
  for (int f = 0; f < 2; ++f)
    pads[f] = find_pad(c, file, solids, open_poses, f, (centroid(finger_root[1 - f].vertices) - centroid(finger_root[f].vertices)).normalized());

  // the pinching direction is the pads' motion relative to each other from shut to open (exactly the joints' axis
  // for sliding fingers, and free of a linkage's common travel along the approach); their faces' normals only when
  // they do not move
  const PadKinematics kinematics{d, pads, open, closed};
  std::array<std::vector<Eigen::Vector3d>, 2> pad_open{kinematics.root(0, open_poses), kinematics.root(1, open_poses)};
  const auto closed_poses = d.link_poses(closed);
  const Eigen::Vector3d opening = (centroid(pad_open[1]) - centroid(pad_open[0])) -
                                  (centroid(kinematics.root(1, closed_poses)) - centroid(kinematics.root(0, closed_poses)));
  const Eigen::Vector3d p = opening.norm() > 1e-3 ? opening.normalized() : Eigen::Vector3d((pads[0].normal - pads[1].normal).normalized());
  if (c.opening) {
    open = preshape(kinematics, p, *c.opening, file);  // kinematics reads `open` from here on: the pre-shaped pose
    open_poses = d.link_poses(open);
    pad_open = {kinematics.root(0, open_poses), kinematics.root(1, open_poses)};
  }
  const core::Bounds palm_box = core::bounds(solids.group(palm, open_poses));  // its box, not its vertices' density
  const GripperFrame frame = place_frame(c, file, d, p, pad_open, palm_box, open_poses);
  auto meshes = std::make_shared<core::GripperMeshes>();
  const double min_gap = trace_pad_path(c, d, kinematics, frame, *meshes);
  core::GripperSpec g = assemble(c, file, solids, palm, pads, open_poses, frame, meshes);
  if (facts) {
    facts->open = open;
    facts->closed = closed;
    facts->root_T_gripper = frame.root_T_gripper;
    facts->min_opening = min_gap;
    for (int f = 0; f < 2; ++f) facts->pad_height[f] = frame.pz[f].hi - frame.pz[f].lo, facts->pad_width[f] = frame.py[f].hi - frame.py[f].lo;
    if (frame.root_T_tcp) facts->gripper_T_tcp = frame.root_T_gripper.inverse() * *frame.root_T_tcp;
  }
  return g;
}

}  // namespace pinch::describe
