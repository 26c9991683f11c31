// Monte-Carlo p_hold over the robust set, one sample per work item (hold_probability.h).
#include "pinch/grasp/hold_probability.h"

#include <atomic>
#include <cmath>

#include "pinch/collide/gripper_collider.h"
#include "pinch/core/parallel.h"
#include "pinch/grasp/contacts.h"
#include "pinch/grasp/load_resistance.h"

namespace pinch::grasp {

namespace {
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
// uniform in (0, 1]: the top 53 bits, never 0 so that the logarithm is finite
double uniform(std::uint64_t& state) { return (double(splitmix64(state) >> 11) + 1.0) * 0x1.0p-53; }
}  // namespace

Draw standard_draw(std::uint64_t sample, std::uint64_t draw) {
  std::uint64_t state = sample * 0x100000001B3ull ^ (draw + 1) * 0xD6E8FEB86659FD93ull;
  double z[12];
  for (int k = 0; k < 12; k += 2) {
    const double radius = std::sqrt(-2.0 * std::log(uniform(state))), angle = 2.0 * M_PI * uniform(state);
    z[k] = radius * std::cos(angle);
    z[k + 1] = radius * std::sin(angle);
  }
  return {{z[0], z[1], z[2]}, {z[3], z[4], z[5]}, {z[6], z[7], z[8]}, z[9], z[10]};
}

std::vector<double> hold_probability(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                                     const core::GraspSet& set, const GenerateOptions& options) {
  if (params.draws <= 0) return {};
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (set.scores.flags[i] & core::GraspScores::kRobust) todo.push_back(i);
  std::vector<double> p(set.samples.size(), 0.0);
  const collide::GripperCollider collider(part.mesh, gripper);
  const geom::TriangleIndex triangles(part.mesh);
  const LoadModel nominal = load_model(set, params);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  auto worker = [&] {
    std::vector<geom::SectionSegment> section;
    std::vector<core::Contact> contacts;
    for (std::size_t k; !stop && (k = next++) < todo.size();) {
      if (options.cancel && options.cancel->load()) { stop = true; break; }
      const std::size_t i = todo[k];
      int held = 0;
      for (int d = 0; d < params.draws; ++d) {
        const Draw z = standard_draw(i, static_cast<std::uint64_t>(d));
        const Eigen::Vector3d rot = params.sigma_rotation * z.rotation;
        Eigen::Isometry3d pose = set.samples[i].pose * Eigen::Translation3d(params.sigma_translation * z.translation);
        if (rot.norm() > 0.0) pose.rotate(Eigen::AngleAxisd(rot.norm(), rot.normalized()));
        if (collider.collides(pose)) continue;
        if (contacts_at(triangles, gripper, pose, params.epsilon, section, contacts) != core::GraspStatus::kContacts) continue;
        LoadModel m = nominal;
        m.mu = std::max(0.0, nominal.mu * (1.0 + params.sigma_mu * z.mu));
        m.mass = std::max(0.0, nominal.mass * (1.0 + params.sigma_mass * z.mass));
        m.centre_of_mass = nominal.centre_of_mass + params.sigma_com * z.centre_of_mass;
        held += load_resistance(contacts.data(), contacts.size(), pose, {}, straight_down_gravity(pose), m).lambda >= 1.0;
      }
      p[i] = double(held) / double(params.draws);
      const std::size_t n = ++done;
      if (options.progress && (n % 16 == 0 || n == todo.size())) options.progress(n, todo.size());
    }
  };
  core::run_workers(options.threads, todo.size(), worker);
  if (stop) throw Cancelled();
  return p;
}

}  // namespace pinch::grasp
