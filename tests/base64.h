// Base64 for the glTF data URIs tests write themselves (core and API tests alike).
#pragma once
#include <cstdint>
#include <string>

namespace test {

inline std::string base64(const std::string& bytes) {
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint8_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint8_t(bytes[i + 1]) << 8 : 0) |
                 (i + 2 < bytes.size() ? uint8_t(bytes[i + 2]) : 0);
    enc += b64[v >> 18 & 63];
    enc += b64[v >> 12 & 63];
    enc += i + 1 < bytes.size() ? b64[v >> 6 & 63] : '=';
    enc += i + 2 < bytes.size() ? b64[v & 63] : '=';
  }
  return enc;
}

}  // namespace test
