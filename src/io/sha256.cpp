// SHA-256 through OpenSSL's EVP interface.
#include "pinch/io/sha256.h"

#include <openssl/evp.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "pinch/core/error.h"

namespace pinch::io {

namespace {
std::string to_hex(const unsigned char* md, unsigned len) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < len; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 15];
  }
  return s;
}
}  // namespace

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  return to_hex(md, len);
}

std::string sha256_file(const std::string& path, std::uint64_t from) {
  // streamed a megabyte at a time: a database of hundreds of MB is hashed without being held in memory
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::InputError(path, "", "no such file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw core::InputError(path, "", "cannot open the file");
  f.seekg(static_cast<std::streamoff>(from));
  if (!f) throw core::InputError(path, "", "shorter than " + std::to_string(from) + " bytes");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) throw std::runtime_error("OpenSSL: no SHA-256");
  std::vector<char> buffer(1 << 20);
  while (f) {
    f.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (f.gcount() > 0) EVP_DigestUpdate(ctx.get(), buffer.data(), static_cast<std::size_t>(f.gcount()));
  }
  if (f.bad()) throw core::InputError(path, "", "read error");
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx.get(), md, &len);
  return to_hex(md, len);
}

}  // namespace pinch::io
