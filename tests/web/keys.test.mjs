// Keyboard and screen readers: every control reachable with Tab and named for assistive
// technology (chromium's accessibility tree, CDP Accessibility.getFullAXTree), and the native
// viewer's keys (src/viewer/keys.hpp) working on the focused canvas. STRIPVIEW_BROWSER picks
// the engine for the keys; the accessibility tree is chromium's.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { engine, info, openViewer, startBrowser, waitFor } from './support.mjs';

let browser;
const state = async (page) => Object.fromEntries(new URLSearchParams(await page.evaluate(() => window.stripview.state())));

before(async () => {
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
});

test('every input, select and button has an accessible name', { skip: engine !== 'chromium' && 'the accessibility tree is read through CDP' }, async () => {
  const page = await openViewer(browser, { query: 'canvas=480x300&links=50&across=2' });
  const cdp = await page.context().newCDPSession(page);
  const { nodes } = await cdp.send('Accessibility.getFullAXTree');
  const kRoles = new Set(['button', 'checkbox', 'combobox', 'slider', 'spinbutton', 'textbox', 'radio']);
  const controls = nodes.filter((n) => !n.ignored && kRoles.has(n.role?.value));
  assert.ok(controls.length >= 30, `${controls.length} controls in the tree`);
  const unnamed = controls.filter((n) => !(n.name?.value || '').trim()).map((n) => `${n.role.value} #${n.backendDOMNodeId}`);
  assert.deepEqual(unnamed, [], 'controls without an accessible name');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test(`${engine}: Tab reaches every enabled control and the canvas`, async () => {
  const page = await openViewer(browser, { query: 'canvas=480x300&links=50&across=2' });
  // canvas[tabindex]: the 3D view; the plots' and the chain map's canvases are pictures, not controls.
  const want = await page.evaluate(() => [...document.querySelectorAll('input, select, button, canvas[tabindex]')]
    .filter((e) => !e.disabled && e.getClientRects().length > 0 || e.id === 'file').map((e) => e.id || e.dataset.view || e.textContent));
  const seen = new Set();
  await page.evaluate(() => document.activeElement?.blur());
  for (let k = 0; k < want.length + 5; ++k) {
    await page.keyboard.press('Tab');
    seen.add(await page.evaluate(() => { const e = document.activeElement; return e.id || e.dataset.view || e.textContent; }));
  }
  const missed = want.filter((w) => !seen.has(w));
  assert.deepEqual(missed, [], 'controls Tab never reached');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test(`${engine}: the native viewer's keys work on the focused canvas, not on a focused control`, async () => {
  const page = await openViewer(browser, { query: 'canvas=480x300&links=50&across=2' });
  const canvas = page.locator('#canvas');
  const press = async (key) => { await canvas.press(key); return state(page); };
  let s = await state(page);
  assert.equal(s.mode, 'exact');
  const zoom = (await info(page)).zoom;  // the factor drawn (auto too)
  await press('ArrowRight');
  assert.equal((await info(page)).frame, 1, 'right arrow: next frame');
  await press('End');
  let i = await info(page);
  assert.equal(i.frame, i.frames - 1, 'End: last frame');
  await press('Home');
  assert.equal((await info(page)).frame, 0, 'Home: first frame');
  await press('+');
  await waitFor(page, (j) => j.zoom === 2 * zoom);  // '+ doubles the zoom' (as drawn)
  await press('-');
  await waitFor(page, (j) => j.zoom === zoom);
  assert.equal((await press('e')).mode, 'simplified', 'e: simplified kinematics');
  assert.equal((await press('o')).overlay, '1', 'o: the undeformed overlay');
  assert.equal((await press('b')).bodyfield, '1', 'b: the bodies by their field');
  assert.equal(await page.locator('#bodyfield').isChecked(), true);
  assert.equal((await press('i')).pins, '0', 'i: no pins');
  assert.equal((await press('p')).pulleys, 'off', 'p: pulleys cut -> off');
  assert.equal((await press('m')).map, 'cividis', 'm: the next colour map (the table: viridis, cividis, batlow, ...)');
  assert.equal((await press('l')).loop, '0', 'l: loop off');
  assert.equal(await page.locator('#mode').inputValue(), 'simplified', 'the controls follow');
  assert.equal(await page.locator('#pins').isChecked(), false);
  const cam = s.cam;
  assert.ok(cam, 'the drawn view has a camera');
  assert.equal((await press('2')).view, 'top', '2: the top view');
  await waitFor(page, (j) => !j.dirty);  // the preset's camera is fitted in the next frame
  const top = (await state(page)).cam;
  assert.ok(top && top !== cam, `2: the camera moved (${cam} -> ${top})`);
  await press(' ');
  await waitFor(page, (j) => j.playing);
  assert.equal(await page.locator('#play').textContent(), 'Pause');
  await press(' ');
  await waitFor(page, (j) => !j.playing);
  // A focused button keeps space for itself: First, not play.
  await press('End');
  await page.locator('#first').press(' ');
  i = await waitFor(page, (j) => j.frame === 0);
  assert.equal(i.playing, false, 'space on a button is the button');
  // Typing in a field is typing: e in the zoom factor's field leaves the kinematics alone.
  await page.locator('#zoom-value').press('e');
  assert.equal((await state(page)).mode, 'simplified', 'typing in a field is no key of the viewer');
  // A click on the view takes the keys back from the control clicked last.
  await page.locator('#next').click();
  const box = await canvas.boundingBox();
  await page.mouse.click(box.x + 2, box.y + 2);
  const f = (await info(page)).frame;
  await page.keyboard.press('ArrowRight');
  assert.equal((await info(page)).frame, f + 1, 'the key went to the view');
  assert.deepEqual(page.problems, []);
  await page.close();
});
