// Reads probebake's files in a browser (or Node): the probe file NAME.json, its --ktx2 3-D SH
// textures and a KTX2 roughness chain. Only the documented formats (probebake-probes(5), the
// KTX2 key/value data); three.js cannot load uncompressed KTX2 cubes or 3-D textures, so this is
// its own small KTX2 reader. Every failure throws an Error naming the file and the problem.

const KTX2_ID = [0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a];
const VK_RGBA16F = 97, VK_RGBA32F = 109;

// The convention presets, numbered as the GLSL's PB_RAW … PB_EXT_IBL.
export const CONVENTIONS = ['raw', 'three', 'filament', 'unity', 'godot', 'babylon', 'ext-ibl'];

function fail(name, why) {
  throw new Error(`cannot read '${name}': ${why}`);
}

// A KTX2 file's header, key/value data and levels (each level's bytes as they are: RGBA16F as
// Uint16Array halves, RGBA32F as Float32Array). Little-endian host assumed, like the writer.
export function parseKtx2(buffer, name) {
  const bytes = new Uint8Array(buffer);
  if (bytes.length < 80 || KTX2_ID.some((b, i) => bytes[i] !== b)) fail(name, 'not a KTX2 file');
  const view = new DataView(buffer);
  const u32 = (at) => view.getUint32(at, true);
  const u64 = (at) => u32(at) + 2 ** 32 * u32(at + 4);
  const vkFormat = u32(12);
  if (vkFormat !== VK_RGBA16F && vkFormat !== VK_RGBA32F) fail(name, `vkFormat ${vkFormat} is not RGBA16F (97) or RGBA32F (109)`);
  const half = vkFormat === VK_RGBA16F;
  const k = {
    half,
    width: u32(20), height: u32(24), depth: u32(28), layers: u32(32), faces: u32(36), levelCount: u32(40),
    keyValues: {}, levels: [],
  };
  if (u32(44) !== 0) fail(name, 'supercompressed KTX2 is not read here');
  if (k.levelCount < 1 || 80 + 24 * k.levelCount > bytes.length) fail(name, `levelCount ${k.levelCount} does not fit the file`);
  const kvdOffset = u32(56), kvdLength = u32(60);
  if (kvdOffset + kvdLength > bytes.length) fail(name, 'the key/value data ends past the end of the file');
  for (let at = kvdOffset; at + 4 <= kvdOffset + kvdLength;) {
    const length = u32(at);
    at += 4;
    if (length === 0 || at + length > kvdOffset + kvdLength) fail(name, 'broken key/value data');
    const pair = bytes.subarray(at, at + length);
    const nul = pair.indexOf(0);
    if (nul <= 0) fail(name, 'a key/value pair without its NUL-terminated key');
    const text = (b) => new TextDecoder().decode(b);
    k.keyValues[text(pair.subarray(0, nul))] = text(pair.subarray(nul + 1)).replace(/\0+$/, '');
    at += (length + 3) & ~3;
  }
  const texelBytes = half ? 8 : 16;
  for (let l = 0; l < k.levelCount; ++l) {
    const offset = u64(80 + 24 * l), length = u64(88 + 24 * l);
    const w = Math.max(1, k.width >> l), h = Math.max(1, k.height >> l), d = Math.max(1, k.depth >> l);
    const expected = w * h * d * Math.max(1, k.faces) * Math.max(1, k.layers) * texelBytes;
    if (length !== expected) fail(name, `level ${l} holds ${length} bytes, expected ${expected}`);
    if (offset + length > bytes.length || offset % texelBytes) fail(name, `level ${l} is not inside the file or not aligned`);
    k.levels.push(half ? new Uint16Array(buffer, offset, length / 2) : new Float32Array(buffer, offset, length / 4));
  }
  return k;
}

async function fetchBytes(url) {
  const r = await fetch(url);
  if (!r.ok) fail(url, `HTTP ${r.status}`);
  return r.arrayBuffer();
}

// NAME.json and, for each grid set with textures, its C coefficient textures stacked along z into
// one RGBA16F array of nx × ny × (nz · C) texels (coefficient c in slices c·nz …), as
// probebake_probes.glsl reads them; for each adaptive set (probebake-probes(5), "Adaptive
// sets"), its indirection grid and its probes' stored coefficients from NAME.bin. Returns {json,
// grids: [{set, min, max, counts, coeffs, convention, width, height, depth, data (Uint16Array)}],
// adaptive: [{set, min, max, cells, subdivision, indirection, level (Uint8Array), first
// (Uint32Array), coeffs, convention, count, stored (Float32Array, count × coeffs × 3), valid}]}.
export async function loadProbeFile(jsonUrl) {
  const r = await fetch(jsonUrl);
  if (!r.ok) fail(jsonUrl, `HTTP ${r.status}`);
  const json = await r.json();
  if (json.format !== 'probebake-probes' || json.format_version !== 1) fail(jsonUrl, 'not a probebake probe file (format_version 1)');
  const convention = CONVENTIONS.indexOf(json.convention);
  if (convention < 0) fail(jsonUrl, `unknown convention '${json.convention}'`);
  const grids = [];
  for (let s = 0; s < json.sets.length; ++s) {
    const set = json.sets[s];
    const textures = (json.textures || []).filter((t) => t.set === s);
    if (set.kind !== 'grid' || textures.length === 0) continue;
    if (textures.length !== json.coeffs) fail(jsonUrl, `set ${s} has ${textures.length} textures, not ${json.coeffs}`);
    const [nx, ny, nz] = set.counts;
    const perTexture = nx * ny * nz * 4;
    const data = new Uint16Array(perTexture * json.coeffs);
    await Promise.all(textures.map(async (t) => {
      if (/[\/\\]/.test(t.file)) fail(jsonUrl, `texture file '${t.file}' is not a name beside it`);
      const url = new URL(t.file, new URL(jsonUrl, globalThis.location?.href)).href;
      const k = parseKtx2(await fetchBytes(url), url);
      if (!k.half || k.faces !== 1 || k.width !== nx || k.height !== ny || k.depth !== nz || k.levelCount !== 1)
        fail(url, `not an RGBA16F ${nx}x${ny}x${nz} 3-D texture of one level`);
      if (k.keyValues.KTXorientation !== 'rdi') fail(url, 'KTXorientation is not "rdi"');
      data.set(k.levels[0], perTexture * t.coefficient);
    }));
    grids.push({set: s, min: set.min, max: set.max, counts: set.counts, coeffs: json.coeffs, convention,
                width: nx, height: ny, depth: nz * json.coeffs, data});
  }
  const adaptive = [];
  let binary = null;
  for (let s = 0; s < json.sets.length; ++s) {
    const set = json.sets[s];
    if (set.kind !== 'adaptive') continue;
    if (!binary) {
      const url = new URL(jsonUrl.replace(/\.json$/, '.bin'), globalThis.location?.href).href;
      const bytes = await fetchBytes(url);
      if (bytes.byteLength !== json.probe_count * json.coeffs * 12) fail(url, `${bytes.byteLength} bytes, not ${json.probe_count} probes x ${json.coeffs} coefficients x 12`);
      binary = new Float32Array(bytes);
    }
    const n = [0, 1, 2].map((a) => set.cells[a] * set.subdivision);
    const cellCount = n[0] * n[1] * n[2];
    if (!Array.isArray(set.cell_level) || set.cell_level.length !== cellCount || set.cell_first.length !== cellCount)
      fail(jsonUrl, `set ${s}: cell_level and cell_first must hold the ${cellCount} indirection cells`);
    for (let c = 0; c < cellCount; ++c) {
      const side = set.cell_level[c] === 0 ? 2 : 4;
      if (!(set.cell_first[c] + side ** 3 <= set.count)) fail(jsonUrl, `set ${s}: cell ${c}'s brick ends past the set's ${set.count} probes`);
    }
    const per = json.coeffs * 3;
    adaptive.push({set: s, min: set.min, max: set.max, cells: set.cells, subdivision: set.subdivision, indirection: n,
                   level: Uint8Array.from(set.cell_level), first: Uint32Array.from(set.cell_first), coeffs: json.coeffs, convention,
                   count: set.count, stored: binary.subarray(set.first * per, (set.first + set.count) * per),
                   valid: json.probes.valid.slice(set.first, set.first + set.count)});
  }
  return {json, grids, adaptive};
}

// A roughness chain: a KTX2 cube with its levels, faces +X −X +Y −Y +Z −Z, and the roughness of
// each level from probebake.roughness ("level k of N: perceptual roughness r = k/(N-1), ...").
// Returns {size, levelCount, half, faces: [level][face] (Uint16Array or Float32Array RGBA)}.
export async function loadChain(url) {
  const k = parseKtx2(await fetchBytes(url), url);
  if (k.faces !== 6 || k.depth !== 0 || k.width !== k.height) fail(url, 'not a cube');
  const m = /^level k of (\d+): perceptual roughness r = k\/(\d+)/.exec(k.keyValues['probebake.roughness'] || '');
  if (!m || Number(m[1]) !== k.levelCount || (k.levelCount > 1 && Number(m[2]) !== k.levelCount - 1))
    fail(url, 'no probebake.roughness key describing its levels: not a probebake roughness chain');
  if ((k.keyValues.KTXorientation || 'rd') !== 'rd') fail(url, 'KTXorientation is not "rd"');
  const faces = k.levels.map((level, l) => {
    const n = Math.max(1, k.width >> l) ** 2 * 4;
    return [0, 1, 2, 3, 4, 5].map((f) => level.subarray(f * n, (f + 1) * n));
  });
  return {size: k.width, levelCount: k.levelCount, half: k.half, faces};
}
