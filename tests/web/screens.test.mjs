// The viewer on phone (390x844) and tablet (820x1180) screens with touch (chromium only: touch
// emulation and touch points come through playwright's hasTouch and CDP
// Input.dispatchTouchEvent): the 3D view takes the screen, the controls open as a bottom sheet,
// the legend and status stay inside the screen, and one finger orbits, two pinch, a tap picks.
import assert from 'node:assert/strict';
import { after, test } from 'node:test';

import { info, openViewer, screenshot, startBrowser, waitFor } from './support.mjs';

const kScreens = [['phone', 390, 844, 3], ['tablet', 820, 1180, 2]];  // CSS pixels, device pixel ratio
const browsers = [];

after(async () => {
  for (const b of browsers) await b.close();
});

const inside = (box, w, h) => box && box.x >= 0 && box.y >= 0 && box.x + box.width <= w + 0.5 && box.y + box.height <= h + 0.5;
const camOf = async (page) => new URLSearchParams(await page.evaluate(() => window.stripview.state())).get('cam');
const distance = (cam) => { const n = cam.split(',').map(Number); return Math.hypot(n[0] - n[3], n[1] - n[4], n[2] - n[5]); };

for (const [name, W, H, dpr] of kScreens) {
  test(`${name} ${W}x${H}: the view fills the screen, controls in a sheet, touch orbits, pinches and picks`, async () => {
    const browser = await startBrowser({ engine: 'chromium', viewport: { width: W, height: H }, hasTouch: true,
                                         isMobile: true, deviceScaleFactor: dpr });
    browsers.push(browser);
    // Without the rigid bodies, so that a tap inside the chain lands on a plate.
    const page = await openViewer(browser, { query: 'links=50&across=2', hash: 'pulleys=off&pins=0' });
    assert.equal(await page.evaluate(() => matchMedia('(pointer: coarse)').matches), true, 'a touch screen');
    const canvas = await page.locator('#canvas').boundingBox();
    const covered = (canvas.width * canvas.height) / (W * H);
    console.log(`${name}: the canvas covers ${(100 * covered).toFixed(1)} % of the screen`);
    assert.ok(covered >= 0.8, `the canvas covers ${(100 * covered).toFixed(1)} % of ${W}x${H}`);
    const i0 = await info(page);
    assert.equal(i0.width, Math.round(canvas.width * dpr), 'the drawing buffer at the device pixel ratio');
    assert.equal(await page.locator('#panel').isVisible(), false, 'the controls start closed');
    for (const id of ['#legend', '#status', '#panel-toggle', 'label[for=file]']) {
      assert.equal(await page.locator(id).isVisible(), true, id);
      assert.ok(inside(await page.locator(id).boundingBox(), W, H), `${id} inside the screen`);
    }
    const legend = await page.locator('#legend').boundingBox();
    assert.ok(inside(legend, canvas.x + canvas.width, canvas.y + canvas.height), 'the legend inside the view');

    // The sheet: opens over the lower part, its controls work, the view stays above it.
    await page.locator('#panel-toggle').tap();
    await page.waitForFunction(() => getComputedStyle(document.getElementById('panel')).transform === 'none');
    assert.equal(await page.locator('#panel-toggle').getAttribute('aria-expanded'), 'true');
    const sheet = await page.locator('#panel').boundingBox();
    assert.ok(sheet.height <= 0.6 * H && sheet.y + sheet.height <= H + 0.5, `the sheet ${JSON.stringify(sheet)}`);
    assert.ok(await page.locator('#legend').isVisible(), 'the legend stays shown');
    assert.ok((await page.locator('#legend').boundingBox()).y + legend.height <= sheet.y + 0.5, 'the legend above the sheet');
    await page.locator('#overlay').tap();
    // The tap's click comes once the touch end is handled: wait for it, not one round trip.
    await page.waitForFunction(() => /overlay=1/.test(window.stripview.state()));
    await page.locator('#overlay').tap();
    await page.locator('#panel-toggle').tap();
    await page.waitForFunction(() => getComputedStyle(document.getElementById('panel')).visibility === 'hidden');

    // Touch on the canvas (CSS pixels of the page).
    const cdp = await page.context().newCDPSession(page);
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', {
      type, touchPoints: points.map(([x, y], id) => ({ x: canvas.x + x, y: canvas.y + y, id })) });
    const cx = Math.round(canvas.width / 2), cy = Math.round(canvas.height / 2);
    const cam0 = await camOf(page);
    await touch('touchStart', [[cx, cy]]);
    for (let k = 1; k <= 5; ++k) await touch('touchMove', [[cx + 16 * k, cy + 5 * k]]);
    await touch('touchEnd', []);
    const cam1 = await camOf(page);
    assert.notEqual(cam1, cam0, 'one finger orbits');
    assert.equal((await info(page)).picked, null, 'a drag is no tap');
    await touch('touchStart', [[cx - 30, cy], [cx + 30, cy]]);
    for (let k = 1; k <= 5; ++k) await touch('touchMove', [[cx - 30 - 12 * k, cy], [cx + 30 + 12 * k, cy]]);
    await touch('touchEnd', []);
    const cam2 = await camOf(page);
    assert.ok(distance(cam2) < 0.8 * distance(cam1), `pinching out dollies in: ${distance(cam1)} -> ${distance(cam2)}`);

    // A tap on a plate picks it: a spot well inside the chain in the viewer's own picture of
    // this view (its 7x7 neighbourhood all chain: a finger is not a pixel), the plate there
    // as the pick API finds it, then a tap on it.
    await page.locator('#fit').evaluate((b) => b.click());
    await waitFor(page, (j) => !j.dirty);
    const w = Math.round(canvas.width), h = Math.round(canvas.height);
    const shot = await screenshot(page, w, h, { legend: false });
    const bg = shot.data.slice(0, 3);
    const fg = (x, y) => {
      const o = 4 * (y * w + x);
      return Math.abs(shot.data[o] - bg[0]) + Math.abs(shot.data[o + 1] - bg[1]) + Math.abs(shot.data[o + 2] - bg[2]) > 60;
    };
    const spots = [];
    for (let y = 4; y < h - 4; y += 3)
      for (let x = 4; x < w - 4; x += 3) {
        let all = true;
        for (let dy = -3; dy <= 3 && all; ++dy) for (let dx = -3; dx <= 3 && all; ++dx) all = fg(x + dx, y + dy);
        if (all) spots.push([x, y]);
      }
    assert.ok(spots.length > 10, `${spots.length} spots inside the chain`);
    // The screenshot is drawn at CSS size, the canvas at the device pixel ratio: the level of
    // detail may differ (a plate's window shows at one size only), so the spot is one where
    // the pick API, on the canvas's own picture, finds a plate; from the middle outwards.
    const mid = Math.floor(spots.length / 2);
    const order = spots.map((_, k) => mid + (k % 2 ? -1 : 1) * Math.ceil(k / 2)).filter((k) => k >= 0 && k < spots.length);
    let picked = null;
    for (const k of order.slice(0, 40)) {
      const [px, py] = spots[k];
      const plate = await page.evaluate(([a, b]) => window.stripview.pick(a, b), [px + 0.5, py + 0.5]);
      if (plate >= 0) { picked = [px + 0.5, py + 0.5, plate]; break; }
    }
    assert.ok(picked, 'the pick API finds a plate at one of the spots inside the chain');
    await page.evaluate(() => window.stripview.pick(1, 1));  // cleared again
    assert.equal((await info(page)).picked, null);
    await touch('touchStart', [[picked[0], picked[1]]]);
    await touch('touchEnd', []);
    const j = await waitFor(page, (k) => k.picked !== null);
    assert.equal(j.picked.plate, picked[2], 'the tap picks the plate under the finger');
    assert.match(await page.locator('#picked').textContent(), new RegExp(`plate${picked[2]} \\(`));
    assert.deepEqual(page.problems, []);
    await page.close();
  });
}

test('desktop 1200x800 with a mouse: the side panel, no Controls button', async () => {
  const browser = await startBrowser({ engine: 'chromium' });
  browsers.push(browser);
  const page = await openViewer(browser, { query: 'links=50&across=2' });
  assert.equal(await page.locator('#panel').isVisible(), true);
  assert.equal(await page.locator('#panel-toggle').isVisible(), false);
  const panel = await page.locator('#panel').boundingBox(), canvas = await page.locator('#canvas').boundingBox();
  assert.ok(panel.x >= canvas.x + canvas.width - 0.5, 'the panel beside the view');
  assert.deepEqual(page.problems, []);
  await page.close();
});
