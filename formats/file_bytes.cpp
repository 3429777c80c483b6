#include "formats/file_bytes.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace probebake {

std::vector<uint8_t> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  const std::streamoff size = in.tellg();
  in.seekg(0);
  std::vector<uint8_t> bytes(size_t(size > 0 ? size : 0));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw Error("cannot read '" + path + "': read failed");
  return bytes;
}

void CheckDecodedSize(const std::string& path, uint64_t width, uint64_t height, uint64_t images) {
  constexpr uint64_t kBytesPerTexel = 16;  // RGBA float
  const uint64_t pages = uint64_t(sysconf(_SC_PHYS_PAGES)), pageSize = uint64_t(sysconf(_SC_PAGE_SIZE));
  const uint64_t physical = pages * pageSize;
  // Overflow-safe: compare in long double.
  const long double need = (long double)width * height * images * kBytesPerTexel;
  if (width == 0 || height == 0) throw Error("cannot read '" + path + "': image has zero size");
  if (need > (long double)physical / 2) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "cannot read '" << path << "': decoded image (" << width << "x" << height;
    if (images > 1) msg << " x " << images;
    msg << ") would need " << double(need / (1ull << 30)) << " GiB, more than half of this machine's "
        << double((long double)physical / (1ull << 30)) << " GiB";
    throw Error(msg.str());
  }
}

}  // namespace probebake
