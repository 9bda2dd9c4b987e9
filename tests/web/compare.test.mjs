// The web viewer's "Compare with" (web/compare.js -> Viewer::openCompare): a second file of
// the same chain splits the canvas, A left and B right, on one clock and one camera; diff:Q
// colours A by A - B as `stripview render --compare B --color-by diff:Q` does (the same
// threshold as viewer.test.mjs's native comparison); the plots panel shows A, B and A - B as
// `stripview history/map A --compare B` compute them. Run by scripts/test-web.sh in chromium.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import {
  compare, decodePng, encodePng, engine, foregroundPixels, info, nativeBin, openViewer, outDir, screenshot,
  startBrowser, waitFor, webgl,
} from './support.mjs';

const W = 480, H = 300;
const kCanvas = `canvas=${W}x${H}&links=50&across=2`;
let browser, a, b;

const save = (name, png) => writeFileSync(join(outDir, name), encodePng(png));
const set = (page, k, v) => page.evaluate(([key, value]) => window.stripview.set(key, value), [k, v]);
const sameContext = webgl === 2 ? {} : { MESA_GLES_VERSION_OVERRIDE: '2.0' };
const native = (args, env = {}) => execFileSync(nativeBin, args, { env: { ...process.env, ...env }, stdio: 'pipe' });
const settled = (j) => !j.waiting && j.scan.done && !j.dirty;
// A CSV's header and rows as numbers ('' as NaN).
function parseCsv(text) {
  const [header, ...rows] = text.trim().split('\n');
  return { header, rows: rows.map((r) => r.split(',').map((v) => (v === '' ? NaN : Number(v)))) };
}
const near = (v, w) => (Number.isNaN(w) ? Number.isNaN(v) : Math.abs(v - w) <= 1e-12 * Math.max(1, Math.abs(w)));

// Columns [x0, x0 + w) of a decoded PNG, as one.
function columns(png, x0, w) {
  const out = { width: w, height: png.height, data: Buffer.alloc(w * png.height * 4) };
  for (let y = 0; y < png.height; ++y) png.data.copy(out.data, y * w * 4, (y * png.width + x0) * 4, (y * png.width + x0 + w) * 4);
  return out;
}

async function compareWith(page, file) {
  const i = await info(page);
  await page.setInputFiles('#compare-file', file);
  const name = file.split('/').pop();
  return waitFor(page, (j) => j.compare === name && j.stats.frames > i.stats.frames && settled(j));
}

async function changed(page, k, v) {
  const i = await info(page);
  await set(page, k, v);
  return waitFor(page, (j) => j.stats.frames > i.stats.frames && settled(j));
}

before(async () => {
  mkdirSync(outDir, { recursive: true });
  assert.ok(existsSync(nativeBin), `native stripview missing at ${nativeBin} (set STRIPVIEW_BIN)`);
  a = join(outDir, 'compare-a.svr');
  b = join(outDir, 'compare-b.svr');
  const demo = ['demo', '--links', '50', '--across', '2', '--frames', '12', '--duration', '0.2'];
  native([...demo, '-o', a]);
  native([...demo, '--misalignment', '0.003', '-o', b]);
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
});

test('compare with: both views draw on one clock and one camera; A - B as render draws it', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: a });
  const half = W / 2;
  let i = await compareWith(page, a);  // A against itself: the halves are one picture
  assert.equal(i.compareLayout, 'side');
  assert.equal(await page.locator('#compare-source').textContent(), 'compared with compare-a.svr');
  const sides = async () => {
    const shot = await screenshot(page, W, H, { legend: false });
    return [columns(shot, 0, half), columns(shot, half, W - half), shot];
  };
  let [left, right, shot] = await sides();
  save('compare-side.png', shot);
  assert.ok(foregroundPixels(left) > 0.05 * half * H && foregroundPixels(right) > 0.05 * half * H);
  // One run, one camera, one time: one picture twice (up to a pixel or two of antialiasing at
  // the split: Firefox measured 1 of 72000 differing).
  const alike = (l, r) => compare(l, r, 2).differing <= 4;
  assert.ok(alike(left, right), 'one picture twice');
  // Time and camera move both.
  for (const [k, v] of [['time', '0.07'], ['view', 'top']]) {
    const before = left;
    await changed(page, k, v);
    [left, right] = await sides();
    assert.ok(compare(before, left, 24).differing > 100, `${k}=${v} changed the left view`);
    assert.ok(alike(left, right), `${k}=${v} moved both views alike`);
  }

  i = await compareWith(page, b);  // 3 mm of misalignment: B differs on the right
  [left, right] = await sides();
  assert.ok(compare(left, right, 24).differing > 20);

  await set(page, 'zoom', '100');  // one zoom, as given to render below
  await set(page, 'colorby', 'diff:stress');
  await changed(page, 'view', 'iso');  // fitted to both at this time, as render --compare fits
  i = await info(page);
  assert.equal(i.compareLayout, 'single');  // A alone, coloured by A - B
  assert.match(i.legend.title, /A - B/);
  const web = await screenshot(page, W, H, { legend: false });
  const file = join(outDir, 'compare-native.png');
  native(['render', a, '--compare', b, '--color-by', 'diff:stress', '-o', file, '--width', String(W), '--height',
          String(H), '--no-legend', '--time', '0.07', '--view', 'iso', '--zoom', '100'], sameContext);
  const ref = decodePng(readFileSync(file));
  const d = compare(ref, web, 24);
  save('compare-web.png', web);
  save('compare-native-vs-web.diff.png', d.diff);
  console.log(`compare diff:stress, native vs browser: ${d.differing} of ${W * H} pixels differ by > 24 ` +
              `(${(100 * d.fraction).toFixed(3)} %), mean channel difference ${d.mean.toFixed(3)}, max ${d.max}`);
  assert.ok(foregroundPixels(web) > 0.05 * W * H);
  assert.ok(d.fraction < 0.005, `${d.differing} pixels differ (diff: ${outDir}/compare-native-vs-web.diff.png)`);
  assert.ok(d.mean < 1.0, `mean channel difference ${d.mean}`);

  // Another chain cannot be compared: one message, the comparison as it was.
  const other = join(outDir, 'compare-other.svr');
  native(['demo', '--links', '60', '--across', '2', '--frames', '4', '-o', other]);
  await page.setInputFiles('#compare-file', other);
  await page.locator('#message.error').waitFor();
  assert.match(await page.locator('#message').textContent(), /not the same chain: plates: 100 in compare-a\.svr, 120 in/);
  assert.equal((await info(page)).compare, 'compare-b.svr');
  await page.locator('#compare-close').click();
  i = await waitFor(page, (j) => j.compare === '' && settled(j));
  assert.equal(i.colorBy, 'field:stress');
  assert.deepEqual(page.problems.filter((p) => !/not the same chain/.test(p)), []);
  await page.close();
});

test('comparing, the plots show A, B and A - B as stripview history and map --compare B do', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: a });
  await compareWith(page, b);
  const plate = 37;
  await set(page, 'pick', String(plate));
  await page.waitForFunction(() => window.stripview.plots.done() && /A - B/.test(window.stripview.plots.csv()));
  assert.deepEqual(await page.evaluate(() => window.stripview.plots.curves()), [2, 1], 'A and B, then A - B');
  // The CSV download: `stripview history A --compare B`'s columns and numbers.
  const wantFile = join(outDir, 'compare-history.csv');
  native(['history', a, '--compare', b, '--plates', String(plate), '--quantity', 'strain', '-o', wantFile]);
  let got;
  if (engine === 'chromium') {
    const download = page.waitForEvent('download');
    await page.locator('#plots-csv').click();
    got = readFileSync(await (await download).path()).toString();
  } else {
    got = await page.evaluate(() => window.stripview.plots.csv());
  }
  const h = parseCsv(got), want = parseCsv(readFileSync(wantFile).toString());
  assert.equal(h.header, want.header);
  assert.equal(h.rows.length, want.rows.length);
  h.rows.forEach((row, r) => row.forEach((v, c) => assert.ok(near(v, want.rows[r][c]), `row ${r} column ${c}: ${v} vs ${want.rows[r][c]}`)));
  assert.ok(want.rows.some((row) => Math.abs(row[3]) > 0), 'B differs from A somewhere');
  // The chain map is A - B: a clicked cell's value is `stripview map A --compare B`'s.
  await page.waitForFunction(() => window.stripview.chainMap.done() && /A - B/.test(window.stripview.chainMap.info().title));
  const mapFile = join(outDir, 'compare-map.csv');
  native(['map', a, '--compare', b, '--quantity', 'strain', '--by', 'plate', '-o', mapFile]);
  const ref = parseCsv(readFileSync(mapFile).toString());
  const m = await page.evaluate(() => window.stripview.chainMap.info());
  assert.equal(m.rows, ref.rows.length);
  assert.ok(Math.abs(m.min + m.max) < 1e-12 * Math.abs(m.max), `the colours centred at zero: ${m.min} .. ${m.max}`);
  const [row, column] = [7, 12];
  const [x, y] = await page.evaluate(([r, c]) => window.stripview.chainMap.cellCenter(r, c), [row, column]);
  const box = await page.locator('#chain-map').boundingBox();
  await page.mouse.click(box.x + x, box.y + y);
  const i = await waitFor(page, (k) => k.picked !== null && k.picked.plate === column);
  assert.equal(i.time, ref.rows[row][0]);
  const value = await page.evaluate(([r, c]) => window.stripview.module().ccall('sv_map_value', 'number',
    ['number', 'number'], [r, c]), [row, column]);
  assert.ok(near(value, ref.rows[row][column + 1]), `cell ${row}, ${column}: ${value} vs ${ref.rows[row][column + 1]}`);
  // Compare closed: A alone again.
  await page.locator('#compare-close').click();
  await page.waitForFunction(() => window.stripview.plots.done() && window.stripview.chainMap.done() &&
    !/A - B/.test(window.stripview.plots.csv() + window.stripview.chainMap.info().title));
  assert.equal(parseCsv(await page.evaluate(() => window.stripview.plots.csv())).header, `time [s],plate ${column} strain`);
  assert.deepEqual(page.problems, []);
  await page.close();
});
