// numpy views of Pinch's data: Eigen vectors and poses shown in place (no copy) with their owner kept alive.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>
#include <vector>

namespace pinch::python {

namespace py = pybind11;

/// N×3 float64 over vectors of Eigen::Vector3d (contiguous doubles), owned by `owner`.
inline py::array points_view(const std::vector<Eigen::Vector3d>& v, py::handle owner) {
  return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t{3}},
                   {static_cast<py::ssize_t>(sizeof(Eigen::Vector3d)), static_cast<py::ssize_t>(sizeof(double))},
                   v.empty() ? nullptr : v.data()->data(), owner);
}

/// N×4×4 float64 over the Eigen::Isometry3d member `pose` of each element of `v` (column-major 4×4 each, one element
/// `sizeof(T)` bytes after the last): strides make row r, column c read (r, c).
template <class T>
py::array poses_view(const std::vector<T>& v, const Eigen::Isometry3d T::*pose, py::handle owner) {
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t{4}, py::ssize_t{4}},
                   {static_cast<py::ssize_t>(sizeof(T)), d, 4 * d}, v.empty() ? nullptr : (v[0].*pose).data(), owner);
}

/// The same over a vector of poses.
inline py::array poses_view(const std::vector<Eigen::Isometry3d>& v, py::handle owner) {
  static_assert(sizeof(Eigen::Isometry3d) == 16 * sizeof(double));
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t{4}, py::ssize_t{4}},
                   {16 * d, d, 4 * d}, v.empty() ? nullptr : v.data()->data(), owner);
}

/// A copy into a new array, for data that is not laid out as numpy wants it.
template <class T>
py::array_t<T> copied(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// A 4×4 (or N×4×4) array as poses; throws ValueError naming `what` for another shape or a non-finite value.
std::vector<Eigen::Isometry3d> poses_from(const py::array& a, const char* what);
Eigen::Isometry3d pose_from(const py::array& a, const char* what);
std::vector<Eigen::Vector3d> points_from(const py::array& a, const char* what);

}  // namespace pinch::python
