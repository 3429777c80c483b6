#pragma once
// A strict, bounded JSON parser (RFC 8259) for the probe file, so that the runtime needs no
// library: recursive descent, at most kMaxJsonDepth nested arrays/objects, duplicate keys and
// anything past the one value refused. Numbers are doubles; strings are UTF-8 with escapes decoded.
#include <string>
#include <string_view>
#include <vector>

namespace probebake::runtime {

inline constexpr int kMaxJsonDepth = 64;

struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> array;   // an array's elements, or an object's values
  std::vector<std::string> keys;  // an object's keys, one per value, in file order

  const JsonValue* Find(std::string_view key) const;  // objects only; nullptr when absent
};

// Throws Error("cannot read 'NAME': invalid JSON at line L, column C: WHY").
JsonValue ParseJson(std::string_view text, const std::string& name);

}  // namespace probebake::runtime
