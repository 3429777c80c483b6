#include "probebake/formats/file_bytes.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "probebake/core/error.h"

namespace probebake {

std::vector<uint8_t> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  const std::streamoff size = in.tellg();
  in.seekg(0);
  std::vector<uint8_t> bytes(size_t(size > 0 ? size : 0));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throw Error("cannot read '" + path + "': read failed");
  return bytes;
}

}  // namespace probebake
