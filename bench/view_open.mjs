// How long `view`'s page takes to open (docs/serve_api.md): a cylinder patch of FACES faces
// (default 100K) with CURVES straight rulings (default 100: the walks along the axis, which
// on a developable cylinder are its generators) made into a tiling file, opened from disk in
// headless Chromium; beside it the 2K hull's tiling at δ 0.1 as the reference in the same run.
//   node bench/view_open.mjs build/straightstrip OUTDIR [FACES] [CURVES]
// Prints, per page: its size, the time from navigation to the page being drawn, and the
// script's own stages (seconds). Machine, commit and Chromium version are printed first.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { launch, openPage, straightstrip, CHROMIUM } from '../tests/browser/browser.mjs';

const [binary, outArg, facesArg = '100000', curvesArg = '100'] = process.argv.slice(2);
const out = path.resolve(outArg);
fs.mkdirSync(out, { recursive: true });
const faces = Number(facesArg), count = Number(curvesArg);

// The rulings at angles (i + 1/2)/count of the patch, walked from z = 1/2 along +z; S is the
// middle one and the others lie on its sides in order, each strip between neighbours.
function cylinderTiling(mesh) {
  const angle = 1.5708, curves = [], middle = Math.floor(count / 2);
  for (let i = 0; i < count; ++i) {
    const theta = (i + 0.5) / count * angle, file = path.join(out, `ruling-${i}.json`);
    if (!fs.existsSync(file)) straightstrip(binary, ['walk', mesh, '--point', `${Math.cos(theta)},${Math.sin(theta)},0.5`, '--direction', '0,0,1', '-o', file]);
    curves.push(JSON.parse(fs.readFileSync(file, 'utf8')).curves[0]);
  }
  const order = [middle, ...Array.from({ length: count - middle - 1 }, (_, k) => middle + 1 + k),
                 ...Array.from({ length: middle }, (_, k) => middle - 1 - k)];
  const doc = JSON.parse(fs.readFileSync(path.join(out, `ruling-${middle}.json`), 'utf8'));
  doc.curves = order.map((i, id) => ({ ...curves[i], id, side: i === middle ? 0 : i > middle ? -1 : 1,
                                       parent: i === middle ? null : id - 1 }));
  doc.strips = [];
  const strip = (inner, outer, side) => ({ inner, outer, side, area: angle / count, inner_length: 1, usage: 1,
    max_width: angle / count, width_profile: Array.from({ length: 50 }, (_, k) => [k / 49, angle / count]) });
  let id = 1;
  for (const side of [-1, 1]) {
    const n = side < 0 ? count - middle - 1 : middle;
    let inner = 0;
    for (let k = 0; k < n; ++k, ++id) { doc.strips.push(strip(inner, id, side)); inner = id; }
    doc.strips.push(strip(inner, null, side));
  }
  doc.parameters.width = angle / count;
  doc.material_usage = 1;
  return doc;
}

const pages = [];
const cylinder = path.join(out, `cylinder-${faces}.off`);
straightstrip(binary, ['gen', 'cylinder', '--faces', String(faces), '-o', cylinder]);
fs.writeFileSync(path.join(out, 'cylinder.json'), JSON.stringify(cylinderTiling(cylinder)));
straightstrip(binary, ['view', cylinder, path.join(out, 'cylinder.json'), '-o', path.join(out, 'cylinder.html')]);
pages.push(['cylinder', `${faces} faces, ${count} curves`]);
const hull = path.join(out, 'hull2k.off');
straightstrip(binary, ['gen', 'hull', '--faces', '2000', '-o', hull]);
straightstrip(binary, ['tile', hull, '--width', '0.1', '-o', path.join(out, 'hull2k.json')]);
straightstrip(binary, ['view', hull, path.join(out, 'hull2k.json'), '-o', path.join(out, 'hull2k.html')]);
pages.push(['hull2k', '2000 faces, tiling at width 0.1']);

const commit = execFileSync('git', ['rev-parse', '--short', 'HEAD'], { encoding: 'utf8' }).trim();
console.log(`machine: ${os.cpus()[0].model}, ${os.cpus().length} cores, load ${os.loadavg()[0].toFixed(1)}; commit ${commit}; ` +
            `${execFileSync(CHROMIUM, ['--version'], { encoding: 'utf8' }).trim()}`);
// CPU seconds of Chromium's processes (this launch's: their command lines name its profile),
// which other work on the machine does not stretch as it stretches wall time.
function chromiumCpuSeconds(profile) {
  let ticks = 0;
  for (const pid of fs.readdirSync('/proc').filter((d) => /^\d+$/.test(d))) {
    try {
      if (!fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes(profile)) continue;
      const fields = fs.readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
      ticks += Number(fields[11]) + Number(fields[12]);  // utime, stime
    } catch { /* the process ended */ }
  }
  return ticks / 100;  // USER_HZ
}
const browser = await launch(out);
try {
  for (const [name, what] of pages) {
    for (let run = 0; run < 2; ++run) {  // the first opening also starts the GPU process
      const cpu0 = chromiumCpuSeconds(browser.profile);
      const { page, errors, seconds } = await openPage(browser.context, `file://${path.join(out, `${name}.html`)}`);
      const cpu = chromiumCpuSeconds(browser.profile) - cpu0;
      const stages = await page.evaluate(() => window.ssView.seconds);
      const mb = fs.statSync(path.join(out, `${name}.html`)).size / 1e6;
      console.log(`${name} (${what}; ${mb.toFixed(1)} MB) run ${run + 1}: ${seconds.toFixed(2)} s to drawn, ` +
                  `${cpu.toFixed(2)} CPU s in Chromium, load ${os.loadavg()[0].toFixed(1)}; stages`,
                  JSON.stringify(stages), errors.length ? `errors: ${errors}` : '');
    }
  }
} finally {
  await browser.close();
}
