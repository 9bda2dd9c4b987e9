// Browser tests of the web viewer (build-web/site) in Debian's headless chromium, where the
// shaders meet a strict GLSL ES 1.00 compiler (ANGLE): a compile error shows as a console
// error and fails the first test. Run by scripts/test-web.sh (node --test) in chromium with
// WebGL 1 and 2 and in firefox-esr (STRIPVIEW_BROWSER, STRIPVIEW_WEBGL: support.mjs).
//
// Needs: the emscripten build in build-web/site, and the native stripview (STRIPVIEW_BIN,
// default build/stripview) for the reference render and the test files.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { PNG } from 'pngjs';

import {
  compare, decodePng, encodePng, foregroundPixels, info, nativeBin, openViewer, outDir, screenshot,
  engine, startBrowser, waitFor, webgl,
} from './support.mjs';

// SwiftShader draws the 1000-plate demo (1.8 M vertices) in seconds on a small CI machine,
// so only the first test uses it; the others show a 100-plate demo (?links=50&across=2) or
// open a 100-plate file made by `stripview demo`.
const W = 480, H = 300;
const kFull = `canvas=${W}x${H}`;
const kCanvas = `${kFull}&links=50&across=2`;
let browser, small;

const save = (name, png) => writeFileSync(join(outDir, name), encodePng(png));
const state = (page) => page.evaluate(() => window.stripview.state());
const set = (page, k, v) => page.evaluate(([key, value]) => window.stripview.set(key, value), [k, v]);
const command = (page, c) => page.evaluate((name) => window.stripview.command(name), c);
// Until the camera in the view state differs from `from` (a wheel's event may land after
// mouse.wheel returns: Firefox sends it through its parent process).
const cameraMoved = (page, from) =>
  page.waitForFunction((c) => new URLSearchParams(window.stripview.state()).get('cam') !== c, from);
// Until the URL holds the state drawn: the page updates it at most 4 times a second, and its
// first state, camera and all, is there from the start.
const urlHoldsState = (page) =>
  page.waitForFunction(() => /cam=/.test(location.hash) &&
                             decodeURIComponent(location.hash.slice(1)) === window.stripview.state());
// The native context whose screenshots antialias as this page's do: ES 2 (supersampling) for
// WebGL 1, Mesa's default ES 3 (MSAA) for WebGL 2.
const sameContext = webgl === 2 ? {} : { MESA_GLES_VERSION_OVERRIDE: '2.0' };
const native = (args, env = {}) => execFileSync(nativeBin, args, { env: { ...process.env, ...env }, stdio: 'pipe' });

// Waits until the viewer has drawn `n` more frames than in `i` and nothing is pending.
// Until the viewer has drawn n more frames with nothing left pending, or, when nothing was
// pending as `i` was taken, until it stays idle for half a second: it redraws only on change,
// so a frame nothing asks for never comes (waiting for one raced the range scan's last redraw).
async function redrawn(page, i, n = 1) {
  let calm = 0;
  return waitFor(page, (j) => {
    const settled = !j.waiting && j.scan.done && !j.dirty;
    if (settled && j.stats.frames >= i.stats.frames + n) return true;
    calm = settled && !i.dirty ? calm + 1 : 0;
    return calm >= 10;
  });
}

async function canvasPixels(page) {
  return decodePng(await page.locator('#canvas').screenshot());
}

before(async () => {
  mkdirSync(outDir, { recursive: true });
  assert.ok(existsSync(nativeBin), `native stripview missing at ${nativeBin} (set STRIPVIEW_BIN)`);
  small = join(outDir, 'small.svr');
  native(['demo', '-o', small, '--links', '50', '--across', '2', '--frames', '12', '--duration', '0.2']);
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
});

test('opens on the demo chain with no console errors and draws it', async () => {
  const page = await openViewer(browser, { query: kFull });
  const i = await info(page);
  assert.equal(i.plates, 1000);
  assert.equal(i.frames, 120);
  assert.equal(i.width, W);
  assert.equal(i.height, H);
  assert.ok(i.stats.drawCalls > 0 && i.stats.strips >= 1000, JSON.stringify(i.stats));
  assert.match(i.context, webgl === 2 ? /WebGL 2\.0/ : /WebGL 1\.0/);
  // Software GL (SwiftShader, llvmpipe): meshes replicated per slot (viewer.hpp, instancing).
  assert.equal(i.instanced, false, 'replicated meshes on software GL');
  // What the page shows: the canvas as composited, not blank.
  const shown = await canvasPixels(page);
  save('canvas.png', shown);
  const fg = foregroundPixels(shown);
  assert.ok(fg > 0.05 * W * H, `only ${fg} pixels differ from the background`);
  assert.equal(await page.locator('#legend').isVisible(), true);
  assert.equal(await page.locator('#legend-title').textContent(), 'stress [MPa]');
  assert.match(await page.locator('#status').textContent(), /^1000 plates · \d+ draw calls · \d+\.\d fps · \d+\.\d ms CPU · /);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('matches the native render of the same view', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: small });
  await set(page, 'time', '0.07');  // between frames: interpolated states
  await waitFor(page, (k) => k.scan.done);  // the run's range and auto zoom (both defaults)
  const i = await info(page);
  assert.match(i.context, webgl === 2 ? /WebGL 2\.0/ : /WebGL 1\.0/, 'the WebGL version asked');
  await set(page, 'view', 'iso');  // fit at this time, as `stripview render` does
  await redrawn(page, i);
  const web = await screenshot(page, W, H, { legend: false });
  // The same antialiasing: an ES 2 context supersamples, as WebGL 1 does (no MSAA
  // renderbuffers); WebGL 2, like Mesa's default ES 3 context, has MSAA.
  const file = join(outDir, 'native.png');
  native(['render', small, '-o', file, '--width', String(W), '--height', String(H), '--no-legend',
          '--time', '0.07', '--view', 'iso'], sameContext);
  const ref = decodePng(readFileSync(file));
  const d = compare(ref, web, 24);
  save('web.png', web);
  save('native-vs-web.diff.png', d.diff);
  console.log(`native vs browser: ${d.differing} of ${W * H} pixels differ by > 24 (${(100 * d.fraction).toFixed(3)} %),` +
              ` mean channel difference ${d.mean.toFixed(3)}, max ${d.max}`);
  assert.ok(foregroundPixels(web) > 0.05 * W * H);
  assert.ok(d.fraction < 0.005, `${d.differing} pixels differ (diff: ${outDir}/native-vs-web.diff.png)`);
  assert.ok(d.mean < 1.0, `mean channel difference ${d.mean}`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The camera fit leaves the HTML legend's box free (sv_reserve, viewer/picture_layout.hpp):
// in a small canvas, where the box takes a good part of it, no pixel of the model lies under it.
// Chromium only: under Firefox (puppeteer, BiDi, windowed in xvfb) the page's viewport does not
// follow a resize here, so the canvas never reaches the size the check needs (to do).
test('the fit leaves the HTML legend box free', { skip: engine === 'firefox' && 'no viewport resize under firefox here' }, async () => {
  const page = await openViewer(browser, { query: 'links=50&across=2', file: small });
  await page.setViewportSize({ width: 900, height: 560 });  // the canvas fills the view, the legend over it
  await waitFor(page, (k) => k.scan.done && k.height > 200 && !k.dirty);
  await set(page, 'view', 'top');  // fitted again beside the box
  await redrawn(page, await info(page));
  const [w, h] = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
  const box = await page.evaluate(() => {
    const c = document.getElementById('canvas'), l = document.getElementById('legend');
    const a = c.getBoundingClientRect(), b = l.getBoundingClientRect();
    const kx = c.width / a.width, ky = c.height / a.height;
    return [b.left - a.left, b.top - a.top, b.right - a.left, b.bottom - a.top]
      .map((v, i) => Math.round(v * (i % 2 ? ky : kx)));
  });
  assert.ok(box[0] >= 0 && box[2] <= w && box[3] <= h && box[2] - box[0] > w / 5, `the legend's box ${box} in ${w}x${h}`);
  // The canvas as shown (a Save PNG has the layout of native render, not the canvas's), with
  // the HTML legend made invisible (its box, and so the fit, unchanged), cut to w x h.
  await page.evaluate(() => { document.getElementById('legend').style.visibility = 'hidden'; });
  const seen = await canvasPixels(page);
  const shot = new PNG({ width: w, height: h });
  for (let y = 0; y < h; ++y) seen.data.copy(shot.data, y * w * 4, y * seen.width * 4, (y * seen.width + w) * 4);
  save('legend-room.png', shot);
  let under = 0, model = 0;
  for (let y = 0; y < h; ++y)
    for (let x = 0; x < w; ++x) {
      const i = 4 * (y * w + x);
      const fg = shot.data[i] < 250 || shot.data[i + 1] < 250 || shot.data[i + 2] < 250;
      model += fg;
      if (fg && x >= box[0] && x < box[2] && y >= box[1] && y < box[3]) ++under;
    }
  assert.ok(model > 0.05 * w * h, `${model} model pixels`);
  assert.equal(under, 0, `${under} model pixels under the legend's box ${box} (${outDir}/legend-room.png)`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The page's Save PNG burns the legend and the text into the picture: its camera is the one
// native `render` fits for them at the picture's size (viewer/picture_layout.hpp), not the
// canvas's beside the HTML legend, so no legend or text pixel lies on the model (the mask:
// the same save without the legend, the camera kept: legend 'room'), as
// tests/gl/test_picture_layout.cpp checks natively; and the save is render's picture of the
// same state. Chromium only, as above.
test('Save PNG fits the model beside the burnt-in legend, as render does', { skip: engine === 'firefox' && 'no viewport resize under firefox here' }, async () => {
  const page = await openViewer(browser, { query: 'links=50&across=2', file: small });
  await page.setViewportSize({ width: 900, height: 560 });  // the HTML legend over the canvas
  await waitFor(page, (k) => k.scan.done && k.height > 200 && !k.dirty);
  for (const [view, w, h] of [['top', 640, 360], ['iso', 320, 180]]) {
    await set(page, 'view', view);
    await redrawn(page, await info(page));
    const a = await screenshot(page, w, h, { legend: true });
    const b = await screenshot(page, w, h, { legend: 'room' });
    let overlay = 0, model = 0, onModel = 0;
    for (let i = 0; i < a.data.length; i += 4) {
      const fg = b.data[i] < 250 || b.data[i + 1] < 250 || b.data[i + 2] < 250;
      const over = [0, 1, 2].some((c) => Math.abs(a.data[i + c] - b.data[i + c]) > 2);
      model += fg;
      overlay += over;
      onModel += fg && over;
    }
    save(`save-png-${view}-${w}x${h}.png`, a);
    assert.ok(model > 0.02 * w * h && overlay > 0.01 * w * h, `${view} ${w}x${h}: ${model} model, ${overlay} overlay pixels`);
    assert.equal(onModel, 0, `${view} ${w}x${h}: ${onModel} legend or text pixels on the model (${outDir}/save-png-${view}-${w}x${h}.png)`);
    if (view === 'top') {  // the same picture as native render of the same state and size
      const file = join(outDir, 'native-save-png.png');
      // Without the canvas's camera: render fits its own, as the save does.
      const fitted = (await state(page)).split('&').filter((kv) => !kv.startsWith('cam=')).join('&');
      native(['render', small, '--state', fitted, '-o', file, '--width', String(w), '--height', String(h)], sameContext);
      const d = compare(decodePng(readFileSync(file)), a, 24);
      save('native-vs-save-png.diff.png', d.diff);
      assert.ok(d.fraction < 0.005, `against native render: ${d.differing} pixels differ (native-vs-save-png.diff.png)`);
      // Without the legend: render --no-legend's fit, the HTML legend's box not kept either.
      native(['render', small, '--state', fitted, '--no-legend', '-o', file, '--width', String(w), '--height', String(h)], sameContext);
      const plain = compare(decodePng(readFileSync(file)), await screenshot(page, w, h, { legend: false }), 24);
      assert.ok(plain.fraction < 0.005, `against native render --no-legend: ${plain.differing} pixels differ`);
    }
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

// On a software rasterizer (SwiftShader here; llvmpipe under Firefox) the page makes the
// canvas without multisampling and the viewer antialiases the picture at rest itself
// (viewer/viewer.hpp, settings aa): what the page shows, paused, is native render's picture;
// while playing, frames are drawn at one sample.
test('on software WebGL the canvas at rest shows the native render', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: small });
  await set(page, 'time', '0.07');
  await set(page, 'view', 'iso');
  let i = await redrawn(page, await info(page));
  assert.match(i.antialias.mode, /^at rest \(software GL, /, 'this machine\'s WebGL is a software rasterizer');
  assert.equal(i.antialias.surfaceSamples, 0, 'the canvas has no multisampling of its own');
  assert.equal(i.antialias.last, true, 'the frame at rest is antialiased');
  assert.match(await page.locator('#status').textContent(), / · antialias: at rest \(software GL/);
  assert.match(i.lod.mode, /^auto \(1 px while moving: software GL\)$/);
  assert.equal(i.lod.coarse, false, 'the frame at rest is at the still tolerance');
  assert.match(await page.locator('#status').textContent(), / · level of detail: auto \(1 px while moving/);
  // The canvas's own pixels: the element's screenshot, whose fractional box (y 37.08 here)
  // takes one row more below, cut to the canvas's size from its top left.
  const shot = decodePng(await page.locator('#canvas').screenshot());
  assert.ok(shot.width >= W && shot.height >= H && shot.width <= W + 1 && shot.height <= H + 1, `${shot.width}x${shot.height}`);
  const shown = new PNG({ width: W, height: H });
  for (let y = 0; y < H; ++y) shot.data.copy(shown.data, y * W * 4, y * shot.width * 4, (y * shot.width + W) * 4);
  const file = join(outDir, 'native-rest.png');
  native(['render', small, '-o', file, '--width', String(W), '--height', String(H), '--no-legend',
          '--time', '0.07', '--view', 'iso'], sameContext);
  const d = compare(decodePng(readFileSync(file)), shown, 24);
  save('canvas-rest.png', shown);
  save('native-vs-canvas.diff.png', d.diff);
  console.log(`native vs canvas at rest: ${d.differing} of ${W * H} pixels differ by > 24 ` +
              `(${(100 * d.fraction).toFixed(3)} %), mean channel difference ${d.mean.toFixed(3)}, max ${d.max}`);
  assert.ok(foregroundPixels(shown) > 0.05 * W * H);
  assert.ok(d.fraction < 0.005, `${d.differing} pixels differ (diff: ${outDir}/native-vs-canvas.diff.png)`);
  assert.ok(d.mean < 1.0, `mean channel difference ${d.mean}`);
  // Playing: one sample a frame.
  await command(page, 'play');
  i = await waitFor(page, (j) => j.playing && j.stats.frames >= i.stats.frames + 2);
  assert.equal(i.antialias.last, false, 'a frame while playing is not antialiased');
  assert.equal(i.lod.coarse, true, 'a frame while playing is at the coarser tolerance');
  await command(page, 'pause');
  i = await redrawn(page, i);
  assert.equal(i.antialias.last, true, 'paused: the frame at rest again');
  assert.equal(i.lod.coarse, false);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('moving the zoom slider changes the image', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const before100 = await screenshot(page, W, H, { legend: false });
  const i = await info(page);
  await page.locator('#zoom').fill('3');  // 10^3
  const j = await redrawn(page, i);
  assert.equal(j.zoom, 1000);
  assert.match(await state(page), /(^|&)zoom=1000(&|$)/);
  assert.equal(await page.locator('#zoom-value').inputValue(), '1000');
  const at1000 = await screenshot(page, W, H, { legend: false });
  const d = compare(before100, at1000, 24);
  assert.ok(d.fraction > 0.01, `zoom 100 -> 1000 changed only ${d.differing} pixels`);
  // The typed value too.
  await page.locator('#zoom-value').fill('1');
  await page.locator('#zoom-value').press('Enter');
  await waitFor(page, (k) => k.zoom === 1);
  assert.equal(Number(await page.locator('#zoom').inputValue()), 0);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('opens .svr and .csv files through the file input; a bad file keeps the scene', async () => {
  const svr = join(outDir, 'input.svr'), csv = join(outDir, 'input.csv');
  native(['demo', '-o', svr, '--links', '50', '--across', '2', '--frames', '4']);
  native(['convert', svr, '-o', csv]);
  const bad = join(outDir, 'bad.svr');
  writeFileSync(bad, 'this is not a results file at all, not even close');
  const badCsv = join(outDir, 'bad.csv');
  writeFileSync(badCsv, 'frame_time,plate,type\n0,0,x\n');

  const page = await openViewer(browser, { query: kCanvas });
  await page.setInputFiles('#file', svr);
  let i = await waitFor(page, (j) => j.source === 'input.svr' && j.stats.frames > 0 && !j.waiting && j.scan.done);
  // A version 2 file: three plate fields, a pin pair per joint and four sheaves, drawn.
  assert.equal(i.bodies, 4 + 2 * 50);
  assert.deepEqual(i.fields, ['stress', 'stress_minus_z', 'tension']);
  assert.equal(i.stats.bodies, 4 + 2 * 50);
  assert.equal(i.plates, 100);
  assert.equal(i.frames, 4);
  assert.equal(await page.locator('#source').textContent(), 'input.svr');
  assert.equal(await page.locator('#message').isVisible(), false);
  // Frames come from File slices; step through all of them.
  for (const c of ['next', 'next', 'last', 'prev', 'first']) {
    const k = await info(page);
    await command(page, c);
    await redrawn(page, k);
  }
  const drawn = await screenshot(page, W, H, { legend: false });
  assert.ok(foregroundPixels(drawn) > 0.02 * W * H);

  await page.setInputFiles('#file', bad);
  await page.locator('#message.error').waitFor();
  const text = await page.locator('#message').textContent();
  assert.match(text, /bad\.svr/);
  assert.match(text, /not a stripview results file/);
  assert.match(text, /still showing the previous results/);
  i = await info(page);
  assert.equal(i.source, 'input.svr');
  assert.equal(i.plates, 100);
  const after = await screenshot(page, W, H, { legend: false });
  assert.equal(compare(drawn, after, 0).differing, 0, 'the previous scene is still drawn');

  await page.setInputFiles('#file', csv);
  i = await waitFor(page, (j) => j.source === 'input.csv' && !j.waiting && j.scan.done);
  assert.equal(i.plates, 100);
  assert.equal(i.frames, 4);
  const fromCsv = await screenshot(page, W, H, { legend: false });
  assert.equal(compare(drawn, fromCsv, 2).differing, 0, 'the CSV form draws the same chain');

  await page.setInputFiles('#file', badCsv);
  // "Opening bad.csv …" comes first, as soon as the file is chosen: wait for the error itself.
  await page.locator('#message.error').waitFor();
  assert.match(await page.locator('#message').textContent(), /bad\.csv: line \d+/);
  assert.equal((await info(page)).source, 'input.csv');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the pins and pulleys controls set the view and change the picture', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const cut = await screenshot(page, W, H, { legend: false });
  await page.selectOption('#pulleys', 'off');
  await waitFor(page, (j) => !j.dirty && j.stats.bodies === 2 * 50);
  assert.match(await page.evaluate(() => window.stripview.state()), /pulleys=off/);
  const off = await screenshot(page, W, H, { legend: false });
  assert.ok(compare(cut, off, 24).differing > 500, 'the sheaves are gone');
  await page.locator('#pins').uncheck();
  await waitFor(page, (j) => !j.dirty && j.stats.bodies === 0);
  assert.match(await page.evaluate(() => window.stripview.state()), /pins=0/);
  await page.selectOption('#pulleys', 'opaque');
  await waitFor(page, (j) => !j.dirty && j.stats.bodies === 4);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the colour menu offers the fields and the kinematic quantities; auto zoom is the default', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const first = await info(page);
  assert.equal(first.colorBy, 'field:stress');
  assert.match(await page.evaluate(() => window.stripview.state()), /(^|&)zoom=auto(&|$)/);
  assert.ok(await page.locator('#zoom-auto').isChecked());
  assert.ok(first.zoom > 1 && first.zoom !== 100, `auto zoom ${first.zoom}`);
  const values = await page.evaluate(() => [...document.querySelectorAll('#colorby option')].map((o) => o.value));
  for (const v of ['field:stress', 'field:tension', 'strain', 'twist', 'twist_rate', 'curvature', 'slope'])
    assert.ok(values.includes(v), `${v} in ${values}`);
  const stress = await screenshot(page, W, H, { legend: false });
  await page.selectOption('#colorby', 'curvature');
  const j = await waitFor(page, (k) => !k.dirty && k.scan.done && k.legend && k.legend.title === 'curvature [1/m]');
  assert.equal(j.colorBy, 'curvature');
  assert.ok(j.legend.min < 0 && j.legend.max > 0, `curvature range ${j.legend.min}..${j.legend.max}`);
  assert.match(await page.evaluate(() => window.stripview.state()), /colorby=curvature/);
  assert.ok(compare(stress, await screenshot(page, W, H, { legend: false }), 24).differing > 500, 'the colours changed');
  // Unticking auto keeps the factor typed; ticking it again brings the run's factor back.
  await page.locator('#zoom-value').fill('250');
  await page.locator('#zoom-value').press('Enter');
  await waitFor(page, (k) => k.zoom === 250 && !k.autoZoom);
  assert.ok(!(await page.locator('#zoom-auto').isChecked()));
  await page.locator('#zoom-auto').check();
  await waitFor(page, (k) => k.autoZoom && Math.abs(k.zoom - first.zoom) < 1e-9);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('clicking a plate picks it and shows its values', async () => {
  // Without the rigid bodies, so that a spot inside the picture is a plate.
  const page = await openViewer(browser, { query: kCanvas, hash: 'pulleys=off&pins=0' });
  const plain = await screenshot(page, W, H, { legend: false });
  // A pixel well inside the chain (its neighbours too: mouse events come in whole CSS pixels).
  const bg = plain.data.slice(0, 3);
  const fg = (x, y) => {
    const o = 4 * (y * W + x);
    return Math.abs(plain.data[o] - bg[0]) + Math.abs(plain.data[o + 1] - bg[1]) + Math.abs(plain.data[o + 2] - bg[2]) > 60;
  };
  const spots = [];
  for (let y = 4; y < H - 4; y += 2)
    for (let x = 4; x < W - 4; x += 2) {
      let inside = true;
      for (let dy = -3; dy <= 3 && inside; ++dy) for (let dx = -3; dx <= 3 && inside; ++dx) inside = fg(x + dx, y + dy);
      if (inside) spots.push([x, y]);
    }
  assert.ok(spots.length > 10, `${spots.length} spots inside the chain`);
  // Nearest the middle of the list, one plate a pixel around too (the API check below): a
  // driver may round the click to whole pixels (puppeteer's WebDriver BiDi actions in Firefox).
  const pickAt = (a, b) => page.evaluate(([u, v]) => window.stripview.pick(u, v), [a, b]);
  let x = -1, y = -1;
  for (let k = 0; k < 40 && x < 0; ++k) {
    const [sx, sy] = spots[Math.floor(spots.length / 2) + (k % 2 ? k : -k) * Math.floor(spots.length / 100)];
    const around = [];
    // All 9 pixels: the page gets the press as whole pixels from the canvas's (fractional) corner.
    for (const dy of [0, -1, 1]) for (const dx of [0, -1, 1]) around.push(await pickAt(sx + dx + 0.5, sy + dy + 0.5));
    if (around[0] >= 0 && around.every((q) => q === around[0])) [x, y] = [sx, sy];
  }
  assert.ok(x >= 0, 'a spot with one plate a pixel around');
  await pickAt(1, 1);  // nothing picked again
  assert.equal((await info(page)).picked, null);
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.click(box.x + x + 0.5, box.y + y + 0.5);
  const i = await waitFor(page, (j) => j.picked !== null);
  const p = i.picked;
  assert.ok(p.plate >= 0 && p.plate < 100);
  for (const k of ['strain', 'twist', 'du0', 'du1', 'f0', 'f1']) assert.ok(Number.isFinite(p[k]), k);
  assert.ok(Math.abs(p.strain) < 1e-2 && Math.abs(p.strain) > 0, `strain ${p.strain}`);
  assert.equal(p.unit, 'MPa');
  const panel = await page.locator('#picked').textContent();
  assert.match(panel, new RegExp(`plate${p.plate} \\(`));
  assert.match(panel, /strain/);
  assert.match(panel, /MPa/);
  const highlighted = await screenshot(page, W, H, { legend: false });
  assert.ok(compare(plain, highlighted, 24).differing > 20, 'the picked plate is highlighted');
  // The same pick through the API, and the background clears it.
  assert.equal(await page.evaluate(([a, b]) => window.stripview.pick(a, b), [x + 0.5, y + 0.5]), p.plate);
  assert.equal(await page.evaluate(() => window.stripview.pick(1, 1)), -1);
  assert.equal((await info(page)).picked, null);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a forced small uniform batch (128 vectors) and no instancing still draw every plate', async () => {
  const ref = await openViewer(browser, { query: kCanvas });
  const expected = await screenshot(ref, W, H, { legend: false });
  const refInfo = await info(ref);
  await ref.close();
  for (const query of ['batch=128', 'batch=128&instancing=1', 'batch=128&instancing=0']) {
    const page = await openViewer(browser, { query: `${kCanvas}&${query}` });
    const i = await info(page);
    assert.equal(i.maxVertexUniformVectors, 128);
    assert.equal(i.batchSize, 29);  // (128 - 9) / 4
    assert.equal(i.instanced, query.includes('instancing=1'), `${query}: ${i.batching}`);
    assert.equal(i.stats.strips, refInfo.stats.strips);
    assert.ok(i.stats.drawCalls >= Math.ceil(100 / 29), `${i.stats.drawCalls} draw calls`);
    const got = await screenshot(page, W, H, { legend: false });
    const d = compare(expected, got, 2);
    assert.equal(d.differing, 0, `${query}: ${d.differing} pixels differ from the default batching`);
    assert.deepEqual(page.problems, []);
    await page.close();
  }
});

test('a lost WebGL context is restored with every GL object rebuilt', async () => {
  const page = await openViewer(browser, { query: `${kCanvas}&instancing=1` });  // the extension too
  const before = await screenshot(page, W, H, { legend: false });
  await page.evaluate((kind) => {
    const gl = document.getElementById('canvas').getContext(kind);
    window.loseContext = gl.getExtension('WEBGL_lose_context');
    window.loseContext.loseContext();
  }, webgl === 2 ? 'webgl2' : 'webgl');
  await waitFor(page, (i) => i.lost);
  assert.match(await page.locator('#status').textContent(), /context lost/);
  const i = await info(page);
  await page.evaluate(() => window.loseContext.restoreContext());
  const j = await waitFor(page, (k) => !k.lost && k.restores === 1 && k.stats.frames > i.stats.frames);
  assert.equal(j.instanced, true, 'ANGLE_instanced_arrays enabled again');
  const after = await screenshot(page, W, H, { legend: false });
  assert.equal(compare(before, after, 2).differing, 0, 'the same picture after the restore');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the view state goes to the URL and back', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  for (const [k, v] of [['zoom', '250'], ['time', '0.07'], ['view', 'top'], ['mode', 'simplified'], ['map', 'coolwarm'],
                        ['overlay', '1']])
    assert.equal(await set(page, k, v), true, k);
  const i = await info(page);
  await redrawn(page, i);
  await urlHoldsState(page);
  const hash = await page.evaluate(() => location.hash.slice(1));
  assert.match(hash, /zoom=250&time=0\.07&mode=simplified/);
  const shot = await screenshot(page, W, H, { legend: false });
  await page.close();

  const again = await openViewer(browser, { query: kCanvas, hash });
  assert.equal(await state(again), hash);
  assert.equal(await again.locator('#mode').inputValue(), 'simplified');
  assert.equal(await again.locator('#overlay').isChecked(), true);
  const shot2 = await screenshot(again, W, H, { legend: false });
  assert.equal(compare(shot, shot2, 2).differing, 0, 'the shared link shows the same picture');
  assert.deepEqual(again.problems, []);
  await again.close();
});

test('a view state from the URL gives the same picture in stripview render --state', async () => {
  const page = await openViewer(browser, { query: kCanvas, file: small });
  for (const [k, v] of [['zoom', '400'], ['time', '0.07'], ['mode', 'simplified'], ['map', 'coolwarm'],
                        ['range', 'frame']])
    assert.equal(await set(page, k, v), true, k);
  let i = await info(page);
  await redrawn(page, i);
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + W / 2, box.y + H / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + W / 2 + 60, box.y + H / 2 - 25, { steps: 4 });
  await page.mouse.up();
  const dragged = new URLSearchParams(await state(page)).get('cam');
  await page.mouse.wheel(0, -300);
  await cameraMoved(page, dragged);  // before waiting for the frame
  i = await info(page);
  await redrawn(page, i);
  await urlHoldsState(page);
  const hash = await page.evaluate(() => decodeURIComponent(location.hash.slice(1)));
  const web = await screenshot(page, W, H, { legend: false });
  await page.close();
  const file = join(outDir, 'native-state.png');
  native(['render', small, '--state', hash, '-o', file, '--width', String(W), '--height', String(H), '--no-legend'],
         sameContext);
  const ref = decodePng(readFileSync(file));
  const d = compare(ref, web, 24);
  save('web-state.png', web);
  save('native-state-vs-web.diff.png', d.diff);
  console.log(`render --state vs browser: ${d.differing} pixels differ by > 24 (${(100 * d.fraction).toFixed(3)} %)`);
  assert.ok(foregroundPixels(web) > 0.05 * W * H);
  assert.ok(d.fraction < 0.005, `${d.differing} pixels differ (diff: ${outDir}/native-state-vs-web.diff.png)`);
  assert.ok(d.mean < 1.0, `mean channel difference ${d.mean}`);
  // The native viewer, headless, from the same link: the picture render makes (legends both).
  const size = ['--width', String(W), '--height', String(H)];
  const es2 = { MESA_GLES_VERSION_OVERRIDE: '2.0' };
  native(['render', small, '--state', hash, '-o', join(outDir, 'render-state.png'), ...size], es2);
  native(['view', small, '--backend', 'headless', '--paused', '--frames', '2', '--state', hash, '--screenshot',
          join(outDir, 'view-state.png'), ...size], es2);
  const v = compare(decodePng(readFileSync(join(outDir, 'render-state.png'))),
                    decodePng(readFileSync(join(outDir, 'view-state.png'))), 8);
  assert.equal(v.differing, 0, 'view --backend headless --state draws what render --state draws');
});

// One picture per state (issue 30): the page's still picture of a state, legend and chain map
// corner included, is native render's of the same state (one drawer: Viewer::screenshot).
test('view states with the legend and the chain map give native render\'s picture', async () => {
  const states = [
    'zoom=150&time=0.05&mode=simplified&map=coolwarm&range=frame&view=top&colorby=tension',
    'zoom=60&time=0.12&overlay=1&normal=rotated&view=front&pins=0&pulleys=translucent&chainmap=1',
    'zoom=40&time=0.03&rigid=0&field=0&view=side&pick=7&focus=10:40&overlay=0&chainmap=0',  // no overlay: its rest shape z-fights the plates in a close-up
  ];
  // WebGL 2 draws a still picture into a 4x MSAA renderbuffer whose sample positions are
  // SwiftShader's, not llvmpipe's: state 0 then differed at 822 edge pixels (0.57 %; WebGL 1,
  // supersampled, passes at 4 samples). At one sample both follow GL's rasterization rules, so
  // there the comparison is of our drawing, not of two MSAA patterns.
  const samples = process.env.STRIPVIEW_WEBGL === '2' ? '&samples=1' : '';
  const page = await openViewer(browser, { query: kCanvas, file: small });
  for (const [n, given] of states.entries()) {
    const s = given + samples;
    for (const pair of s.split('&')) {
      const [k, v] = pair.split('=');
      assert.equal(await set(page, k, v), true, `${k}=${v}`);
    }
    await redrawn(page, await info(page));
    const web = await screenshot(page, W, H, { legend: true });
    // The keys given and those the states before left set, without the canvas's camera: the
    // save fits its own beside the burnt-in legend (the view is a preset's fit), as render does.
    const full = (await state(page)).split('&').filter((kv) => !kv.startsWith('cam=')).join('&');
    const file = join(outDir, `native-one-picture-${n}.png`);
    native(['render', small, '--state', full, '-o', file, '--width', String(W), '--height', String(H)], sameContext);
    const d = compare(decodePng(readFileSync(file)), web, 24);
    save(`web-one-picture-${n}.png`, web);
    save(`native-one-picture-${n}-vs-web.diff.png`, d.diff);
    assert.ok(d.fraction < 0.005, `${s}: ${d.differing} pixels differ (diff: native-one-picture-${n}-vs-web.diff.png)`);
    assert.ok(d.mean < 1.0, `${s}: mean channel difference ${d.mean}`);
  }
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The pins coloured by their own field (issue 32, item 5): the checkbox sets bodyfield=1, the
// HTML legend gets the bodies' bar (title and unit from the file), and the still picture with
// both bars is native render's of the same state.
test('the pins coloured by their contact force: a second bar, and the picture stripview render makes', async () => {
  const pins = join(outDir, 'pins.svr');
  native(['demo', '-o', pins, '--links', '50', '--across', '2', '--frames', '12', '--duration', '0.2', '--pin-forces']);
  const page = await openViewer(browser, { query: kCanvas, file: pins });
  assert.equal(await set(page, 'pulleys', 'off'), true);
  await redrawn(page, await info(page));
  const plain = await screenshot(page, W, H, { legend: false });
  assert.equal((await info(page)).bodyLegend, null, 'no bodies\' bar while off');
  await page.locator('#bodyfield').check();
  await redrawn(page, await info(page));
  const i = await info(page);
  assert.match(await state(page), /bodyfield=1/);
  assert.equal(i.bodyLegend.title, 'contact force [N]');
  assert.equal(await page.locator('#body-legend').isVisible(), true);
  assert.equal(await page.locator('#body-legend-title').textContent(), 'contact force [N]');
  const coloured = await screenshot(page, W, H, { legend: false });
  assert.ok(compare(plain, coloured, 24).differing > 100, 'the pins changed colour');
  const web = await screenshot(page, W, H, { legend: true });
  const file = join(outDir, 'native-body-field.png');
  // Without the canvas's camera: the save fits its own beside the burnt-in legend, as render does.
  const fitted = (await state(page)).split('&').filter((kv) => !kv.startsWith('cam=')).join('&');
  native(['render', pins, '--state', fitted, '-o', file, '--width', String(W), '--height', String(H)], sameContext);
  const d = compare(decodePng(readFileSync(file)), web, 24);
  save('web-body-field.png', web);
  save('native-body-field-vs-web.diff.png', d.diff);
  assert.ok(d.fraction < 0.005, `${d.differing} pixels differ (diff: native-body-field-vs-web.diff.png)`);
  assert.ok(d.mean < 1.0, `mean channel difference ${d.mean}`);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('mouse orbit, pan and dolly move the camera; fit and presets bring it back', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const fitted = await screenshot(page, W, H, { legend: false });
  const box = await page.locator('#canvas').boundingBox();
  const cx = box.x + W / 2, cy = box.y + H / 2;
  const camOf = async () => new URLSearchParams(await state(page)).get('cam');
  const cam0 = await camOf();
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 80, cy + 30, { steps: 5 });
  await page.mouse.up();
  const cam1 = await camOf();
  assert.notEqual(cam1, cam0, 'left drag orbits');
  await page.mouse.move(cx, cy);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(cx - 40, cy, { steps: 4 });
  await page.mouse.up({ button: 'right' });
  const cam2 = await camOf();
  assert.notEqual(cam2, cam1, 'right drag pans');
  const e1 = cam2.split(',').map(Number), t1 = e1.slice(3, 6), t2 = cam1.split(',').map(Number).slice(3, 6);
  assert.notDeepEqual(t1, t2, 'pan moves the target');
  await page.mouse.wheel(0, -300);
  await cameraMoved(page, cam2);
  const cam3 = await camOf();
  const dist = (c) => { const n = c.split(',').map(Number); return Math.hypot(n[0] - n[3], n[1] - n[4], n[2] - n[5]); };
  assert.ok(dist(cam3) < dist(cam2) * 0.8, 'the wheel dollies in');
  assert.equal((await info(page)).picked, null, 'drags do not pick');
  const i = await info(page);
  await page.locator('#fit').click();
  await redrawn(page, i);
  const refit = await screenshot(page, W, H, { legend: false });
  assert.equal(compare(fitted, refit, 2).differing, 0, 'fit returns to the fitted view');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('VCR controls: play advances time, the buttons step frames', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const camOf = async () => new URLSearchParams(await state(page)).get('cam');
  const cam = await camOf();
  await page.locator('#play').click();
  await waitFor(page, (i) => i.playing && i.time > 0.02);
  assert.equal(await camOf(), cam, 'the camera does not move with time');
  assert.equal(await page.locator('#play').textContent(), 'Pause');
  await page.locator('#play').click();
  const paused = await waitFor(page, (i) => !i.playing);
  await page.waitForTimeout(200);
  assert.equal((await info(page)).time, paused.time, 'paused time stays');
  await page.locator('#first').click();
  assert.equal((await info(page)).time, 0);
  await page.locator('#next').click();
  assert.equal((await info(page)).frame, 1);
  await page.locator('#last').click();
  let i = await info(page);
  assert.equal(i.time, i.t1);
  await page.locator('#prev').click();
  i = await info(page);
  assert.equal(i.frame, i.frames - 2);
  // The time slider sets any time between frames (interpolated states).
  await page.locator('#time').fill('0.0123');
  i = await waitFor(page, (j) => Math.abs(j.time - 0.0123) < 1e-9);
  assert.match(await page.locator('#time-value').textContent(), /t = 0\.0123 s/);
  // Loop off: playback stops at the last frame.
  await page.locator('#loop').uncheck();
  await set(page, 'speed', '0.5');
  await set(page, 'time', String(i.t1 - 0.01));
  await command(page, 'play');
  i = await waitFor(page, (j) => !j.playing);
  assert.equal(i.time, i.t1);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// The page owns its WebGL context (ViewerOptions::ownsContext): a played frame reads no GL
// state back, as each such read may be a round trip to the GPU process that waits for the
// frames before it (docs/benchmark-history.md, "The page waited for the GPU": in Chromium most
// of a SwiftShader frame). Left: the
// viewport and the GPU timer's disjoint flag (EXT_disjoint_timer_query), which Chromium answers
// without one (microseconds each, measured).
test('played frames read no GL state back', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  await page.evaluate(() => {
    const reads = (window.__stateReads = {});
    for (const C of [window.WebGLRenderingContext, window.WebGL2RenderingContext].filter(Boolean)) {
      for (const name of ['getParameter', 'isEnabled', 'getVertexAttrib', 'getVertexAttribOffset', 'getError']) {
        const f = C.prototype[name];
        C.prototype[name] = function (...args) {
          const kGpuDisjoint = 0x8FBB;
          if (!(name === 'getParameter' && (args[0] === this.VIEWPORT || args[0] === kGpuDisjoint))) {
            const key = `${name}(${args.join(', ')})`;
            reads[key] = (reads[key] || 0) + 1;
          }
          return f.apply(this, args);
        };
      }
    }
  });
  // Counted from the third played frame on: the frame at rest after opening (antialiased, it
  // reads the scissor test around its resolve) may come just before playing starts.
  await command(page, 'play');
  const h = await info(page);
  const i = await waitFor(page, (k) => k.playing && k.stats.frames >= h.stats.frames + 2);
  await page.evaluate(() => { for (const k of Object.keys(window.__stateReads)) delete window.__stateReads[k]; });
  const j = await waitFor(page, (k) => k.stats.frames >= i.stats.frames + 5);
  const reads = await page.evaluate(() => ({ ...window.__stateReads }));
  await command(page, 'pause');
  // Not j.time > i.time: the 2 s demo loops, and 5 SwiftShader frames can take longer than that.
  assert.ok(j.playing && j.time !== i.time, 'the frames were played');
  assert.deepEqual(reads, {});
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('screenshots of any size, opaque or transparent, with the legend', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const opaque = await screenshot(page, 300, 200, { legend: false });
  assert.equal(opaque.width, 300);
  assert.equal(opaque.height, 200);
  assert.equal(opaque.data[3], 255);
  const clear = await screenshot(page, 600, 360, { transparent: true, legend: false });
  assert.equal(clear.width, 600);
  assert.equal(clear.data[3], 0, 'transparent background');
  assert.ok(foregroundPixels(clear) > 0, 'the chain is in it');
  let opaqueChain = 0;
  for (let k = 3; k < clear.data.length; k += 4) if (clear.data[k] === 255) ++opaqueChain;
  assert.ok(opaqueChain > 0.01 * 600 * 360, `${opaqueChain} opaque pixels`);
  const legend = await screenshot(page, W, H, { legend: true });
  const plain = await screenshot(page, W, H, { legend: false });
  assert.ok(compare(plain, legend, 24).differing > 500, 'the legend is burnt in');
  assert.deepEqual(page.problems, []);
  await page.close();
});
