// Opening plugins and system libraries on first use (dlopen), once per process.
#include "pinch/core/backend.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

#ifndef PINCH_PLUGIN_DIR
#define PINCH_PLUGIN_DIR ""
#endif

namespace pinch::core {

namespace {
std::mutex opened_mutex;
std::map<std::string, void*>& opened() {
  static std::map<std::string, void*> handles;  // never closed: their code may run until exit
  return handles;
}

// where the code that asks lives: the program itself, or the Python module that holds this library
std::filesystem::path own_folder() {
  Dl_info info{};
  std::error_code ec;
  if (dladdr(reinterpret_cast<void*>(&plugin_symbol), &info) && info.dli_fname && std::string(info.dli_fname).find('/') != std::string::npos)
    return std::filesystem::absolute(info.dli_fname, ec).parent_path();
  return std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
}

void* open_once(const std::string& key, const std::vector<std::string>& candidates, const std::string& looked) {
  const std::lock_guard<std::mutex> lock(opened_mutex);
  if (const auto it = opened().find(key); it != opened().end()) return it->second;
  std::string why;
  for (const auto& c : candidates) {
    // RTLD_LOCAL: a library's own symbols (OSMesa's gl*) stay its own
    if (void* h = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) return opened()[key] = h;
    if (const char* e = dlerror(); e && why.empty()) why = e;
  }
  throw std::runtime_error(key + ": cannot be opened (" + looked + (why.empty() ? "" : "; " + why) + ")");
}

void* symbol_in(void* handle, const std::string& library, const char* symbol) {
  if (void* s = dlsym(handle, symbol)) return s;
  throw std::runtime_error(library + ": has no " + symbol);
}
}  // namespace

void* plugin_symbol(const std::string& name, const char* symbol) {
  const std::string file = "libpinch_" + name + ".so";
  const std::filesystem::path here = own_folder();
  std::vector<std::string> candidates{(here / file).string(), (here.parent_path() / file).string()};
  if (*PINCH_PLUGIN_DIR) candidates.push_back((std::filesystem::path(PINCH_PLUGIN_DIR) / file).string());
  std::string looked = "looked in " + here.string() + ", " + here.parent_path().string();
  if (*PINCH_PLUGIN_DIR) looked += " and " + std::string(PINCH_PLUGIN_DIR);
  return symbol_in(open_once(file, candidates, looked), file, symbol);
}

void* system_symbol(const std::string& file, const char* symbol) {
  return symbol_in(open_once(file, {file}, "the system's library path"), file, symbol);
}

}  // namespace pinch::core
