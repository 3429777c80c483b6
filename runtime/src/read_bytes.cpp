#include "read_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "probebake/runtime/error.h"

namespace probebake::runtime {

std::string ReadFileBytes(const std::string& path, uint64_t maxBytes) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  std::string bytes;
  char buffer[65536];
  for (;;) {
    const size_t n = std::fread(buffer, 1, sizeof buffer, f);
    if (n == 0) break;
    bytes.append(buffer, n);
    if (bytes.size() > maxBytes) {
      bytes.resize(size_t(maxBytes) + 1);
      break;
    }
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw Error("cannot read '" + path + "': read error");
  return bytes;
}

}  // namespace probebake::runtime
