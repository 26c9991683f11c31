// Content hashes that tie skeletons and databases to the exact part file they were made from.
#pragma once
#include <string>

namespace pinch::io {

/// Lower-case hex SHA-256 of a byte string.
std::string sha256_hex(const std::string& bytes);

/// SHA-256 of a file's content; throws InputError when it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace pinch::io
