// `serve` in headless Chromium and over its API (docs/serve_api.md): it listens on 127.0.0.1
// only; a press on the mesh and a drag set p and v, S is drawn, and its document is the one
// `walk` writes for the same p and v; "Tile" runs the 288-face hat's tiling to the end with
// its progress, the downloaded file passes `check`, and the downloaded cut sheets are what
// `sheets` writes for it; a second tiling is answered "busy", a cancelled one stops; a
// self-crossing S is marked where it crosses; bad requests get a 4xx and a message.
// Usage: node serve_page.mjs STRAIGHTSTRIP
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { launch, openPage, shot, countColour, straightstrip, outDir, SOURCE, CROSSING } from './browser.mjs';

const binary = process.argv[2];
const dir = outDir('serve');

// `serve MESH --port 0` until this test ends; resolves to its port once it listens.
const servers = [];
function serve(mesh) {
  return new Promise((resolve, reject) => {
    const child = spawn(binary, ['serve', mesh, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    servers.push(child);
    let text = '';
    child.stdout.on('data', (d) => { text += d; const m = text.match(/http:\/\/127\.0\.0\.1:(\d+)\//); if (m) resolve(Number(m[1])); });
    child.stderr.on('data', (d) => process.stderr.write(d));
    child.on('exit', (code) => reject(new Error(`serve exited with ${code}: ${text}`)));
  });
}

// A raw request (node's fetch would normalise "/../" away).
function request(port, method, target, body, headers = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: '127.0.0.1', port, method, path: target, headers }, (res) => {
      let text = '';
      res.on('data', (d) => { text += d; });
      res.on('end', () => { let json = null; try { json = JSON.parse(text); } catch { /* not JSON */ } resolve({ status: res.statusCode, json, text }); });
    });
    req.on('error', reject);
    req.end(body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body));
  });
}

// The listening sockets of `port` in /proc/net/tcp{,6}: their local addresses.
function listeners(port) {
  const hex = port.toString(16).toUpperCase().padStart(4, '0');
  const out = [];
  for (const file of ['/proc/net/tcp', '/proc/net/tcp6']) {
    if (!fs.existsSync(file)) continue;
    for (const line of fs.readFileSync(file, 'utf8').split('\n').slice(1)) {
      const f = line.trim().split(/\s+/);
      if (f.length > 3 && f[3] === '0A' && f[1].endsWith(`:${hex}`)) out.push(`${file}: ${f[1]}`);
    }
  }
  return out;
}

const without = (doc, keys) => { const copy = structuredClone(doc); for (const k of keys) delete copy.stats[k]; return copy; };
const until = async (what, f, seconds = 120) => {
  for (const t0 = Date.now(); Date.now() - t0 < seconds * 1000; await new Promise((r) => setTimeout(r, 100))) { const v = await f(); if (v) return v; }
  throw new Error(`timed out waiting for ${what}`);
};

const hat = path.join(dir, 'hat.off');
straightstrip(binary, ['gen', 'hat', '--faces', '300', '-o', hat]);
// A steep pyramid (apex angle sum well below π): S beside the apex winds round it and
// crosses itself (tests/test_walk.cpp, "walk errors name the problem").
const pyramid = path.join(dir, 'pyramid.off');
const rim = Array.from({ length: 8 }, (_, i) => `${Math.cos(i * Math.PI / 4).toFixed(6)} ${Math.sin(i * Math.PI / 4).toFixed(6)} 0`);
fs.writeFileSync(pyramid, `OFF\n9 8 0\n0 0 6\n${rim.join('\n')}\n${Array.from({ length: 8 }, (_, i) => `3 0 ${1 + i} ${1 + (i + 1) % 8}`).join('\n')}\n`);

const browser = await launch(dir);
try {
  const port = await serve(hat);

  // Bound to the loopback address alone.
  const bound = listeners(port);
  assert.deepEqual(bound, [`/proc/net/tcp: 0100007F:${port.toString(16).toUpperCase().padStart(4, '0')}`], `listening sockets ${bound}`);

  // Bad requests: 4xx, each with its message.
  const bad = [
    ['POST', '/api/walk', '{"point": [0, 0, 1], "direction": [1, 0', 400, /malformed JSON/],
    ['POST', '/api/walk', { point: [0, 0, 3], direction: [1, 0, 0] }, 400, /from the mesh/],
    ['POST', '/api/walk', { point: [0, 0, 1] }, 400, /"direction" must be an array/],
    ['POST', '/api/tile', { point: [0, 0, 1], direction: [1, 0, 0], width: 0 }, 400, /"width" must be positive/],
    ['POST', '/api/tile', { point: [0, 0, 1], direction: [1, 0, 0], width: '-0.1' }, 400, /"width" must be positive/],
    ['POST', '/api/walk', JSON.stringify({ point: [0, 0, 1], direction: [1, 0, 0], pad: 'x'.repeat(70000) }), 413, /over 65536 bytes/],
    ['GET', '/../../etc/passwd', undefined, 404, /no such path/],
    ['GET', '/viewer.js', undefined, 404, /no such path/],
    ['GET', '/api/jobs/99', undefined, 404, /no tiling job 99/],
    ['GET', '/api/jobs/99/sheets', undefined, 404, /no tiling job 99/],
  ];
  for (const [method, target, body, status, message] of bad) {
    const text = body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body);
    const headers = text === undefined ? {} : { 'Content-Type': 'application/json', 'Content-Length': Buffer.byteLength(text) };
    const r = await request(port, method, target, text, headers);
    assert.equal(r.status, status, `${method} ${target}: ${r.text}`);
    assert.match(r.json?.error ?? '', message, `${method} ${target}`);
  }

  // The page: a press on the mesh and a drag draw S, which is `walk`'s for that p and v.
  const { page, errors } = await openPage(browser.context, `http://127.0.0.1:${port}/`);
  const before = await shot(page, path.join(dir, 'serve-mesh.png'));
  assert.equal(countColour(before, SOURCE), 0, 'S drawn before any drag');
  const box = await page.locator('#view canvas').boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 70, cy + 15, { steps: 6 });
  await page.mouse.up();
  const walked = await until('the walk', () => page.evaluate(() => window.ssView.walkIdle() && window.ssView.lastWalk));
  assert.equal(walked.status, 200, JSON.stringify(walked.response));
  const after = await shot(page, path.join(dir, 'serve-walk.png'));
  assert.ok(countColour(after, SOURCE) > 50, `S drawn: ${countColour(after, SOURCE)} pixels`);
  const p = walked.request.point.map(String).join(','), v = walked.request.direction.map(String).join(',');
  const walkFile = path.join(dir, 'walk.json');
  straightstrip(binary, ['walk', hat, '--point', p, '--direction', v, '-o', walkFile]);
  assert.deepEqual(without(walked.response, ['seconds']), without(JSON.parse(fs.readFileSync(walkFile, 'utf8')), ['seconds']),
                   `the page's S for p ${p}, v ${v} is not walk's`);

  // "Tile" to the end; the progress bar follows the tiling's own count; the JSON downloaded
  // passes check. S from the point docs/format.md's example snaps to (a dragged S need not
  // have a tiling: the search can find no valid neighbour), through the page's own walk.
  await page.evaluate(() => window.ssView.walk([-0.0267234742301053, -0.0645161739200482, 0.990048993390497], [1, 0, 0]));
  const tiled = await until('the walk to tile', () => page.evaluate(() => window.ssView.walkIdle() && window.ssView.lastWalk));
  assert.equal(tiled.status, 200, JSON.stringify(tiled.response).slice(0, 300));
  await page.fill('#width', '0.3');
  await page.click('#tile');
  const seen = new Set();
  const job = await until('the tiling', async () => {
    const j = await page.evaluate(() => window.ssView.job);
    if (j) seen.add(j.strips);
    return j && j.state !== 'running' && j;
  });
  assert.equal(job.state, 'done', JSON.stringify(job).slice(0, 400));
  const progress = await page.evaluate(() => [document.getElementById('progress').value, document.getElementById('progress').max]);
  assert.equal(progress[0], progress[1], 'the progress bar is full');
  await page.screenshot({ path: path.join(dir, 'serve-tiling.png') });
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download-json')]);
  const tilingFile = path.join(dir, 'downloaded-tiling.json');
  await download.saveAs(tilingFile);
  const checked = straightstrip(binary, ['check', hat, tilingFile], { allowFailure: true });
  assert.equal(checked.status, 0, `check of the downloaded tiling:\n${checked.stdout}${checked.stderr}`);
  const downloadedDoc = JSON.parse(fs.readFileSync(tilingFile, 'utf8'));
  assert.equal(downloadedDoc.parameters.width, 0.3);
  assert.equal(downloadedDoc.stats.strips, job.strips, 'the last progress count is the strips made');
  const [objDownload] = await Promise.all([page.waitForEvent('download'), page.click('#download-obj')]);
  const objFile = path.join(dir, 'downloaded-tiling.obj');
  await objDownload.saveAs(objFile);
  const objects = fs.readFileSync(objFile, 'utf8').split('\n').filter((l) => l.startsWith('o '));
  assert.equal(objects.length, downloadedDoc.curves.length, 'one OBJ object per curve');

  // The cut sheets: the archive the page downloads unpacks to the folder `sheets` writes for
  // the downloaded tiling file, file for file and byte for byte.
  const [sheetsDownload] = await Promise.all([page.waitForEvent('download'), page.click('#download-sheets')]);
  const tarFile = path.join(dir, 'downloaded-sheets.tar');
  await sheetsDownload.saveAs(tarFile);
  const unpacked = path.join(dir, 'downloaded-sheets');
  fs.mkdirSync(unpacked);
  execFileSync('tar', ['-xf', tarFile, '-C', unpacked]);
  const cliSheets = path.join(dir, 'cli-sheets');
  straightstrip(binary, ['sheets', hat, tilingFile, '-o', cliSheets]);
  const listing = (root) => fs.readdirSync(root, { recursive: true }).filter((f) => fs.statSync(path.join(root, f)).isFile()).sort();
  const names = listing(cliSheets);
  assert.deepEqual(listing(path.join(unpacked, 'sheets')), names, 'the files of the downloaded cut sheets');
  for (const name of names) {
    assert.ok(fs.readFileSync(path.join(unpacked, 'sheets', name)).equals(fs.readFileSync(path.join(cliSheets, name))),
              `downloaded sheets/${name} differs from what \`sheets\` writes`);
  }
  // A row per strip in the cut list (up to its blank line), on the tiling's sides, and a
  // sheet (SVG and DXF) per part of them.
  const [table] = fs.readFileSync(path.join(cliSheets, 'cutlist.csv'), 'utf8').split('\n\n');
  const rows = table.split('\n').slice(1).map((row) => row.split(','));
  const sides = (list) => list.map(Number).sort((a, b) => a - b);
  assert.deepEqual(sides(rows.map((row) => row[1])), sides(downloadedDoc.strips.map((t) => t.side)), 'cut list rows by side');
  const parts = rows.reduce((n, row) => n + Number(row[5]), 0);
  assert.equal(names.filter((n) => /^piece_.*\.svg$/.test(n)).length, parts, 'an SVG sheet per part');
  assert.equal(names.filter((n) => /^piece_.*\.dxf$/.test(n)).length, parts, 'a DXF sheet per part');

  // One tiling at a time: a second is "busy"; a cancelled one ends cancelled.
  const long = { point: tiled.request.point, direction: tiled.request.direction, width: '0.03' };
  const first = await request(port, 'POST', '/api/tile', long);
  assert.equal(first.status, 202, first.text);
  const second = await request(port, 'POST', '/api/tile', long);
  assert.equal(second.status, 409, second.text);
  assert.match(second.json.error, /^busy/);
  const unfinished = await request(port, 'GET', `/api/jobs/${first.json.job}/sheets`);
  assert.equal(unfinished.status, 409, unfinished.text);
  assert.match(unfinished.json.error, /is (running|cancelled): cut sheets are made from a finished tiling/);
  const cancelled = await request(port, 'DELETE', `/api/jobs/${first.json.job}`);
  assert.equal(cancelled.status, 200, cancelled.text);
  const end = await until('the cancellation', async () => {
    const r = await request(port, 'GET', `/api/jobs/${first.json.job}`);
    return r.json.state !== 'running' && r.json;
  });
  assert.equal(end.state, 'cancelled', JSON.stringify(end).slice(0, 300));

  // A self-crossing S: the walk's message, and the point where it crosses marked.
  const pyramidPort = await serve(pyramid);
  const crossing = await openPage(browser.context, `http://127.0.0.1:${pyramidPort}/`);
  // A point inside face (apex, rim 0, rim 1) near the apex, walking round it.
  const onFace = [0.07 + 0.01 * 0.707107, 0.01 * 0.707107, 6 - 0.08 * 6];
  await crossing.page.evaluate(([q]) => window.ssView.walk(q, [0, 1, 0]), [onFace]);
  const failed = await until('the failed walk', () => crossing.page.evaluate(() => window.ssView.walkIdle() && window.ssView.lastWalk));
  assert.equal(failed.status, 422, JSON.stringify(failed.response));
  assert.match(failed.response.error, /crosses itself/);
  const marked = await crossing.page.evaluate(() => window.ssView.crossingMarks);
  assert.ok(marked.length >= 1, 'the crossing is marked');
  const crossingShot = await shot(crossing.page, path.join(dir, 'serve-crossing.png'));
  assert.ok(countColour(crossingShot, CROSSING) > 20, 'the crossing mark is drawn');
  assert.match(await crossing.page.locator('#status').textContent(), /crosses itself/);

  // Chromium logs a walk's 422 answer (S crossing itself: on the pyramid, and maybe for a
  // direction on the way while dragging) as a failed resource; nothing else may go wrong.
  assert.deepEqual([...errors, ...crossing.errors].filter((e) => !/status of 422/.test(e)), [], 'console errors');
  console.log(`progress counts seen: ${[...seen].sort((a, b) => a - b).join(' ')}; screenshots in ${dir}`);
} finally {
  await browser.close();
  for (const child of servers) child.kill('SIGTERM');
}
