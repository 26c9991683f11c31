// ACRONYM's grasp file (field_formats.h): the HDF5 datasets its tools read, in metres, written atomically.
#include <array>

#include "hdf5_file.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/field_formats.h"

namespace pinch::io {

namespace {
constexpr double kM = 1e-3;  // mm to m

// ACRONYM keeps its scalars and names as scalar datasets, not attributes
void scalar(hid_t file, const std::string& name, double value, const std::string& path) {
  h5::Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  h5::Handle d(H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.valid() || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0)
    throw core::InputError(path, name, "HDF5 write failed (disk full?)");
}

void text(hid_t file, const std::string& name, const std::string& value, const std::string& path) {
  h5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  h5::Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  h5::Handle d(H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  if (!d.valid() || H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, stored.data()) < 0)
    throw core::InputError(path, name, "HDF5 write failed (disk full?)");
}
}  // namespace

void write_acronym(const std::string& path, const FieldExport& e) {
  h5::QuietErrors quiet;
  core::AtomicOutput out(path);
  {
    h5::Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
    h5::Handle file(H5Fcreate(out.temp_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
    if (!file.valid()) throw core::InputError(path, "", "cannot create the file (is the folder there and writable?)");
    h5::Writer w(file, path);
    for (const char* g : {"/grasps", "/grasps/qualities", "/grasps/qualities/flex", "/object", "/gripper"}) w.group(g);
    std::vector<double> transforms;
    std::vector<std::int32_t> success;
    for (const ExportGrasp& g : e.grasps) {
      Eigen::Matrix4d T = (g.part_T_gripper * e.hand.gripper_T_base).matrix();
      T.block<3, 1>(0, 3) *= kM;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) transforms.push_back(T(r, c));
      success.push_back(g.success ? 1 : 0);
    }
    const hsize_t n = e.grasps.size();
    w.dataset("/grasps/transforms", H5T_NATIVE_DOUBLE, {n, 4, 4}, transforms.data());
    w.dataset("/grasps/qualities/flex/object_in_gripper", H5T_NATIVE_INT32, {n}, success.data());
    text(file, "/object/file", e.part_file, path);
    scalar(file, "/object/scale", e.part_file_to_metre, path);
    scalar(file, "/object/mass", e.mass, path);
    const std::array<double, 3> com{e.centre_of_mass.x() * kM, e.centre_of_mass.y() * kM, e.centre_of_mass.z() * kM};
    w.dataset("/object/com", H5T_NATIVE_DOUBLE, {3}, com.data());
    scalar(file, "/object/density", e.density, path);
    scalar(file, "/object/friction", e.friction, path);
    text(file, "/gripper/type", e.hand.name, path);
    // what ACRONYM's readers ignore and a person needs: where the grasps came from and what their fields mean
    w.attr_string("/", "pinch_source", e.database);
    w.attr_string("/", "pinch_conventions",
                  "grasps/transforms: the pose of the hand's base link " + e.hand.base_link +
                      " in the mesh frame (the mesh file's axes scaled by object/scale to metres), 4x4 homogeneous, m; "
                      "object/com in m in that frame; object/mass kg; object/density kg/m3; object/friction mu");
    w.attr_string("/grasps/qualities/flex/object_in_gripper", "pinch_rule", e.success_rule);
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw core::InputError(path, "", "HDF5 flush failed (disk full?)");
  }
  out.commit();
}

}  // namespace pinch::io
