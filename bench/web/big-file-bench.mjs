// A results file of about 1 GB through the web viewer's file input (headless Chromium): time
// to the first frame, to the end of the global range scan, per frame while playing, per scrub
// (a random time, until drawn), and the memory of the browser's processes (resident set, all
// of them, sampled every 200 ms) beside the file's size: File slices are kept in a 256 MiB
// LRU cache (web/viewer.js), so the memory must stay far under the file. A benchmark, not a
// test: it prints what it measured (BENCHMARKS.md has the figures).
//
//   node bench/web/big-file-bench.mjs [--file big.svr] [--frames 9300]
//
// Without --file it writes build-web/big.svr with `stripview demo --frames N` (1000 plates;
// 9300 frames are 1.006 GB). Needs the Emscripten build and `npm ci --prefix tests/web`.
import { execFileSync } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';

import { info, nativeBin, openViewer, repo, startBrowser, waitFor } from '../../tests/web/support.mjs';

const { values: opt } = parseArgs({
  options: { file: { type: 'string', default: '' }, frames: { type: 'string', default: '9300' } },
});
const load = () => execFileSync('uptime', { encoding: 'utf8' }).trim();
let file = opt.file;
if (!file) {
  file = join(repo, 'build-web/big.svr');
  if (!existsSync(file)) {
    const t0 = Date.now();
    execFileSync(nativeBin, ['demo', '-o', file, '--frames', opt.frames, '--duration', String(Number(opt.frames) / 600)]);
    console.log(`# wrote ${file} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  }
}
const bytes = statSync(file).size;
const name = file.split('/').pop();

// The resident set of the browser: every process whose command line names its profile, and
// their descendants (the renderer, GPU and utility processes).
function browserRss(profile) {
  const rows = execFileSync('ps', ['-eo', 'pid=,ppid=,rss=,args='], { encoding: 'utf8' }).trim().split('\n')
    .map((l) => { const m = l.trim().match(/^(\d+)\s+(\d+)\s+(\d+)\s+(.*)$/); return m && { pid: +m[1], ppid: +m[2], rss: +m[3], args: m[4] }; })
    .filter(Boolean);
  const inside = new Set(rows.filter((r) => r.args.includes(profile)).map((r) => r.pid));
  for (let grew = true; grew;) {
    grew = false;
    for (const r of rows) if (!inside.has(r.pid) && inside.has(r.ppid)) { inside.add(r.pid); grew = true; }
  }
  return rows.filter((r) => inside.has(r.pid)).reduce((s, r) => s + r.rss * 1024, 0);
}

const browser = await startBrowser();
let peak = 0;
const sampler = setInterval(() => { peak = Math.max(peak, browserRss(browser.profile)); }, 200);
const MB = (b) => (b / 1e6).toFixed(0);
try {
  const page = await openViewer(browser, { query: 'canvas=1280x720' });
  const idle = browserRss(browser.profile);
  console.log(`# ${name}: ${(bytes / 1e9).toFixed(3)} GB; browser at rest on the demo: ${MB(idle)} MB resident; ${load()}`);
  const before = (await info(page)).stats.frames;
  let t0 = Date.now();
  await page.setInputFiles('#file', file);
  const first = await waitFor(page, (i) => i.source === name && i.stats.frames > before && !i.waiting, 600000);
  const tFirst = (Date.now() - t0) / 1000;
  const done = await waitFor(page, (i) => i.scan.done, 1800000);
  const tScan = (Date.now() - t0) / 1000;
  const afterScan = peak;
  console.log(`open: first frame after ${tFirst.toFixed(2)} s; global range scan of ${done.frames} frames done after ` +
              `${tScan.toFixed(1)} s (${(bytes / 1e6 / tScan).toFixed(0)} MB/s); ${first.plates} plates`);
  // Playing: frames drawn over 6 s of wall time, the viewer's CPU side of the last one.
  await page.evaluate(() => window.stripview.command('play'));
  await page.waitForTimeout(1000);
  const p0 = await info(page);
  t0 = Date.now();
  await page.waitForTimeout(6000);
  const p1 = await info(page);
  const secs = (Date.now() - t0) / 1000;
  await page.evaluate(() => window.stripview.command('pause'));
  console.log(`play: ${((p1.stats.frames - p0.stats.frames) / secs).toFixed(1)} frames drawn per second, ` +
              `simulation time ${p0.time.toFixed(3)} -> ${p1.time.toFixed(3)} s, last frame ${p1.stats.ms.toFixed(1)} ms CPU`);
  // Scrubbing: 20 random times across the file, each until drawn with its bytes read.
  const lat = [];
  for (let k = 0; k < 20; ++k) {
    const t = ((k * 7919) % 1000) / 1000 * done.t1;
    const i = await info(page);
    const s0 = Date.now();
    await page.evaluate((v) => window.stripview.set('time', String(v)), t);
    await waitFor(page, (j) => j.stats.frames > i.stats.frames && !j.waiting && !j.dirty, 60000);
    lat.push(Date.now() - s0);
  }
  lat.sort((a, b) => a - b);
  console.log(`scrub: 20 random times, median ${lat[10]} ms, max ${lat[19]} ms until drawn`);
  const heap = await page.evaluate(() => window.stripview.module().HEAPU8.length);
  console.log(`memory: browser peak ${MB(peak)} MB resident (${MB(afterScan)} MB by the end of the scan), ` +
              `${MB(peak - idle)} MB over the demo at rest, for a ${MB(bytes)} MB file; wasm heap ${MB(heap)} MB; ${load()}`);
  if (page.problems.length) console.log(`problems: ${page.problems.join('; ')}`);
  await page.close();
} finally {
  clearInterval(sampler);
  await browser.close();
}
