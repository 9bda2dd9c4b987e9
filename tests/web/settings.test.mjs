// The page's settings controls are made from the settings table (viewer/settings.hpp,
// sv_settings_table): every menu's choices, labels and default, every checkbox's default, the
// preset view buttons; web/index.html holds no <option> list or default of a setting.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { engine, info, openViewer, repo, startBrowser } from './support.mjs';

let browser;

before(async () => {
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
});

// The table as C++ gives it, and what the page's controls show.
const readPage = (page) => page.evaluate(() => {
  const M = window.stripview.module();
  const table = Object.fromEntries(JSON.parse(M.ccall('sv_settings_table', 'string', [], [])).map((k) => [k.name, k]));
  const menu = (id) => ({ value: document.getElementById(id).value,
    options: [...document.getElementById(id).options].map((o) => ({ value: o.value, label: o.textContent })) });
  const menus = Object.fromEntries(['mode', 'normal', 'map', 'range', 'pulleys', 'speed', 'track'].map((id) => [id, menu(id)]));
  const checks = Object.fromEntries(['rigid', 'overlay', 'field', 'bodyfield', 'loop', 'pins', 'lod', 'zoom-auto']
    .map((id) => [id, document.getElementById(id).checked]));
  const views = [...document.querySelectorAll('[data-view]')].map((b) => ({ value: b.dataset.view, label: b.textContent }));
  return { table, menus, checks, views };
});

const menuOf = (key) => key.choices.filter((c) => c.menu).map(({ value, label }) => ({ value, label }));

test(`${engine}: the page's menus, labels and defaults are the settings table's`, async () => {
  const page = await openViewer(browser, { query: 'canvas=480x300&links=50&across=2' });
  const { table, menus, checks, views } = await readPage(page);
  assert.ok(Object.keys(table).length >= 28, `${Object.keys(table).length} keys`);
  for (const key of ['mode', 'normal', 'map', 'range', 'pulleys', 'speed']) {
    assert.deepEqual(menus[key].options, menuOf(table[key]), `${key}'s options`);
    assert.equal(menus[key].value, table[key].default, `${key}'s default`);
  }
  assert.ok(!menus.range.options.some((o) => o.value === 'fixed'), 'range=fixed is not in the menu (no min, max fields)');
  assert.equal(menus.pulleys.options.find((o) => o.value === 'cut').label, 'cut in half');
  // Tracking: the track key's "off" (its one choice, -1), then follow's choices.
  assert.deepEqual(menus.track.options, [{ value: '-1', label: table.track.choices[0].label }, ...menuOf(table.follow)]);
  assert.equal(table.track.default, '-1');
  assert.equal(menus.track.value, '-1');
  for (const key of ['rigid', 'overlay', 'field', 'bodyfield', 'loop', 'pins']) {
    assert.equal(table[key].type, 'flag');
    assert.equal(checks[key], table[key].default === '1', `${key}'s default`);
  }
  // The two checkboxes of choice and number keys set the values the table gives them.
  assert.deepEqual(table.lod.checkbox, { on: 'auto', off: 'off' });
  assert.deepEqual(table.zoom.checkbox, { on: 'auto', off: '' });
  assert.equal(checks.lod, table.lod.default !== table.lod.checkbox.off);
  assert.equal(checks['zoom-auto'], table.zoom.default === table.zoom.checkbox.on);
  assert.deepEqual(views, menuOf(table.view));
  assert.deepEqual(page.problems, []);
  await page.close();
});

test(`${engine}: a link's settings show on the controls made from the table`, async () => {
  const page = await openViewer(browser, { query: 'canvas=480x300&links=50&across=2',
    hash: 'pulleys=off&pins=0&speed=2&lod=off&range=frame&map=coolwarm&loop=0&zoom=50' });
  const { menus, checks } = await readPage(page);
  assert.equal(menus.pulleys.value, 'off');
  assert.equal(menus.speed.value, '2');
  assert.equal(menus.range.value, 'frame');
  assert.equal(menus.map.value, 'coolwarm');
  assert.deepEqual([checks.pins, checks.lod, checks.loop, checks['zoom-auto']], [false, false, false, false]);
  // And a menu sets its key: back to the table's default, which state() then leaves out.
  await page.selectOption('#pulleys', 'cut');
  const state = Object.fromEntries(new URLSearchParams(await page.evaluate(() => window.stripview.state())));
  assert.equal(state.pulleys, undefined, 'pulleys=cut is the default: not written');
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('web/index.html holds no <option> list or default of a setting', () => {
  const html = readFileSync(join(repo, 'web/index.html'), 'utf8');
  for (const id of ['mode', 'normal', 'map', 'range', 'pulleys', 'speed', 'track']) {
    assert.match(html, new RegExp(`<select id="${id}"></select>`), `#${id} is an empty <select>`);
  }
  for (const id of ['rigid', 'overlay', 'field', 'loop', 'pins', 'lod', 'zoom-auto']) {
    assert.doesNotMatch(html, new RegExp(`id="${id}"[^>]*checked`), `#${id} has no default of its own`);
  }
  assert.doesNotMatch(html, /data-view=/, 'the preset views come from the table');
});

// The page's start options are keys of the table too (PageStart, read by sv_start through the
// same parser): set in the URL's query they size the canvas, pick the WebGL version and the
// demo chain; they are never written to the view state.
test(`${engine}: the start options in the URL are the table's keys and take effect`, async () => {
  const page = await openViewer(browser, { query: 'canvas=320x200&links=60&across=3&webgl=2' });
  const got = await page.evaluate(() => {
    const c = document.getElementById('canvas');
    return { width: c.width, height: c.height, css: c.getBoundingClientRect().width, state: window.stripview.state() };
  });
  const { table } = await readPage(page);
  const i = await info(page);
  for (const key of ['canvas', 'webgl', 'links', 'across']) {
    assert.equal(table[key]?.start, true, `${key} is a start key of the table`);
    assert.deepEqual(table[key].frontEnds, ['web'], `${key} is the page's only`);
  }
  assert.deepEqual([got.width, got.height], [320, 200], 'canvas=320x200: the drawing buffer');
  assert.equal(got.css, 320, 'and its size on the page');
  assert.equal(i.plates, 180, 'links=60&across=3: a demo of 60 links, 3 plates across');
  assert.match(i.context, /WebGL 2\.0/, 'webgl=2');
  assert.doesNotMatch(got.state, /canvas=|webgl=|links=|across=/, 'start options are not a view');
  assert.equal(await page.evaluate(() => document.getElementById('message').hidden), true);
  assert.deepEqual(page.problems, []);
  await page.close();
});

// A bad start option: one line naming the key, as the hash's; the good ones still apply.
test(`${engine}: a bad start option is one clear message; the viewer starts with the rest`, async () => {
  const page = await openViewer(browser, { query: 'canvas=big&links=50&across=2&webgl=3' });
  const text = await page.evaluate(() => document.getElementById('message').textContent);
  assert.match(text, /^Some of the start options in the URL were not applied: canvas: expected WxH, each 1\.\.8192, got 'big'; webgl: expected 1 \| 2, got '3'$/);
  const i = await info(page);
  assert.equal(i.plates, 100, 'links=50&across=2 applied');
  assert.match(i.context, /WebGL 1\.0/, 'the default WebGL');
  assert.deepEqual(page.problems, []);
  await page.close();
});
