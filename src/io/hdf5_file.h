// Thin RAII and typed helpers over the HDF5 C API, shared by the database reader and writer.
#pragma once
#include <hdf5.h>

#include <string>
#include <vector>

#include "pinch/core/error.h"

namespace pinch::io::h5 {

/// Owns one hid_t and closes it with the right function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { if (id_ >= 0) close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// Silences HDF5's own error stack printing for the lifetime of the object; we report errors ourselves.
struct QuietErrors {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  QuietErrors() { H5Eget_auto2(H5E_DEFAULT, &func, &data); H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

class Writer {
 public:
  explicit Writer(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
  void group(const std::string& name);
  void attr_string(const std::string& object, const std::string& name, const std::string& value);
  void attr_double(const std::string& object, const std::string& name, double value);
  void attr_int(const std::string& object, const std::string& name, long value);
  void dataset(const std::string& name, hid_t mem_type, const std::vector<hsize_t>& dims, const void* data);

 private:
  void check(herr_t r, const std::string& what) const;
  hid_t file_;
  std::string path_;
};

class Reader {
 public:
  Reader(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
  bool has_attr(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  double attr_double(const std::string& object, const std::string& name) const;
  long attr_int(const std::string& object, const std::string& name) const;
  /// One scalar attribute of `type` into `value`; `what` ("number", "integer") names it in errors.
  void attr_scalar(const std::string& object, const std::string& name, hid_t type, void* value, const char* what) const;
  /// Dimensions of a dataset; fails unless its rank is `rank` and every size is at most `max_elems` in total.
  std::vector<hsize_t> dims(const std::string& name, int rank, hsize_t max_elems) const;
  void read(const std::string& name, hid_t mem_type, void* out) const;
  [[noreturn]] void fail(const std::string& field, const std::string& why) const { throw core::InputError(path_, field, why); }

 private:
  hid_t file_;
  std::string path_;
};

}  // namespace pinch::io::h5
