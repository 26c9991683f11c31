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
#include "pinch/geom/average_radius.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/inside.h"
#include "pinch/grasp/contacts.h"
#include "pinch/grasp/sampling_grid.h"
#include "pinch/io/json_files.h"

namespace pinch::grasp {

core::GridShape plan_grid(const geom::Part& part, const core::Skeleton& skeleton, const core::Params& params) {
  const double R = std::isfinite(params.average_radius) ? params.average_radius
                                                        : geom::mean_surface_distance(part.mesh, skeleton);
  return make_grid(skeleton, params, R);
}

std::vector<std::string> check_skeleton(const geom::Part& part, const core::Skeleton& skeleton, const core::Params& params,
                                        const std::string& skeleton_file) {
  std::vector<std::string> warnings;
  const auto& b = part.report.bounds;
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

core::GraspSet generate_grasps(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                               const core::Params& params, const GenerateOptions& options, PhaseTimes* times) {
  using Clock = std::chrono::steady_clock;
  core::GraspSet set;
  set.grid = plan_grid(part, skeleton, params);
  const core::GridShape& grid = set.grid;
  if (grid.paper_total > kMaxSamples)
    throw core::InputError("", "delta_d", "the grid has " + std::to_string(grid.paper_total) + " samples, more than the limit of " +
                                              std::to_string(kMaxSamples) + ": use a larger delta_d or larger angular steps");
  core::Params used = params;
  used.average_radius = grid.average_radius;
  used.delta_theta = grid.delta_theta;
  used.delta_phi = grid.delta_phi;
  used.pad_radius = std::isfinite(params.pad_radius) ? params.pad_radius : core::pad_contact_radius(gripper);
  set.part_file = part.file;
  set.part_sha256 = part.sha256;
  set.part_units = io::units_name(part.units);
  set.repair_json = part.repair.to_json();
  set.skeleton_json = io::skeleton_to_json(skeleton);
  set.gripper_json = io::gripper_to_json(gripper);
  set.params_json = io::params_to_json(used);
  set.centre_of_mass = part.report.centre_of_mass;
  set.max_radius = part.report.max_radius;
  set.volume = part.report.volume;
  set.pad_radius = used.pad_radius;
  set.samples.resize(grid.total);

  // one work item per skeleton position (segment, i_d): all its orientations share one near-triangle list
  std::vector<std::pair<int, int>> positions;
  for (int s = 0; s < static_cast<int>(grid.n_d.size()); ++s)
    for (int i = 0; i < grid.n_d[s]; ++i) positions.emplace_back(s, i);
  std::vector<std::vector<core::Contact>> contacts_of(positions.size());

  const collide::GripperCollider collider(part.mesh, gripper);
  const core::GraspRegion region = core::grasp_region(gripper);
  const double reach = core::grasp_region_radius(gripper) * (1.0 + 1e-9) + 1e-9;
  std::vector<SegmentFrame> frames;
  for (int s = 0; s < static_cast<int>(skeleton.segments.size()); ++s) frames.push_back(segment_frame(skeleton, s));

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex times_mutex;
  PhaseTimes total_times;
  auto worker = [&] {
    PhaseTimes local;
    std::vector<geom::SectionSegment> section;
    for (std::size_t w; !stop && (w = next++) < positions.size();) {
      if (options.cancel && options.cancel->load()) { stop = true; break; }
      const auto [s, i_d] = positions[w];
      const double d = i_d * grid.delta_d;
      const std::vector<int> near = geom::triangles_near(part.mesh, frames[s].origin + d * frames[s].t, reach);
      std::vector<core::Contact>& contacts = contacts_of[w];
      for (int it = 0; it < grid.n_theta && !stop; ++it) {
        if (options.cancel && options.cancel->load()) { stop = true; break; }
        for (int ip = 0; ip < grid.n_phi; ++ip) {
          const core::GridIndex gi{s, i_d, it, ip};
          core::GraspSample& g = set.samples[grid.flat(gi)];
          g.index = gi;
          g.d = d;
          g.theta = it * grid.delta_theta;
          g.phi = ip * grid.delta_phi;
          g.pose = grasp_pose(frames[s], g.d, g.theta, g.phi);
          const auto t0 = Clock::now();
          const bool hit = collider.collides(g.pose);
          const auto t1 = Clock::now();
          local.collision += std::chrono::duration<double>(t1 - t0).count();
          if (hit) { g.status = core::GraspStatus::kCollision; continue; }
          section.clear();
          geom::slice_plane(part.mesh, near, g.pose, section);
          const auto t2 = Clock::now();
          const std::size_t before = contacts.size();
          g.status = find_contacts(section, part.mesh, g.pose, region, params.epsilon, contacts);
          if (g.status != core::GraspStatus::kContacts) contacts.resize(before);
          g.contact_begin = static_cast<std::uint32_t>(before);  // local for now, made global below
          g.contact_count = static_cast<std::uint32_t>(contacts.size() - before);
          const auto t3 = Clock::now();
          local.slicing += std::chrono::duration<double>(t2 - t1).count();
          local.contacts += std::chrono::duration<double>(t3 - t2).count();
          if (options.on_evaluated && g.status == core::GraspStatus::kContacts)
            options.on_evaluated(g, std::numeric_limits<double>::quiet_NaN());
        }
      }
      const std::size_t n = ++done;
      if (options.progress) options.progress(n, positions.size());
    }
    std::lock_guard<std::mutex> lock(times_mutex);
    total_times.collision += local.collision;
    total_times.slicing += local.slicing;
    total_times.contacts += local.contacts;
  };
  core::run_workers(options.threads, positions.size(), worker);
  if (stop) throw Cancelled();

  // concatenate per-position contacts in grid order: the database is the same whatever the thread count. Reserved
  // once and each position's list freed as it is copied, so the contacts are held about twice at the peak, not
  // three times and more (growing by doubling kept the old and new arrays and every list: 312 MB on the scan-like
  // con-rod, against 300 allowed)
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
  if (times) *times = total_times;
  return set;
}

}  // namespace pinch::grasp
