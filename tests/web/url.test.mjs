// The page opens a run at a URL (?src=): a real nginx (support.mjs's startNginx) serves the
// site and a results folder; the page reads the run by range requests, and what it fetched
// is counted twice, by the page and in nginx's access log. A 404 and a server without range
// support, too.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import { copyFileSync, existsSync, mkdtempSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { launch } from './engines.mjs';
import { compare, decodePng, engine, foregroundPixels, info, nativeBin, screenshot, startNginx, waitFor, webgl }
  from './support.mjs';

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

// A run being written (?follow=1): `stripview demo --append-every` appends 40 frames 100 ms
// apart while the page follows it through nginx; the page's frame count rises to 40, the
// time stays on the newest frame, the scan (range over all frames) ends equal to native
// `info` of the finished file, and the frames were fetched about once (the scan extended,
// not redone).
test(`${engine}: ?follow=1 follows a run being written, to its last frame`, async () => {
  const dir = mkdtempSync(join(tmpdir(), 'stripview-follow-'));
  const path = join(dir, 'growing.svr');
  const frames = 40;
  const server = await startNginx(dir);
  const browser = await launch(engine);
  let writer = null;
  try {
    // The page first (its WebAssembly takes seconds to start), then the writer.
    const page = await pageAt(browser, server, 'range=global');
    writer = spawn(nativeBin, ['demo', '--links', '60', '--across', '2', '--frames', String(frames), '--no-pins',
                               '--append-every', '100', '-o', path], { stdio: 'ignore' });
    const wrote = new Promise((done) => writer.on('exit', done));
    while (!existsSync(path)) await new Promise((r) => setTimeout(r, 10));
    assert.equal(await page.evaluate(() => window.stripview.openUrl('runs/growing.svr', { follow: true })), true);
    assert.ok((await page.evaluate(() => location.search)).includes('follow=1'), 'the address bar says follow=1');
    let i = await waitFor(page, (x) => x.source === 'growing.svr' && x.stats.frames > 0);
    await page.evaluate(() => window.stripview.command('last'));
    const counts = [i.frames];
    for (const t0 = Date.now(); Date.now() - t0 < 60000;) {
      i = await info(page);
      if (i.frames !== counts.at(-1)) {
        counts.push(i.frames);
        assert.equal(i.frame, i.frames - 1, `on the newest frame at ${i.frames} frames`);
      }
      if (i.frames === frames && i.scan.done && !(await page.evaluate(() => window.stripview.following()))) break;
      await page.waitForTimeout(30);
    }
    assert.equal(await wrote, 0, 'the writer finished');
    console.log(`frame counts seen while following: ${counts.join(' ')}`);
    assert.equal(i.frames, frames);
    assert.ok(counts.length >= 4, `the count rose while the page followed: ${counts}`);
    assert.deepEqual(counts, [...counts].sort((a, b) => a - b));
    assert.equal(i.frame, frames - 1, 'ends on the last frame');
    assert.equal(await page.evaluate(() => window.stripview.following()), false, 'stops once the writer finished');
    const native = JSON.parse(execFileSync(nativeBin, ['info', path, '--json']).toString());
    assert.equal(native.being_written, false);
    assert.equal(i.scan.frames, native.frames);
    const stress = native.fields[0];
    assert.equal(i.legend.range, 'global');
    assert.equal(i.scan.range[0], stress.min, 'the scan\'s range is info\'s');
    assert.equal(i.scan.range[1], stress.max);
    const served = server.served('growing.svr');
    const fileBytes = readFileSync(path).length;
    console.log(`following: ${served.bytes} bytes in ${served.requests} requests (file ${fileBytes})`);
    assert.ok(served.bytes < fileBytes * 1.2 + 1e6, `frames fetched about once: ${served.bytes} of ${fileBytes}`);
    assert.deepEqual(page.problems, []);
  } finally {
    writer?.kill();
    await browser.close();
    server.stop();
  }
});

// A server of another origin without the CORS headers (serve-web.sh --no-cors), and a file
// replaced on the server while the page reads it (its ETag changed between range requests):
// one line each, and the run shown stays.
test(`${engine}: a CORS refusal and a file changed under the reader are one line each`, async () => {
  const server = await startNginx(runs);
  const other = await startNginx(runs, ['--no-cors']);
  const dir = mkdtempSync(join(tmpdir(), 'stripview-changed-'));
  copyFileSync(join(runs, 'big.svr'), join(dir, 'run.svr'));
  const changing = await startNginx(dir);
  const browser = await launch(engine);
  try {
    const page = await pageAt(browser, server, 'src=runs/small.svr');
    await waitFor(page, (i) => i.source === 'small.svr' && i.stats.frames > 0 && i.scan.done);
    assert.equal(await page.evaluate((u) => window.stripview.openUrl(u), `${other.url}runs/small-b.svr`), false);
    let text = await page.locator('#message').textContent();
    assert.ok(text.includes('CORS') && text.includes('still showing the previous results'), text);
    assert.ok(!text.includes('\n'), 'one line');
    assert.equal((await info(page)).source, 'small.svr');
    const direct = await fetch(`${other.url}runs/small-b.svr`, { headers: { Range: 'bytes=0-31' } });
    assert.equal(direct.status, 206, 'the other origin serves the file');
    assert.equal(direct.headers.get('access-control-allow-origin'), null, 'without the CORS headers');

    assert.equal(await page.evaluate((u) => window.stripview.openUrl(u), `${changing.url}runs/run.svr`), true);
    const first = await waitFor(page, (i) => i.source === 'run.svr' && i.stats.frames > 0);
    assert.ok(!first.scan.done, 'replaced while the scan reads it');
    // A larger run (every range asked stays inside it): another size, so another ETag.
    execFileSync(nativeBin, ['demo', '--links', '300', '--across', '8', '--frames', '64', '-o', join(dir, 'next.svr')]);
    renameSync(join(dir, 'next.svr'), join(dir, 'run.svr'));
    for (const t0 = Date.now(); !text.includes('changed on the server') && Date.now() - t0 < 10000;) {
      await page.waitForTimeout(50);
      text = await page.locator('#message').textContent();
    }
    assert.ok(text.includes('changed on the server') && text.includes('still showing what was read'), text);
    const after = await info(page);
    assert.equal(after.source, 'run.svr', 'the frames read stay shown');
    assert.ok(after.stats.frames >= first.stats.frames);
    const requests = changing.served('run.svr').requests;
    await page.waitForTimeout(500);
    assert.equal(changing.served('run.svr').requests, requests, 'no more requests for a changed file');
    assert.deepEqual(page.problems, []);
  } finally {
    await browser.close();
    server.stop();
    other.stop();
    changing.stop();
  }
});

// Open URL… and Copy link: the link (?src= and the view as the hash) opened in a new page
// draws the same picture, and so does `stripview render --state LINK` (<= 0.5 % of pixels
// differ by more than 24, the web tolerance of viewer.test.mjs).
test(`${engine}: Open URL…, Copy link, and the link in a new page and in stripview render`, async () => {
  const server = await startNginx(runs);
  const browser = await launch(engine);
  const W = 480, H = 270;
  try {
    const page = await pageAt(browser, server, `canvas=${W}x${H}`);
    await page.click('#open-url');
    await page.fill('#url-input', `${server.url}runs/small.svr`);
    await page.click('#url-form button[type=submit]');
    await waitFor(page, (i) => i.source === 'small.svr' && i.scan.done && !i.waiting);
    for (const [k, v] of [['zoom', '150'], ['time', '0.4'], ['mode', 'simplified'], ['map', 'coolwarm'], ['view', 'top']])
      assert.equal(await page.evaluate(([key, value]) => window.stripview.set(key, value), [k, v]), true, k);
    await waitFor(page, (i) => !i.dirty && !i.waiting);
    await page.waitForTimeout(300);  // the hash follows the view (at most 4 times a second)
    await page.click('#copy-link');
    await page.waitForTimeout(100);
    const text = await page.locator('#message').textContent();
    const link = await page.evaluate(() => window.stripview.link());
    assert.ok(text.endsWith(link), `${text} shows ${link}`);
    assert.equal(new URL(link).searchParams.get('src'), `${server.url}runs/small.svr`, link);
    assert.ok(new URL(link).hash.includes('zoom=150'), link);
    const shown = await screenshot(page, W, H, { legend: false });

    const again = await browser.newPage();
    await again.goto(link);
    await again.evaluate(() => window.stripview.ready);
    await waitFor(again, (i) => i.source === 'small.svr' && i.scan.done && !i.waiting && !i.dirty);
    const opened = await screenshot(again, W, H, { legend: false });
    assert.ok(foregroundPixels(shown) > 0.02 * W * H, 'a chain is drawn');
    const d = compare(shown, opened, 24);
    console.log(`the link in a new page: ${d.differing} pixels differ by > 24`);
    assert.ok(d.fraction <= 0.005, `${d.differing} pixels differ`);

    const png = join(mkdtempSync(join(tmpdir(), 'stripview-link-')), 'link.png');
    execFileSync(nativeBin, ['render', '--state', link, '--width', String(W), '--height', String(H), '--no-legend', '-o', png],
                 { env: { ...process.env, ...(webgl === 2 ? {} : { MESA_GLES_VERSION_OVERRIDE: '2.0' }) } });
    const n = compare(decodePng(readFileSync(png)), shown, 24);
    console.log(`stripview render --state LINK: ${n.differing} pixels differ by > 24`);
    assert.ok(n.fraction <= 0.005, `${n.differing} pixels differ from render --state LINK`);
  } finally {
    await browser.close();
    server.stop();
  }
});

// The large run: a run of STRIPVIEW_URL_TEST_MB megabytes (default the 200)
// made by `stripview demo` at test time. A view of one frame at a time (fixed zoom,
// range=frame) draws its first frame after under 1 MB; scrubbing to 10 random times fetches
// only the frames those times need (nginx's access log); then range=global scans the whole
// run once, equal to native `info`.
const bigMb = Number(process.env.STRIPVIEW_URL_TEST_MB || 200);
test(`${engine}: a ${bigMb} MB run at a URL: first frame under 1 MB, scrubbing fetches only its frames, the scan equals info`, async () => {
  const dir = mkdtempSync(join(tmpdir(), 'stripview-large-'));
  const path = join(dir, 'large.svr');
  const kFrameBytes = 264806;  // a frame of the 300-link, 8-across demo (2400 plates, 120 pins)
  const frames = Math.ceil(bigMb * 1e6 / kFrameBytes);
  let t0 = Date.now();
  execFileSync(nativeBin, ['demo', '--links', '300', '--across', '8', '--frames', String(frames), '--duration',
                           String(frames / 30), '-o', path]);
  const native = JSON.parse(execFileSync(nativeBin, ['info', path, '--json']).toString());
  const bytes = readFileSync(path).length;
  console.log(`made ${bytes} bytes (${frames} frames) and its info in ${Date.now() - t0} ms`);
  const frameBytes = Math.floor(bytes / frames);
  const server = await startNginx(dir);
  const browser = await launch(engine);
  try {
    const page = await pageAt(browser, server, 'src=runs/large.svr&range=frame&zoom=100');
    await waitFor(page, (x) => x.source === 'large.svr' && x.stats.frames > 0 && !x.waiting);
    const atFirst = await page.evaluate(() => window.stripview.fetched().atFirstDraw);
    console.log(`first frame drawn after ${atFirst} bytes of ${bytes}`);
    assert.ok(atFirst < 1e6, `first frame after under 1 MB: ${atFirst}`);
    let seed = 33;
    const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    const before = server.served('large.svr');
    for (let k = 0; k < 10; ++k) {
      const time = native.time_range[0] + random() * (native.time_range[1] - native.time_range[0]);
      await page.evaluate((t) => window.stripview.set('time', t), time);
      await waitFor(page, (x) => !x.waiting && !x.dirty);
    }
    const after = server.served('large.svr');
    const scrubBytes = after.bytes - before.bytes, scrubRequests = after.requests - before.requests;
    console.log(`10 scrubs: ${scrubBytes} bytes in ${scrubRequests} requests (a frame is ${frameBytes} bytes)`);
    // Each time needs the frames around it: at most 2, each one request of at least 256 KiB.
    assert.ok(scrubRequests <= 20 && scrubBytes <= 20 * Math.max(frameBytes, 1 << 18), 'only the frames needed');
    assert.ok(scrubRequests >= 5, 'the scrubs fetched their frames');
    // The main thread's long tasks (over 50 ms, Chromium's longtask entries) while the scan
    // fetches and reads the run, against the same view at rest: what a Worker could take away.
    const longTasks = () => page.evaluate(() => {
      window.svLong = [];
      new PerformanceObserver((l) => { for (const e of l.getEntries()) window.svLong.push(e.duration); })
        .observe({ type: 'longtask', buffered: false });
    });
    const longTaskSummary = () => page.evaluate(() => {
      const d = window.svLong || [];
      return { count: d.length, max: Math.round(Math.max(0, ...d)), total: Math.round(d.reduce((a, b) => a + b, 0)) };
    });
    if (engine === 'chromium') await longTasks();
    t0 = Date.now();
    await page.evaluate(() => window.stripview.set('range', 'global'));
    const i = await waitFor(page, (x) => x.scan.done && !x.waiting && !x.dirty, 240000);
    if (engine === 'chromium') {
      const scanMs = Date.now() - t0, busy = await longTaskSummary();
      await longTasks();
      await page.waitForTimeout(3000);
      const rest = await longTaskSummary();
      console.log(`long tasks during the ${scanMs} ms scan: ${JSON.stringify(busy)}; in 3 s at rest: ${JSON.stringify(rest)}`);
      // The scan goes in time slices and the fetches are asynchronous: no task holds the page
      // for long (here none over 50 ms in 14 s; the bound leaves room for a loaded machine).
      assert.ok(busy.max < 250, `the longest main-thread task while scanning: ${busy.max} ms`);
    }
    const served = server.served('large.svr');
    console.log(`the scan: ${Date.now() - t0} ms; ${served.bytes} bytes in ${served.requests} requests in all`);
    assert.equal(i.frames, native.frames);
    assert.equal(i.scan.frames, native.frames);
    assert.equal(i.scan.range[0], native.fields[0].min, 'the run-wide range is info\'s');
    assert.equal(i.scan.range[1], native.fields[0].max);
    assert.ok(served.bytes <= bytes * 1.05 + 20 * (1 << 18), `the file read about once: ${served.bytes} of ${bytes}`);
    assert.deepEqual(served.statuses, ['206']);
    assert.deepEqual(page.problems, []);
  } finally {
    await browser.close();
    server.stop();
  }
});
