// The WGSL of runtime/shaders/probebake_probes.wgsl on WebGPU: a compute shader evaluates the
// functions at one sample per invocation into a storage buffer that is read back. The same inputs
// and outputs as gpu_eval.js (the GLSL), for shader_test.mjs.
import {loadChain, loadProbeFile} from '/viewer/probebake_files.js';

const adapter = navigator.gpu && await navigator.gpu.requestAdapter();
if (!adapter) throw new Error('no WebGPU adapter');
const device = await adapter.requestDevice();
device.addEventListener('uncapturederror', (e) => console.error('WebGPU: ' + e.error.message));
const library = await (await fetch('/shaders/probebake_probes.wgsl')).text();

async function compile(code) {
  const module = device.createShaderModule({code: library + code});
  const info = await module.getCompilationInfo();
  const errors = info.messages.filter((m) => m.type === 'error');
  if (errors.length) throw new Error('WGSL: ' + errors.map((m) => `${m.lineNum}:${m.linePos} ${m.message}`).join('; '));
  return device.createComputePipeline({layout: 'auto', compute: {module, entryPoint: 'main'}});
}

function buffer(data, usage) {
  const b = device.createBuffer({size: Math.max(16, data.byteLength), usage: usage | GPUBufferUsage.COPY_DST});
  device.queue.writeBuffer(b, 0, data);
  return b;
}

// Runs `pipeline` over `count` samples with bind group 0 = entries (+ inputs at 0, output at 1).
async function run(pipeline, inputs, count, entries) {
  const output = device.createBuffer({size: 16 * count, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC});
  const read = device.createBuffer({size: 16 * count, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST});
  const group = device.createBindGroup({layout: pipeline.getBindGroupLayout(0), entries: [
    {binding: 0, resource: {buffer: buffer(inputs, GPUBufferUsage.STORAGE)}}, {binding: 1, resource: {buffer: output}}, ...entries]});
  const encoder = device.createCommandEncoder();
  const pass = encoder.beginComputePass();
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, group);
  pass.dispatchWorkgroups(Math.ceil(count / 64));
  pass.end();
  encoder.copyBufferToBuffer(output, 0, read, 0, 16 * count);
  device.queue.submit([encoder.finish()]);
  await read.mapAsync(GPUMapMode.READ);
  const out = Array.from(new Float32Array(read.getMappedRange()));
  read.unmap();
  return Array.from({length: count}, (_, k) => out.slice(4 * k, 4 * k + 3));
}

const probePipeline = await compile(`
  @group(0) @binding(0) var<storage, read> inputs: array<vec4f>;
  @group(0) @binding(1) var<storage, read_write> outputs: array<vec4f>;
  @group(0) @binding(2) var<uniform> grid: PbGrid;
  @group(0) @binding(3) var sh: texture_3d<f32>;
  @group(0) @binding(4) var<uniform> mode: vec4i;
  @compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
    let k = id.x;
    if (k >= arrayLength(&outputs)) { return; }
    let p = inputs[2u * k].xyz;
    let n = inputs[2u * k + 1u].xyz;
    outputs[k] = vec4f(select(pbRadiance(sh, grid, p, n), pbIrradiance(sh, grid, p, n), mode.x == 0), 1.0);
  }`);

export async function evaluateProbes(jsonUrl, samples, mode) {
  const {grids} = await loadProbeFile(jsonUrl);
  const g = grids[0];
  const texture = device.createTexture({size: [g.width, g.height, g.depth], dimension: '3d', format: 'rgba16float',
                                        usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
  device.queue.writeTexture({texture}, g.data, {bytesPerRow: 8 * g.width, rowsPerImage: g.height}, [g.width, g.height, g.depth]);
  const uniform = new ArrayBuffer(64);
  new Float32Array(uniform, 0, 3).set(g.min);
  new Float32Array(uniform, 16, 3).set(g.max);
  new Int32Array(uniform, 32, 5).set([...g.counts, g.coeffs, g.convention]);
  const inputs = new Float32Array(samples.flatMap((s) => [...s.p, 0, ...s.n, 0]));
  return run(probePipeline, inputs, samples.length, [
    {binding: 2, resource: {buffer: buffer(uniform, GPUBufferUsage.UNIFORM)}}, {binding: 3, resource: texture.createView()},
    {binding: 4, resource: {buffer: buffer(new Int32Array([mode === 'irradiance' ? 0 : 1, 0, 0, 0]), GPUBufferUsage.UNIFORM)}}]);
}

const chainPipeline = await compile(`
  @group(0) @binding(0) var<storage, read> inputs: array<vec4f>;
  @group(0) @binding(1) var<storage, read_write> outputs: array<vec4f>;
  @group(0) @binding(2) var chain: texture_cube<f32>;
  @group(0) @binding(3) var chainSampler: sampler;
  @group(0) @binding(4) var<uniform> levelCount: vec4f;
  @compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
    let k = id.x;
    if (k >= arrayLength(&outputs)) { return; }
    let a = inputs[k];
    outputs[k] = vec4f(pbSampleChain(chain, chainSampler, a.xyz, a.w, levelCount.x), 1.0);
  }`);

export async function evaluateChain(url, samples) {
  const c = await loadChain(url);
  if (!c.half) throw new Error('the WGSL test takes an RGBA16F chain (rgba32float is not filterable without float32-filterable)');
  const texture = device.createTexture({size: [c.size, c.size, 6], mipLevelCount: c.levelCount, format: 'rgba16float',
                                        usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST});
  for (let l = 0; l < c.levelCount; ++l)
    for (let f = 0; f < 6; ++f) {
      const n = Math.max(1, c.size >> l);
      device.queue.writeTexture({texture, mipLevel: l, origin: [0, 0, f]}, c.faces[l][f], {bytesPerRow: 8 * n, rowsPerImage: n}, [n, n, 1]);
    }
  const sampler = device.createSampler({magFilter: 'nearest', minFilter: 'nearest', mipmapFilter: 'linear'});
  const inputs = new Float32Array(samples.flatMap((s) => [...s.d, s.roughness]));
  return run(chainPipeline, inputs, samples.length, [
    {binding: 2, resource: texture.createView({dimension: 'cube'})}, {binding: 3, resource: sampler},
    {binding: 4, resource: {buffer: buffer(new Float32Array([c.levelCount, 0, 0, 0]), GPUBufferUsage.UNIFORM)}}]);
}
