#pragma once
// The one error type of probebake. The library never prints and never exits: it throws this,
// carrying what failed and why ("cannot read 'sky.exr': not an OpenEXR file"). main() catches it.
#include <stdexcept>
#include <string>

namespace probebake {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(OneLine(what)) {}

  // A message is one line, whatever bytes of a hostile file it quotes (a key, a name, a
  // decoder's reason): line breaks become spaces, other control characters '?'.
  static std::string OneLine(std::string text) {
    for (char& c : text)
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
      else if ((unsigned char)c < 0x20 || c == 0x7f) c = '?';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
  }
};

// An error in what the user asked for (bad flag value, unknown layout): the CLI exits 2 for it.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(what) {}
};

// Checks that stay on in release builds (input validation, not internal invariants).
#define PROBEBAKE_CHECK(cond, msg)              \
  do {                                          \
    if (!(cond)) throw ::probebake::Error(msg); \
  } while (0)

}  // namespace probebake
