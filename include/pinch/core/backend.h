// Libraries opened when first used instead of at start-up: Pinch's plugins (Open3D's pose estimation, sdformat's
// reader) and Mesa's OSMesa. Linked into every program, their loading cost each process more than its work.
#pragma once
#include <string>

namespace pinch::core {

/// The address of `symbol` in Pinch's plugin `name`: libpinch_NAME.so beside the running program (or the module
/// that holds this code), in its parent folder, or in the build folder it was made in; opened on first use and
/// kept open. Throws std::runtime_error, one line naming the library and where it looked.
void* plugin_symbol(const std::string& name, const char* symbol);

/// The C++ function of type F that plugin `name`'s entry point `accessor` (a C function taking nothing) returns the
/// address of.
template <typename F>
F plugin_function(const std::string& name, const char* accessor) {
  using Accessor = void* (*)();
  return reinterpret_cast<F>(reinterpret_cast<Accessor>(plugin_symbol(name, accessor))());
}

/// The same for a system library by its file name (e.g. libOSMesa.so.8), found by the dynamic loader's search.
void* system_symbol(const std::string& file, const char* symbol);

}  // namespace pinch::core
