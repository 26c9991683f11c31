// Typed attribute and dataset access over the HDF5 C API, with object timestamps switched off.
#include "hdf5_file.h"

namespace pinch::io::h5 {

void Writer::check(herr_t r, const std::string& what) const {
  if (r < 0) throw core::InputError(path_, what, "HDF5 write failed");
}

void Writer::group(const std::string& name) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl, 0);
  Handle g(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) check(-1, name);
}

static hid_t open_object(hid_t file, const std::string& object) { return H5Oopen(file, object.c_str(), H5P_DEFAULT); }

void Writer::attr_string(const std::string& object, const std::string& name, const std::string& value) {
  Handle obj(open_object(file_, object), H5Oclose);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  check(a.valid() ? H5Awrite(a, type, v.data()) : -1, object + "@" + name);
}

void Writer::attr_double(const std::string& object, const std::string& name, double value) {
  Handle obj(open_object(file_, object), H5Oclose);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(a.valid() ? H5Awrite(a, H5T_NATIVE_DOUBLE, &value) : -1, object + "@" + name);
}

void Writer::attr_int(const std::string& object, const std::string& name, long value) {
  Handle obj(open_object(file_, object), H5Oclose);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  check(a.valid() ? H5Awrite(a, H5T_NATIVE_LONG, &value) : -1, object + "@" + name);
}

void Writer::dataset(const std::string& name, hid_t mem_type, const std::vector<hsize_t>& dims, const void* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl, 0);
  hid_t file_type = mem_type;
  if (H5Tequal(mem_type, H5T_NATIVE_DOUBLE) > 0) file_type = H5T_IEEE_F64LE;
  else if (H5Tequal(mem_type, H5T_NATIVE_INT32) > 0) file_type = H5T_STD_I32LE;
  else if (H5Tequal(mem_type, H5T_NATIVE_UINT32) > 0) file_type = H5T_STD_U32LE;
  else if (H5Tequal(mem_type, H5T_NATIVE_UINT8) > 0) file_type = H5T_STD_U8LE;
  Handle d(H5Dcreate2(file_, name.c_str(), file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  if (!d.valid()) check(-1, name);
  bool empty = false;
  for (auto n : dims) empty |= n == 0;
  if (!empty) check(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

bool Reader::has_attr(const std::string& object, const std::string& name) const {
  return H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string Reader::attr_string(const std::string& object, const std::string& name) const {
  if (H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) fail(object + "@" + name, "missing");
  Handle a(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0) fail(object + "@" + name, "expected a fixed-length string");
  const std::size_t n = H5Tget_size(type);
  if (n == 0 || n > (64u << 20)) fail(object + "@" + name, "string size out of range");
  std::string s(n, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem, n);
  H5Tset_strpad(mem, H5T_STR_NULLPAD);
  if (H5Aread(a, mem, s.data()) < 0) fail(object + "@" + name, "unreadable");
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

void Reader::attr_scalar(const std::string& object, const std::string& name, hid_t type, void* value, const char* what) const {
  if (H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) fail(object + "@" + name, "missing");
  Handle a(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(a), H5Sclose);
  if (H5Sget_simple_extent_npoints(space) != 1) fail(object + "@" + name, std::string("expected one ") + what);
  if (H5Aread(a, type, value) < 0) fail(object + "@" + name, std::string("not ") + (what[0] == 'i' ? "an " : "a ") + what);
}

double Reader::attr_double(const std::string& object, const std::string& name) const {
  double v = 0.0;
  attr_scalar(object, name, H5T_NATIVE_DOUBLE, &v, "number");
  return v;
}

long Reader::attr_int(const std::string& object, const std::string& name) const {
  long v = 0;
  attr_scalar(object, name, H5T_NATIVE_LONG, &v, "integer");
  return v;
}

std::vector<hsize_t> Reader::dims(const std::string& name, int rank, hsize_t max_elems) const {
  if (H5Lexists(file_, name.c_str(), H5P_DEFAULT) <= 0) fail(name, "missing dataset");
  Handle d(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(name, "not a dataset");
  Handle space(H5Dget_space(d), H5Sclose);
  if (H5Sget_simple_extent_ndims(space) != rank) fail(name, "expected rank " + std::to_string(rank));
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t total = 1;
  for (auto n : dims) {
    if (n > max_elems || (n && total > max_elems / n)) fail(name, "too large");
    total *= n;
  }
  return dims;
}

void Reader::read(const std::string& name, hid_t mem_type, void* out) const {
  Handle d(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(d), H5Sclose);
  if (H5Sget_simple_extent_npoints(space) == 0) return;
  if (H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) fail(name, "unreadable or of the wrong type");
}

}  // namespace pinch::io::h5
