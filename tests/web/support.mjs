// Shared by the browser tests: the browser (STRIPVIEW_BROWSER=chromium, the default, or
// firefox: engines.mjs, never a downloaded browser), the WebGL version asked
// (STRIPVIEW_WEBGL=2: every page opens with ?webgl=2), the viewer served from 127.0.0.1, PNG
// decoding and image comparison.
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import net from 'node:net';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

import { PNG } from 'pngjs';

import { serve } from '../../web/serve.mjs';
import { launch } from './engines.mjs';

export const repo = resolve(import.meta.dirname ?? new URL('.', import.meta.url).pathname, '../..');
export const siteDir = process.env.STRIPVIEW_WEB_DIR || join(repo, 'build-web/site');
export const nativeBin = process.env.STRIPVIEW_BIN || join(repo, 'build/stripview');
export const outDir = process.env.STRIPVIEW_WEB_OUT || join(repo, 'build-web/test-output');
export const engine = process.env.STRIPVIEW_BROWSER || 'chromium';
export const webgl = process.env.STRIPVIEW_WEBGL === '2' ? 2 : 1;

// One browser with a fresh profile, and the site's server; close() ends both. options: as
// engines.mjs launch() (viewport, hasTouch, chromiumArgs, firefoxPrefs, ...), and engine.
export async function startBrowser(options = {}) {
  const browser = await launch(options.engine || engine, options);
  const { server, url } = await serve(siteDir, 0);
  return {
    context: browser,
    engine: browser.engine,
    profile: browser.profile,
    url,
    async close() {
      await browser.close();
      server.close();
    },
  };
}

// Opens the viewer at `query` + `hash` and waits until it has drawn, then opens `file`
// (a path) through the file input when given; collects console errors, page errors and
// failed requests in page.problems.
export async function openViewer(browser, { query = '', hash = '', file = '' } = {}) {
  const page = await browser.context.newPage();
  page.problems = [];
  page.on('console', (m) => { if (m.type() === 'error') page.problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => page.problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => page.problems.push(`request failed: ${r.url()}`));
  if (webgl === 2 && !/(^|&)webgl=/.test(query)) query = query ? `${query}&webgl=2` : 'webgl=2';
  await page.goto(`${browser.url}${query ? '?' + query : ''}${hash ? '#' + hash : ''}`);
  await page.evaluate(() => window.stripview.ready);
  // Drawn after the scan: the auto zoom and the global range are the run's from then on.
  await waitFor(page, (i) => i.stats.frames > 0 && i.scan.done && !i.waiting && !i.dirty);
  if (file) {
    const before = await info(page);
    await page.setInputFiles('#file', file);
    const name = file.split('/').pop();
    await waitFor(page, (i) => i.source === name && i.stats.frames > before.stats.frames && i.scan.done && !i.waiting &&
                           !i.dirty);
  }
  return page;
}

const freePort = () => new Promise((done) => {
  const s = net.createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => done(p)); });
});
const accepting = (port) => new Promise((done) => {
  const c = net.connect(port, '127.0.0.1', () => { c.end(); done(true); }).on('error', () => done(false));
});

// A real nginx (scripts/serve-web.sh, the configuration users run) over the site and the
// folder `results` (at /runs/); `extra`: more options of the script. stop() ends it.
export async function startNginx(results, extra = []) {
  const port = await freePort();
  const prefix = mkdtempSync(join(tmpdir(), 'stripview-nginx-'));
  const child = spawn('bash', [join(repo, 'scripts/serve-web.sh'), '--site', siteDir, '--results', results,
                               '--listen', `127.0.0.1:${port}`, '--prefix', prefix, ...extra],
                      { stdio: 'ignore', detached: true });
  for (let i = 0; i < 200 && !(await accepting(port)); ++i) await new Promise((r) => setTimeout(r, 25));
  return {
    url: `http://127.0.0.1:${port}/`,
    // Body bytes and requests nginx served for /runs/NAME, and their statuses.
    served(name) {
      const log = existsSync(join(prefix, 'access.log')) ? readFileSync(join(prefix, 'access.log'), 'utf8') : '';
      const lines = log.split('\n').filter((l) => l.includes(`"GET /runs/${name} `));
      const fields = lines.map((l) => l.slice(l.indexOf('" ', l.indexOf('GET')) + 2).split(' '));
      return { bytes: fields.reduce((s, f) => s + Number(f[2]), 0), requests: lines.length,
               statuses: [...new Set(fields.map((f) => f[0]))] };
    },
    stop() { try { process.kill(-child.pid, 'SIGTERM'); } catch { /* gone */ } },
  };
}

export const info = (page) => page.evaluate(() => window.stripview.info());

// Polls the viewer's info() until pred(info) holds.
export async function waitFor(page, pred, timeoutMs = 60000) {
  const t0 = Date.now();
  for (;;) {
    const i = await info(page);
    if (pred(i)) return i;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting; last info: ${JSON.stringify(i).slice(0, 800)}`);
    await page.waitForTimeout(50);
  }
}

// The viewer's offscreen screenshot (the renderer's own pixels) as a decoded PNG.
export async function screenshot(page, width, height, options = {}) {
  const bytes = await page.evaluate(([w, h, o]) => Array.from(window.stripview.screenshot(w, h, o)),
                                    [width, height, options]);
  return PNG.sync.read(Buffer.from(bytes));
}

export const decodePng = (buffer) => PNG.sync.read(buffer);
export const encodePng = (png) => PNG.sync.write(png);

// Per-pixel comparison in the manner of the native image tests (compareImages): a pixel
// differs when a colour channel is off by more than `threshold`.
export function compare(a, b, threshold) {
  if (a.width !== b.width || a.height !== b.height)
    throw new Error(`sizes differ: ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  let differing = 0, sum = 0, max = 0;
  const diff = new PNG({ width: a.width, height: a.height });
  for (let i = 0; i < a.data.length; i += 4) {
    let d = 0;
    for (let c = 0; c < 3; ++c) {
      const e = Math.abs(a.data[i + c] - b.data[i + c]);
      d = Math.max(d, e);
      sum += e;
    }
    max = Math.max(max, d);
    if (d > threshold) ++differing;
    const grey = (a.data[i] + a.data[i + 1] + a.data[i + 2]) / 12;
    diff.data[i] = d > threshold ? 128 + d / 2 : d > 0 ? 128 + d / 2 : grey;
    diff.data[i + 1] = d > threshold ? 0 : d > 0 ? 128 + d / 2 : grey;
    diff.data[i + 2] = d > 0 ? 0 : grey;
    diff.data[i + 3] = 255;
  }
  return { differing, fraction: differing / (a.width * a.height), max, mean: sum / (a.width * a.height * 3), diff };
}

// Pixels that differ from the background colour (the first pixel's) by more than 16.
export function foregroundPixels(png) {
  const bg = png.data.slice(0, 3);
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - bg[0]) + Math.abs(png.data[i + 1] - bg[1]) + Math.abs(png.data[i + 2] - bg[2]) > 16) ++n;
  }
  return n;
}
