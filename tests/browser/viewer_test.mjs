// The viewer (examples/viewer) in headless Chromium on a bake of the example room, served by
// examples/viewer/serve.sh: pixels of the lit scene at points spread over the image must match the
// C++ runtime's irradiance there (albedo · E/π · exposure, sRGB-encoded, as the page documents),
// within a tolerance that a wrong sign (the normal negated) or axis (the grid mirrored in x) breaks
// at most points; the chain on its spheres likewise (against CubeChain::Sample at the reflected
// direction, which +X/−X swapped or rows flipped break); any console or page error fails.
//   node viewer_test.mjs --modules NODE_MODULES --source SOURCE_DIR --data DIR --reference BROWSER_REFERENCE
//        [--width 320 --height 200] [--screenshots DIR]
import {execFileSync, spawn} from 'node:child_process';
import path from 'node:path';
import {launch} from './browser.mjs';

const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (i % 2 ? a : [...a, [v.replace(/^--/, ''), all[i + 1]]]), []));
const width = Number(args.width || 320), height = Number(args.height || 200);
const started = Date.now();
const failures = [];

// examples/viewer/serve.sh on a free port; resolves to [address, process].
function serve(serveArgs) {
  const child = spawn('sh', [path.join(args.source, 'examples/viewer/serve.sh'), ...serveArgs, '--port', '0'], {stdio: ['ignore', 'pipe', 'inherit']});
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      if (out.includes('\n')) resolve([out.split('\n')[0].trim(), child]);
    });
    child.on('exit', (code) => reject(new Error(`serve.sh exited with ${code}`)));
  });
}

async function open(browser, address, errors) {
  const page = await browser.newPage();
  page.on('console', (m) => m.type() === 'error' && errors.push('console: ' + m.text()));
  page.on('pageerror', (e) => errors.push('page error: ' + e.message));
  page.on('requestfailed', (r) => errors.push('request failed: ' + r.url()));
  page.on('response', (r) => r.status() >= 400 && errors.push(`HTTP ${r.status()}: ${r.url()}`));
  await page.setViewport({width, height});
  await page.goto(address, {waitUntil: 'load'});
  await page.waitForFunction('window.viewer !== undefined', {timeout: 90000});
  const error = await page.evaluate(() => window.viewer.error);
  if (error) throw new Error('the viewer failed: ' + error);
  return page;
}

const encode = (v) => {  // linear → 8-bit sRGB, as the viewer's encodeSrgb and the canvas store it
  const c = Math.min(Math.max(v, 0), 1);
  return 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
};
// The pixel may be off by the 8-bit rounding and the half-float texels (2^-11, some 3e-3 over a
// blend after the viewer's float math), taken through the sRGB curve.
const within = (pixel, v) => pixel >= Math.floor(encode(v * (1 - 3e-3) - 1e-4)) - 1 && pixel <= Math.ceil(encode(v * (1 + 3e-3) + 1e-4)) + 1;

// Pixels of the lit scene of probe file `name` (the page's address + `query`) against the C++
// runtime's irradiance there.
async function checkRoom(name, label, query) {
  const [address, server] = await serve([path.join(args.data, name)]);
  servers.push(server);
  if (query) {
    const shot = await open(browser, address + '&bare=1', errors);
    await shot.screenshot({path: path.join(args.screenshots || args.data, 'viewer_room_adaptive.png')});
    await shot.close();
  }
  const page = await open(browser, address + '&bare=1' + query, errors);
  if (!query) await page.screenshot({path: path.join(args.screenshots || args.data, 'viewer_room.png')});
  const exposure = await page.evaluate(() => window.viewer.exposure);
  const {rgba} = await page.evaluate(() => window.viewer.pixels());
  // Points on a grid over the image, kept where the pixel and its neighbours 2 px away see the
  // same lit (not emissive) surface with the same normal: away from edges.
  const candidates = [];
  for (let gy = 0; gy < 12; ++gy)
    for (let gx = 0; gx < 16; ++gx) candidates.push([Math.round((gx + 0.5) * width / 16), Math.round((gy + 0.5) * height / 12)]);
  const picks = await page.evaluate((c) => c.map(([x, y]) => [[x, y], [x - 2, y], [x + 2, y], [x, y - 2], [x, y + 2]].map(([u, v]) => window.viewer.pick(u + 0.5, v + 0.5))), candidates);
  const samples = [];
  picks.forEach((around, k) => {
    const [s] = around;
    if (!s || s.emissive.some((e) => e > 0) || s.metallic > 0) return;
    if (!around.every((o) => o && o.object === s.object && o.n.reduce((d, v, a) => d + v * s.n[a], 0) > 0.999)) return;
    samples.push({...s, x: candidates[k][0], y: candidates[k][1]});
  });
  const lines = (f) => samples.map((s) => f(s).join(' ')).join('\n') + '\n';
  const irradiance = (input) => execFileSync(args.reference, ['irradiance', path.join(args.data, name)], {input, encoding: 'utf8'})
    .trim().split('\n').map((l) => l.split(' ').map(Number));
  const right = irradiance(lines((s) => [...s.p, ...s.n]));
  const wrongSign = irradiance(lines((s) => [...s.p, ...s.n.map((v) => -v)]));  // the normal's sign
  const wrongAxis = irradiance(lines((s) => [-s.p[0], s.p[1], s.p[2], ...s.n]));  // the grid mirrored in x (its box is centred on x = 0)
  let good = 0, informative = 0, caughtSign = 0, caughtAxis = 0;
  samples.forEach((s, k) => {
    const at = 4 * ((height - 1 - s.y) * width + s.x);  // readPixels rows run bottom to top
    const pixel = [0, 1, 2].map((ch) => rgba[at + ch]);
    const value = (e) => [0, 1, 2].map((ch) => s.albedo[ch] * e[ch] / Math.PI * exposure);
    const want = value(right[k]);
    const ok = [0, 1, 2].every((ch) => within(pixel[ch], want[ch]));
    good += ok;
    if (!ok) console.log(`  pixel (${s.x}, ${s.y}) ${s.name}: ${pixel} but the runtime gives ${want.map((v) => encode(v).toFixed(1))}`);
    if (want.some((v) => v > 0.002 && v < 0.98)) {  // neither black nor clipped: a wrong value would show
      informative++;
      caughtSign += ![0, 1, 2].every((ch) => within(pixel[ch], value(wrongSign[k])[ch]));
      caughtAxis += ![0, 1, 2].every((ch) => within(pixel[ch], value(wrongAxis[k])[ch]));
    }
  });
  console.log(`${label}: ${samples.length} pixels checked, ${good} match the runtime; of ${informative} unclipped, ` +
              `a wrong sign is caught at ${caughtSign}, a wrong axis at ${caughtAxis}; exposure ${exposure.toPrecision(4)}`);
  if (samples.length < 40) failures.push(`${label}: only ${samples.length} usable pixels`);
  if (good !== samples.length) failures.push(`${label}: ${samples.length - good} pixels differ from the runtime`);
  if (caughtSign < informative / 2 || caughtAxis < informative / 2) failures.push(`${label}: the tolerance does not catch a wrong sign or axis`);
  await page.close();
}

const browser = await launch(args.modules, {width, height});
const servers = [];
const errors = [];
try {
  // The room lit by a grid (room.json) and by an adaptive set (room_adaptive.json, its bricks
  // sampled in the shader after one indirection fetch).
  // (The adaptive room without its probe balls: thousands of them stand in front of the surfaces
  // the check picks; the screenshot shows them.)
  for (const [name, label, query] of [['room.json', 'room', ''], ['room_adaptive.json', 'adaptive room', '&spheres=0']]) await checkRoom(name, label, query);

  const [chainAddress, chainServer] = await serve(['--mode', 'chain', '--chain', path.join(args.data, 'courtyard_ggx.ktx2')]);
  servers.push(chainServer);
  const chainPage = await open(browser, chainAddress + '&bare=1', errors);
  await chainPage.screenshot({path: path.join(args.screenshots || args.data, 'viewer_chain.png')});
  await chainPage.close();
  // The chain on its spheres, with its texels unfiltered (filter=nearest, linear between levels:
  // CubeChain::Sample's rule): pixels on the spheres against the runtime at the reflected
  // direction the page's raycast gives, where that direction is 0.2 texel from texel edges (a
  // mirror doubles the small difference between the raycast's normal and the rasteriser's).
  const nearest = await open(browser, chainAddress + '&bare=1&filter=nearest', errors);
  const chainExposure = await nearest.evaluate(() => window.viewer.exposure);
  const chainPixels = (await nearest.evaluate(() => window.viewer.pixels())).rgba;
  const onSpheres = [];
  for (let y = 1; y < height; y += 3)
    for (let x = 1; x < width; x += 3) onSpheres.push([x, y]);
  const hits = (await nearest.evaluate((c) => c.map(([x, y]) => window.viewer.pick(x + 0.5, y + 0.5)), onSpheres))
    .map((h, k) => h && {...h, x: onSpheres[k][0], y: onSpheres[k][1]}).filter(Boolean);
  const chainAt = (f) => execFileSync(args.reference, ['chainat', path.join(args.data, 'courtyard_ggx.ktx2'), '0.2'],
                                      {input: hits.map((h) => [...f(h.d), h.roughness].join(' ')).join('\n') + '\n', encoding: 'utf8'})
    .trim().split('\n').map((l) => l.split(' ').map(Number));
  const chainRight = chainAt((d) => d), chainFace = chainAt((d) => [-d[0], d[1], d[2]]), chainFlip = chainAt((d) => [d[0], -d[1], d[2]]);
  // Half texels, the GPU's level fraction (1/128 of the two levels' difference) and 8-bit rounding.
  const chainWithin = (pixel, r, ch) => {
    const v = r[ch] * chainExposure, spread = (2e-3 * Math.max(Math.abs(r[3 + ch]), Math.abs(r[6 + ch])) + Math.abs(r[6 + ch] - r[3 + ch]) / 128) * chainExposure;
    return pixel >= Math.floor(encode(v - spread - 1e-4)) - 1 && pixel <= Math.ceil(encode(v + spread + 1e-4)) + 1;
  };
  let checked = 0, matching = 0, chainInformative = 0, caughtFace = 0, caughtFlip = 0;
  hits.forEach((h, k) => {
    if (!chainRight[k][9]) return;  // near a texel edge
    checked++;
    const at = 4 * ((height - 1 - h.y) * width + h.x);
    const pixel = [0, 1, 2].map((ch) => chainPixels[at + ch]);
    const ok = [0, 1, 2].every((ch) => chainWithin(pixel[ch], chainRight[k], ch));
    matching += ok;
    if (!ok) console.log(`  chain pixel (${h.x}, ${h.y}) r ${h.roughness}: ${pixel} but the runtime gives ${chainRight[k].slice(0, 3).map((v) => encode(v * chainExposure).toFixed(1))}`);
    if (chainRight[k].slice(0, 3).some((v) => v * chainExposure > 0.002 && v * chainExposure < 0.98)) {
      chainInformative++;
      caughtFace += ![0, 1, 2].every((ch) => chainWithin(pixel[ch], chainFace[k], ch));
      caughtFlip += ![0, 1, 2].every((ch) => chainWithin(pixel[ch], chainFlip[k], ch));
    }
  });
  console.log(`chain: ${checked} sphere pixels checked, ${matching} match the runtime; of ${chainInformative} unclipped, ` +
              `+X/-X swapped is caught at ${caughtFace}, rows flipped at ${caughtFlip}`);
  if (checked < 40) failures.push(`only ${checked} usable chain pixels`);
  if (matching !== checked) failures.push(`${checked - matching} chain pixels differ from the runtime`);
  if (caughtFace < chainInformative / 2 || caughtFlip < chainInformative / 2) failures.push('the tolerance does not catch a wrong face order');
} catch (e) {
  failures.push(String(e.stack || e));
} finally {
  await browser.close();
  for (const s of servers) s.kill('SIGTERM');
}
failures.push(...errors);
console.log(`browser time ${((Date.now() - started) / 1000).toFixed(1)} s`);
if (failures.length) {
  console.error('FAILED:\n  ' + failures.join('\n  '));
  process.exit(1);
}
console.log('the viewer shows what the runtime computes');
