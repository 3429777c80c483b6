#pragma once
// A material texture of a scene, sampled bilinearly in linear RGBA: 8-bit sRGB images kept as
// their bytes (decoded on lookup through a 256-entry table, a quarter of the memory of floats),
// others as linear floats; and how a
// material reads one (glTF's textureInfo): which UV set, KHR_texture_transform's affine map of
// the UVs, and the sampler's wrap modes.
#include <cstdint>
#include <vector>

#include <glm/mat2x2.hpp>

#include "probebake/core/math.h"

namespace probebake {

// glTF sampler wrap modes (10497, 33071, 33648).
enum class TextureWrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };

struct MaterialTexture {
  int width = 0, height = 0;
  // Row 0 is the top (glTF UV (0, 0) is the top-left corner). One of the two is filled:
  std::vector<float> rgba;     // linear RGBA
  std::vector<uint8_t> srgb8;  // RGBA bytes: RGB sRGB-encoded, alpha linear

  size_t Bytes() const { return rgba.size() * sizeof(float) + srgb8.size(); }

  // Bilinear at glTF UV coordinates, texel indices outside the image wrapped by `s` (along u)
  // and `t` (along v).
  void Sample(const Vec2& uv, float out[4], TextureWrap s = TextureWrap::Repeat, TextureWrap t = TextureWrap::Repeat) const;
};

// How a material reads a texture: uv' = linear · uv + offset on UV set `texCoord`.
struct TextureLookup {
  int texture = -1;        // index into Scene::textures; -1: none
  int texCoord = 0;        // TEXCOORD_0 or TEXCOORD_1
  glm::dmat2 linear{1.0};  // KHR_texture_transform's rotation · scale
  Vec2 offset{0, 0};
  TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;

  bool Present() const { return texture >= 0; }
  Vec2 Transform(const Vec2& uv) const { return linear * uv + offset; }
  // KHR_texture_transform's matrix T · R · S (the extension's own definition: a rotation by
  // `rotation` radians counter-clockwise in UV space, whose v axis points down).
  void SetTransform(const Vec2& offsetUv, double rotation, const Vec2& scale);
};

// The sRGB transfer function, sRGB-encoded [0, 1] to linear.
float SrgbToLinear(float v);

}  // namespace probebake
