// `view`'s page in headless Chromium (docs/serve_api.md): the 2K hull's tiling at δ 0.1 opens
// from disk without console errors, the canvas shows the mesh, S and the curves (pixels of
// their colours counted in screenshots, and gone with their layer), the strips the page drew
// have the file's areas, and hovering a strip names it. Usage: node view_page.mjs STRAIGHTSTRIP
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launch, openPage, shot, countColour, countNonWhite, straightstrip, outDir, CURVE, SOURCE, WORST } from './browser.mjs';

const binary = process.argv[2];
const dir = outDir('view');
const mesh = path.join(dir, 'hull2k.off'), tiling = path.join(dir, 'hull2k.json'), html = path.join(dir, 'view.html');
straightstrip(binary, ['gen', 'hull', '--faces', '2000', '-o', mesh]);
straightstrip(binary, ['tile', mesh, '--width', '0.1', '-o', tiling]);
straightstrip(binary, ['view', mesh, tiling, '-o', html]);
const doc = JSON.parse(fs.readFileSync(tiling, 'utf8'));
assert.ok(doc.strips.length >= 10, `the 2K hull at width 0.1 has ${doc.strips.length} strips`);

const browser = await launch(dir);
try {
  const { page, errors, seconds } = await openPage(browser.context, `file://${html}`);
  const drawn = await page.evaluate(() => ({ error: window.ssView.stripAreaError, seconds: window.ssView.seconds }));
  console.log(`view.html (${(fs.statSync(html).size / 1e6).toFixed(2)} MB) ready in ${seconds.toFixed(2)} s; drawing:`, drawn.seconds);

  // The strips drawn are the file's: each strip's pieces of faces add up to its area. (The
  // pieces are cut from the file's points in double; 1e-6 is far above that rounding and far
  // below the smallest strip of the hull, which is about 1e-2 of the mesh's area.)
  assert.ok(drawn.error !== null && drawn.error < 1e-6, `strip areas drawn differ from the file's by ${drawn.error}`);

  const all = await shot(page, path.join(dir, 'view-labels.png'));
  const total = all.width * all.height;
  const meshPixels = countNonWhite(all), curvePixels = countColour(all, CURVE), sourcePixels = countColour(all, SOURCE);
  console.log(`canvas ${all.width}x${all.height}: mesh ${meshPixels} px, curves ${curvePixels} px, S ${sourcePixels} px`);
  assert.ok(meshPixels > 0.08 * total, `the mesh covers ${meshPixels} of ${total} pixels`);
  assert.ok(curvePixels > 2000, `${curvePixels} pixels of the curve colour`);
  assert.ok(sourcePixels > 100, `${sourcePixels} pixels of S's colour`);

  // The curve colour comes from the curves layer alone.
  await page.click('[data-layer="curves"]');
  const noCurves = await shot(page, path.join(dir, 'view-no-curves.png'));
  assert.equal(countColour(noCurves, CURVE), 0, 'curve-coloured pixels with the curves layer off');
  assert.ok(countColour(noCurves, SOURCE) >= sourcePixels, 'S stays drawn without the other curves');
  await page.click('[data-layer="curves"]');

  // Hovering a strip shows its label, length and usage as the file has them.
  const k = Math.floor(doc.strips.length / 2);
  const at = await page.evaluate((strip) => window.ssView.stripScreenPoint(strip), k);
  assert.ok(at, `strip ${k} is visible`);
  await page.mouse.move(at.x, at.y);
  const tooltip = page.locator('#tooltip');
  await tooltip.waitFor({ state: 'visible', timeout: 5000 });
  const text = await tooltip.textContent();
  const s = doc.strips[k];
  const label = `strip ${k} (side ${s.side > 0 ? '+1' : '-1'}, between curve ${s.inner} and ${s.outer === null ? 'the boundary' : `curve ${s.outer}`})`;
  assert.ok(text.startsWith(label), `tooltip "${text}" does not name ${label}`);
  assert.ok(text.includes(`usage ${s.usage.toFixed(4)}`) && text.includes(`length ${s.inner_length.toFixed(4)}`), `tooltip "${text}"`);
  await page.screenshot({ path: path.join(dir, 'view-hover.png') });

  // The other colourings: by usage, and by local width with the widest spots marked.
  await page.click('input[name=colour][value=usage]');
  await page.screenshot({ path: path.join(dir, 'view-usage.png') });
  await page.click('input[name=colour][value=width]');
  const width = await shot(page, path.join(dir, 'view-width.png'));
  const worst = await page.evaluate(() => window.ssView.worstSpots);
  const widest = Math.max(...doc.strips.flatMap((t) => t.width_profile.map(([, w]) => w))) / doc.parameters.width;
  // The page reads the file's numbers to nine significant digits (docs/serve_api.md).
  assert.ok(Math.abs(worst[0].ratio - widest) < 1e-8, `the first marked spot (w/δ ${worst[0].ratio}) is the widest sample of the file (${widest})`);
  assert.ok(countColour(width, WORST) > 0, 'the widest spots are marked on the canvas');
  await page.click('[data-layer="edges"]');
  await page.screenshot({ path: path.join(dir, 'view-edges.png') });

  assert.deepEqual(errors, [], 'console errors');
  console.log(`screenshots in ${dir}`);
} finally {
  await browser.close();
}
