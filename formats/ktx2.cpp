#include "probebake/formats/ktx2.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

#include "probebake/core/error.h"
#include "probebake/formats/byte_io.h"
#include "probebake/formats/file_bytes.h"
#include "probebake/formats/input_limits.h"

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
      for (int c = 0; c < 4; ++c) samples.push_back({bits * c, bits, channelId[c] | kFloat | kSigned, FloatBits(-1.0f), FloatBits(1.0f)});
      break;
    }
    case PixelFormat::Rg16f:
    case PixelFormat::Rg32f: {
      const uint32_t bits = format == PixelFormat::Rg16f ? 16 : 32;
      for (int c = 0; c < 2; ++c) samples.push_back({bits * c, bits, channelId[c] | kFloat | kSigned, FloatBits(-1.0f), FloatBits(1.0f)});
      break;
    }
    case PixelFormat::B10g11r11:
      samples = {{0, 11, 0 | kFloat, 0, FloatBits(1.0f)}, {11, 11, 1 | kFloat, 0, FloatBits(1.0f)}, {22, 10, 2 | kFloat, 0, FloatBits(1.0f)}};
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
  w[0] = uint32_t(4 * w.size());             // dfdTotalSize
  w[1] = 0;                                  // vendorId 0 (Khronos), descriptorType 0 (basic)
  w[2] = 2u | ((24u + 16u * n) << 16);       // versionNumber 2, descriptorBlockSize
  w[3] = 1u | (1u << 8) | (transfer << 16);  // colorModel RGBSDA, primaries BT709, transfer, flags 0
  w[4] = 0;                                  // texelBlockDimension 1×1×1×1 (stored minus one)
  w[5] = Info(format).texelBytes;            // bytesPlane0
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
  while (y) {
    const uint64_t t = x % y;
    x = y;
    y = t;
  }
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
  out.U32(0);                    // layerCount: not an array
  out.U32(uint32_t(tex.faceCount));
  out.U32(levels);
  out.U32(0);  // supercompressionScheme: none

  const std::vector<uint32_t> dfd = DataFormatDescriptor(tex.format);
  std::map<std::string, std::string> kv = tex.metadata;  // std::map: sorted by key bytes, as the spec wants
  kv["KTXorientation"] = tex.depth > 0 ? "rdi" : "rd";   // x right, y down (rows), z in (slices)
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

namespace {

// Checks that the Data Format Descriptor at `dfd` (its `length` bytes) describes `format` as
// DataFormatDescriptor writes it: the block layout, colour model, transfer function, texel size and
// every sample's bit offset, length and channel (sample bounds are not compared: writers differ).
std::string DfdMismatch(const uint8_t* dfd, uint64_t length, PixelFormat format) {
  const std::vector<uint32_t> want = DataFormatDescriptor(format);
  if (length < 4 * 7) return "is shorter than one basic descriptor block";
  std::vector<uint32_t> got(size_t(std::min<uint64_t>(length, 4 * want.size())) / 4);
  std::memcpy(got.data(), dfd, 4 * got.size());
  if (got[0] != length) return "dfdTotalSize " + std::to_string(got[0]) + " is not the dfdByteLength " + std::to_string(length);
  if (got[1] != 0 || (got[2] & 0xffff) != 2) return "is not a Khronos basic descriptor block, version 2";
  if (got.size() != want.size() || got[2] != want[2]) return "has the wrong number of samples for the format";
  if ((got[3] & 0xff) != (want[3] & 0xff)) return "has colour model " + std::to_string(got[3] & 0xff) + ", not RGBSDA";
  if (((got[3] >> 16) & 0xff) != ((want[3] >> 16) & 0xff))
    return "has transfer function " + std::to_string((got[3] >> 16) & 0xff) + ", not the format's " + std::to_string((want[3] >> 16) & 0xff);
  if (got[4] != want[4] || (got[5] & 0xff) != (want[5] & 0xff)) return "has the wrong texel block size";
  for (size_t w = 7; w < want.size(); w += 4)
    if (got[w] != want[w]) return "sample " + std::to_string((w - 7) / 4) + " does not match the format";
  return "";
}

Error Ktx2Error(const std::string& path, const std::string& why) { return Error("cannot read '" + path + "': " + why); }

// The key/value data: NUL-terminated keys, each value with its trailing NULs dropped.
std::map<std::string, std::string> ReadKeyValueData(ByteReader& in, const std::vector<uint8_t>& bytes, uint32_t offset, uint32_t length,
                                                    const std::string& path) {
  std::map<std::string, std::string> metadata;
  if (!length) return metadata;
  in.Seek(offset);
  in.Require(length, "the KTX2 key/value data");
  const uint64_t end = uint64_t(offset) + length;
  while (in.Position() + 4 <= end) {
    const uint32_t len = in.U32();
    if (len == 0 || in.Position() + len > end) throw Ktx2Error(path, "broken KTX2 key/value data");
    const char* p = reinterpret_cast<const char*>(bytes.data() + in.Position());
    const size_t keyLen = strnlen(p, len);
    std::string key(p, keyLen);
    std::string value = keyLen < len ? std::string(p + keyLen + 1, len - keyLen - 1) : std::string();
    while (!value.empty() && value.back() == '\0') value.pop_back();
    metadata[key] = value;
    in.Seek(in.Position() + ((uint64_t(len) + 3) & ~uint64_t(3)));
  }
  return metadata;
}

struct Ktx2Shape {
  PixelFormat format;
  uint32_t width, height, faces, levels;
};

// The level index, all of it checked before any level is decoded: each level where the spec
// puts it (past the index, aligned to lcm(texel size, 4)), of the size its dimensions give,
// inside the file, and no two levels sharing bytes. Returns each level's byte offset.
std::vector<uint64_t> CheckedLevelOffsets(ByteReader& in, size_t fileBytes, const Ktx2Shape& shape, const std::string& path) {
  const PixelFormatInfo& info = Info(shape.format);
  const uint64_t indexEnd = kHeaderBytes + uint64_t(kLevelIndexEntryBytes) * shape.levels;
  const uint64_t align = Lcm(info.texelBytes, 4);
  struct Range {
    uint64_t begin, end;
    uint32_t level;
  };
  std::vector<Range> ranges;
  std::vector<uint64_t> offsets;
  for (uint32_t l = 0; l < shape.levels; ++l) {
    in.Seek(kHeaderBytes + kLevelIndexEntryBytes * l);
    const uint64_t offset = in.U64(), length = in.U64(), uncompressed = in.U64();
    const std::string level = "level " + std::to_string(l);
    const uint64_t expected = uint64_t(LevelSize(int(shape.width), int(l))) * LevelSize(int(shape.height), int(l)) * shape.faces * info.texelBytes;
    if (length != expected) throw Ktx2Error(path, level + " holds " + std::to_string(length) + " bytes, expected " + std::to_string(expected));
    if (uncompressed != length)
      throw Ktx2Error(path, level + ": uncompressedByteLength " + std::to_string(uncompressed) + " is not its byteLength " + std::to_string(length) +
                                " (no supercompression)");
    if (offset < indexEnd) throw Ktx2Error(path, level + " starts at byte " + std::to_string(offset) + ", inside the header or level index");
    if (offset % align) throw Ktx2Error(path, level + " starts at byte " + std::to_string(offset) + ", not a multiple of " + std::to_string(align));
    if (offset > fileBytes || fileBytes - offset < length) throw Ktx2Error(path, "file is truncated (" + level + " ends past the end of the file)");
    ranges.push_back({offset, offset + length, l});
    offsets.push_back(offset);
  }
  std::sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.begin < b.begin; });
  for (size_t k = 1; k < ranges.size(); ++k)
    if (ranges[k].begin < ranges[k - 1].end)
      throw Ktx2Error(path, "levels " + std::to_string(ranges[k - 1].level) + " and " + std::to_string(ranges[k].level) + " overlap");
  return offsets;
}

}  // namespace

Texture ReadKtx2(const std::string& path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  ByteReader in(bytes, path);
  auto fail = [&](const std::string& why) { return Ktx2Error(path, why); };
  in.Require(kHeaderBytes, "the KTX2 header");
  if (std::memcmp(bytes.data(), kIdentifier, 12) != 0) throw fail("not a KTX2 file");
  in.Seek(12);
  const uint32_t vkFormat = in.U32(), typeSize = in.U32(), width = in.U32(), height = in.U32(), depth = in.U32();
  const uint32_t layers = in.U32(), faces = in.U32(), levelCount = in.U32(), scheme = in.U32();
  const auto format = PixelFormatFromVk(vkFormat);
  if (!format) throw fail("KTX2 vkFormat " + std::to_string(vkFormat) + " is not supported (supported: " + PixelFormatNames() + ")");
  const PixelFormatInfo& info = Info(*format);
  if (typeSize != info.typeSize)
    throw fail("typeSize " + std::to_string(typeSize) + " does not match vkFormat " + std::to_string(vkFormat) + " (" + info.name + ", typeSize " +
               std::to_string(info.typeSize) + ")");
  if (scheme != 0) throw fail("supercompressed KTX2 (scheme " + std::to_string(scheme) + ") is not supported");
  if (depth > 1 || layers > 1) throw fail("3D and array KTX2 textures are not environment maps");
  if (faces != 1 && faces != 6) throw fail("faceCount " + std::to_string(faces) + " (must be 1 or 6)");
  if (width == 0 || height == 0) throw fail("KTX2 texture has zero size");
  if (faces == 6 && width != height)
    throw fail("a cube's faces must be square, this one's are " + std::to_string(width) + "x" + std::to_string(height));
  CheckPixelCount(path, width, height, faces);  // level 0 alone first: this also bounds the sides
  uint32_t maxLevels = 1;                       // levels until the larger side reaches 1
  while ((std::max(width, height) >> maxLevels) >= 1) ++maxLevels;
  const uint32_t levels = std::max(1u, levelCount);
  if (levels > maxLevels)
    throw fail("levelCount " + std::to_string(levels) + " is more than a " + std::to_string(width) + "x" + std::to_string(height) + " image has (" +
               std::to_string(maxLevels) + ")");
  const uint64_t indexEnd = kHeaderBytes + uint64_t(kLevelIndexEntryBytes) * levels;
  in.Require(indexEnd - in.Position(), "the KTX2 level index");
  uint64_t texels = 0;
  for (uint32_t l = 0; l < levels; ++l) texels += uint64_t(LevelSize(int(width), int(l))) * LevelSize(int(height), int(l)) * faces;
  CheckTexelTotal(path, texels,
                  "the " + std::to_string(width) + "x" + std::to_string(height) + " texture (" + std::to_string(faces) + " faces, " +
                      std::to_string(levels) + " levels)");
  CheckFileHolds(path, bytes.size(), (long double)texels * info.texelBytes, "its header's texture");

  const uint32_t dfdOffset = in.U32(), dfdLength = in.U32(), kvdOffset = in.U32(), kvdLength = in.U32();
  if (dfdLength == 0) throw fail("the KTX2 file has no Data Format Descriptor");
  in.Seek(dfdOffset);
  in.Require(dfdLength, "the KTX2 Data Format Descriptor");
  if (const std::string why = DfdMismatch(bytes.data() + dfdOffset, dfdLength, *format); !why.empty())
    throw fail("the Data Format Descriptor " + why + " (vkFormat " + std::to_string(vkFormat) + ", " + info.name + ")");

  Texture tex;
  tex.format = *format;
  tex.width = int(width);
  tex.height = int(height);
  tex.faceCount = int(faces);
  tex.metadata = ReadKeyValueData(in, bytes, kvdOffset, kvdLength, path);
  const std::vector<uint64_t> offsets = CheckedLevelOffsets(in, bytes.size(), {*format, width, height, faces, levels}, path);
  tex.levels.resize(levels);
  for (uint32_t l = 0; l < levels; ++l) {
    const uint8_t* p = bytes.data() + offsets[l];
    const int w = LevelSize(int(width), int(l)), h = LevelSize(int(height), int(l));
    for (uint32_t f = 0; f < faces; ++f) {
      Image face(w, h);
      DecodeTexels(*format, p, face.TexelCount(), face.Data());
      p += face.TexelCount() * info.texelBytes;
      tex.levels[l].push_back(std::move(face));
    }
  }
  return tex;
}

}  // namespace probebake
