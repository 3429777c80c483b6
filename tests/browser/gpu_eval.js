// Renders the GLSL of runtime/shaders/probebake_probes.glsl in WebGL 2 into an RGBA32F target,
// one pixel per sample, and reads the pixels back: what the browser tests compare with the C++
// runtime. Loaded by shader_page.html; the textures come from examples/viewer/probebake_files.js.
import {loadChain, loadProbeFile} from '/viewer/probebake_files.js';

const gl = document.createElement('canvas').getContext('webgl2');
if (!gl) throw new Error('no WebGL 2');
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no EXT_color_buffer_float');
gl.getExtension('OES_texture_float_linear');

const library = await (await fetch('/shaders/probebake_probes.glsl')).text();

function program(main) {
  const vs = `#version 300 es
    void main() { gl_Position = vec4(vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0), 0.0, 1.0); }`;
  const fs = `#version 300 es
    precision highp float; precision highp int; precision highp sampler2D; precision highp sampler3D; precision highp samplerCube;
    ${library}
    uniform sampler2D inputs;
    out vec4 color;
    ${main}`;
  const p = gl.createProgram();
  for (const [type, source] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('shader: ' + gl.getShaderInfoLog(s));
    gl.attachShader(p, s);
  }
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error('link: ' + gl.getProgramInfoLog(p));
  return p;
}

// Rows of vec4 inputs (one texel per sample) → an RGBA32F texture on unit 0.
function inputTexture(rows) {
  const width = rows[0].length / 4;
  const t = gl.createTexture();
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, t);
  const data = new Float32Array(rows.flatMap((r) => Array.from(r)));
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, rows.length, 0, gl.RGBA, gl.FLOAT, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  return width;
}

function render(p, width) {
  const target = gl.createTexture();
  gl.activeTexture(gl.TEXTURE3);
  gl.bindTexture(gl.TEXTURE_2D, target);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, 1, 0, gl.RGBA, gl.FLOAT, null);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
  if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('float target incomplete');
  gl.viewport(0, 0, width, 1);
  gl.useProgram(p);
  gl.uniform1i(gl.getUniformLocation(p, 'inputs'), 0);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const out = new Float32Array(4 * width);
  gl.readPixels(0, 0, width, 1, gl.RGBA, gl.FLOAT, out);
  const error = gl.getError();
  if (error) throw new Error('WebGL error ' + error);
  return Array.from(out);
}

// One grid's stacked SH texture on unit 1, and the PbGrid uniform `grid`.
export function bindGrid(p, grid) {
  const t = gl.createTexture();
  gl.activeTexture(gl.TEXTURE1);
  gl.bindTexture(gl.TEXTURE_3D, t);
  gl.texImage3D(gl.TEXTURE_3D, 0, gl.RGBA16F, grid.width, grid.height, grid.depth, 0, gl.RGBA, gl.HALF_FLOAT, grid.data);
  gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.useProgram(p);
  gl.uniform1i(gl.getUniformLocation(p, 'sh'), 1);
  gl.uniform3fv(gl.getUniformLocation(p, 'grid.boxMin'), grid.min);
  gl.uniform3fv(gl.getUniformLocation(p, 'grid.boxMax'), grid.max);
  gl.uniform3iv(gl.getUniformLocation(p, 'grid.counts'), grid.counts);
  gl.uniform1i(gl.getUniformLocation(p, 'grid.coeffs'), grid.coeffs);
  gl.uniform1i(gl.getUniformLocation(p, 'grid.convention'), grid.convention);
}

const probeProgram = program(`
  uniform highp sampler3D sh;
  uniform PbGrid grid;
  uniform int mode;
  void main() {
    int x = int(gl_FragCoord.x);
    vec3 p = texelFetch(inputs, ivec2(x, 0), 0).xyz, n = texelFetch(inputs, ivec2(x, 1), 0).xyz;
    color = vec4(mode == 0 ? pbIrradiance(sh, grid, p, n) : pbRadiance(sh, grid, p, n), 1.0);
  }`);

// samples: [{p, n}]; mode 'irradiance' or 'radiance'. Returns [[r, g, b]] per sample.
export async function evaluateProbes(jsonUrl, samples, mode) {
  const {grids} = await loadProbeFile(jsonUrl);
  bindGrid(probeProgram, grids[0]);
  gl.uniform1i(gl.getUniformLocation(probeProgram, 'mode'), mode === 'irradiance' ? 0 : 1);
  const width = inputTexture([samples.flatMap((s) => [...s.p, 0]), samples.flatMap((s) => [...s.n, 0])]);
  const out = render(probeProgram, width);
  return samples.map((_, k) => out.slice(4 * k, 4 * k + 3));
}

const chainProgram = program(`
  uniform highp samplerCube chain;
  uniform float levelCount;
  void main() {
    vec4 a = texelFetch(inputs, ivec2(int(gl_FragCoord.x), 0), 0);
    color = vec4(pbSampleChain(chain, a.xyz, a.w, levelCount), 1.0);
  }`);

// samples: [{d, roughness}]; the chain with NEAREST_MIPMAP_LINEAR, the C++ runtime's filter.
export async function evaluateChain(url, samples) {
  const c = await loadChain(url);
  const t = gl.createTexture();
  gl.activeTexture(gl.TEXTURE2);
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, t);
  for (let l = 0; l < c.levelCount; ++l)
    for (let f = 0; f < 6; ++f) {
      const n = Math.max(1, c.size >> l);
      gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, l, c.half ? gl.RGBA16F : gl.RGBA32F, n, n, 0, gl.RGBA,
                    c.half ? gl.HALF_FLOAT : gl.FLOAT, c.faces[l][f]);
    }
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAX_LEVEL, c.levelCount - 1);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.useProgram(chainProgram);
  gl.uniform1i(gl.getUniformLocation(chainProgram, 'chain'), 2);
  gl.uniform1f(gl.getUniformLocation(chainProgram, 'levelCount'), c.levelCount);
  const width = inputTexture([samples.flatMap((s) => [...s.d, s.roughness])]);
  const out = render(chainProgram, width);
  return samples.map((_, k) => out.slice(4 * k, 4 * k + 3));
}
