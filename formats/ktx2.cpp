#include "formats/ktx2.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "formats/byte_io.h"
#include "formats/file_bytes.h"

namespace probebake {
namespace {

constexpr uint8_t kIdentifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr uint32_t kHeaderBytes = 80, kLevelIndexEntryBytes = 24;

uint32_t FloatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// Basic Data Format Descriptor (Khronos Data Format 1.3 §5), as KTX-Software's vk2dfd writes it.
std::vector<uint32_t> DataFormatDescriptor(PixelFormat format) {
  struct Sample {
    uint32_t bitOffset, bitLength, channelType, lower, upper;
  };
  constexpr uint32_t kFloat = 0x80, kSigned = 0x40, kExponent = 0x20, kLinear = 0x10;
  uint32_t transfer = 1;  // KHR_DF_TRANSFER_LINEAR
  std::vector<Sample> samples;
  const uint32_t channelId[4] = {0, 1, 2, 15};  // R, G, B, A
  switch (format) {
    case PixelFormat::Rgba16f:
    case PixelFormat::Rgba32f: {
      const uint32_t bits = format == PixelFormat::Rgba16f ? 16 : 32;
      for (int c = 0; c < 4; ++c)
        samples.push_back({bits * c, bits, channelId[c] | kFloat | kSigned, FloatBits(-1.0f), FloatBits(1.0f)});
      break;
    }
    case PixelFormat::Rg16f:
    case PixelFormat::Rg32f: {
      const uint32_t bits = format == PixelFormat::Rg16f ? 16 : 32;
      for (int c = 0; c < 2; ++c)
        samples.push_back({bits * c, bits, channelId[c] | kFloat | kSigned, FloatBits(-1.0f), FloatBits(1.0f)});
      break;
    }
    case PixelFormat::B10g11r11:
      samples = {{0, 11, 0 | kFloat, 0, FloatBits(1.0f)},
                 {11, 11, 1 | kFloat, 0, FloatBits(1.0f)},
                 {22, 10, 2 | kFloat, 0, FloatBits(1.0f)}};
      break;
    case PixelFormat::E5b9g9r9:
      for (uint32_t c = 0; c < 3; ++c) {
        samples.push_back({9 * c, 9, c, 0, 8448});
        samples.push_back({27, 5, c | kExponent, 15, 31});
      }
      break;
    case PixelFormat::Rgba8Srgb:
      transfer = 2;  // KHR_DF_TRANSFER_SRGB; alpha is linear
      for (int c = 0; c < 4; ++c) samples.push_back({8u * c, 8, channelId[c] | (c == 3 ? kLinear : 0u), 0, 255});
      break;
  }
  const uint32_t n = uint32_t(samples.size());
  std::vector<uint32_t> w(7 + 4 * n);
  w[0] = uint32_t(4 * w.size());                // dfdTotalSize
  w[1] = 0;                                     // vendorId 0 (Khronos), descriptorType 0 (basic)
  w[2] = 2u | ((24u + 16u * n) << 16);          // versionNumber 2, descriptorBlockSize
  w[3] = 1u | (1u << 8) | (transfer << 16);     // colorModel RGBSDA, primaries BT709, transfer, flags 0
  w[4] = 0;                                     // texelBlockDimension 1×1×1×1 (stored minus one)
  w[5] = Info(format).texelBytes;               // bytesPlane0
  w[6] = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const Sample& s = samples[i];
    w[7 + 4 * i] = s.bitOffset | ((s.bitLength - 1) << 16) | (s.channelType << 24);
    w[8 + 4 * i] = 0;  // samplePosition
    w[9 + 4 * i] = s.lower;
    w[10 + 4 * i] = s.upper;
  }
  return w;
}

uint64_t Lcm(uint64_t a, uint64_t b) {
  uint64_t x = a, y = b;
  while (y) { const uint64_t t = x % y; x = y; y = t; }
  return a / x * b;
}
uint64_t AlignUp(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }

int LevelSize(int size, int level) { return std::max(1, size >> level); }

}  // namespace

void WriteKtx2(const std::string& path, const Texture& tex) {
  const PixelFormatInfo& info = Info(tex.format);
  const uint32_t levels = uint32_t(tex.LevelCount());
  PROBEBAKE_CHECK(levels >= 1, "KTX2 '" + path + "': no levels to write");
  PROBEBAKE_CHECK(tex.depth == 0 || (levels == 1 && tex.faceCount == 1 && int(tex.levels[0].size()) == tex.depth),
                  "KTX2 '" + path + "': a 3D texture has one level of `depth` slices");
  const int slices = tex.depth > 0 ? tex.depth : tex.faceCount;  // images per level
  ByteWriter out(path);
  out.Bytes(kIdentifier, 12);
  out.U32(info.vkFormat);
  out.U32(info.typeSize);
  out.U32(uint32_t(tex.width));
  out.U32(uint32_t(tex.height));
  out.U32(uint32_t(tex.depth));  // pixelDepth: 0 for 2D or cube
  out.U32(0);  // layerCount: not an array
  out.U32(uint32_t(tex.faceCount));
  out.U32(levels);
  out.U32(0);  // supercompressionScheme: none

  const std::vector<uint32_t> dfd = DataFormatDescriptor(tex.format);
  std::map<std::string, std::string> kv = tex.metadata;  // std::map: sorted by key bytes, as the spec wants
  kv["KTXorientation"] = tex.depth > 0 ? "rdi" : "rd";  // x right, y down (rows), z in (slices)
  kv["KTXwriter"] = std::string("probebake ") + PROBEBAKE_VERSION;
  ByteWriter kvd;
  for (const auto& [key, value] : kv) {
    const uint32_t length = uint32_t(key.size() + 1 + value.size() + 1);  // both NUL-terminated
    kvd.U32(length);
    kvd.Bytes(key.c_str(), key.size() + 1);
    kvd.Bytes(value.c_str(), value.size() + 1);
    kvd.PadTo(4);
  }

  const uint32_t dfdOffset = kHeaderBytes + kLevelIndexEntryBytes * levels;
  const uint32_t dfdLength = uint32_t(4 * dfd.size());
  const uint32_t kvdOffset = dfdOffset + dfdLength;
  const uint32_t kvdLength = uint32_t(kvd.Size());
  out.U32(dfdOffset);
  out.U32(dfdLength);
  out.U32(kvdLength ? kvdOffset : 0);
  out.U32(kvdLength);
  out.U64(0);  // sgdByteOffset
  out.U64(0);  // sgdByteLength

  // Level index: offsets of levels stored smallest first, each aligned to lcm(texel size, 4).
  const uint64_t align = Lcm(info.texelBytes, 4);
  std::vector<uint64_t> offset(levels), length(levels);
  uint64_t cursor = uint64_t(kvdOffset) + kvdLength;
  for (int l = int(levels) - 1; l >= 0; --l) {
    cursor = AlignUp(cursor, align);
    offset[l] = cursor;
    length[l] = uint64_t(LevelSize(tex.width, l)) * LevelSize(tex.height, l) * slices * info.texelBytes;
    cursor += length[l];
  }
  for (uint32_t l = 0; l < levels; ++l) {
    out.U64(offset[l]);
    out.U64(length[l]);
    out.U64(length[l]);  // uncompressedByteLength = byteLength without supercompression
  }
  for (uint32_t w : dfd) out.U32(w);
  out.Append(kvd);
  for (int l = int(levels) - 1; l >= 0; --l) {
    out.PadTo(align);
    PROBEBAKE_CHECK(int(tex.levels[l].size()) == slices, "KTX2 '" + path + "': level has wrong face count");
    for (const Image& face : tex.levels[l]) {
      PROBEBAKE_CHECK(face.Width() == LevelSize(tex.width, l) && face.Height() == LevelSize(tex.height, l),
                      "KTX2 '" + path + "': level " + std::to_string(l) + " has the wrong size");
      AppendEncoded(out, tex.format, face);
    }
  }
  out.Finish();
}

bool LooksLikeKtx2(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint8_t id[12] = {};
  return in.read(reinterpret_cast<char*>(id), 12) && std::memcmp(id, kIdentifier, 12) == 0;
}

Texture ReadKtx2(const std::string& path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  ByteReader in(bytes, path);
  in.Require(kHeaderBytes, "the KTX2 header");
  if (std::memcmp(bytes.data(), kIdentifier, 12) != 0) throw Error("cannot read '" + path + "': not a KTX2 file");
  in.Seek(12);
  const uint32_t vkFormat = in.U32(), typeSize = in.U32(), width = in.U32(), height = in.U32(), depth = in.U32();
  const uint32_t layers = in.U32(), faces = in.U32(), levelCount = in.U32(), scheme = in.U32();
  (void)typeSize;
  const auto format = PixelFormatFromVk(vkFormat);
  if (!format)
    throw Error("cannot read '" + path + "': KTX2 vkFormat " + std::to_string(vkFormat) +
                " is not supported (supported: " + PixelFormatNames() + ")");
  if (scheme != 0) throw Error("cannot read '" + path + "': supercompressed KTX2 (scheme " + std::to_string(scheme) + ") is not supported");
  if (depth > 1 || layers > 1) throw Error("cannot read '" + path + "': 3D and array KTX2 textures are not environment maps");
  if (faces != 1 && faces != 6) throw Error("cannot read '" + path + "': faceCount " + std::to_string(faces) + " (must be 1 or 6)");
  if (width == 0 || height == 0) throw Error("cannot read '" + path + "': KTX2 texture has zero size");
  const uint32_t levels = std::max(1u, levelCount);
  if (levels > 32) throw Error("cannot read '" + path + "': levelCount " + std::to_string(levels) + " is impossible");
  CheckDecodedSize(path, width, height, uint64_t(faces) * 2);  // a full chain is < 4/3 of level 0
  const uint32_t dfdOffset = in.U32(), dfdLength = in.U32(), kvdOffset = in.U32(), kvdLength = in.U32();
  (void)dfdOffset;
  (void)dfdLength;

  Texture tex;
  tex.format = *format;
  tex.width = int(width);
  tex.height = int(height);
  tex.faceCount = int(faces);
  if (kvdLength) {
    in.Seek(kvdOffset);
    in.Require(kvdLength, "the KTX2 key/value data");
    const uint64_t end = uint64_t(kvdOffset) + kvdLength;
    while (in.Position() + 4 <= end) {
      const uint32_t len = in.U32();
      if (len == 0 || in.Position() + len > end) throw Error("cannot read '" + path + "': broken KTX2 key/value data");
      const char* p = reinterpret_cast<const char*>(bytes.data() + in.Position());
      const size_t keyLen = strnlen(p, len);
      std::string key(p, keyLen);
      std::string value = keyLen < len ? std::string(p + keyLen + 1, len - keyLen - 1) : std::string();
      while (!value.empty() && value.back() == '\0') value.pop_back();
      tex.metadata[key] = value;
      in.Seek(in.Position() + ((len + 3) & ~3u));
    }
  }
  const uint32_t texelBytes = Info(*format).texelBytes;
  tex.levels.resize(levels);
  for (uint32_t l = 0; l < levels; ++l) {
    in.Seek(kHeaderBytes + kLevelIndexEntryBytes * l);
    const uint64_t offset = in.U64(), length = in.U64();
    const int w = LevelSize(int(width), int(l)), h = LevelSize(int(height), int(l));
    const uint64_t expected = uint64_t(w) * h * faces * texelBytes;
    if (length != expected)
      throw Error("cannot read '" + path + "': level " + std::to_string(l) + " holds " + std::to_string(length) +
                  " bytes, expected " + std::to_string(expected));
    if (offset > bytes.size() || bytes.size() - offset < length)
      throw Error("cannot read '" + path + "': file is truncated (level " + std::to_string(l) + " ends past the end of the file)");
    const uint8_t* p = bytes.data() + offset;
    for (uint32_t f = 0; f < faces; ++f) {
      Image face(w, h);
      DecodeTexels(*format, p, face.TexelCount(), face.Data());
      p += face.TexelCount() * texelBytes;
      tex.levels[l].push_back(std::move(face));
    }
  }
  return tex;
}

}  // namespace probebake
