// Parallel, deterministic dense sampling: each skeleton position is one work item; results land in grid order.
#include "pinch/grasp/generate.h"

#include <chrono>
#include <limits>
#include <cmath>
#include <mutex>
#include <thread>

#include "pinch/collide/gripper_collider.h"
#include "pinch/core/error.h"
#include "pinch/core/parallel.h"
#include "pinch/core/short_number.h"
#include "pinch/geom/average_radius.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/triangle_index.h"
#include "pinch/grasp/contacts.h"
#include "pinch/grasp/sampling_grid.h"

namespace pinch::grasp {

core::GridShape plan_grid(const geom::Part& part, const core::Skeleton& skeleton, const core::Params& params) {
  const double R = std::isfinite(params.average_radius) ? params.average_radius
                                                        : geom::mean_surface_distance(part.mesh, skeleton);
  return make_grid(skeleton, params, R);
}

std::vector<std::string> check_skeleton(const geom::Part& part, const core::Skeleton& skeleton, const core::Params& params,
                                        const std::string& skeleton_file) {
  std::vector<std::string> warnings;
  // a wrap stands a little off its surface, and a node may lie in that margin (a flat sheet's wrap is all margin)
  const core::Bounds b = part.repair.wrapped ? core::bounds(part.solid()) : part.report.bounds;
  const double slack = 1e-6 * b.diagonal();
  for (std::size_t i = 0; i < skeleton.nodes.size(); ++i) {
    const Eigen::Vector3d& n = skeleton.nodes[i];
    const std::string field = "nodes[" + std::to_string(i) + "]";
    if ((n.array() < b.min.array() - slack).any() || (n.array() > b.max.array() + slack).any())
      throw core::InputError(skeleton_file, field, "outside the part's bounding box (is the skeleton for this part, in mm?)");
    if (part.has_solid() && !geom::is_inside(part.solid(), n))
      throw core::InputError(skeleton_file, field, "outside the part's solid: nodes must lie inside the material");
  }
  for (std::size_t i = 0; i < skeleton.segments.size(); ++i)
    if (skeleton.length(static_cast<int>(i)) < params.delta_d)
      warnings.push_back(skeleton_file + ": segments[" + std::to_string(i) + "]: shorter than delta_d (" +
                         std::to_string(skeleton.length(static_cast<int>(i))) + " mm): sampled at d = 0 only");
  if (!part.sha256.empty() && !skeleton.part_sha256.empty() && part.sha256 != skeleton.part_sha256)
    warnings.push_back(skeleton_file + ": part.sha256: drawn on a different file than " + part.file);
  return warnings;
}

namespace {

// Stage 1: what scoring needs of the part and the gripper (the centre of mass, the torque scale, the volume, the pad
// radius resolved) and which part it is. The inputs' JSON is the caller's to record (io::record_inputs).
void stamp_inputs(core::GraspSet& set, const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params) {
  set.part_file = part.file;
  set.part_sha256 = part.sha256;
  set.repair_json = part.repair.to_json();
  set.centre_of_mass = part.report.centre_of_mass;
  set.max_radius = part.report.max_radius;
  set.volume = part.report.volume;
  set.pad_radius = std::isfinite(params.pad_radius) ? params.pad_radius : core::pad_contact_radius(gripper);
}

// What every position's evaluation shares: the part, the open gripper's collider and the grid's frames.
struct PositionContext {
  const geom::Part& part;
  const core::GridShape& grid;
  const core::Params& params;
  const collide::GripperCollider collider;
  const core::GraspRegion region;
  const double reach;  // the grasp region's radius: triangles farther from the skeleton point cannot be touched
  const geom::TriangleIndex triangles;
  std::vector<SegmentFrame> frames;
};

// Stage 2: every orientation (θ, φ) at one skeleton position (segment s, i_d): pose, open-gripper collision,
// cross-section and contacts. The position's contacts go to `contacts`, each sample's range local to it.
// False when cancelled.
bool evaluate_position(const PositionContext& c, int s, int i_d, core::GraspSet& set, std::vector<core::Contact>& contacts,
                       const GenerateOptions& options, PhaseTimes& times) {
  using Clock = std::chrono::steady_clock;
  const core::GridShape& grid = c.grid;
  const double d = i_d * grid.delta_d;
  const geom::TriangleIndex::Near near = c.triangles.near_clusters(c.frames[s].origin + d * c.frames[s].t, c.reach);
  std::vector<geom::SectionSegment> section;
  std::vector<int> cut;  // the near triangles the orientation's plane may cut
  for (int it = 0; it < grid.n_theta; ++it) {
    if (options.cancel && options.cancel->load()) return false;
    for (int ip = 0; ip < grid.n_phi; ++ip) {
      const core::GridIndex gi{s, i_d, it, ip};
      core::GraspSample& g = set.samples[grid.flat(gi)];
      g.index = gi;
      g.d = d;
      g.theta = it * grid.delta_theta;
      g.phi = ip * grid.delta_phi;
      g.pose = grasp_pose(c.frames[s], g.d, g.theta, g.phi);
      const auto t0 = Clock::now();
      const bool hit = c.collider.collides(g.pose);
      const auto t1 = Clock::now();
      times.collision += std::chrono::duration<double>(t1 - t0).count();
      if (hit) { g.status = core::GraspStatus::kCollision; continue; }
      section.clear();
      geom::TriangleIndex::crossing(near, g.pose.translation(), g.pose.linear().col(1), cut);
      geom::slice_plane(c.part.mesh, cut, g.pose, section);
      const auto t2 = Clock::now();
      const std::size_t before = contacts.size();
      g.status = find_contacts(section, c.part.mesh, g.pose, c.region, c.params.epsilon, contacts);
      if (g.status != core::GraspStatus::kContacts) contacts.resize(before);
      g.contact_begin = static_cast<std::uint32_t>(before);  // local for now, made global by assemble_contacts
      g.contact_count = static_cast<std::uint32_t>(contacts.size() - before);
      const auto t3 = Clock::now();
      times.slicing += std::chrono::duration<double>(t2 - t1).count();
      times.contacts += std::chrono::duration<double>(t3 - t2).count();
      if (options.on_evaluated && g.status == core::GraspStatus::kContacts)
        options.on_evaluated(g, std::numeric_limits<double>::quiet_NaN());
    }
  }
  return true;
}

// Stage 3: the positions' contacts concatenated in grid order, so the database is the same whatever the thread
// count. Reserved once and each position's list freed as it is copied: the contacts are held about twice at the
// peak, not three times and more as growing by doubling would.
void assemble_contacts(core::GraspSet& set, const std::vector<std::pair<int, int>>& positions,
                       std::vector<std::vector<core::Contact>>& contacts_of) {
  const core::GridShape& grid = set.grid;
  std::size_t total_contacts = 0;
  for (const auto& c : contacts_of) total_contacts += c.size();
  set.contacts.reserve(total_contacts);
  std::size_t offset = 0;
  for (std::size_t w = 0; w < positions.size(); ++w) {
    const auto [s, i_d] = positions[w];
    for (int it = 0; it < grid.n_theta; ++it)
      for (int ip = 0; ip < grid.n_phi; ++ip) {
        core::GraspSample& g = set.samples[grid.flat({s, i_d, it, ip})];
        if (g.contact_count) g.contact_begin += static_cast<std::uint32_t>(offset);
        else g.contact_begin = static_cast<std::uint32_t>(offset);
      }
    set.contacts.insert(set.contacts.end(), contacts_of[w].begin(), contacts_of[w].end());
    offset += contacts_of[w].size();
    std::vector<core::Contact>().swap(contacts_of[w]);
  }
}

// A part whose thinnest extent is many times the opening was most likely read in the wrong unit (a file in mm
// taken for metres grows a thousandfold): said beside the grid's limit, which is what such a part reaches first.
constexpr double kFarTooLarge = 10.0;
std::string units_hint(const geom::Part& part, const core::GripperSpec& gripper) {
  const Eigen::Vector3d size = part.report.bounds.size();
  if (!(size.minCoeff() > kFarTooLarge * gripper.max_opening)) return "";
  return "; the part is " + core::short_number(size.x(), 4) + " x " + core::short_number(size.y(), 4) + " x " +
         core::short_number(size.z(), 4) + " mm, its thinnest extent " +
         core::short_number(size.minCoeff() / gripper.max_opening, 3) + " times the gripper's " +
         core::short_number(gripper.max_opening, 4) + " mm opening: are its units right (--units)?";
}
}  // namespace

core::GraspSet generate_grasps(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                               const core::Params& params, const GenerateOptions& options, PhaseTimes* times) {
  core::GraspSet set;
  set.grid = plan_grid(part, skeleton, params);
  if (set.grid.paper_total > kMaxSamples)
    throw core::InputError(part.file, "delta_d", "the grid has " + std::to_string(set.grid.paper_total) + " samples, more than the limit of " +
                                              std::to_string(kMaxSamples) + ": use a larger delta_d or larger angular steps" +
                                              units_hint(part, gripper));
  stamp_inputs(set, part, gripper, params);
  set.samples.resize(set.grid.total);

  // one work item per skeleton position (segment, i_d): all its orientations share one near-triangle list
  std::vector<std::pair<int, int>> positions;
  for (int s = 0; s < static_cast<int>(set.grid.n_d.size()); ++s)
    for (int i = 0; i < set.grid.n_d[s]; ++i) positions.emplace_back(s, i);
  std::vector<std::vector<core::Contact>> contacts_of(positions.size());
  PositionContext context{part, set.grid, params, collide::GripperCollider(part.mesh, gripper), core::grasp_region(gripper),
                          core::grasp_region_radius(gripper) * (1.0 + 1e-9) + 1e-9, geom::TriangleIndex(part.mesh), {}};
  for (int s = 0; s < static_cast<int>(skeleton.segments.size()); ++s) context.frames.push_back(segment_frame(skeleton, s));

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex times_mutex;
  PhaseTimes total_times;
  auto worker = [&] {
    PhaseTimes local;
    for (std::size_t w; !stop && (w = next++) < positions.size();) {
      if ((options.cancel && options.cancel->load()) ||
          !evaluate_position(context, positions[w].first, positions[w].second, set, contacts_of[w], options, local)) {
        stop = true;
        break;
      }
      if (options.progress) options.progress(++done, positions.size());
    }
    std::lock_guard<std::mutex> lock(times_mutex);
    total_times.collision += local.collision;
    total_times.slicing += local.slicing;
    total_times.contacts += local.contacts;
  };
  core::run_workers(options.threads, positions.size(), worker);
  if (stop) throw Cancelled();
  assemble_contacts(set, positions, contacts_of);
  if (times) *times = total_times;
  return set;
}

}  // namespace pinch::grasp
