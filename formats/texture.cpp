#include "probebake/formats/texture.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "probebake/formats/byte_io.h"
#include "probebake/formats/half_float.h"

namespace probebake {
namespace {

const PixelFormatInfo kFormats[] = {
    {PixelFormat::Rgba16f, "rgba16f", 97, 10, 8, 2},      {PixelFormat::Rgba32f, "rgba32f", 109, 2, 16, 4},
    {PixelFormat::B10g11r11, "b10g11r11", 122, 26, 4, 4}, {PixelFormat::E5b9g9r9, "e5b9g9r9", 123, 67, 4, 4},
    {PixelFormat::Rgba8Srgb, "rgba8srgb", 43, 29, 4, 1},  {PixelFormat::Rg16f, "rg16f", 83, 34, 4, 2},
    {PixelFormat::Rg32f, "rg32f", 103, 16, 8, 4},
};

// Unsigned float with a 5-bit exponent (bias 15) and `mantissaBits` bits, as in B10G11R11:
// round to nearest, negative and NaN to 0, too large to the largest finite value.
uint32_t PackUnsignedFloat(float v, int mantissaBits) {
  const uint32_t maxFinite = (30u << mantissaBits) | ((1u << mantissaBits) - 1);
  if (!(v > 0.0f)) return 0;
  int e;
  const double m = std::frexp(double(v), &e);  // v = m · 2^e, m in [0.5, 1)
  int biased = e - 1 + 15;
  const double scale = double(1u << mantissaBits);
  if (biased <= 0) {  // subnormal: v / 2^-14 in units of 2^-mantissaBits
    const uint32_t mant = uint32_t(std::nearbyint(std::ldexp(double(v), 14) * scale));
    return std::min(mant, maxFinite);  // a carry into 1 << mantissaBits is the smallest normal
  }
  uint32_t mant = uint32_t(std::nearbyint((2.0 * m - 1.0) * scale));
  if (mant == (1u << mantissaBits)) {
    mant = 0;
    ++biased;
  }
  if (biased >= 31) return maxFinite;
  return (uint32_t(biased) << mantissaBits) | mant;
}

float UnpackUnsignedFloat(uint32_t bits, int mantissaBits) {
  const uint32_t e = (bits >> mantissaBits) & 31u, m = bits & ((1u << mantissaBits) - 1);
  const double scale = double(1u << mantissaBits);
  if (e == 0) return float(std::ldexp(m / scale, -14));
  if (e == 31) return m ? NAN : INFINITY;
  return float(std::ldexp(1.0 + m / scale, int(e) - 15));
}

// Shared-exponent RGB9E5 (EXT_texture_shared_exponent): N = 9, B = 15, Emax = 31.
uint32_t PackE5b9g9r9(const float* rgb) {
  constexpr int kN = 9, kB = 15, kEmax = 31;
  const double maxValue = (511.0 / 512.0) * std::ldexp(1.0, kEmax - kB);
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = std::isnan(rgb[i]) || rgb[i] < 0 ? 0.0 : std::min(double(rgb[i]), maxValue);
  const double maxc = std::max({c[0], c[1], c[2]});
  int exp = std::max(-kB - 1, maxc > 0 ? int(std::floor(std::log2(maxc))) : -kB - 1) + 1 + kB;
  double denom = std::ldexp(1.0, exp - kB - kN);
  if (int(std::floor(maxc / denom + 0.5)) == (1 << kN)) {
    denom *= 2;
    ++exp;
  }
  uint32_t out = uint32_t(exp) << 27;
  for (int i = 0; i < 3; ++i) out |= std::min(511u, uint32_t(std::floor(c[i] / denom + 0.5))) << (9 * i);
  return out;
}

void UnpackE5b9g9r9(uint32_t w, float* rgb) {
  const double s = std::ldexp(1.0, int(w >> 27) - 15 - 9);
  for (int i = 0; i < 3; ++i) rgb[i] = float(((w >> (9 * i)) & 511u) * s);
}

float SrgbEncode(float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; }
float SrgbDecode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
uint8_t ToByte(float v) { return uint8_t(std::nearbyint(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

const PixelFormatInfo& Info(PixelFormat format) { return kFormats[int(format)]; }

std::optional<PixelFormat> ParsePixelFormat(const std::string& name) {
  for (const auto& f : kFormats)
    if (name == f.name) return f.format;
  return std::nullopt;
}
std::optional<PixelFormat> PixelFormatFromVk(uint32_t vk) {
  for (const auto& f : kFormats)
    if (vk == f.vkFormat) return f.format;
  return std::nullopt;
}
std::optional<PixelFormat> PixelFormatFromDxgi(uint32_t dxgi) {
  for (const auto& f : kFormats)
    if (dxgi == f.dxgiFormat) return f.format;
  return std::nullopt;
}
std::string PixelFormatNames() {
  std::string s;
  for (const auto& f : kFormats) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

void EncodeTexels(PixelFormat format, const float* rgba, size_t count, uint8_t* out) {
  if (format == PixelFormat::Rgba16f) {  // the common case, eight values at a time where it can
    uint16_t halves[1024];
    for (size_t done = 0; done < 4 * count;) {
      const size_t n = std::min<size_t>(1024, 4 * count - done);
      FloatsToHalvesClamped(rgba + done, n, halves);
      std::memcpy(out + 2 * done, halves, 2 * n);  // little-endian host
      done += n;
    }
    return;
  }
  for (size_t t = 0; t < count; ++t, rgba += 4) {
    switch (format) {
      case PixelFormat::Rgba16f: break;  // above
      case PixelFormat::Rgba32f: std::memcpy(out + 16 * t, rgba, 16); break;
      case PixelFormat::Rg16f: {
        uint16_t h[2];
        FloatsToHalvesClamped(rgba, 2, h);
        std::memcpy(out + 4 * t, h, 4);
        break;
      }
      case PixelFormat::Rg32f: std::memcpy(out + 8 * t, rgba, 8); break;
      case PixelFormat::B10g11r11: {
        const uint32_t w = PackUnsignedFloat(rgba[0], 6) | (PackUnsignedFloat(rgba[1], 6) << 11) | (PackUnsignedFloat(rgba[2], 5) << 22);
        std::memcpy(out + 4 * t, &w, 4);
        break;
      }
      case PixelFormat::E5b9g9r9: {
        const uint32_t w = PackE5b9g9r9(rgba);
        std::memcpy(out + 4 * t, &w, 4);
        break;
      }
      case PixelFormat::Rgba8Srgb:
        for (int c = 0; c < 3; ++c) out[4 * t + c] = ToByte(SrgbEncode(std::max(0.0f, rgba[c])));
        out[4 * t + 3] = ToByte(rgba[3]);  // alpha stays linear
        break;
    }
  }
}

void AppendEncoded(ByteWriter& out, PixelFormat format, const Image& image) {
  std::vector<uint8_t> row(size_t(image.Width()) * Info(format).texelBytes);
  for (int y = 0; y < image.Height(); ++y) {
    EncodeTexels(format, image.Texel(0, y), size_t(image.Width()), row.data());
    out.Bytes(row.data(), row.size());
  }
}

void DecodeTexels(PixelFormat format, const uint8_t* in, size_t count, float* rgba) {
  for (size_t t = 0; t < count; ++t, rgba += 4) {
    switch (format) {
      case PixelFormat::Rgba16f: {
        uint16_t h[4];
        std::memcpy(h, in + 8 * t, 8);
        for (int c = 0; c < 4; ++c) rgba[c] = float(Imath::half(Imath::half::FromBits, h[c]));
        break;
      }
      case PixelFormat::Rgba32f: std::memcpy(rgba, in + 16 * t, 16); break;
      case PixelFormat::Rg16f: {
        uint16_t h[2];
        std::memcpy(h, in + 4 * t, 4);
        rgba[0] = float(Imath::half(Imath::half::FromBits, h[0]));
        rgba[1] = float(Imath::half(Imath::half::FromBits, h[1]));
        rgba[2] = 0.0f;
        rgba[3] = 1.0f;
        break;
      }
      case PixelFormat::Rg32f:
        std::memcpy(rgba, in + 8 * t, 8);
        rgba[2] = 0.0f;
        rgba[3] = 1.0f;
        break;
      case PixelFormat::B10g11r11: {
        uint32_t w;
        std::memcpy(&w, in + 4 * t, 4);
        rgba[0] = UnpackUnsignedFloat(w & 0x7ffu, 6);
        rgba[1] = UnpackUnsignedFloat((w >> 11) & 0x7ffu, 6);
        rgba[2] = UnpackUnsignedFloat((w >> 22) & 0x3ffu, 5);
        rgba[3] = 1.0f;
        break;
      }
      case PixelFormat::E5b9g9r9: {
        uint32_t w;
        std::memcpy(&w, in + 4 * t, 4);
        UnpackE5b9g9r9(w, rgba);
        rgba[3] = 1.0f;
        break;
      }
      case PixelFormat::Rgba8Srgb:
        for (int c = 0; c < 3; ++c) rgba[c] = SrgbDecode(in[4 * t + c] / 255.0f);
        rgba[3] = in[4 * t + 3] / 255.0f;
        break;
    }
  }
}

}  // namespace probebake
