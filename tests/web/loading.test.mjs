// Loading feedback (chromium): the WebAssembly module's download shown as MB of MB with a
// progress bar, a results file's opening and its field-range scan as frames of frames, and
// the first frame drawn before the scan ends. The progress line's texts are recorded from the
// page's start by a MutationObserver (playwright's addInitScript).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { info, nativeBin, outDir, startBrowser, waitFor } from './support.mjs';

let browser;

before(async () => {
  browser = await startBrowser({ engine: 'chromium' });
});

after(async () => {
  await browser?.close();
});

test('the wasm download, a file opening and its range scan show their progress; the first frame comes first', async () => {
  mkdirSync(outDir, { recursive: true });
  const file = join(outDir, 'long.svr');  // 200 plates x 1500 frames
  execFileSync(nativeBin, ['demo', '-o', file, '--links', '100', '--across', '2', '--frames', '1500', '--duration', '3']);
  const page = await browser.context.newPage();
  await page.addInitScript(() => {
    window.loadingSeen = [];
    new MutationObserver(() => {
      const box = document.getElementById('loading');
      if (!box) return;
      const bar = document.getElementById('loading-bar');
      const last = window.loadingSeen[window.loadingSeen.length - 1];
      const now = { text: document.getElementById('loading-text').textContent, shown: !box.hidden,
                    value: bar.hasAttribute('value') ? bar.value : null, max: bar.max,
                    ...(window.stripview?.module() ? (({ source, stats }) => ({ source, frames: stats.frames }))(
                      window.stripview.info()) : {}) };
      if (!last || last.text !== now.text || last.shown !== now.shown) window.loadingSeen.push(now);
    }).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
  });
  await page.goto(`${browser.url}?canvas=480x300&links=50&across=2`);
  await page.evaluate(() => window.stripview.ready);
  await waitFor(page, (i) => i.stats.frames > 0 && i.scan.done);
  let seen = await page.evaluate(() => window.loadingSeen);
  const wasm = seen.filter((s) => /^Loading the viewer: [\d.]+ of [\d.]+ MB$/.test(s.text));
  assert.ok(wasm.length >= 1, `wasm progress: ${JSON.stringify(seen.slice(0, 6))}`);
  assert.ok(wasm.at(-1).max > 500e3, 'out of the module\'s size');
  assert.ok(seen.some((s) => s.text === 'Starting WebGL…'));
  assert.equal(await page.locator('#loading').isVisible(), false, 'gone once the view is drawn');

  await page.evaluate(() => { window.loadingSeen = []; });
  const drawn = (await info(page)).stats.frames;
  await page.setInputFiles('#file', file);
  const done = await waitFor(page, (i) => i.source === 'long.svr' && i.scan.done && !i.waiting, 120000);
  assert.equal(done.frames, 1500);
  seen = await page.evaluate(() => window.loadingSeen);
  assert.ok(seen.some((s) => /^Opening long\.svr \([\d.]+ MB\)…$/.test(s.text)), JSON.stringify(seen.slice(0, 4)));
  const scan = seen.filter((s) => /^Finding the field range: frame \d+ of 1500$/.test(s.text));
  assert.ok(scan.length >= 2, `scan progress: ${JSON.stringify(seen.map((s) => s.text))}`);
  assert.ok(scan[0].value < 1500 && scan[0].max === 1500, 'a bar of frames of frames');
  assert.ok(scan.some((s) => s.source === 'long.svr' && s.frames > drawn && s.value < 1500),
            'the file drawn while its scan runs');
  console.log(`scan progress shown ${scan.length} times; ${JSON.stringify(scan.slice(0, 3))}`);
  await waitFor(page, () => true);
  assert.equal(await page.locator('#loading').isVisible(), false, 'gone once the scan is done');
  await page.close();
});
