// The studio's status line as a typed result: what the last action said, and whether it failed.
#pragma once
#include <string>

namespace pinch::studio {

struct Status {
  enum class Kind { kInfo, kError };
  Kind kind = Kind::kInfo;
  std::string text;  ///< as shown; an error's starts with "error: "

  void info(std::string message) { kind = Kind::kInfo, text = std::move(message); }
  void error(const std::string& message) { kind = Kind::kError, text = "error: " + message; }
  bool failed() const { return kind == Kind::kError; }
  bool operator==(const Status&) const = default;
};

}  // namespace pinch::studio
