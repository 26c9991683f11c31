// What every fuzz target shares: the input bytes as a file (Pinch's readers take paths, as users give them), and
// the rule that a reader may refuse input only with core::InputError. Anything else escaping is a crash to fix.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "pinch/core/error.h"

namespace pinch::fuzz {

/// Writes the input to this process's own file with the given extension (readers choose formats by it).
inline std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  // this process's own name, of one length whatever the pid, so that nothing a reader does with the path (its
  // length, its characters) varies between two runs of the same inputs
  char name[64];
  std::snprintf(name, sizeof name, "/tmp/pinch-fuzz-%010d", static_cast<int>(getpid()));
  const std::string path = name + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return path;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

/// Runs a reader; a clean refusal is fine, other exceptions propagate and libFuzzer reports them.
template <class Reader>
int accept_or_refuse(Reader&& read) {
  try {
    read();
  } catch (const core::InputError&) {
  }
  return 0;
}

}  // namespace pinch::fuzz
