// Loads a `prefilter --gltf` output with Babylon.js's own glTF loader (NullEngine, in Node) and
// reports what Babylon makes of it, for prefilter_cli_test.cpp (CliPrefilter.Gltf…) to check:
//   node babylon_ibl.cjs NODE_MODULES FILE.gltf NORMALS.json
// NORMALS.json: {"normals": [[x, y, z], ...]} in the glTF frame. Prints one JSON object:
//   probeWorld        where Babylon puts a node the script adds at glTF (1, 2, 3)
//   levels, size, lodScale, level   the specular mips Babylon received, and the texture's intensity
//   loaderIrradiance  E/π at each normal as Babylon's PBR shader computes it from what the loader
//                     built out of irradianceCoefficients (the normal taken into Babylon's world
//                     by the loader's own root transform)
//   cubeIrradiance    the same from the harmonics Babylon computes from the decoded level-0 faces
//                     (CubeMapToSphericalPolynomialTools: Babylon's face orientation)
//   radiance          the decoded level-0 radiance Babylon would sample in each normal's direction
// The PNGs are decoded here (RGBD, as Babylon's rgbdDecode), since a NullEngine decodes no images.
'use strict';
const fs = require('fs');
const path = require('path');
const zlib = require('zlib');

const [modules, gltfPath, normalsPath] = process.argv.slice(2);
const BABYLON = require(path.join(modules, 'babylonjs'));
require(path.join(modules, 'babylonjs-loaders'));
BABYLON.Logger.LogLevels = BABYLON.Logger.ErrorLogLevel;

// An 8-bit RGBA, non-interlaced PNG (what probebake writes) to its bytes.
function decodePng(buf) {
  let pos = 8, width = 0, height = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[9] !== 6 || data[12] !== 0) throw new Error('not an 8-bit RGBA non-interlaced PNG');
    } else if (type === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * 4, out = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= 4 ? out[y * stride + x - 4] : 0, b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= 4 && y > 0 ? out[(y - 1) * stride + x - 4] : 0;
      let p = line[x];
      if (filter === 1) p += a;
      else if (filter === 2) p += b;
      else if (filter === 3) p += (a + b) >> 1;
      else if (filter === 4) {
        const pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - 2 * c);
        p += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = p & 255;
    }
  }
  return { width, height, bytes: out };
}

// Babylon's rgbdDecode: rgb^2.2 / a.
function decodeRgbd(png) {
  const n = png.width * png.height, out = new Float32Array(n * 4);
  for (let t = 0; t < n; ++t) {
    const d = png.bytes[4 * t + 3] / 255;
    for (let c = 0; c < 3; ++c) out[4 * t + c] = Math.pow(png.bytes[4 * t + c] / 255, 2.2) / d;
    out[4 * t + 3] = 1;
  }
  return out;
}

// Babylon's computeEnvironmentIrradiance as its PBR material runs it by default
// (DEFAULT_USE_SPHERICAL_HARMONICS): the polynomial's pre-scaled harmonics against the normal.
function evaluate(polynomial, n) {
  const h = polynomial.preScaledHarmonics;
  const terms = [[h.l00, 1], [h.l1_1, n.y], [h.l10, n.z], [h.l11, n.x], [h.l2_2, n.y * n.x], [h.l2_1, n.y * n.z],
                 [h.l20, 3 * n.z * n.z - 1], [h.l21, n.z * n.x], [h.l22, n.x * n.x - n.y * n.y]];
  return ['x', 'y', 'z'].map((ch) => terms.reduce((sum, [l, t]) => sum + l[ch] * t, 0));
}

// The texel a GPU samples for direction d (the cube-map rule of OpenGL / WebGL), nearest.
function cubeLookup(faces, size, d) {
  const ax = Math.abs(d.x), ay = Math.abs(d.y), az = Math.abs(d.z);
  let face, sc, tc, ma;
  if (ax >= ay && ax >= az) { ma = ax; face = d.x > 0 ? 0 : 1; sc = d.x > 0 ? -d.z : d.z; tc = -d.y; }
  else if (ay >= az) { ma = ay; face = d.y > 0 ? 2 : 3; sc = d.x; tc = d.y > 0 ? d.z : -d.z; }
  else { ma = az; face = d.z > 0 ? 4 : 5; sc = d.z > 0 ? d.x : -d.x; tc = -d.y; }
  const i = Math.min(size - 1, Math.floor((sc / ma + 1) / 2 * size)), j = Math.min(size - 1, Math.floor((tc / ma + 1) / 2 * size));
  const t = 4 * (j * size + i);
  return [faces[face][t], faces[face][t + 1], faces[face][t + 2]];
}

(async () => {
  const gltf = JSON.parse(fs.readFileSync(gltfPath, 'utf8'));
  const dir = path.dirname(gltfPath);
  const pngs = gltf.images.map((img) => fs.readFileSync(path.join(dir, img.uri)));
  // Self-contained (a NullEngine in Node has no XMLHttpRequest), plus a node to see the frame by.
  gltf.images = pngs.map((b) => ({ uri: 'data:image/png;base64,' + b.toString('base64') }));
  gltf.nodes = [{ name: 'probe', translation: [1, 2, 3] }];
  gltf.scenes[gltf.scene].nodes = [0];

  let received = null;
  BABYLON.RawCubeTexture.prototype.updateRGBDAsync = function (data, polynomial, lodScale) {
    received = { data, polynomial, lodScale };
    return Promise.resolve();
  };
  const engine = new BABYLON.NullEngine();
  // A NullEngine has no GL to make a raw cube with: an empty internal texture stands in.
  engine.createRawCubeTexture = function (data, size) {
    const texture = new BABYLON.InternalTexture(this, BABYLON.InternalTextureSource.CubeRaw);
    texture.isCube = true;
    texture.width = texture.height = texture.baseWidth = texture.baseHeight = size;
    texture.isReady = true;
    return texture;
  };
  const scene = new BABYLON.Scene(engine);
  const uri = 'data:model/gltf+json;base64,' + Buffer.from(JSON.stringify(gltf)).toString('base64');
  await BABYLON.SceneLoader.AppendAsync('', uri, scene, undefined, '.gltf');
  if (!received || !scene.environmentTexture) throw new Error('Babylon set no environment texture');

  const probe = scene.getTransformNodeByName('probe');
  probe.computeWorldMatrix(true);
  const root = scene.getMeshByName('__root__');
  const toWorld = root ? root.computeWorldMatrix(true) : BABYLON.Matrix.Identity();

  const light = gltf.extensions.EXT_lights_image_based.lights[0];
  const size = light.specularImageSize;
  const faces = light.specularImages[0].map((index) => decodeRgbd(decodePng(pngs[index])));
  const names = ['right', 'left', 'up', 'down', 'front', 'back'];
  const cubeInfo = { size, format: BABYLON.Constants.TEXTUREFORMAT_RGBA, type: BABYLON.Constants.TEXTURETYPE_FLOAT, gammaSpace: false };
  names.forEach((name, f) => { cubeInfo[name] = faces[f]; });
  const cubePolynomial = BABYLON.CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial(cubeInfo);

  const normals = JSON.parse(fs.readFileSync(normalsPath, 'utf8')).normals;
  const out = { probeWorld: probe.getAbsolutePosition().asArray(), levels: received.data.length, size,
                lodScale: received.lodScale, level: scene.environmentTexture.level,
                loaderIrradiance: [], cubeIrradiance: [], radiance: [] };
  for (const [x, y, z] of normals) {
    const n = BABYLON.Vector3.TransformNormal(new BABYLON.Vector3(x, y, z), toWorld).normalize();
    out.loaderIrradiance.push(evaluate(received.polynomial, n));
    out.cubeIrradiance.push(evaluate(cubePolynomial, n).map((v) => v * light.intensity));
    out.radiance.push(cubeLookup(faces, size, n).map((v) => v * light.intensity));
  }
  console.log(JSON.stringify(out));
})().catch((e) => { console.error(String(e && e.stack ? e.stack : e).slice(0, 2000)); process.exit(1); });
