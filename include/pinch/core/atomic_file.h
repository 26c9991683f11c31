// Atomic output: write to a temporary file beside the target, then rename, so no half-written file is ever seen.
#pragma once
#include <string>

namespace pinch::core {

/// Holds a temporary path next to `target`; commit() renames it over the target, the destructor removes it otherwise.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const std::string& temp_path() const { return temp_; }
  void commit();

 private:
  std::string target_, temp_;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically; throws InputError(path, "", why) when the folder is not writable.
void write_file_atomically(const std::string& path, const std::string& content);

/// Reads a whole file; throws InputError(path, "", why) when missing or unreadable.
std::string read_file(const std::string& path);

}  // namespace pinch::core
