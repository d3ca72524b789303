// What the browser tests share (docs/serve_api.md): Debian's Chromium driven headless through
// the DevTools protocol (playwright-core, no browser download), screenshots decoded to count
// the pixels of a colour, and the straightstrip binary run as a child process.
import { chromium } from 'playwright-core';
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import assert from 'node:assert/strict';

export const CHROMIUM = process.env.STRAIGHTSTRIP_CHROMIUM || '/usr/bin/chromium';

// WebGL without a GPU: Chromium's SwiftShader (software) backend.
export async function launch(outDir) {
  const profile = fs.mkdtempSync(path.join(outDir, 'profile-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 900, height: 700 },
    acceptDownloads: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
           '--disable-sync'],
  });
  return { context, profile, close: async () => { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); } };
}

// A page whose console errors and uncaught exceptions are collected.
export async function openPage(context, url) {
  const page = context.pages()[0] || await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  const t0 = Date.now();
  await page.goto(url, { timeout: 120000 });
  await page.waitForFunction(() => window.ssView && window.ssView.ready, null, { timeout: 60000 });
  return { page, errors, seconds: (Date.now() - t0) / 1000 };
}

// PNG (8-bit RGB or RGBA, not interlaced: what Chromium writes) to {width, height, rgba}.
export function decodePng(buffer) {
  assert.equal(buffer.readUInt32BE(0), 0x89504e47, 'not a PNG');
  let offset = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset), type = buffer.toString('ascii', offset + 4, offset + 8);
    const body = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0); height = body.readUInt32BE(4);
      assert.equal(body[8], 8, 'PNG bit depth'); assert.equal(body[12], 0, 'interlaced PNG');
      channels = { 2: 3, 6: 4 }[body[9]];
      assert.ok(channels, `PNG colour type ${body[9]}`);
    } else if (type === 'IDAT') idat.push(body);
    offset += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat)), stride = width * channels;
  const rgba = new Uint8Array(width * height * 4), prev = new Uint8Array(stride), line = new Uint8Array(stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    for (let i = 0; i < stride; ++i) {
      const x = raw[y * (stride + 1) + 1 + i], a = i >= channels ? line[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
      let v;
      if (filter === 0) v = x; else if (filter === 1) v = x + a; else if (filter === 2) v = x + b;
      else if (filter === 3) v = x + ((a + b) >> 1);
      else { const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c); v = x + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c); }
      line[i] = v & 255;
    }
    for (let px = 0; px < width; ++px) {
      for (let k = 0; k < 3; ++k) rgba[4 * (y * width + px) + k] = line[px * channels + k];
      rgba[4 * (y * width + px) + 3] = channels === 4 ? line[px * channels + 3] : 255;
    }
    prev.set(line);
  }
  return { width, height, rgba };
}

// Pixels of exactly this colour, and pixels not background white.
export function countColour(image, [r, g, b]) {
  let n = 0;
  for (let i = 0; i < image.rgba.length; i += 4) if (image.rgba[i] === r && image.rgba[i + 1] === g && image.rgba[i + 2] === b) ++n;
  return n;
}
export function countNonWhite(image) {
  let n = 0;
  for (let i = 0; i < image.rgba.length; i += 4) if (image.rgba[i] < 250 || image.rgba[i + 1] < 250 || image.rgba[i + 2] < 250) ++n;
  return n;
}

// The canvas only (the panel would hide part of it), as pixels, saved for a person to look at.
export async function shot(page, file) {
  const buffer = await page.locator('#view canvas').screenshot({ path: file });
  return decodePng(buffer);
}

export const CURVE = [0, 0, 255], SOURCE = [255, 0, 0], WORST = [255, 0, 255], CROSSING = [0, 0, 0];

export function straightstrip(binary, args, options = {}) {
  const r = spawnSync(binary, args, { encoding: 'utf8', ...options });
  if (r.status !== 0 && !options.allowFailure) throw new Error(`straightstrip ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
  return r;
}

export function outDir(name) {
  const dir = path.resolve(process.env.STRAIGHTSTRIP_BROWSER_OUT || 'browser-out', name);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  return dir;
}

export { execFileSync };
