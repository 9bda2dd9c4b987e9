// Where the web viewer's frames spend their time in WebGL calls: every method of the WebGL
// context is wrapped (before the page loads) to add up its calls and wall time, over a few
// seconds of the demo playing in headless Chromium (SwiftShader), 1280x720. A call that waits
// for the GPU process shows with a large total; state reads (getParameter) did, before the
// viewer stopped reading the state back in its own context (docs/benchmark-history.md, "The
// page waited for the GPU"). A benchmark, not a test: it prints what it measured and never fails on it.
//
//   node bench/web/bench-gl-calls.mjs [--seconds 6] [--top 20]
//
// Needs the Emscripten build in build-web/site (STRIPVIEW_WEB_DIR to point elsewhere).
import { parseArgs } from 'node:util';

import { info, startBrowser, waitFor } from '../../tests/web/support.mjs';

const { values: opt } = parseArgs({
  options: { seconds: { type: 'string', default: '6' }, top: { type: 'string', default: '20' } },
});

const browser = await startBrowser();
try {
  const page = await browser.context.newPage();
  await page.addInitScript(() => {
    const calls = (window.__glCalls = {});
    for (const C of [window.WebGLRenderingContext, window.WebGL2RenderingContext].filter(Boolean)) {
      for (const name of Object.getOwnPropertyNames(C.prototype)) {
        const d = Object.getOwnPropertyDescriptor(C.prototype, name);
        if (!d || typeof d.value !== 'function') continue;
        const f = d.value;
        const byArgument = ['getParameter', 'isEnabled', 'getVertexAttrib'].includes(name);
        C.prototype[name] = function (...args) {
          const t0 = performance.now();
          const r = f.apply(this, args);
          const ms = performance.now() - t0;
          const key = byArgument ? `${name}(0x${Number(args[args.length - 1]).toString(16)})` : name;
          const e = calls[key] || (calls[key] = { n: 0, ms: 0, max: 0 });
          e.n += 1, e.ms += ms, e.max = Math.max(e.max, ms);
          return r;
        };
      }
    }
  });
  await page.goto(`${browser.url}?canvas=1280x720#speed=0.05&range=frame`);
  await page.evaluate(() => window.stripview.ready);
  await waitFor(page, (i) => i.stats.frames > 0 && i.scan.done && !i.waiting && !i.dirty);
  await page.evaluate(() => window.stripview.command('play'));
  await page.waitForTimeout(2000);  // warm-up: the first frames compile and upload
  await page.evaluate(() => { for (const k of Object.keys(window.__glCalls)) delete window.__glCalls[k]; });
  const a = await info(page), t0 = Date.now();
  await page.waitForTimeout(Number(opt.seconds) * 1000);
  const b = await info(page), wall = (Date.now() - t0) / 1000;
  const calls = await page.evaluate(() => window.__glCalls);
  const frames = b.stats.frames - a.stats.frames;
  console.log(`# ${frames} frames in ${wall.toFixed(1)} s (${(frames / wall).toFixed(2)} fps), ` +
              `the viewer's CPU side of the last: ${b.stats.ms.toFixed(1)} ms`);
  console.log('# call                                     calls   total ms   ms a frame   max ms');
  for (const [k, e] of Object.entries(calls).sort((x, y) => y[1].ms - x[1].ms).slice(0, Number(opt.top)))
    console.log(`${k.padEnd(40)} ${String(e.n).padStart(7)} ${e.ms.toFixed(1).padStart(10)} ` +
                `${(e.ms / Math.max(1, frames)).toFixed(2).padStart(12)} ${e.max.toFixed(1).padStart(8)}`);
} finally {
  await browser.close();
}
