// The closed form of λ over the soft-pad model, and the load wrench of the part's weight (load_resistance.h).
#include "pinch/grasp/load_resistance.h"

#include <cmath>
#include <limits>

#include "pinch/grasp/contact_patch.h"


namespace pinch::grasp {

LoadResistance load_resistance_closed_form(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                           const Eigen::Vector3d& pinch_axis, const std::array<core::PadPatch, 2>& pads,
                                           const LoadModel& model) {
  const Eigen::Vector3d x = pinch_axis.normalized();
  const double f_x = std::abs(force.dot(x)), f_t = (force - force.dot(x) * x).norm();
  const double m_x = std::abs(moment.dot(x)), m_t = (moment - moment.dot(x) * x).norm();
  const double F = model.grip_force, mu = model.mu;
  const core::PadPatch& off = force.dot(x) > 0.0 ? pads[0] : pads[1];  // the pad the load along x unloads
  const double b = pads[0].torsion_radius + pads[1].torsion_radius, c = pads[0].tilt_radius + pads[1].tilt_radius;
  // each limit as (numerator, denominator): λ ≤ numerator / denominator
  const std::array<std::pair<double, double>, 4> limits{{{2.0 * mu * F, f_t + mu * f_x},
                                                          {mu * b * F, m_x + mu * off.torsion_radius * f_x},
                                                          {c * F, m_t + off.tilt_radius * f_x},
                                                          {F, f_x}}};
  LoadResistance out{kUnloadedLambda, BindingLimit::kUnloaded};
  const double scale = std::max(0.5 * c, 1e-9);
  for (std::size_t k = 0; k < limits.size(); ++k) {
    const auto [num, den] = limits[k];
    // a load this small against the scale of the wrench is no load: rounding must not pick the binding limit
    if (!(den > 1e-12 * (force.norm() + moment.norm() / scale) && den > 0.0)) continue;
    const double lambda = num / den;
    if (lambda < out.lambda) out = {lambda, static_cast<BindingLimit>(k + 1)};
  }
  return out;
}

LoadResistance load_resistance_closed_form(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                           const Eigen::Vector3d& pinch_axis, const LoadModel& model) {
  const core::PadPatch disc = disc_patch(model.pad_radius);
  return load_resistance_closed_form(force, moment, pinch_axis, {disc, disc}, model);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> load_wrench(const Eigen::Vector3d& origin, const Eigen::Vector3d& gravity_direction,
                                                        const LoadModel& model) {
  const Eigen::Vector3d f = model.mass * (model.gravity + model.lift_acceleration) * gravity_direction.normalized();
  return {f, (model.centre_of_mass - origin).cross(f)};
}

PinchLine pinch_line(const core::Contact* contacts, std::size_t count, const Eigen::Isometry3d& pose,
                     const std::array<core::PadPatch, 2>& pads) {
  Eigen::Vector3d centroid[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int n[2] = {0, 0};
  for (std::size_t i = 0; i < count; ++i) {
    const int f = contacts[i].finger == 2 ? 1 : 0;
    centroid[f] += contacts[i].point;
    ++n[f];
  }
  PinchLine line;
  line.axis = pose.linear().col(0);
  line.pads = pads;
  line.valid = n[0] > 0 && n[1] > 0;
  line.origin = line.valid ? Eigen::Vector3d(0.5 * (centroid[0] / n[0] + centroid[1] / n[1])) : pose.translation();
  return line;
}

LoadResistance load_resistance(const PinchLine& line, const Eigen::Vector3d& gravity_direction, const LoadModel& model) {
  if (!line.valid) return {};
  const auto [f, m] = load_wrench(line.origin, gravity_direction, model);
  std::array<core::PadPatch, 2> pads = line.pads;
  for (core::PadPatch& p : pads)
    if (!(p.area > 0.0)) p = disc_patch(model.pad_radius);
  return load_resistance_closed_form(f, m, line.axis, pads, model);
}

LoadResistance load_resistance(const core::Contact* contacts, std::size_t count, const Eigen::Isometry3d& pose,
                               const std::array<core::PadPatch, 2>& pads, const Eigen::Vector3d& gravity_direction,
                               const LoadModel& model) {
  return load_resistance(pinch_line(contacts, count, pose, pads), gravity_direction, model);
}

LoadModel load_model(const core::GraspSet& set, const core::Params& params) {
  LoadModel m;
  m.grip_force = params.grip_force;
  m.mu = params.mu;
  m.pad_radius = set.pad_radius;
  m.mass = params.density * set.volume * 1e-9;  // kg/m³ · mm³
  m.lift_acceleration = params.lift_acceleration;
  m.centre_of_mass = set.centre_of_mass;
  return m;
}

}  // namespace pinch::grasp
