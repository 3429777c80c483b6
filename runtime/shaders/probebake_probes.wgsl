// probebake_probes.wgsl: the functions of probebake_probes.glsl in WGSL (WebGPU), the same math
// and the same texture layout; tested against the C++ runtime in headless Chromium (WebGPU on
// SwiftShader) like the GLSL. See probebake_probes.glsl and probebake-runtime(3).
//
// PROBE GRIDS: the C coefficient textures of one grid as ONE texture_3d<f32> (rgba16float) of
// nx × ny × (nz · C) texels, coefficient c in slices c·nz … c·nz + nz − 1; read with textureLoad
// only. A = 1 marks a valid probe, 0 one inside geometry. ROUGHNESS CHAINS: a texture_cube<f32>
// with every level, faces +X −X +Y −Y +Z −Z as array layers 0 … 5, rows as stored.

// The box, probes per axis, coefficient count (4, 9 or 16) and preset of one grid. As a uniform:
// boxMin at byte 0, boxMax 16, counts 32, coeffs 44, convention 48; 64 bytes.
struct PbGrid {
  boxMin: vec3f,
  boxMax: vec3f,
  counts: vec3i,
  coeffs: i32,
  convention: i32,  // PB_RAW … PB_EXT_IBL, as the probe file's "convention" says
}

const PB_RAW = 0;
const PB_THREE = 1;
const PB_FILAMENT = 2;
const PB_UNITY = 3;
const PB_GODOT = 4;
const PB_BABYLON = 5;
const PB_EXT_IBL = 6;
const PB_PI = 3.14159265358979;

// K_i of Y_i = K_i · polynomial (CONVENTIONS.md, exact expressions).
fn pbShConstant(i: i32) -> f32 {
  if (i == 0) { return 0.28209479177387814; }
  if (i < 4) { return 0.4886025119029199; }
  if (i == 4 || i == 5 || i == 7) { return 1.0925484305920792; }
  if (i == 6) { return 0.31539156525252005; }
  if (i == 8) { return 0.5462742152960396; }
  if (i == 9 || i == 15) { return 0.5900435899266435; }
  if (i == 10) { return 2.890611442640554; }
  if (i == 11 || i == 13) { return 0.4570457994644658; }
  if (i == 12) { return 0.3731763325901154; }
  return 1.445305721320277;
}

fn pbShBand(i: i32) -> i32 { return select(select(select(3, 2, i < 9), 1, i < 4), 0, i < 1); }

// Â_l (Ramamoorthi & Hanrahan 2001): π, 2π/3, π/4, 0.
fn pbCosineLobe(l: i32) -> f32 {
  if (l == 0) { return PB_PI; }
  if (l == 1) { return 2.0 * PB_PI / 3.0; }
  if (l == 2) { return PB_PI / 4.0; }
  return 0.0;
}

// The factor f_i the preset stores coefficient i with (stored = f_i · L_i); 0 where it drops it.
fn pbConventionFactor(convention: i32, i: i32) -> f32 {
  let l = pbShBand(i);
  let a = pbCosineLobe(l);
  let oddInX = i == 3 || i == 4 || i == 7 || i == 10 || i == 13 || i == 15;
  let x = select(1.0, -1.0, oddInX);
  let cs = select(1.0, -1.0, ((i - l * (l + 1)) & 1) != 0);
  if (convention == PB_FILAMENT) { return pbShConstant(i) * a / PB_PI; }
  if (convention == PB_UNITY) { return pbShConstant(i) * a / PB_PI * x; }
  if (convention == PB_GODOT) { return 1.0 / PB_PI; }
  if (convention == PB_BABYLON) { return a / PB_PI * cs * x; }
  if (convention == PB_EXT_IBL) { return a * cs * x; }
  return 1.0;
}

// Y_i(d) for a unit d, i < 16.
fn pbShBasis(i: i32, d: vec3f) -> f32 {
  let x = d.x;
  let y = d.y;
  let z = d.z;
  var p = 1.0;
  switch i {
    case 1: { p = y; }
    case 2: { p = z; }
    case 3: { p = x; }
    case 4: { p = x * y; }
    case 5: { p = y * z; }
    case 6: { p = 3.0 * z * z - 1.0; }
    case 7: { p = x * z; }
    case 8: { p = x * x - y * y; }
    case 9: { p = y * (3.0 * x * x - y * y); }
    case 10: { p = x * y * z; }
    case 11: { p = y * (5.0 * z * z - 1.0); }
    case 12: { p = z * (5.0 * z * z - 3.0); }
    case 13: { p = x * (5.0 * z * z - 1.0); }
    case 14: { p = z * (x * x - y * y); }
    case 15: { p = x * (x * x - 3.0 * y * y); }
    default: {}
  }
  return pbShConstant(i) * p;
}

struct PbTaps {
  lo: vec3i,
  hi: vec3i,
  w: array<f32, 8>,
}

fn pbCorner(t: PbTaps, c: i32) -> vec3i {
  return select(t.lo, t.hi, vec3<bool>((c & 1) != 0, (c & 2) != 0, (c & 4) != 0));
}

// The 8 probes around p (clamped into the box) and their weights: trilinear, invalid probes
// weighted out and the rest renormalised, the plain weights where none is valid.
fn pbGridTaps(sh: texture_3d<f32>, g: PbGrid, p: vec3f) -> PbTaps {
  var t: PbTaps;
  let n = vec3f(g.counts);
  let extent = g.boxMax - g.boxMin;
  let q = clamp((p - g.boxMin) / max(extent, vec3f(1e-30)) * (n - 1.0), vec3f(0.0), n - 1.0);
  var lo = min(vec3i(floor(q)), max(g.counts - 2, vec3i(0)));
  var frac = q - vec3f(lo);
  var hi = min(lo + 1, g.counts - 1);
  for (var a = 0; a < 3; a++) {
    if (g.counts[a] == 1 || !(extent[a] > 0.0)) {
      lo[a] = 0;
      hi[a] = min(1, g.counts[a] - 1);
      frac[a] = 0.0;
    }
  }
  t.lo = lo;
  t.hi = hi;
  var plain: array<f32, 8>;
  var validSum = 0.0;
  for (var c = 0; c < 8; c++) {
    let f = select(1.0 - frac, frac, vec3<bool>((c & 1) != 0, (c & 2) != 0, (c & 4) != 0));
    plain[c] = f.x * f.y * f.z;
    let valid = textureLoad(sh, pbCorner(t, c), 0).a;  // coefficient 0's slices
    t.w[c] = select(0.0, plain[c] * valid, plain[c] > 0.0);
    validSum += t.w[c];
  }
  for (var c = 0; c < 8; c++) { t.w[c] = select(plain[c], t.w[c] / validSum, validSum > 0.0); }
  return t;
}

fn pbTapCoefficient(sh: texture_3d<f32>, g: PbGrid, t: PbTaps, i: i32) -> vec3f {
  var sum = vec3f(0.0);
  for (var c = 0; c < 8; c++) {
    if (t.w[c] == 0.0) { continue; }
    let ijk = pbCorner(t, c) + vec3i(0, 0, i * g.counts.z);
    sum += t.w[c] * textureLoad(sh, ijk, 0).rgb;
  }
  return sum;
}

// The raw radiance coefficient L_i at p (the preset undone; 0 where the preset dropped it).
fn pbShCoefficient(sh: texture_3d<f32>, g: PbGrid, p: vec3f, i: i32) -> vec3f {
  let f = pbConventionFactor(g.convention, i);
  if (f == 0.0) { return vec3f(0.0); }
  return pbTapCoefficient(sh, g, pbGridTaps(sh, g, p), i) / f;
}

// Irradiance (lux) at p on a surface of unit normal n: E(n) = Σ Â_l L_i Y_i(n).
fn pbIrradiance(sh: texture_3d<f32>, g: PbGrid, p: vec3f, n: vec3f) -> vec3f {
  let t = pbGridTaps(sh, g, p);
  var e = vec3f(0.0);
  for (var i = 0; i < min(g.coeffs, 16); i++) {
    let f = pbConventionFactor(g.convention, i);
    let a = pbCosineLobe(pbShBand(i));
    if (f == 0.0 || a == 0.0) { continue; }
    e += pbTapCoefficient(sh, g, t, i) * (a / f * pbShBasis(i, n));
  }
  return e;
}

// Radiance (nits) arriving at p from unit direction d: L(d) = Σ L_i Y_i(d).
fn pbRadiance(sh: texture_3d<f32>, g: PbGrid, p: vec3f, d: vec3f) -> vec3f {
  let t = pbGridTaps(sh, g, p);
  var l = vec3f(0.0);
  for (var i = 0; i < min(g.coeffs, 16); i++) {
    let f = pbConventionFactor(g.convention, i);
    if (f == 0.0) { continue; }
    l += pbTapCoefficient(sh, g, t, i) * (pbShBasis(i, d) / f);
  }
  return l;
}

// The chain's (fractional) level of perceptual roughness r: r(N − 1), clamped to [0, N − 1].
fn pbChainLevel(roughness: f32, levelCount: f32) -> f32 { return clamp(roughness, 0.0, 1.0) * (levelCount - 1.0); }

// Radiance (nits) of the chain in direction d at roughness r (a sampler with mipmapFilter
// "linear" and nearest min/mag filters gives CubeChain::Sample's value).
fn pbSampleChain(chain: texture_cube<f32>, s: sampler, d: vec3f, roughness: f32, levelCount: f32) -> vec3f {
  return textureSampleLevel(chain, s, d, pbChainLevel(roughness, levelCount)).rgb;
}
