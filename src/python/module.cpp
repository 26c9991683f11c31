// The pinch Python module (pybind11): the pipeline of the command line, with numpy arrays and Python exceptions.
#include "arrays.h"
#include "pinch/core/error.h"
#include "pinch/grasp/generate.h"

namespace pinch::python {

void bind_offline(py::module_& m);
void bind_databases(py::module_& m);
void bind_online(py::module_& m);

namespace {
std::vector<Eigen::Isometry3d> checked_poses(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const char* what) {
  const bool one = a.ndim() == 2;
  if (!((one && a.shape(0) == 4 && a.shape(1) == 4) || (a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4)))
    throw core::InputError("", what, "expected a 4×4 pose or N×4×4 poses");
  const std::size_t n = one ? 1 : static_cast<std::size_t>(a.shape(0));
  std::vector<Eigen::Isometry3d> out(n);
  const double* d = a.data();
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) T(r, c) = d[k * 16 + r * 4 + c];
    if (!T.allFinite()) throw core::InputError("", what, "a pose is not finite");
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if (!(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0 || !T.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
      throw core::InputError("", what, "a pose is not a rigid transform (rotation and translation, last row 0 0 0 1)");
    out[k].matrix() = T;
  }
  return out;
}
}  // namespace

std::vector<Eigen::Isometry3d> poses_from(const py::array& a, const char* what) { return checked_poses(a, what); }

Eigen::Isometry3d pose_from(const py::array& a, const char* what) {
  if (a.ndim() != 2) throw core::InputError("", what, "expected a 4×4 pose");
  return checked_poses(a, what)[0];
}

std::vector<Eigen::Vector3d> points_from(const py::array& in, const char* what) {
  const py::array_t<double, py::array::c_style | py::array::forcecast> a(in);
  if (a.ndim() != 2 || a.shape(1) != 3) throw core::InputError("", what, "expected N×3 points (mm)");
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = Eigen::Vector3d(a.at(k, 0), a.at(k, 1), a.at(k, 2));
    if (!out[k].allFinite()) throw core::InputError("", what, "a point is not finite");
  }
  return out;
}

}  // namespace pinch::python

PYBIND11_MODULE(pinch, m) {
  namespace py = pybind11;
  m.doc() = "Pinch: two-finger grasps for bin picking. Millimetres and the part frame unless a name says otherwise; "
            "poses are 4×4 homogeneous T_a_b (b's frame in a's), gripper frame G: x pinching, z approach, origin the grasp point.";
  static py::exception<pinch::core::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<pinch::grasp::Cancelled> cancelled(m, "Cancelled", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pinch::core::InputError& e) {
      input_error(e.what());  // the CLI's one line, without its "pinch: error: "
    } catch (const pinch::grasp::Cancelled& e) {
      cancelled(e.what());
    }
  });
  pinch::python::bind_offline(m);
  pinch::python::bind_databases(m);
  pinch::python::bind_online(m);
}
