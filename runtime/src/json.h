#pragma once
// A strict, bounded JSON parser (RFC 8259) for the probe file, so that the runtime needs no
// library: recursive descent, at most kMaxJsonDepth nested arrays/objects, duplicate keys and
// anything past the one value refused. Numbers are doubles; strings are UTF-8 with escapes decoded.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace probebake::runtime {

inline constexpr int kMaxJsonDepth = 64;

struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;

  const JsonValue* Find(std::string_view key) const;  // objects only; nullptr when absent
};

// Throws Error("cannot read 'NAME': invalid JSON at line L, column C: WHY").
JsonValue ParseJson(std::string_view text, const std::string& name);

}  // namespace probebake::runtime
