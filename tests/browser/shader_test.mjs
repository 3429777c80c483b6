// The GLSL (WebGL 2) and WGSL (WebGPU) of runtime/shaders against the C++ runtime: probe bakes in every preset (16
// coefficients) and a roughness chain, evaluated at the same points by browser_reference (C++) and
// by the shaders in headless Chromium; every GPU value must be within the tolerance of the CPU's,
// and for each kind of mistake (a wrong sign, axis, preset or face order, whose values
// browser_reference also gives) most samples must fall outside it, so that the tolerance is shown
// to catch them.
//   node shader_test.mjs --modules NODE_MODULES --source SOURCE_DIR --data DIR --reference BROWSER_REFERENCE
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {launch, openPage} from './browser.mjs';

const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (i % 2 ? a : [...a, [v.replace(/^--/, ''), all[i + 1]]]), []));
const source = args.source, data = args.data;
const reference = (...a) => JSON.parse(execFileSync(args.reference, a, {encoding: 'utf8', maxBuffer: 1 << 26}));
const failures = [];
const started = Date.now();

// How far the GPU may be from the CPU: float32 arithmetic on the same half texels, 4e-6 of the
// sum of the terms' sizes (some 70 float32 roundings of it; SwiftShader stays within 1/6 of that)
// and a floor for values near 0.
const probeTolerance = (terms, ch) => 4e-6 * terms[ch] + 1e-7;
// The chain: half texels, and the GPU's level fraction (SwiftShader rounds it to 1/256) moving
// the blend by up to 1/128 of the two levels' difference.
const chainTolerance = (s, ch) => 2e-3 * Math.max(Math.abs(s.lo[ch]), Math.abs(s.hi[ch])) + Math.abs(s.hi[ch] - s.lo[ch]) / 128 + 1e-6;

function compare(name, samples, gpu, want, tolerance, wrongs) {
  let worst = 0, bad = 0;
  const caught = Object.fromEntries(wrongs.map((w) => [w, 0]));
  samples.forEach((s, k) => {
    for (let ch = 0; ch < 3; ++ch) {
      const tol = tolerance(s, ch), err = Math.abs(gpu[k][ch] - s[want][ch]);
      worst = Math.max(worst, err / tol);
      if (!(err <= tol)) bad++;
    }
    for (const w of wrongs)
      if ([0, 1, 2].some((ch) => !(Math.abs(gpu[k][ch] - s[w][ch]) <= tolerance(s, ch)))) caught[w]++;
  });
  const line = `${name}: ${samples.length} samples, worst |gpu - cpu| = ${worst.toFixed(3)} of the tolerance` +
               wrongs.map((w) => `, ${w} caught at ${caught[w]}/${samples.length}`).join('');
  console.log(line);
  if (bad) failures.push(`${name}: ${bad} values outside the tolerance`);
  for (const w of wrongs)
    if (caught[w] < samples.length / 2) failures.push(`${name}: the tolerance does not catch ${w} (${caught[w]}/${samples.length})`);
}

const browser = await launch(args.modules);
const errors = [];
try {
  const page = await openPage(browser, {viewer: path.join(source, 'examples/viewer'), shaders: path.join(source, 'runtime/shaders'),
                                        test: path.join(source, 'tests/browser'), data}, errors);
  await page.goto('http://probebake.test/test/shader_page.html');
  await page.waitForFunction('window.gpuReady === true || window.gpuFailed', {timeout: 60000});
  for (const lang of ['glsl', 'wgsl'])
  for (const preset of ['raw', 'three', 'filament', 'unity', 'godot', 'babylon', 'ext-ibl']) {
    const ref = reference('probes', path.join(data, `${preset}.json`), '48', '7');
    const samples = ref.samples;
    for (const mode of ['irradiance', 'radiance']) {
      const gpu = await page.evaluate((l, url, s, m) => window.gpu[l].evaluateProbes(url, s, m), lang, `/data/${preset}.json`,
                                      samples.map(({p, n}) => ({p, n})), mode);
      const wrongs = mode === 'irradiance' ? ['wrong_sign', 'wrong_axis', ...(preset === 'raw' || preset === 'three' ? [] : ['wrong_preset'])] : [];
      compare(`${lang} ${preset} ${mode}`, samples, gpu, mode, (s, ch) => probeTolerance(s[`${mode}_terms`], ch), wrongs);
      if (mode === 'irradiance') {  // the half-float textures against the float32 probe file, for the record
        const rel = Math.max(...samples.map((s, k) => Math.max(...[0, 1, 2].map((ch) => Math.abs(gpu[k][ch] - s.file_irradiance[ch]) / (s.irradiance_terms[ch] + 1e-9)))));
        console.log(`  against the probe file (float32): at most ${rel.toExponential(2)} of the terms' size`);
      }
    }
  }
  const chain = reference('chain', path.join(data, 'sky_ggx.ktx2'), '96', '11');
  for (const lang of ['glsl', 'wgsl']) {
    const gpu = await page.evaluate((l, url, s) => window.gpu[l].evaluateChain(url, s), lang, '/data/sky_ggx.ktx2',
                                    chain.samples.map(({d, roughness}) => ({d, roughness})));
    compare(`${lang} chain ${chain.size}² × ${chain.levels} levels`, chain.samples, gpu, 'value', chainTolerance, ['wrong_face', 'wrong_flip']);
  }
} catch (e) {
  failures.push(String(e.stack || e));
} finally {
  await browser.close();
}
failures.push(...errors);
console.log(`browser time ${((Date.now() - started) / 1000).toFixed(1)} s`);
if (failures.length) {
  console.error('FAILED:\n  ' + failures.join('\n  '));
  process.exit(1);
}
console.log('all GLSL and WGSL functions agree with the C++ runtime');
