// three.js's own SphericalHarmonics3.getIrradianceAt on coefficients from probebake.
//   node three_irradiance.mjs THREE_DIR IN.json   (IN: {"sh": [[r, g, b] × 9], "normals": [[x, y, z], ...]})
// Prints a JSON array of [r, g, b] irradiance, one per normal.
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';

const [threeDir, input] = process.argv.slice(2);
const { SphericalHarmonics3 } = await import(pathToFileURL(join(threeDir, 'src/math/SphericalHarmonics3.js')).href);
const { Vector3 } = await import(pathToFileURL(join(threeDir, 'src/math/Vector3.js')).href);
const data = JSON.parse(readFileSync(input, 'utf8'));
const sh = new SphericalHarmonics3().fromArray(data.sh.flat());
const out = data.normals.map(([x, y, z]) => {
  const e = sh.getIrradianceAt(new Vector3(x, y, z), new Vector3());
  return [e.x, e.y, e.z];
});
console.log(JSON.stringify(out));
