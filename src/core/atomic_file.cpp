// Temporary-then-rename file output, and whole-file reads with clear errors.
#include "pinch/core/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "pinch/core/error.h"

namespace pinch::core {

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
  temp_ = target_ + ".tmp." + std::to_string(::getpid());
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicOutput::commit() {
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw core::InputError(target_, "", "cannot replace the file: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path(), std::ios::binary | std::ios::trunc);
    if (!f) throw core::InputError(path, "", "cannot write the file (is the folder there and writable?)");
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) throw core::InputError(path, "", "write failed (disk full?)");
  }
  out.commit();
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::InputError(path, "", "no such file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw core::InputError(path, "", "cannot open the file");
  // sized once from the file's length (a string stream grows by doubling, then copies out: three times the file)
  std::string bytes;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) bytes.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  while (f) {
    f.read(buffer, sizeof buffer);
    bytes.append(buffer, static_cast<std::size_t>(f.gcount()));
  }
  if (f.bad()) throw core::InputError(path, "", "read error");
  return bytes;
}

}  // namespace pinch::core
