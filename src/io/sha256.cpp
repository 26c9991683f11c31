// SHA-256 through OpenSSL's EVP interface.
#include "pinch/io/sha256.h"

#include <openssl/evp.h>

#include "pinch/io/atomic_file.h"

namespace pinch::io {

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < len; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 15];
  }
  return s;
}

std::string sha256_file(const std::string& path) { return sha256_hex(read_file(path)); }

}  // namespace pinch::io
