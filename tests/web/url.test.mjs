// The page opens a run at a URL (?src=): a real nginx (support.mjs's startNginx) serves the
// site and a results folder; the page reads the run by range requests, and what it fetched
// is counted twice, by the page and in nginx's access log. A 404 and a server without range
// support, too.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { launch } from './engines.mjs';
import { engine, info, nativeBin, startNginx, waitFor, webgl } from './support.mjs';

const runs = mkdtempSync(join(tmpdir(), 'stripview-runs-'));
execFileSync(nativeBin, ['demo', '--links', '300', '--across', '8', '--frames', '60', '-o', join(runs, 'big.svr')]);
execFileSync(nativeBin, ['demo', '--links', '60', '--across', '2', '--frames', '10', '-o', join(runs, 'small.svr')]);
execFileSync(nativeBin, ['demo', '--links', '60', '--across', '2', '--frames', '10', '--tension', '2500', '-o',
                         join(runs, 'small-b.svr')]);
writeFileSync(join(runs, 'notes.svr'), 'not results\n');
const native = JSON.parse(execFileSync(nativeBin, ['info', join(runs, 'big.svr'), '--json']).toString());
const bigBytes = readFileSync(join(runs, 'big.svr')).length;

async function pageAt(browser, server, query) {
  const page = await browser.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`page error: ${e.message}`));
  const q = webgl === 2 ? `${query}&webgl=2` : query;
  await page.goto(`${server.url}index.html?${q}`);
  await page.evaluate(() => window.stripview.ready);
  return page;
}

test(`${engine}: ?src= opens a run at a URL by range requests, counted by the page and by nginx`, async () => {
  const server = await startNginx(runs);
  const browser = await launch(engine);
  try {
    const page = await pageAt(browser, server, 'src=runs/big.svr');
    const first = await waitFor(page, (i) => i.source === 'big.svr' && i.stats.frames > 0);
    const atFirst = await page.evaluate(() => window.stripview.fetched().atFirstDraw);
    console.log(`first frame drawn with ${atFirst} bytes fetched of ${bigBytes}`);
    assert.ok(atFirst < 1e6, `the first frame drawn after fetching under 1 MB: ${atFirst} of ${bigBytes}`);
    const i = await waitFor(page, (x) => x.scan.done && !x.waiting, 120000);
    assert.equal(i.plates, native.plates);
    assert.equal(i.frames, native.frames);
    assert.equal(first.plates, native.plates);
    const fetched = await page.evaluate(() => window.stripview.fetched());
    const served = server.served('big.svr');
    assert.deepEqual(served.statuses, ['206'], 'every request a range request');
    assert.equal(fetched.bytes, served.bytes, 'the page counted what nginx sent');
    assert.equal(fetched.requests, served.requests);
    assert.ok(served.bytes <= bigBytes * 1.05, `the scan read the file about once: ${served.bytes} of ${bigBytes}`);
    console.log(`the whole scan: ${served.bytes} bytes in ${served.requests} requests (file ${bigBytes})`);
    assert.deepEqual(page.problems, []);
  } finally {
    await browser.close();
    server.stop();
  }
});

test(`${engine}: ?compare= reads the second run at a URL too`, async () => {
  const server = await startNginx(runs);
  const browser = await launch(engine);
  try {
    const page = await pageAt(browser, server, 'src=runs/small.svr&compare=runs/small-b.svr');
    await waitFor(page, (i) => i.source === 'small.svr' && i.compare === 'small-b.svr' &&
                               i.stats.frames > 0 && !i.waiting);
    assert.ok(server.served('small-b.svr').requests >= 1);
    assert.deepEqual(server.served('small-b.svr').statuses, ['206']);
  } finally {
    await browser.close();
    server.stop();
  }
});

test(`${engine}: a 404 and a file that is not results are one line each; the run shown stays`, async () => {
  const server = await startNginx(runs);
  const browser = await launch(engine);
  try {
    const page = await pageAt(browser, server, 'src=runs/small.svr');
    await waitFor(page, (i) => i.source === 'small.svr' && i.stats.frames > 0 && i.scan.done);
    for (const [src, words] of [['runs/missing.svr', 'HTTP 404'], ['runs/notes.svr', 'not a stripview results file']]) {
      assert.equal(await page.evaluate((u) => window.stripview.openUrl(u), src), false);
      const text = await page.locator('#message').textContent();
      assert.ok(text.includes(words) && text.includes('still showing the previous results'), text);
      assert.equal((await info(page)).source, 'small.svr');
    }
  } finally {
    await browser.close();
    server.stop();
  }
});

test(`${engine}: a server without range support: a small run is read whole`, async () => {
  const server = await startNginx(runs, ['--no-ranges']);
  const browser = await launch(engine);
  try {
    const page = await pageAt(browser, server, 'src=runs/small.svr');
    const i = await waitFor(page, (x) => x.source === 'small.svr' && x.stats.frames > 0 && x.scan.done);
    assert.equal(i.plates, 120);
    const fetched = await page.evaluate(() => window.stripview.fetched());
    assert.equal(fetched.whole, true);
    assert.deepEqual(server.served('small.svr').statuses, ['200']);
    assert.equal(server.served('small.svr').requests, 1);
  } finally {
    await browser.close();
    server.stop();
  }
});
