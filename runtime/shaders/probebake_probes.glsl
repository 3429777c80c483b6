// probebake_probes.glsl: evaluate a probebake bake in a shader. GLSL ES 3.00 (WebGL 2) and
// GLSL 3.30+; paste or #include after the #version line and a `precision highp float;`.
// The same math as the C++ runtime (probebake-runtime(3)), tested against it in headless Chromium
// (tests/browser/): CONVENTIONS.md of probebake for the SH basis, the presets and the grid.
//
// PROBE GRIDS. `probes --ktx2` writes per grid set and coefficient c a 3-D RGBA16F KTX2 of
// nx × ny × nz texels, texel (i, j, k) = probe (i, j, k): RGB coefficient c in the file's preset, A
// 1 for a valid probe and 0 for one inside geometry (probebake-probes(5)). Upload the C textures of
// one grid as ONE sampler3D of nx × ny × (nz · C) texels, coefficient c in slices c·nz … c·nz + nz − 1
// (WebGL 2 cannot index an array of samplers by a loop variable); the functions only texelFetch it,
// so its filter does not matter. A point p is clamped into the box; the 8 probes around it are
// blended trilinearly, invalid ones weighted out and the weights renormalised (the plain weights
// where all of them are invalid: those hold what the bake filled them with).
//
// ROUGHNESS CHAINS. `prefilter` / `capture --prefilter` write a KTX2 cube, faces +X −X +Y −Y +Z −Z
// in the GL / KTX2 "rd" orientation (upload each face's rows as they are, no flip), level k of N
// at perceptual roughness k/(N − 1) (its key/value probebake.roughness says so).

// The box, probes per axis, coefficient count (4, 9 or 16) and preset of one grid.
struct PbGrid {
  vec3 boxMin;
  vec3 boxMax;
  ivec3 counts;
  int coeffs;
  int convention;  // PB_RAW … PB_EXT_IBL, as the probe file's "convention" says
};

const int PB_RAW = 0;
const int PB_THREE = 1;
const int PB_FILAMENT = 2;
const int PB_UNITY = 3;
const int PB_GODOT = 4;
const int PB_BABYLON = 5;
const int PB_EXT_IBL = 6;

const float PB_PI = 3.14159265358979;

// K_i of Y_i = K_i · polynomial (CONVENTIONS.md, exact expressions).
float pbShConstant(int i) {
  if (i == 0) return 0.28209479177387814;                 // 1/(2√π)
  if (i < 4) return 0.4886025119029199;                   // √3/(2√π)
  if (i == 4 || i == 5 || i == 7) return 1.0925484305920792;  // √15/(2√π)
  if (i == 6) return 0.31539156525252005;                 // √5/(4√π)
  if (i == 8) return 0.5462742152960396;                  // √15/(4√π)
  if (i == 9 || i == 15) return 0.5900435899266435;       // √(35/2π)/4
  if (i == 10) return 2.890611442640554;                  // √(105/π)/2
  if (i == 11 || i == 13) return 0.4570457994644658;      // √(21/2π)/4
  if (i == 12) return 0.3731763325901154;                 // √(7/π)/4
  return 1.445305721320277;                               // i = 14: √(105/π)/4
}

int pbShBand(int i) { return i < 1 ? 0 : i < 4 ? 1 : i < 9 ? 2 : 3; }

// Â_l (Ramamoorthi & Hanrahan 2001): π, 2π/3, π/4, 0.
float pbCosineLobe(int l) { return l == 0 ? PB_PI : l == 1 ? 2.0 * PB_PI / 3.0 : l == 2 ? PB_PI / 4.0 : 0.0; }

// The factor f_i the preset stores coefficient i with (stored = f_i · L_i, L_i the raw radiance
// projection); 0 where the preset drops it (band 3 of the presets scaled by Â_l).
float pbConventionFactor(int convention, int i) {
  float a = pbCosineLobe(pbShBand(i));
  bool oddInX = i == 3 || i == 4 || i == 7 || i == 10 || i == 13 || i == 15;
  int l = pbShBand(i);
  bool oddM = ((i - l * (l + 1)) & 1) != 0;
  float x = oddInX ? -1.0 : 1.0;
  float cs = oddM ? -1.0 : 1.0;
  if (convention == PB_FILAMENT) return pbShConstant(i) * a / PB_PI;
  if (convention == PB_UNITY) return pbShConstant(i) * a / PB_PI * x;
  if (convention == PB_GODOT) return 1.0 / PB_PI;
  if (convention == PB_BABYLON) return a / PB_PI * cs * x;
  if (convention == PB_EXT_IBL) return a * cs * x;
  return 1.0;  // raw, three
}

// Y_i(d) for a unit d, i < 16.
float pbShBasis(int i, vec3 d) {
  float x = d.x, y = d.y, z = d.z;
  float p;
  if (i == 0) p = 1.0;
  else if (i == 1) p = y;
  else if (i == 2) p = z;
  else if (i == 3) p = x;
  else if (i == 4) p = x * y;
  else if (i == 5) p = y * z;
  else if (i == 6) p = 3.0 * z * z - 1.0;
  else if (i == 7) p = x * z;
  else if (i == 8) p = x * x - y * y;
  else if (i == 9) p = y * (3.0 * x * x - y * y);
  else if (i == 10) p = x * y * z;
  else if (i == 11) p = y * (5.0 * z * z - 1.0);
  else if (i == 12) p = z * (5.0 * z * z - 3.0);
  else if (i == 13) p = x * (5.0 * z * z - 1.0);
  else if (i == 14) p = z * (x * x - y * y);
  else p = x * (x * x - 3.0 * y * y);
  return pbShConstant(i) * p;
}

// Σ_taps w · (coefficient i of the probe), in the file's preset, with the taps of p.
struct PbTaps {
  ivec3 lo;
  ivec3 hi;
  vec3 frac;
  float w[8];
};

PbTaps pbGridTaps(highp sampler3D sh, PbGrid g, vec3 p) {
  PbTaps t;
  vec3 n = vec3(g.counts);
  vec3 extent = g.boxMax - g.boxMin;
  vec3 q = clamp((p - g.boxMin) / max(extent, vec3(1e-30)) * (n - 1.0), vec3(0.0), n - 1.0);
  t.lo = min(ivec3(floor(q)), max(g.counts - 2, ivec3(0)));
  t.frac = q - vec3(t.lo);
  t.hi = min(t.lo + 1, g.counts - 1);
  for (int a = 0; a < 3; ++a)  // an axis with one probe (or an empty extent) has weight 1 on its first
    if (g.counts[a] == 1 || !(extent[a] > 0.0)) {
      t.lo[a] = 0;
      t.hi[a] = min(1, g.counts[a] - 1);
      t.frac[a] = 0.0;
    }
  float validSum = 0.0;
  float plain[8];
  for (int c = 0; c < 8; ++c) {
    vec3 up = vec3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1));
    vec3 f = mix(1.0 - t.frac, t.frac, up);
    plain[c] = f.x * f.y * f.z;
    ivec3 ijk = ivec3(mix(vec3(t.lo), vec3(t.hi), up));
    float valid = texelFetch(sh, ijk, 0).a;  // coefficient 0's slices: A is the same in all
    t.w[c] = plain[c] > 0.0 ? plain[c] * valid : 0.0;
    validSum += t.w[c];
  }
  for (int c = 0; c < 8; ++c) t.w[c] = validSum > 0.0 ? t.w[c] / validSum : plain[c];
  return t;
}

vec3 pbTapCoefficient(highp sampler3D sh, PbGrid g, PbTaps t, int i) {
  vec3 sum = vec3(0.0);
  for (int c = 0; c < 8; ++c) {
    if (t.w[c] == 0.0) continue;
    ivec3 ijk = ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    ijk = ivec3(mix(vec3(t.lo), vec3(t.hi), vec3(ijk)));
    ijk.z += i * g.counts.z;
    sum += t.w[c] * texelFetch(sh, ijk, 0).rgb;
  }
  return sum;
}

// The raw radiance coefficient L_i at p (the preset undone; 0 where the preset dropped it).
vec3 pbShCoefficient(highp sampler3D sh, PbGrid g, vec3 p, int i) {
  float f = pbConventionFactor(g.convention, i);
  return f == 0.0 ? vec3(0.0) : pbTapCoefficient(sh, g, pbGridTaps(sh, g, p), i) / f;
}

// Irradiance (lux) at p on a surface of unit normal n: E(n) = Σ Â_l L_i Y_i(n). A Lambertian
// surface of albedo ρ leaves ρE/π nits.
vec3 pbIrradiance(highp sampler3D sh, PbGrid g, vec3 p, vec3 n) {
  PbTaps t = pbGridTaps(sh, g, p);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 16; ++i) {
    if (i >= g.coeffs) break;
    float f = pbConventionFactor(g.convention, i);
    float a = pbCosineLobe(pbShBand(i));
    if (f == 0.0 || a == 0.0) continue;
    e += pbTapCoefficient(sh, g, t, i) * (a / f * pbShBasis(i, n));
  }
  return e;
}

// Radiance (nits) arriving at p from unit direction d: L(d) = Σ L_i Y_i(d).
vec3 pbRadiance(highp sampler3D sh, PbGrid g, vec3 p, vec3 d) {
  PbTaps t = pbGridTaps(sh, g, p);
  vec3 l = vec3(0.0);
  for (int i = 0; i < 16; ++i) {
    if (i >= g.coeffs) break;
    float f = pbConventionFactor(g.convention, i);
    if (f == 0.0) continue;
    l += pbTapCoefficient(sh, g, t, i) * (pbShBasis(i, d) / f);
  }
  return l;
}

// The chain's (fractional) level of perceptual roughness r: r(N − 1), clamped to [0, N − 1].
float pbChainLevel(float roughness, float levelCount) { return clamp(roughness, 0.0, 1.0) * (levelCount - 1.0); }

// Radiance (nits) of the chain in direction d at roughness r: a trilinear lookup between the two
// levels around pbChainLevel (with NEAREST_MIPMAP_LINEAR it is what the C++ runtime's
// CubeChain::Sample gives: nearest texel, linear between levels).
vec3 pbSampleChain(highp samplerCube chain, vec3 d, float roughness, float levelCount) {
  return textureLod(chain, d, pbChainLevel(roughness, levelCount)).rgb;
}
