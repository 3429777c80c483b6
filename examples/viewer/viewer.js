// The probebake viewer: a glTF scene lit per pixel by its baked probes (trilinear SH from the
// --ktx2 textures, the GLSL of runtime/shaders/probebake_probes.glsl; or an adaptive set's bricks
// after one indirection fetch, probebake-probes(5) "Adaptive sets"), reflective (metallic)
// surfaces lit from a roughness chain, and the probes shown as spheres, invalid ones ringed red and
// relocated ones ringed yellow with a line from their grid position. Or, with mode=chain, a
// roughness chain on a row of mirror spheres, roughness 0 to 1.
//
// URL parameters (serve.sh writes them):
//   probes=URL     NAME.json of `probebake probes --ktx2` (its first grid set with textures, or its first
//                  adaptive set, whichever comes first, lights the scene; an adaptive set needs no --ktx2)
//   scene=URL      the glTF (serve.sh serves the one NAME.json's settings.scene names)
//   chain=URL      a KTX2 chain from `prefilter` or `capture --prefilter`, for metallic surfaces / mode=chain
//   mode=scene|chain, spheres=0|1 (default 1), exposure=NUMBER (default: from the probes),
//   camera=x,y,z,tx,ty,tz, bare=1 (no text: screenshots), filter=nearest (the chain's texels
//   unfiltered, linear between levels: what the C++ runtime's CubeChain::Sample gives; for tests)
// Output: linear radiance (nits) × exposure, clamped, sRGB-encoded; no tone curve, so that a
// pixel can be checked against the C++ runtime (tests/browser/viewer_test.mjs).
import * as THREE from 'three';
import {GLTFLoader} from 'three/addons/loaders/GLTFLoader.js';
import {OrbitControls} from 'three/addons/controls/OrbitControls.js';
import {loadChain, loadProbeFile} from './probebake_files.js';

const params = new URLSearchParams(location.search);
const info = document.getElementById('info');
if (params.get('bare') === '1') document.body.classList.add('bare');
const library = await (await fetch('/shaders/probebake_probes.glsl')).text();

const renderer = new THREE.WebGLRenderer({antialias: false, preserveDrawingBuffer: true});
renderer.setPixelRatio(1);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(70, window.innerWidth / window.innerHeight, 0.02, 200);

const vertexShader = `
  out vec3 vWorldPos;
  out vec3 vWorldNormal;
  out vec2 vUv;
  void main() {
    vec4 w = modelMatrix * vec4(position, 1.0);
    vWorldPos = w.xyz;
    vWorldNormal = normalize(transpose(inverse(mat3(modelMatrix))) * normal);
    vUv = uv;
    gl_Position = projectionMatrix * viewMatrix * w;
  }`;

const fragmentPrefix = `
  precision highp sampler3D;
  ${library}
  uniform float exposure;
  layout(location = 0) out highp vec4 outColor;
  in vec3 vWorldPos;
  in vec3 vWorldNormal;
  in vec2 vUv;
  // Display: clamp, then the sRGB transfer function (IEC 61966-2-1).
  vec3 encodeSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
  }
  vec3 facingNormal() {
    vec3 n = normalize(vWorldNormal);
    return gl_FrontFacing ? n : -n;
  }`;

// A surface of the scene: Lambertian albedo × E/π from the probes, plus emission, plus a metallic
// part that reflects the chain (no Fresnel term: a viewer, not a renderer).
const surfaceShader = fragmentPrefix + `
  uniform highp sampler3D sh;
  uniform PbGrid grid;
  uniform vec3 baseColor;
  uniform vec3 emissive;
  uniform float metallic;
  uniform float roughness;
  uniform bool hasMap;
  uniform sampler2D map;
  uniform bool hasChain;
  uniform highp samplerCube chain;
  uniform float chainLevels;
  void main() {
    vec3 n = facingNormal();
    vec3 albedo = baseColor * (hasMap ? texture(map, vUv).rgb : vec3(1.0));
    vec3 l = albedo * (1.0 - metallic) * max(pbIrradiance(sh, grid, vWorldPos, n), 0.0) / PB_PI + emissive;
    if (hasChain && metallic > 0.0) {
      vec3 v = normalize(cameraPosition - vWorldPos);
      l += metallic * albedo * pbSampleChain(chain, reflect(-v, n), roughness, chainLevels);
    }
    outColor = vec4(encodeSrgb(l * exposure), 1.0);
  }`;

// A probe: a white Lambertian ball lit by that probe's own coefficients (the grid sampled at its
// grid point, where the weights pick it alone).
const probeShader = fragmentPrefix + `
  uniform highp sampler3D sh;
  uniform PbGrid grid;
  uniform vec3 gridPoint;
  void main() {
    vec3 e = max(pbIrradiance(sh, grid, gridPoint, facingNormal()), 0.0);
    outColor = vec4(encodeSrgb(e / PB_PI * exposure), 1.0);
  }`;

// An adaptive set: the indirection grid as a 3-D texture (per cell: r = its brick's level, g = its
// first probe) and the probes' stored coefficients as a 2-D texture (texel probe · coeffs + i, rows
// of 4096; a = 1 for a valid probe), sampled by the runtime's rule (ProbeFile::Sample).
const adaptiveLibrary = `
  uniform highp sampler3D cells;
  uniform highp sampler2D bricks;
  uniform vec3 boxMin;
  uniform vec3 boxMax;
  uniform ivec3 cellCounts;
  uniform int subdivision;
  uniform int coeffs;
  uniform int convention;
  vec4 brickTexel(int k) { return texelFetch(bricks, ivec2(k % 4096, k / 4096), 0); }
  // Irradiance at p on normal n: the 8 brick probes around p, trilinear, invalid ones weighed out
  // (unless all 8 are), then E(n) = sum of A_l L_i Y_i(n) with the preset undone.
  vec3 adaptiveIrradiance(vec3 p, vec3 n) {
    vec3 g = clamp((p - boxMin) / (boxMax - boxMin) * vec3(cellCounts), vec3(0.0), vec3(cellCounts));
    ivec3 c = min(ivec3(g), cellCounts - 1);
    vec4 entry = texelFetch(cells, c, 0);
    int level = int(entry.r + 0.5), first = int(entry.g + 0.5);
    int side = level == 0 ? 2 : 4;
    int span = subdivision / (level <= 1 ? 1 : level == 2 ? 3 : 9);
    vec3 t = (g - vec3(c / span * span)) / float(span) * float(side - 1);
    ivec3 lo = min(ivec3(t), ivec3(side - 2));
    vec3 f = t - vec3(lo);
    int index[8];
    float weight[8];
    float valid = 0.0;
    for (int k = 0; k < 8; ++k) {
      ivec3 o = ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
      ivec3 q = lo + o;
      index[k] = first + q.x + side * (q.y + side * q.z);
      vec3 w = mix(1.0 - f, f, vec3(o));
      weight[k] = w.x * w.y * w.z;
      if (weight[k] > 0.0 && brickTexel(index[k] * coeffs).a > 0.5) valid += weight[k];
    }
    if (valid > 0.0)
      for (int k = 0; k < 8; ++k) weight[k] = brickTexel(index[k] * coeffs).a > 0.5 ? weight[k] / valid : 0.0;
    vec3 e = vec3(0.0);
    for (int i = 0; i < 16; ++i) {
      if (i >= coeffs) break;
      float fi = pbConventionFactor(convention, i);
      float a = pbCosineLobe(pbShBand(i));
      if (fi == 0.0 || a == 0.0) continue;
      vec3 l = vec3(0.0);
      for (int k = 0; k < 8; ++k)
        if (weight[k] > 0.0) l += weight[k] * brickTexel(index[k] * coeffs + i).rgb;
      e += l * (a / fi * pbShBasis(i, n));
    }
    return e;
  }`;

const adaptiveSurfaceShader = surfaceShader.replace('uniform highp sampler3D sh;\n  uniform PbGrid grid;', adaptiveLibrary)
  .replace('pbIrradiance(sh, grid, vWorldPos, n)', 'adaptiveIrradiance(vWorldPos, n)');

// An adaptive set's probes as one instanced mesh of balls, each lit by the set at its centre.
const instancedVertexShader = `
  out vec3 vWorldPos;
  out vec3 vWorldNormal;
  out vec2 vUv;
  out vec3 vCentre;
  void main() {
    mat4 m = modelMatrix * instanceMatrix;
    vec4 w = m * vec4(position, 1.0);
    vWorldPos = w.xyz;
    vCentre = (m * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vWorldNormal = normalize(mat3(m) * normal);
    vUv = uv;
    gl_Position = projectionMatrix * viewMatrix * w;
  }`;
const adaptiveProbeShader = fragmentPrefix + adaptiveLibrary + `
  in vec3 vCentre;
  void main() {
    vec3 e = max(adaptiveIrradiance(vCentre, facingNormal()), 0.0);
    outColor = vec4(encodeSrgb(e / PB_PI * exposure), 1.0);
  }`;

// A mirror ball (or the background) showing the chain at one roughness.
const chainShader = fragmentPrefix + `
  uniform highp samplerCube chain;
  uniform float chainLevels;
  uniform float roughness;
  uniform bool background;
  void main() {
    vec3 v = normalize(cameraPosition - vWorldPos);
    vec3 d = background ? -v : reflect(-v, facingNormal());
    outColor = vec4(encodeSrgb(pbSampleChain(chain, d, roughness, chainLevels) * exposure), 1.0);
  }`;

function material(fragmentShader, uniforms, side = THREE.FrontSide) {
  return new THREE.ShaderMaterial({glslVersion: THREE.GLSL3, vertexShader, fragmentShader, uniforms, side});
}

function halfToFloat(h) {
  const e = (h >> 10) & 31, m = h & 1023, s = h & 0x8000 ? -1 : 1;
  return s * (e === 0 ? m * 2 ** -24 : e === 31 ? (m ? NaN : Infinity) : (1 + m / 1024) * 2 ** (e - 15));
}

// Probe data is fetched texel by texel (the shader interpolates by the runtime's rule), so every
// data texture is RGBA, unfiltered and tightly packed.
function nearestRgba(texture, type) {
  texture.type = type;
  texture.format = THREE.RGBAFormat;
  texture.minFilter = texture.magFilter = THREE.NearestFilter;
  texture.unpackAlignment = 1;
  texture.needsUpdate = true;
  return texture;
}

// The grid's 3-D texture and PbGrid uniform values.
function gridUniforms(grid) {
  const texture = nearestRgba(new THREE.Data3DTexture(grid.data, grid.width, grid.height, grid.depth), THREE.HalfFloatType);
  return {
    sh: {value: texture},
    grid: {value: {boxMin: new THREE.Vector3(...grid.min), boxMax: new THREE.Vector3(...grid.max), counts: grid.counts,
                   coeffs: grid.coeffs, convention: grid.convention}},
  };
}

// The adaptive set's two textures and uniform values.
function adaptiveUniforms(set) {
  const [nx, ny, nz] = set.indirection;
  const cellData = new Float32Array(4 * nx * ny * nz);
  for (let c = 0; c < nx * ny * nz; ++c) {
    cellData[4 * c] = set.level[c];
    cellData[4 * c + 1] = set.first[c];
  }
  const cells = new THREE.Data3DTexture(cellData, nx, ny, nz);
  const texels = set.count * set.coeffs, rows = Math.max(1, Math.ceil(texels / 4096));
  const brickData = new Float32Array(4 * 4096 * rows);
  for (let k = 0; k < texels; ++k) {
    for (let ch = 0; ch < 3; ++ch) brickData[4 * k + ch] = set.stored[3 * k + ch];
    brickData[4 * k + 3] = set.valid[Math.floor(k / set.coeffs)] ? 1 : 0;
  }
  const bricks = new THREE.DataTexture(brickData, 4096, rows, THREE.RGBAFormat, THREE.FloatType);
  for (const t of [cells, bricks]) nearestRgba(t, THREE.FloatType);
  return {
    cells: {value: cells}, bricks: {value: bricks},
    boxMin: {value: new THREE.Vector3(...set.min)}, boxMax: {value: new THREE.Vector3(...set.max)},
    cellCounts: {value: new THREE.Vector3(nx, ny, nz)}, subdivision: {value: set.subdivision},
    coeffs: {value: set.coeffs}, convention: {value: set.convention},
  };
}

// The chain as a THREE.CubeTexture of DataTextures with every level (no mipmaps generated).
function chainTexture(c) {
  const type = c.half ? THREE.HalfFloatType : THREE.FloatType;
  const face = (l, f) => new THREE.DataTexture(c.faces[l][f], Math.max(1, c.size >> l), Math.max(1, c.size >> l), THREE.RGBAFormat, type);
  const texture = new THREE.CubeTexture([0, 1, 2, 3, 4, 5].map((f) => face(0, f)));
  texture.mipmaps = c.faces.slice(1).map((_, k) => ({image: [0, 1, 2, 3, 4, 5].map((f) => face(k + 1, f))}));
  texture.type = type;
  texture.format = THREE.RGBAFormat;
  texture.generateMipmaps = false;
  const nearest = params.get('filter') === 'nearest';
  texture.minFilter = nearest ? THREE.NearestMipmapLinearFilter : THREE.LinearMipmapLinearFilter;
  texture.magFilter = nearest ? THREE.NearestFilter : THREE.LinearFilter;
  texture.flipY = false;
  texture.needsUpdate = true;
  return texture;
}

function setCamera(fallback) {
  const c = (params.get('camera') || '').split(',').map(Number);
  const [p, t] = c.length === 6 && c.every(Number.isFinite) ? [c.slice(0, 3), c.slice(3)] : fallback;
  camera.position.set(...p);
  camera.lookAt(...t);
  return new THREE.Vector3(...t);
}

const exposure = {value: 1};
const pickable = [];

async function showScene() {
  const probesUrl = params.get('probes');
  if (!probesUrl) throw new Error('no probes= in the address: serve a bake with serve.sh NAME.json');
  const {json, grids, adaptive} = await loadProbeFile(probesUrl);
  // The first set that can light the scene: a grid with textures or an adaptive set.
  const lit = [...grids.map((g) => ({kind: 'grid', set: g.set, g})), ...adaptive.map((a) => ({kind: 'adaptive', set: a.set, a}))]
    .sort((x, y) => x.set - y.set)[0];
  if (!lit) throw new Error(`cannot read '${probesUrl}': no grid set with --ktx2 textures (bake with probes --ktx2) and no adaptive set`);
  const grid = lit.kind === 'grid' ? lit.g : null, field = lit.kind === 'adaptive' ? lit.a : null;
  const shared = grid ? gridUniforms(grid) : adaptiveUniforms(field);
  const chain = params.get('chain') ? await loadChain(params.get('chain')) : null;
  const chainUniforms = {hasChain: {value: !!chain}, chain: {value: chain ? chainTexture(chain) : null},
                         chainLevels: {value: chain ? chain.levelCount : 1}};

  // Exposure: a white surface lit by the probes' mean radiance (L_0 · Y_0, the preset undone) at 0.5.
  const convention = grid ? grid.convention : field.convention;
  const f0 = [1, 1, 1 / Math.PI, 1 / Math.PI, 1 / Math.PI, 1, Math.PI][convention];  // factor of coefficient 0 per preset
  let mean = 0, count = 0;
  const addMean = (rgb) => {
    mean += 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    count++;
  };
  if (grid) {
    for (let t = 0; t < grid.width * grid.height * (grid.depth / grid.coeffs); ++t)
      if (halfToFloat(grid.data[4 * t + 3]) === 1) addMean([0, 1, 2].map((ch) => halfToFloat(grid.data[4 * t + ch]) / f0 * 0.28209479177387814));
  } else {
    for (let q = 0; q < field.count; ++q)
      if (field.valid[q]) addMean([0, 1, 2].map((ch) => field.stored[q * field.coeffs * 3 + ch] / f0 * 0.28209479177387814));
  }
  exposure.value = Number(params.get('exposure')) || 0.5 / Math.max(mean / Math.max(count, 1), 1e-6);

  const sceneUrl = params.get('scene');
  if (!sceneUrl) throw new Error('no scene= in the address');
  const gltf = await new GLTFLoader().loadAsync(sceneUrl);
  gltf.scene.traverse((o) => {
    if (!o.isMesh) return;
    if (!o.geometry.attributes.normal) {  // glTF: flat normals where a primitive has none
      o.geometry = o.geometry.toNonIndexed();
      o.geometry.computeVertexNormals();
    }
    const m = o.material;
    const emissive = m.emissive ? m.emissive.clone().multiplyScalar(m.emissiveIntensity ?? 1) : new THREE.Color(0, 0, 0);
    o.userData.surface = {albedo: m.color.toArray(), emissive: emissive.toArray(), metallic: m.metalness ?? 0, name: m.name};
    o.material = material(grid ? surfaceShader : adaptiveSurfaceShader, {
      ...shared, ...chainUniforms, exposure,
      baseColor: {value: m.color.clone()}, emissive: {value: emissive}, metallic: {value: m.metalness ?? 0},
      roughness: {value: m.roughness ?? 1}, hasMap: {value: !!m.map}, map: {value: m.map},
    }, m.side === THREE.DoubleSide ? THREE.DoubleSide : THREE.FrontSide);
    pickable.push(o);
  });
  scene.add(gltf.scene);

  if (params.get('spheres') !== '0' && field) {
    // Each distinct probe position once (bricks repeat the probes on the faces they share).
    const set = json.sets[field.set];
    const seen = new Map();
    for (let q = 0; q < field.count; ++q) {
      const p = set.first + q, key = json.probes.position[p].join(',');
      if (!seen.has(key)) seen.set(key, p);
    }
    const size = [0, 1, 2].map((a) => (set.max[a] - set.min[a]) / (set.cells[a] * 3 ** Math.max(0, set.max_level)));
    const radius = Math.min(0.12 * Math.min(...size), 0.12);  // small: a fine brick holds probes 0.1 m apart or less
    const ball = new THREE.SphereGeometry(radius, 16, 12), ring = new THREE.TorusGeometry(radius * 1.8, radius * 0.3, 6, 24);
    const balls = new THREE.InstancedMesh(ball, new THREE.ShaderMaterial({glslVersion: THREE.GLSL3, vertexShader: instancedVertexShader,
                                                                        fragmentShader: adaptiveProbeShader, uniforms: {...shared, exposure}}), seen.size);
    let n = 0;
    for (const p of seen.values()) {
      balls.setMatrixAt(n++, new THREE.Matrix4().makeTranslation(...json.probes.position[p]));
      if (!json.probes.valid[p]) {
        const r = new THREE.Mesh(ring, new THREE.MeshBasicMaterial({color: 0xff2020}));
        r.position.set(...json.probes.position[p]);
        r.lookAt(camera.position);
        scene.add(r);
      }
    }
    scene.add(balls);
  } else if (params.get('spheres') !== '0') {
    const set = json.sets[grid.set];
    const spacing = Math.min(...[0, 1, 2].map((a) => (set.counts[a] > 1 ? (set.max[a] - set.min[a]) / (set.counts[a] - 1) : Infinity)));
    const radius = Math.min(0.08 * (Number.isFinite(spacing) ? spacing : 1), 0.12);
    const ball = new THREE.SphereGeometry(radius, 24, 16);
    const ring = new THREE.TorusGeometry(radius * 1.8, radius * 0.3, 6, 24);
    for (let k = 0; k < set.counts[2]; ++k)
      for (let j = 0; j < set.counts[1]; ++j)
        for (let i = 0; i < set.counts[0]; ++i) {
          const p = set.first + i + set.counts[0] * (j + set.counts[1] * k);
          const at = [i, j, k].map((v, a) => (set.counts[a] > 1 ? set.min[a] + v * (set.max[a] - set.min[a]) / (set.counts[a] - 1) : (set.min[a] + set.max[a]) / 2));
          const sphere = new THREE.Mesh(ball, material(probeShader, {...shared, exposure, gridPoint: {value: new THREE.Vector3(...at)}}));
          sphere.position.set(...json.probes.position[p]);
          scene.add(sphere);
          const mark = !json.probes.valid[p] ? 0xff2020 : json.probes.relocated[p] ? 0xffd000 : null;
          if (mark !== null) {
            const r = new THREE.Mesh(ring, new THREE.MeshBasicMaterial({color: mark}));
            r.position.copy(sphere.position);
            r.lookAt(camera.position);
            scene.add(r);
          }
          if (json.probes.relocated[p]) {
            const line = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(...at), sphere.position]);
            scene.add(new THREE.Line(line, new THREE.LineBasicMaterial({color: 0xffd000})));
          }
        }
  }
  const invalid = json.probes.valid.filter((v) => !v).length, relocated = json.probes.relocated.filter((v) => v).length;
  const levels = field ? `, adaptive set ${field.set}: bricks at levels 0.. ${json.sets[field.set].placement.bricks_at_level.join(' ')}` : '';
  info.textContent = `${json.probe_count} probes (${invalid} invalid: red, ${relocated} relocated: yellow), ` +
                     `${json.coeffs} coefficients, ${json.convention}${levels}; exposure ${exposure.value.toPrecision(3)}`;
  const set = json.sets[lit.set];
  const centre = [0, 1, 2].map((a) => (set.min[a] + set.max[a]) / 2), depth = set.max[2] - set.min[2];
  return setCamera([[centre[0], centre[1], centre[2] + 0.48 * depth], [centre[0], centre[1] - 0.1 * depth, set.min[2]]]);
}

async function showChain() {
  const url = params.get('chain');
  if (!url) throw new Error('mode=chain needs chain=URL');
  const chain = await loadChain(url);
  const texture = chainTexture(chain);
  exposure.value = Number(params.get('exposure')) || 1;
  const common = {chain: {value: texture}, chainLevels: {value: chain.levelCount}, exposure};
  const sky = new THREE.Mesh(new THREE.SphereGeometry(50, 32, 16),
                             material(chainShader, {...common, roughness: {value: 0}, background: {value: true}}, THREE.BackSide));
  scene.add(sky);
  const n = chain.levelCount, ball = new THREE.SphereGeometry(0.45, 48, 32);
  for (let k = 0; k < n; ++k) {
    const r = n > 1 ? k / (n - 1) : 0;
    const s = new THREE.Mesh(ball, material(chainShader, {...common, roughness: {value: r}, background: {value: false}}));
    s.position.set((k - (n - 1) / 2) * 1.05, 0, 0);
    s.userData.chainSphere = {roughness: r};
    pickable.push(s);
    scene.add(s);
  }
  info.textContent = `${url}: ${chain.size}² × ${n} levels, roughness 0 … 1 left to right`;
  const width = n * 1.05;
  return setCamera([[0, 0.25, 0.62 * width], [0, 0, 0]]);
}

// For tests and scripts: the surface under a pixel, as the shader sees it (the vertex normals
// interpolated, facing the camera): {p, n, albedo, emissive, metallic, name} on the scene, or
// {d (the reflected direction), roughness} on a chain's sphere.
function pick(x, y) {
  const ray = new THREE.Raycaster();
  ray.setFromCamera(new THREE.Vector2((x / window.innerWidth) * 2 - 1, 1 - (y / window.innerHeight) * 2), camera);
  const hit = ray.intersectObjects(scene.children, true)[0];
  if (!hit || !pickable.includes(hit.object)) return null;
  const n = hit.normal.clone().transformDirection(hit.object.matrixWorld);
  if (n.dot(ray.ray.direction) > 0) n.negate();
  if (hit.object.userData.chainSphere) {
    const d = ray.ray.direction.clone().addScaledVector(n, -2 * ray.ray.direction.dot(n));
    return {d: d.toArray(), roughness: hit.object.userData.chainSphere.roughness, object: hit.object.uuid};
  }
  return {p: hit.point.toArray(), n: n.toArray(), object: hit.object.uuid, ...hit.object.userData.surface};
}

try {
  const target = params.get('mode') === 'chain' ? await showChain() : await showScene();
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(target);
  controls.update();
  const draw = () => renderer.render(scene, camera);
  controls.addEventListener('change', draw);
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    draw();
  });
  draw();
  // Read the canvas back (drawn with preserveDrawingBuffer) as 8-bit RGBA, rows top to bottom.
  const pixels = () => {
    const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, out = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return {width: w, height: h, rgba: Array.from(out), bottomUp: true};
  };
  window.viewer = {ready: true, exposure: exposure.value, pick, pixels};
} catch (e) {
  info.textContent = String(e.message || e);
  console.error(e.message || e);
  window.viewer = {ready: false, error: String(e.message || e)};
}
