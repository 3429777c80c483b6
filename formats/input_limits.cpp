#include "probebake/formats/input_limits.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "probebake/core/error.h"

namespace probebake {
namespace {

std::atomic<uint64_t> gMaxPixels{0}, gMaxTriangles{0};  // 0: not set by the command line
std::atomic<bool> gAllowOutsideUris{false};

std::string Grouped(uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

uint64_t FromEnvironment(const char* name, uint64_t fallback) {
  const char* env = std::getenv(name);
  if (!env || !*env) return fallback;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(env, &end, 10);
  if (errno || *end || v == 0 || env[0] == '-') throw UsageError(std::string(name) + "='" + env + "' is not a positive integer");
  return v;
}

}  // namespace

uint64_t MaxPixels() {
  const uint64_t set = gMaxPixels.load();
  return set ? set : FromEnvironment("PROBEBAKE_MAX_PIXELS", kDefaultMaxPixels);
}
// Also through the environment, which the OpenImageIO plugin (a module with its own copy of
// this file) and the forwarded probebake-bake read.
static void SetInEnvironment(const char* name, uint64_t value) {
  if (value) setenv(name, std::to_string(value).c_str(), 1);
  else unsetenv(name);
}

void SetMaxPixels(uint64_t texels) {
  gMaxPixels = texels;
  SetInEnvironment("PROBEBAKE_MAX_PIXELS", texels);
}

uint64_t MaxTriangles() {
  const uint64_t set = gMaxTriangles.load();
  return set ? set : FromEnvironment("PROBEBAKE_MAX_TRIANGLES", kDefaultMaxTriangles);
}
void SetMaxTriangles(uint64_t triangles) {
  gMaxTriangles = triangles;
  SetInEnvironment("PROBEBAKE_MAX_TRIANGLES", triangles);
}

void CheckTexelTotal(const std::string& path, uint64_t texels, const std::string& what) {
  const uint64_t limit = MaxPixels();
  if (texels > limit)
    throw Error("cannot read '" + path + "': " + what + " decodes to " + Grouped(texels) + " texels, more than the limit of " + Grouped(limit) +
                " (raise it with --max-pixels or PROBEBAKE_MAX_PIXELS)");
}

void CheckPixelCount(const std::string& path, uint64_t width, uint64_t height, uint64_t images) {
  if (width == 0 || height == 0) throw Error("cannot read '" + path + "': image has zero size");
  if (width > kMaxImageSide || height > kMaxImageSide)
    throw Error("cannot read '" + path + "': the " + std::to_string(width) + "x" + std::to_string(height) + " image has a side longer than " +
                Grouped(kMaxImageSide) + " texels");
  std::string what = "the " + std::to_string(width) + "x" + std::to_string(height) + " image";
  if (images > 1) what += " x " + std::to_string(images);
  // Each factor is below 2^32 from every header we read; the product is checked without overflow.
  const long double texels = (long double)width * height * images;
  if (texels > (long double)UINT64_MAX) CheckTexelTotal(path, UINT64_MAX, what);
  CheckTexelTotal(path, uint64_t(texels), what);
}

void CheckFileHolds(const std::string& path, uint64_t fileBytes, long double leastBytes, const std::string& what) {
  if ((long double)fileBytes >= leastBytes) return;
  std::ostringstream msg;
  msg.precision(0);
  msg << std::fixed << "cannot read '" << path << "': " << what << " needs at least " << leastBytes << " bytes, the file has only " << fileBytes
      << " (truncated, or a hostile header)";
  throw Error(msg.str());
}

bool AllowOutsideUris() { return gAllowOutsideUris.load(); }
void SetAllowOutsideUris(bool allow) { gAllowOutsideUris = allow; }

}  // namespace probebake

namespace probebake {

void CheckPngChunks(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the decoder reports what is wrong with opening it
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8) || std::memcmp(head, kSignature, 8) != 0) return;
  in.seekg(0, std::ios::end);
  const uint64_t fileBytes = uint64_t(in.tellg());
  for (uint64_t at = 8; at + 8 <= fileBytes;) {
    unsigned char chunk[8];
    in.seekg(std::streamoff(at));
    if (!in.read(reinterpret_cast<char*>(chunk), 8)) return;
    const uint64_t length = uint64_t(chunk[0]) << 24 | uint64_t(chunk[1]) << 16 | uint64_t(chunk[2]) << 8 | chunk[3];
    std::string type(reinterpret_cast<const char*>(chunk + 4), 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    if (at + 12 + length > fileBytes)
      throw Error("cannot read '" + path + "': chunk '" + type + "' at byte " + std::to_string(at) + " claims " + Grouped(length) +
                  " bytes, past the end of the " + Grouped(fileBytes) + "-byte file");
    if (type == "IEND") return;
    at += 12 + length;
  }
}

}  // namespace probebake
