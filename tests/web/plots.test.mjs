// Browser tests of the analysis panel under the view (web/plots.js, web/chain-map.js): time
// histories drawn with uPlot for the picked plates, the time cursor linked both ways, the CSV
// download, the chain map with its click and "Go to worst plate", and envelope colouring
// against `stripview render`. Every number is checked against the native stripview (history,
// map, info, render), not through the page's code. Chromium by default; STRIPVIEW_BROWSER=
// firefox runs all but the download (engines.mjs has no download event for it).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import {
  compare, decodePng, encodePng, engine, foregroundPixels, info, nativeBin, openViewer, outDir, screenshot,
  startBrowser, waitFor, webgl,
} from './support.mjs';

const W = 480, H = 300;
const kCanvas = `canvas=${W}x${H}&links=50&across=2`;  // the small demo until the file opens
let browser, small;
const native = (args, env = {}) => execFileSync(nativeBin, args, { env: { ...process.env, ...env }, stdio: 'pipe' }).toString();
const sameContext = webgl === 2 ? {} : { MESA_GLES_VERSION_OVERRIDE: '2.0' };

before(async () => {
  mkdirSync(outDir, { recursive: true });
  small = join(outDir, 'plots-small.svr');
  native(['demo', '-o', small, '--links', '50', '--across', '2', '--frames', '12', '--duration', '0.2']);
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
});

const plotsDone = (page) => page.waitForFunction(() => window.stripview.plots.done());
const mapDone = (page) => page.waitForFunction(() => window.stripview.chainMap.done());


// The CSV rows as numbers ('' as NaN), the header apart.
function parseCsv(text) {
  const [header, ...rows] = text.trim().split('\n');
  return { header, rows: rows.map((r) => r.split(',').map((v) => (v === '' ? NaN : Number(v)))) };
}
function assertSameCsv(got, want) {
  const a = parseCsv(got), b = parseCsv(want);
  assert.equal(a.header, b.header);
  assert.equal(a.rows.length, b.rows.length);
  a.rows.forEach((row, r) => row.forEach((v, c) => {
    const w = b.rows[r][c];
    assert.ok(Number.isNaN(v) ? Number.isNaN(w) : Math.abs(v - w) <= 1e-12 * Math.max(1, Math.abs(w)),
              `row ${r} column ${c}: ${v} vs ${w}`);
  }));
}

// Pixels of `png` within 40 (sum over channels) of the colour #rrggbb.
function colourPixels(png, hex) {
  const c = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4)
    if (Math.abs(png.data[i] - c[0]) + Math.abs(png.data[i + 1] - c[1]) + Math.abs(png.data[i + 2] - c[2]) < 40) ++n;
  return n;
}
// The mean x of the magenta time line in a screenshot of a chart (NaN when none).
function cursorX(png) {
  let sum = 0, n = 0;
  for (let y = 0; y < png.height; ++y)
    for (let x = 0; x < png.width; ++x) {
      const i = 4 * (y * png.width + x);
      if (png.data[i] > 230 && png.data[i + 1] < 30 && png.data[i + 2] > 230) sum += x, ++n;
    }
  return n > 10 ? sum / n : NaN;
}
// `n` spots of the view (CSS pixels) each well inside a different plate (the same plate a
// pixel around: mouse events come in whole pixels), found with the viewer's pick; none is
// left picked.
async function plateSpots(page, n) {
  const shot = await screenshot(page, W, H, { legend: false });
  const bg = shot.data.slice(0, 3);
  const fg = (x, y) => {
    const o = 4 * (y * W + x);
    return Math.abs(shot.data[o] - bg[0]) + Math.abs(shot.data[o + 1] - bg[1]) + Math.abs(shot.data[o + 2] - bg[2]) > 60;
  };
  const inside = [];
  for (let y = 4; y < H - 4; y += 3)
    for (let x = 4; x < W - 4; x += 3) {
      let ok = true;
      for (let dy = -3; dy <= 3 && ok; ++dy) for (let dx = -3; dx <= 3 && ok; ++dx) ok = fg(x + dx, y + dy);
      if (ok) inside.push([x, y]);
    }
  const pickAt = (u, v) => page.evaluate(([p, q]) => window.stripview.pick(p, q), [u, v]);
  const found = [];
  const step = Math.max(1, Math.floor(inside.length / 60));
  for (let k = 0; k < inside.length && found.length < n; k += step) {
    const [x, y] = inside[k];
    const plate = await pickAt(x + 0.5, y + 0.5);
    if (plate < 0 || found.some((f) => f.plate === plate)) continue;
    let same = true;
    for (const dy of [-1, 0, 1]) for (const dx of [-1, 0, 1]) if (same && (dx || dy)) same = (await pickAt(x + dx + 0.5, y + dy + 0.5)) === plate;
    if (same) found.push({ x: x + 0.5, y: y + 0.5, plate });
  }
  await pickAt(1, 1);  // the background: nothing picked
  assert.equal(found.length, n, `${found.length} plate spots of ${n}`);
  return found;
}
const chartShot = async (page) => decodePng(await page.locator('#plots canvas').first().screenshot());

test('two picked plates draw two curves per quantity; the CSV download is what stripview history writes', async () => {
  const page = await openViewer(browser, { query: kCanvas, hash: 'pulleys=off&pins=0', file: small });
  const [a, b] = await plateSpots(page, 2);
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + a.x, box.y + a.y);
  await waitFor(page, (i) => i.picked !== null && i.picked.plate === a.plate);
  assert.deepEqual(await page.evaluate(() => window.stripview.plots.plates()), [a.plate]);
  // shift-click adds a plate (the view's shift-drag still pans).
  await page.keyboard.down('Shift');
  await page.mouse.click(box.x + b.x, box.y + b.y);
  await page.keyboard.up('Shift');
  const plates = await page.evaluate(() => window.stripview.plots.plates());
  assert.equal(plates.length, 2, `plates ${plates}`);
  assert.deepEqual(plates, [a.plate, b.plate]);
  await plotsDone(page);
  // The strain axis's labels tell its ticks apart (steps of 0.0005 need four decimals):
  // distinct, evenly spaced when read back.
  for (const labels of await page.evaluate(() => window.stripview.plots.tickLabels())) {
    assert.ok(labels.length >= 2, `tick labels ${labels}`);
    assert.equal(new Set(labels).size, labels.length, `tick labels ${labels}`);
    const v = labels.map(Number), step = v[1] - v[0];
    assert.ok(v.every((x, k) => Number.isFinite(x) && Math.abs(x - v[0] - k * step) <= 1e-9 * Math.abs(step) * labels.length),
              `tick labels ${labels}`);
  }
  // A second quantity, ticked in the panel: one chart each, a curve per plate in each.
  await page.locator('#plots-quantities input[value="field:stress"]').check();
  await plotsDone(page);
  assert.deepEqual(await page.evaluate(() => window.stripview.plots.curves()), [2, 2]);
  const shot = await chartShot(page);
  writeFileSync(join(outDir, 'plots-chart.png'), encodePng(shot));
  for (const colour of ['#e69f00', '#56b4e9'])  // the first two curves' colours (Okabe-Ito), drawn
    assert.ok(colourPixels(shot, colour) > 30, `${colour}: ${colourPixels(shot, colour)} pixels`);
  const want = join(outDir, 'plots-history.csv');
  const quantities = await page.evaluate(() => window.stripview.plots.quantities());
  assert.deepEqual([...quantities].sort(), ['field:stress', 'strain']);
  native(['history', small, '--plates', plates.join(','), '--quantity', quantities.join(','), '-o', want]);
  let got;
  if (engine === 'chromium') {
    const download = page.waitForEvent('download');
    await page.locator('#plots-csv').click();
    const d = await download;
    assert.match(d.suggestedFilename(), /\.csv$/);
    got = readFileSync(await d.path()).toString();
  } else {
    got = await page.evaluate(() => window.stripview.plots.csv());
  }
  assertSameCsv(got, readFileSync(want).toString());
  // The selection is the viewer core's (sv_info): a shift-click on a plate in it takes that
  // plate away, the last one left is the pick; a shift-drag pans and leaves it.
  assert.deepEqual((await info(page)).selection, [a.plate, b.plate]);
  await page.keyboard.down('Shift');
  await page.mouse.click(box.x + b.x, box.y + b.y);
  const j = await waitFor(page, (i) => i.selection.length === 1);
  assert.deepEqual(j.selection, [a.plate]);
  assert.equal(j.picked.plate, a.plate);
  assert.deepEqual(await page.evaluate(() => window.stripview.plots.plates()), [a.plate]);
  const cam = new URLSearchParams(await page.evaluate(() => window.stripview.state())).get('cam');
  await page.mouse.move(box.x + 20, box.y + 20);
  await page.mouse.down();
  await page.mouse.move(box.x + 60, box.y + 40, { steps: 4 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  assert.notEqual(new URLSearchParams(await page.evaluate(() => window.stripview.state())).get('cam'), cam, 'shift-drag pans');
  assert.deepEqual((await info(page)).selection, [a.plate]);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// A picked pin's contact force over time (issue 32, item 5): a click on a pin of a run whose
// bodies carry a field shows its field's history, the numbers `history --body-field`'s.
test('a clicked pin shows its contact force over time, as stripview history --body-field', async () => {
  const pins = join(outDir, 'plots-pins.svr');
  native(['demo', '-o', pins, '--links', '50', '--across', '2', '--frames', '12', '--duration', '0.2', '--pin-forces']);
  const page = await openViewer(browser, { query: kCanvas, hash: 'pulleys=off&field=0&bodyfield=1&view=top', file: pins });
  // The pins are the only colourful pixels (grey plates, no sheaves): a spot inside one.
  const shot = await screenshot(page, W, H, { legend: false });
  const colourful = (x, y) => {
    const o = 4 * (y * W + x), c = [shot.data[o], shot.data[o + 1], shot.data[o + 2]];
    return Math.max(...c) - Math.min(...c) > 40;
  };
  const box = await page.locator('#canvas').boundingBox();
  let body = null;
  for (let y = 3; y < H - 3 && body === null; y += 2)
    for (let x = 3; x < W - 3 && body === null; x += 2) {
      if (!colourful(x, y) || !colourful(x - 1, y) || !colourful(x + 1, y) || !colourful(x, y - 1) || !colourful(x, y + 1)) continue;
      await page.mouse.click(box.x + x + 0.5, box.y + y + 0.5);
      const i = await info(page);
      if (i.pickedBody && i.pickedBody.kind === 'pin') body = i.pickedBody.body;
    }
  assert.notEqual(body, null, 'a pin clicked');
  await page.waitForFunction((b) => window.stripview.plots.bodies().join() === String(b), body);
  await plotsDone(page);
  assert.deepEqual(await page.evaluate(() => window.stripview.plots.curves()), [1]);
  const want = join(outDir, 'plots-pin-history.csv');
  native(['history', pins, '--body-field', '--bodies', String(body), '-o', want]);
  assertSameCsv(await page.evaluate(() => window.stripview.plots.csv()), readFileSync(want).toString());
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('playing moves the time cursor in the plots; a press in a plot sets the time', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: small });
  await page.evaluate(() => window.stripview.set('pick', 12));
  // Loop off: playback stops at the end, so the time cannot wrap back to the start between
  // the wait below and the pause (CI saw t 0.00013 s after a wait for 30 % of the run).
  await page.evaluate(() => window.stripview.set('loop', '0'));
  await plotsDone(page);
  const i0 = await info(page);
  const x0 = cursorX(await chartShot(page));
  assert.ok(Number.isFinite(x0), 'the time line is drawn');
  await page.evaluate(() => window.stripview.command('play'));
  await waitFor(page, (i) => i.time > i0.t0 + 0.3 * (i0.t1 - i0.t0));
  await page.evaluate(() => window.stripview.command('pause'));
  const i1 = await info(page);
  // The chart redraws on the page's next sync: under load that can take a while.
  let x1 = NaN;
  for (let tries = 0; tries < 50 && !(x1 > x0 + 20); ++tries) {
    await page.waitForTimeout(100);
    x1 = cursorX(await chartShot(page));
  }
  assert.ok(x1 > x0 + 20, `the line moved from x ${x0} to ${x1} (t ${i0.time} -> ${i1.time})`);
  // A press at three quarters of the plot area's width: the time three quarters into the run.
  const over = await page.locator('#plots .u-over').first().boundingBox();
  await page.mouse.click(over.x + 0.75 * over.width, over.y + over.height / 2);
  const i2 = await info(page);
  const want = i0.t0 + 0.75 * (i0.t1 - i0.t0), pixel = (i0.t1 - i0.t0) / over.width;
  assert.ok(Math.abs(i2.time - want) < 2 * pixel, `time ${i2.time}, expected ${want} +- ${2 * pixel}`);
  assert.equal(i2.playing, false);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a click in the chain map sets the time and picks the plate; go to worst plate', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: small });
  await mapDone(page);
  const m = await page.evaluate(() => window.stripview.chainMap.info());
  assert.equal(m.by, 'plate');
  assert.equal(m.columns, 100);
  assert.equal(m.rows, 12);
  // The map's numbers are `stripview map`'s.
  const csvFile = join(outDir, 'plots-map.csv');
  native(['map', small, '--quantity', 'strain', '--by', 'plate', '-o', csvFile]);
  const ref = parseCsv(readFileSync(csvFile).toString());
  const [row, column] = [7, 37];
  const value = await page.evaluate(([r, c]) => window.stripview.module().ccall('sv_map_value', 'number',
    ['number', 'number'], [r, c]), [row, column]);
  assert.ok(Math.abs(value - ref.rows[row][column + 1]) <= 1e-12 * Math.abs(ref.rows[row][column + 1]));
  // The cell's centre from the cells' area (as `stripview map` lays them out).
  const a = m.area, box = await page.locator('#chain-map').boundingBox();
  const x = a.x0 + ((column + 0.5) / m.columns) * (a.x1 - a.x0), y = a.y0 + ((row + 0.5) / m.rows) * (a.y1 - a.y0);
  await page.mouse.move(box.x + x, box.y + y);
  assert.match(await page.locator('#map-readout').textContent(), new RegExp(`^plate ${column} · t = `));
  await page.mouse.click(box.x + x, box.y + y);
  const i = await waitFor(page, (k) => k.picked !== null);
  assert.equal(i.picked.plate, column);
  assert.equal(i.time, ref.rows[row][0]);
  assert.deepEqual(await page.evaluate(() => window.stripview.plots.plates()), [column], 'the plots follow the pick');
  // Go to worst plate: `stripview info`'s worst strain.
  const worst = native(['info', small]).match(/worst strain: plate (\d+), \S+ at t = (\S+) s \(frame (\d+)\)/);
  assert.ok(worst);
  await page.locator('#worst').click();
  const j = await waitFor(page, (k) => k.picked && k.picked.plate === Number(worst[1]));
  assert.ok(Math.abs(j.time - Number(worst[2])) < 1e-5, `time ${j.time} vs ${worst[2]}`);
  assert.equal(j.frame, Number(worst[3]));
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('colouring by max:strain matches stripview render --color-by max:strain', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: small });
  const values = await page.evaluate(() => [...document.querySelectorAll('#colorby option')].map((o) => o.value));
  assert.ok(values.includes('max:strain'), `max:strain in ${values}`);
  await page.selectOption('#colorby', 'max:strain');
  await set(page, 'time', '0.07');
  await waitFor(page, (k) => k.scan.done && k.legend && k.legend.title === 'max strain');
  await page.evaluate(() => window.stripview.set('view', 'iso'));
  await waitFor(page, (k) => !k.dirty && k.scan.done);
  const web = await screenshot(page, W, H, { legend: false });
  const file = join(outDir, 'native-max-strain.png');
  native(['render', small, '-o', file, '--width', String(W), '--height', String(H), '--no-legend', '--time', '0.07',
          '--view', 'iso', '--color-by', 'max:strain'], sameContext);
  const d = compare(decodePng(readFileSync(file)), web, 24);
  writeFileSync(join(outDir, 'web-max-strain.png'), encodePng(web));
  writeFileSync(join(outDir, 'native-vs-web-max-strain.diff.png'), encodePng(d.diff));
  console.log(`max:strain native vs browser: ${d.differing} of ${W * H} pixels differ by > 24, mean ${d.mean.toFixed(3)}`);
  assert.ok(foregroundPixels(web) > 0.05 * W * H);
  assert.ok(d.fraction < 0.005, `${d.differing} pixels differ`);
  assert.ok(d.mean < 1.0, `mean channel difference ${d.mean}`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

const set = (page, k, v) => page.evaluate(([key, value]) => window.stripview.set(key, value), [k, v]);
