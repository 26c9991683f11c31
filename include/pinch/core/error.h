// Errors about user input: every message names the file and the field, on one line.
#pragma once
#include <stdexcept>
#include <string>

namespace pinch::core {

/// Thrown for bad input. what() reads "FILE: FIELD: message" so the CLI prints it as is.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, const std::string& message)
      : std::runtime_error(compose(file, field, message)), file_(std::move(file)), field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string compose(const std::string& file, const std::string& field, const std::string& message) {
    // no file: the value came from the command line, and the field (a flag) names it
    std::string s = file;
    if (!field.empty()) s += (s.empty() ? "" : ": ") + field;
    return s.empty() ? message : s + ": " + message;
  }
  std::string file_, field_;
};

}  // namespace pinch::core
