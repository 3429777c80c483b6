#include "json.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "probebake/runtime/error.h"
#include "quote.h"

namespace probebake::runtime {

const JsonValue* JsonValue::Find(std::string_view key) const {
  if (type != Type::Object) return nullptr;
  for (size_t k = 0; k < keys.size(); ++k)
    if (keys[k] == key) return &array[k];
  return nullptr;
}

namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  JsonValue Document() {
    SkipSpace();
    JsonValue v = Value(0);
    SkipSpace();
    if (pos_ != text_.size()) Fail("text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    size_t line = 1, column = 1;
    for (size_t k = 0; k < pos_ && k < text_.size(); ++k) {
      if (text_[k] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw Error("cannot read '" + name_ + "': invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + why);
  }

  void SkipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r')) ++pos_;
  }
  bool Eat(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void Expect(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) Fail("unexpected character");
    pos_ += word.size();
  }

  // Up to this many keys, each new key is compared with those before it; a larger object is
  // checked once, sorted, when it closes (no quadratic time on a hostile object of many keys).
  static constexpr size_t kLinearKeyCheck = 16;
  void CheckUniqueKeys(const std::vector<std::string>& keys) {
    std::vector<std::string_view> sorted(keys.begin(), keys.end());
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 1; k < sorted.size(); ++k)
      if (sorted[k] == sorted[k - 1]) Fail("duplicate key " + Quote(sorted[k]) + " in the object that ends here");
  }

  JsonValue Value(int depth) {
    if (pos_ >= text_.size()) Fail("unexpected end of text");
    JsonValue v;
    switch (text_[pos_]) {
      case '{': Object(v, depth + 1); break;
      case '[': Array(v, depth + 1); break;
      case '"':
        v.type = JsonValue::Type::String;
        v.string = String();
        break;
      case 't':
        Expect("true");
        v.type = JsonValue::Type::Bool;
        v.boolean = true;
        break;
      case 'f':
        Expect("false");
        v.type = JsonValue::Type::Bool;
        break;
      case 'n': Expect("null"); break;
      default: v.type = JsonValue::Type::Number; v.number = Number();
    }
    return v;
  }

  void Object(JsonValue& v, int depth) {
    if (depth > kMaxJsonDepth) Fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    v.type = JsonValue::Type::Object;
    ++pos_;
    SkipSpace();
    if (Eat('}')) return;
    for (;;) {
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') Fail("a key string expected");
      std::string key = String();
      if (v.keys.size() < kLinearKeyCheck && v.Find(key)) Fail("duplicate key " + Quote(key));
      SkipSpace();
      if (!Eat(':')) Fail("':' expected");
      SkipSpace();
      JsonValue member = Value(depth);
      v.keys.push_back(std::move(key));
      v.array.push_back(std::move(member));
      SkipSpace();
      if (Eat('}')) {
        if (v.keys.size() > kLinearKeyCheck) CheckUniqueKeys(v.keys);
        return;
      }
      if (!Eat(',')) Fail("',' or '}' expected");
    }
  }

  void Array(JsonValue& v, int depth) {
    if (depth > kMaxJsonDepth) Fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    v.type = JsonValue::Type::Array;
    ++pos_;
    SkipSpace();
    if (Eat(']')) return;
    for (;;) {
      SkipSpace();
      v.array.push_back(Value(depth));
      SkipSpace();
      if (Eat(']')) return;
      if (!Eat(',')) Fail("',' or ']' expected");
    }
  }

  unsigned Hex4() {
    if (text_.size() - pos_ < 4) Fail("unexpected end of text in a \\u escape");
    unsigned u = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text_[pos_++];
      u <<= 4;
      if (c >= '0' && c <= '9') u |= unsigned(c - '0');
      else if (c >= 'a' && c <= 'f') u |= unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') u |= unsigned(c - 'A' + 10);
      else Fail("bad \\u escape");
    }
    return u;
  }

  static void AppendUtf8(std::string& s, unsigned cp) {
    if (cp < 0x80) {
      s += char(cp);
    } else if (cp < 0x800) {
      s += char(0xC0 | (cp >> 6));
      s += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      s += char(0xE0 | (cp >> 12));
      s += char(0x80 | ((cp >> 6) & 0x3F));
      s += char(0x80 | (cp & 0x3F));
    } else {
      s += char(0xF0 | (cp >> 18));
      s += char(0x80 | ((cp >> 12) & 0x3F));
      s += char(0x80 | ((cp >> 6) & 0x3F));
      s += char(0x80 | (cp & 0x3F));
    }
  }

  std::string String() {
    ++pos_;  // the opening quote
    std::string s;
    for (;;) {
      if (pos_ >= text_.size()) Fail("unterminated string");
      const unsigned char c = static_cast<unsigned char>(text_[pos_++]);
      if (c == '"') return s;
      if (c < 0x20) Fail("control character in a string");
      if (c != '\\') {
        s += char(c);
        continue;
      }
      if (pos_ >= text_.size()) Fail("unterminated string");
      const char e = text_[pos_++];
      switch (e) {
        case '"': s += '"'; break;
        case '\\': s += '\\'; break;
        case '/': s += '/'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'n': s += '\n'; break;
        case 'r': s += '\r'; break;
        case 't': s += '\t'; break;
        case 'u': {
          unsigned cp = Hex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) Fail("lone low surrogate in a \\u escape");
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (!(Eat('\\') && Eat('u'))) Fail("high surrogate without its low surrogate");
            const unsigned lo = Hex4();
            if (lo < 0xDC00 || lo > 0xDFFF) Fail("high surrogate without its low surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          AppendUtf8(s, cp);
          break;
        }
        default: Fail("bad escape in a string");
      }
    }
  }

  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?, then std::from_chars (locale-independent).
  double Number() {
    const size_t start = pos_;
    auto digits = [&] {
      const size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ - from;
    };
    Eat('-');
    if (pos_ < text_.size() && text_[pos_] == '0') {
      ++pos_;
    } else if (digits() == 0) {
      Fail("unexpected character");
    }
    if (Eat('.') && digits() == 0) Fail("digits expected after '.'");
    if (Eat('e') || Eat('E')) {
      if (!Eat('+')) Eat('-');
      if (digits() == 0) Fail("digits expected in the exponent");
    }
    double v = 0;
    const std::string_view number = text_.substr(start, pos_ - start);
    const auto r = std::from_chars(number.data(), number.data() + number.size(), v);
    const bool underflow =
        r.ec == std::errc::result_out_of_range && (number.find("e-") != std::string_view::npos || number.find("E-") != std::string_view::npos);
    if (underflow) return number[0] == '-' ? -0.0 : 0.0;  // below the smallest double: zero, as strtod gives
    if (r.ec != std::errc() || !std::isfinite(v)) {
      pos_ = start;
      Fail("number out of range");
    }
    return v;
  }

  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0;
};

}  // namespace

JsonValue ParseJson(std::string_view text, const std::string& name) { return Parser(text, name).Document(); }

}  // namespace probebake::runtime
