// Headless Chromium (Debian's `chromium`, WebGL 2 through SwiftShader) driven by puppeteer-core,
// for the browser tests. Pages are served from folders on disk through request interception
// (routes: URL prefix → folder), so no server or port is needed; any console error or page error
// is collected and fails the test.
import {createRequire} from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

const TYPES = {'.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
               '.glsl': 'text/plain', '.gltf': 'model/gltf+json'};

export async function launch(modulesDir, {width = 64, height = 64} = {}) {
  const puppeteer = createRequire(path.join(path.resolve(modulesDir), 'noop.js'))('puppeteer-core');
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    // WebGL 2 and WebGPU on SwiftShader; WebGPU needs a secure origin, which the intercepted one is made.
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-sandbox', '--enable-unsafe-webgpu',
           '--use-webgpu-adapter=swiftshader', '--enable-features=Vulkan', '--unsafely-treat-insecure-origin-as-secure=http://probebake.test'],
    defaultViewport: {width, height},
  });
  return browser;
}

// A page whose requests to http://probebake.test/PREFIX/... are answered from routes[PREFIX].
export async function openPage(browser, routes, errors) {
  const page = await browser.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push('console: ' + m.text());
  });
  page.on('pageerror', (e) => errors.push('page error: ' + e.message));
  page.on('requestfailed', (r) => errors.push('request failed: ' + r.url()));
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (url.host !== 'probebake.test') return r.abort();
    const [, prefix, ...rest] = decodeURIComponent(url.pathname).split('/');
    const root = routes[prefix];
    const file = root && path.join(root, ...rest);
    if (!file || !file.startsWith(root) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      errors.push('not found: ' + url.pathname);
      return r.respond({status: 404, body: 'not found'});
    }
    r.respond({status: 200, contentType: TYPES[path.extname(file)] || 'application/octet-stream', body: fs.readFileSync(file)});
  });
  return page;
}
