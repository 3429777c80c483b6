// Decodes the real HDRIs of the npm package @pmndrs/assets (CC0, Poly Haven) into EXR files:
// each `hdri/NAME.exr.js` is `export default 'data:application/exr;base64,…'`, a 512×256 half
// float DWAB lat-long. Usage: node decode_hdri.mjs PACKAGE_DIR OUT_DIR
import fs from 'node:fs';
import path from 'node:path';

const [packageDir, outDir] = process.argv.slice(2);
if (!packageDir || !outDir) {
  console.error('usage: node decode_hdri.mjs PACKAGE_DIR OUT_DIR');
  process.exit(2);
}
const hdriDir = path.join(packageDir, 'hdri');
fs.mkdirSync(outDir, { recursive: true });
let count = 0;
for (const name of fs.readdirSync(hdriDir).sort()) {
  if (!name.endsWith('.exr.js')) continue;
  const text = fs.readFileSync(path.join(hdriDir, name), 'utf8');
  const match = text.match(/data:application\/exr;base64,([A-Za-z0-9+/=]+)/);
  if (!match) {
    console.error(`decode_hdri: ${name}: no base64 EXR data URI`);
    process.exit(1);
  }
  const bytes = Buffer.from(match[1], 'base64');
  if (bytes.readUInt32LE(0) !== 20000630) {
    console.error(`decode_hdri: ${name}: not an OpenEXR file after decoding`);
    process.exit(1);
  }
  const target = path.join(outDir, name.replace(/\.js$/, ''));
  fs.writeFileSync(target + '.tmp', bytes);
  fs.renameSync(target + '.tmp', target);
  ++count;
}
if (count === 0) {
  console.error(`decode_hdri: no hdri/*.exr.js in ${packageDir}`);
  process.exit(1);
}
console.log(`decode_hdri: ${count} maps in ${outDir}`);
