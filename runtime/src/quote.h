#pragma once
// A value from a file, quoted in an error message: control bytes shown as '?' and at most 60
// bytes, so that a hostile string can neither break the message's one line nor flood it.
#include <string>
#include <string_view>

namespace probebake::runtime {

inline std::string Quote(std::string_view s) {
  constexpr size_t kMax = 60;
  std::string out = "\"";
  for (size_t k = 0; k < s.size() && k < kMax; ++k) {
    const unsigned char c = static_cast<unsigned char>(s[k]);
    out += c < 0x20 || c == 0x7F ? '?' : char(c);
  }
  return out + (s.size() > kMax ? "...\"" : "\"");
}

}  // namespace probebake::runtime
