// The browser's Record video timed (BENCHMARKS.md): the default demo chain (1000 plates) from
// the fitted iso view, 1280x720 at 30 fps, in Debian's headless chromium (SwiftShader WebGL,
// its WebCodecs encoders). Usage: node bench/web/video-bench.mjs [webm|mp4 ...]
import { openViewer, startBrowser } from '../../tests/web/support.mjs';

const formats = process.argv.slice(2).length ? process.argv.slice(2) : ['webm', 'mp4'];
const browser = await startBrowser();
try {
  const page = await openViewer(browser, { query: 'canvas=480x300' });
  for (const format of formats) {
    const r = await page.evaluate(async (f) => {
      const t0 = performance.now();
      let frames = 0;
      const blob = await window.stripview.recordVideo({ format: f, width: 1280, height: 720, fps: 30,
        onProgress: (done) => { frames = done; } });
      return { seconds: (performance.now() - t0) / 1000, frames, bytes: blob.size };
    }, format);
    console.log(`${format}: ${r.frames} frames 1280x720 in ${r.seconds.toFixed(1)} s (${(r.bytes / 1e6).toFixed(2)} MB)`);
  }
  await page.close();
} finally {
  await browser.close();
}
