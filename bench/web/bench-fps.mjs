// Frames per second of the web viewer in headless Chromium (SwiftShader, the CPU), playing the
// demo chain in a 1280x720 canvas, with the level of detail on (lod=auto, the default: on
// software GL coarser while moving), at the still picture's tolerance in every frame (lod=fine)
// and off, in turns so that a change in a shared machine's load hits both alike. A benchmark, not a
// test: it prints what it measured and never fails on a figure (BENCHMARKS.md has them).
//
//   node bench/web/bench-fps.mjs [--seconds 8] [--rounds 2] [--size 1280x720] [--query links=50&across=2]
//
// Needs the Emscripten build in build-web/site (scripts/test-web.sh builds it) and
// `npm ci --prefix tests/web`. Per run: the page presents frames while playing (the viewer
// draws each animation frame while the time moves); fps = frames drawn / wall seconds over the
// window, after a warm-up; beside it the viewer's own frame rate (its last second), the CPU
// side of the last frame, and the GPU time where EXT_disjoint_timer_query exists.
import { parseArgs } from 'node:util';
import { execFileSync } from 'node:child_process';

import { info, openViewer, startBrowser, waitFor } from '../../tests/web/support.mjs';

const { values: opt } = parseArgs({
  options: {
    seconds: { type: 'string', default: '8' },
    rounds: { type: 'string', default: '2' },
    size: { type: 'string', default: '1280x720' },
    query: { type: 'string', default: '' },
  },
});
const seconds = Number(opt.seconds), rounds = Number(opt.rounds);
const [W, H] = opt.size.split('x').map(Number);
const load = () => { try { return execFileSync('uptime', { encoding: 'utf8' }).trim(); } catch { return '?'; } };

const browser = await startBrowser();
try {
  const query = `canvas=${W}x${H}${opt.query ? '&' + opt.query : ''}`;
  const page = await openViewer(browser, { query, hash: 'speed=0.05&range=frame' });
  const first = await info(page);
  console.log(`# ${first.plates} plates, canvas ${W}x${H}, ${first.context}`);
  console.log(`# ${first.batching}`);
  console.log(`# load before: ${load()}`);
  const gpu = () => page.evaluate(() => {
    const g = window.stripview.module().svGpu;
    return g ? { supported: g.supported, ms: g.ms } : null;
  });
  const results = { auto: [], fine: [], off: [] };
  for (let r = 0; r < rounds; ++r) {
    for (const lod of ['auto', 'fine', 'off']) {
      await page.evaluate((v) => window.stripview.set('lod', v), lod);
      await page.evaluate(() => window.stripview.command('play'));
      // Warm-up: two frames at this setting (the first may compile or upload).
      const w = await info(page);
      await waitFor(page, (i) => i.stats.frames >= w.stats.frames + 2, 120000);
      const a = await info(page), t0 = Date.now();
      await page.waitForTimeout(seconds * 1000);
      let b = await info(page);
      if (b.stats.frames < a.stats.frames + 2) b = await waitFor(page, (i) => i.stats.frames >= a.stats.frames + 2, 120000);
      const wall = (Date.now() - t0) / 1000;
      await page.evaluate(() => window.stripview.command('pause'));
      const frames = b.stats.frames - a.stats.frames;
      const g = await gpu();
      const row = {
        lod, frames, wall, fps: frames / wall, viewerFps: b.stats.fps, cpuMs: b.stats.ms, vertices: b.stats.vertices,
        drawCalls: b.stats.drawCalls, coarser: b.stats.coarser,
        gpuMs: g && g.supported ? g.ms : null, gpuTimer: g ? g.supported : null,
      };
      results[lod].push(row);
      console.log(`lod=${lod}: ${row.fps.toFixed(2)} fps (${frames} frames in ${wall.toFixed(1)} s; viewer ` +
                  `${row.viewerFps.toFixed(2)} fps), ${row.cpuMs.toFixed(1)} ms CPU, ` +
                  `${row.gpuTimer ? (row.gpuMs === null ? 'GPU time pending' : row.gpuMs.toFixed(1) + ' ms GPU') :
                    'no EXT_disjoint_timer_query'}, ${row.vertices} vertices, ${row.drawCalls} draw calls, ` +
                  `${row.coarser} plates coarser`);
    }
  }
  console.log(`# load after: ${load()}`);
  if (page.problems.length) console.log(`# page problems: ${page.problems.join('; ')}`);
  const median = (v) => { const s = [...v].sort((x, y) => x - y); return s[Math.floor((s.length - 1) / 2)]; };
  console.log(JSON.stringify({
    schema: 'stripview-web-fps/1', width: W, height: H, plates: first.plates, context: first.context,
    medianFps: Object.fromEntries(Object.entries(results).map(([k, v]) => [k, median(v.map((r) => r.fps))])), results,
  }));
} finally {
  await browser.close();
}
