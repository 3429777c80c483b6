// What every fuzz target here shares: writing the input where a reader that takes paths can find
// it, and the error contract a reader must keep on any input: it may fail only with its own error
// type, in one line that names the file; anything else traps and so becomes a finding.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace probebake::fuzz {

inline void WriteInput(const std::string& path, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

// Runs `read` and traps unless it returns or throws an `ExpectedError` whose message is one line
// containing `named` (the input's path, or the stem every input file of the target shares).
template <class ExpectedError, class Read>
void KeepsTheErrorContract(const std::string& named, Read&& read) {
  try {
    read();
  } catch (const ExpectedError& e) {
    const std::string what = e.what();
    if (what.find(named) == std::string::npos || what.find('\n') != std::string::npos) {
      std::fprintf(stderr, "error message breaks the contract (one line naming the file): %s\n", what.c_str());
      __builtin_trap();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "the reader threw something other than its own error type: %s\n", e.what());
    __builtin_trap();
  }
}

}  // namespace probebake::fuzz
