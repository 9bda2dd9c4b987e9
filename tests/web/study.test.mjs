// The HTML study (`stripview study RUNS -o RUNS/study.html`, docs/study.md) served by nginx
// beside the viewer (scripts/serve-web.sh: the site at /, the runs at /runs/): a click on a
// column's name sorts the rows by its numbers (as numbers, not as text), a click on a run opens
// it in the viewer (which draws it: its name and frame count), two checked runs open in
// compare; the small chain maps and the trend plot are pictures the browser decodes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { launch } from './engines.mjs';
import { engine, nativeBin, startNginx, waitFor } from './support.mjs';

// Tensions whose order as text (1200, 2500, 600) is not their order as numbers.
const tensions = { 't600.svr': 600, 't2500.svr': 2500, 't1200.svr': 1200 };
const runs = mkdtempSync(join(tmpdir(), 'stripview-study-'));
for (const [name, t] of Object.entries(tensions))
  execFileSync(nativeBin, ['demo', '--links', '50', '--across', '2', '--frames', '6', '--no-pins', '--no-pulleys',
                           '--tension', `${t}`, '-o', join(runs, name)]);
execFileSync(nativeBin, ['study', runs, '--jobs', '1', '-o', join(runs, 'study.html')]);  // --viewer ../index.html

let server, browser, page;  // one page for the tests (a new page costs seconds on a loaded machine)
before(async () => {
  server = await startNginx(runs);
  browser = await launch(engine);
  page = await browser.newPage();
  page.on('pageerror', (e) => page.problems.push(`page error: ${e.message}`));
});
after(async () => {
  await browser?.close();
  server?.stop();
  rmSync(runs, { recursive: true, force: true });
});

async function studyPage() {
  page.problems = [];
  await page.goto(`${server.url}runs/study.html`);
  return page;
}

// After a click that leaves the study: the viewer's page, drawn once its runs are read.
async function viewerAfterClick() {
  for (let i = 0; i < 400; ++i) {
    const there = await page.evaluate(() => location.pathname === '/index.html' && !!window.stripview).catch(() => false);
    if (there) break;
    await page.waitForTimeout(50);
  }
  await page.evaluate(() => window.stripview.ready);
  return page;
}

const column = (page, name) => page.evaluate((n) => {
  const cells = [...document.querySelectorAll('#study thead th')];
  const k = cells.findIndex((th) => th.textContent === n);
  return [...document.querySelectorAll('#study tbody tr')].map((tr) => [tr.dataset.run, tr.cells[k].dataset.v]);
}, name);
const header = async (page, name) => {
  const k = await page.evaluate((n) => [...document.querySelectorAll('#study thead th')].findIndex((th) => th.textContent === n) + 1, name);
  assert.ok(k > 0, `a column '${name}'`);
  return page.locator(`#study thead th:nth-child(${k})`);
};

test(`${engine}: a click on a column sorts the runs by its numbers; the maps and the trends are drawn`, async () => {
  await studyPage();
  const names = async () => (await column(page, 'file')).map((r) => r[0]);
  assert.deepEqual(await names(), ['t1200.svr', 't2500.svr', 't600.svr']);  // the folder's order, by name
  await (await header(page, 'tension [N]')).click();
  const rows = await column(page, 'tension [N]');
  assert.deepEqual(rows.map((r) => r[0]), ['t600.svr', 't1200.svr', 't2500.svr']);
  assert.deepEqual(rows.map((r) => Number(r[1])), [600, 1200, 2500]);
  await (await header(page, 'tension [N]')).click();  // again: descending
  assert.deepEqual((await column(page, 'tension [N]')).map((r) => r[0]), ['t2500.svr', 't1200.svr', 't600.svr']);
  await (await header(page, 'file')).press('Enter');  // the keyboard sorts too; a file's name as text
  assert.deepEqual(await names(), ['t1200.svr', 't2500.svr', 't600.svr']);
  const pictures = await page.evaluate(() => ({
    maps: [...document.querySelectorAll('.maps img')].map((i) => i.complete && i.naturalWidth),
    trend: [...document.querySelectorAll('figure.trend svg, figure.trend img')].map((e) => e.getBoundingClientRect().width),
  }));
  assert.deepEqual(pictures.maps, [300, 300, 300], 'three chain maps, decoded');
  assert.ok(pictures.trend.length === 1 && pictures.trend[0] > 300, JSON.stringify(pictures.trend));
  assert.deepEqual(page.problems, []);
});

test(`${engine}: a click on a run opens it in the viewer, read from where it is`, async () => {
  await studyPage();
  await page.locator('#study a[data-run="t2500.svr"]').click();
  await viewerAfterClick();
  const i = await waitFor(page, (x) => x.source === 't2500.svr' && x.stats.frames > 0 && x.scan.done && !x.waiting);
  assert.equal(i.frames, 6);
  assert.equal(i.plates, 100);
  assert.ok(server.served('t2500.svr').requests >= 1);
  assert.deepEqual(page.problems, []);
});

test(`${engine}: two checked runs open in compare`, async () => {
  await studyPage();
  assert.equal(await page.evaluate(() => document.getElementById('compare').disabled), true);
  await page.locator('#study tr[data-run="t600.svr"] input.pick').check();
  await page.locator('#study tr[data-run="t1200.svr"] input.pick').check();
  assert.equal(await page.evaluate(() => document.getElementById('compare').disabled), false);
  await page.locator('#compare').click();
  await viewerAfterClick();
  const i = await waitFor(page, (x) => x.source === 't600.svr' && x.compare === 't1200.svr' && x.stats.frames > 0 &&
                                      !x.waiting);
  assert.equal(i.frames, 6);
  assert.deepEqual(page.problems, []);
});
