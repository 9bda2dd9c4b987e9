// Record video in Debian's headless chromium: the page draws each frame offscreen through the
// viewer core, WebCodecs encodes it, the bundled muxer writes the file, and the download is
// checked by ffprobe (codec, size, frame count); Cancel leaves no download; a streamed file's
// frames are recorded once their slices arrived (sv_record_ready, no message read). Run by
// scripts/test-web.sh after viewer.test.mjs (the same needs: build-web/site, ffprobe).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';

import { info, nativeBin, openViewer, outDir, startBrowser, waitFor } from './support.mjs';

const kCanvas = 'canvas=480x300&links=50&across=2';  // a 100-plate demo: quick in SwiftShader
let browser;

function probe(file) {
  const out = execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-select_streams', 'v:0', '-show_entries',
    'stream=codec_name,width,height,nb_read_frames', '-of', 'default=noprint_wrappers=1', file]).toString();
  return Object.fromEntries(out.trim().split('\n').map((l) => l.split('=')));
}

async function fill(page, fields) {
  for (const [id, value] of Object.entries(fields)) {
    if (id === 'video-format') await page.selectOption(`#${id}`, value);
    else await page.fill(`#${id}`, String(value));
  }
}

before(async () => {
  mkdirSync(outDir, { recursive: true });
  browser = await startBrowser();
});

after(async () => {
  await browser?.close();
});

test('Record video downloads a file that ffprobe reads as asked', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const formats = await page.evaluate(() => window.stripview.videoFormats(160, 96, 5));
  assert.ok(formats.webm || formats.mp4, `no encoder: ${JSON.stringify(formats)}`);
  const t = await page.evaluate(() => window.stripview.info());
  // The demo's t0 .. t1 at speed 1 and 5 fps.
  const frames = String(Math.max(1, Math.round((t.t1 - t.t0) * 5)));
  for (const [format, codec] of [['webm', 'vp9'], ['mp4', 'h264']]) {
    if (!formats[format]) {
      // The control says so and the other is offered.
      const label = await page.locator(`#video-format option[value=${format}]`).textContent();
      assert.match(label, /no encoder in this browser/);
      continue;
    }
    await fill(page, { 'video-format': format, 'video-width': 160, 'video-height': 96, 'video-fps': 5, 'video-sweep': '' });
    const download = page.waitForEvent('download', { timeout: 300000 });
    await page.click('#record');
    const d = await download;
    assert.equal(d.suggestedFilename(), `stripview.${format}`);
    const file = join(outDir, `recorded.${format}`);
    await d.saveAs(file);
    const p = probe(file);
    assert.deepEqual([p.codec_name, p.width, p.height, p.nb_read_frames], [codec, '160', '96', frames], JSON.stringify(p));
    await page.waitForFunction(() => /Recorded/.test(document.getElementById('video-status').textContent));
  }
  // The view is back as it was: the same time as before the recording.
  assert.equal((await page.evaluate(() => window.stripview.info())).time, t.time);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('Cancel stops a recording and leaves no download', async () => {
  const page = await openViewer(browser, { query: kCanvas });
  const formats = await page.evaluate(() => window.stripview.videoFormats(320, 192, 30));
  await fill(page, { 'video-format': formats.webm ? 'webm' : 'mp4', 'video-width': 320, 'video-height': 192, 'video-fps': 30 });
  let downloads = 0;
  page.on('download', () => ++downloads);
  await page.click('#record');
  await page.waitForFunction(() => /frame [2-9]/.test(document.getElementById('video-status').textContent),
    null, { timeout: 120000 });
  await page.click('#record-cancel');
  await page.waitForFunction(() => /cancelled/.test(document.getElementById('video-status').textContent));
  await new Promise((r) => setTimeout(r, 1000));
  assert.equal(downloads, 0);
  assert.equal(await page.locator('#record').isDisabled(), false);
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a streamed file records while its slices still arrive', async () => {
  const file = join(outDir, 'streamed-video.svr');  // 100 plates x 300 frames, 4.5 MB: several File slices
  execFileSync(nativeBin, ['demo', '-o', file, '--links', '50', '--across', '2', '--frames', '300', '--duration', '3']);
  const page = await openViewer(browser, { query: kCanvas });
  const formats = await page.evaluate(() => window.stripview.videoFormats(160, 96, 5));
  const format = formats.webm ? 'webm' : formats.mp4 ? 'mp4' : null;
  assert.ok(format, `no encoder: ${JSON.stringify(formats)}`);
  await page.setInputFiles('#file', file);
  const i = await waitFor(page, (j) => j.source === 'streamed-video.svr');
  console.log(`recording while the scan is at ${JSON.stringify(i.scan)}`);
  const record = (f, sweep) => page.evaluate(async ([format, sweep, t1]) => {
    // The sweep holds the time shown: the run's end, whose slice nothing has asked for yet.
    if (sweep) window.stripview.set('time', t1);
    const blob = await window.stripview.recordVideo({ format, width: 160, height: 96, fps: 5, sweep });
    return Array.from(new Uint8Array(await blob.arrayBuffer()));
  }, [f, sweep, i.t1]);
  for (const [sweep, frames] of [[40, 10], [0, Math.round((i.t1 - i.t0) * 5)]]) {  // 2 s of sweep; t0 .. t1
    const out = join(outDir, `streamed-${sweep}.${format}`);
    writeFileSync(out, Buffer.from(await record(format, sweep)));
    const p = probe(out);
    assert.equal(p.nb_read_frames, String(frames), JSON.stringify(p));
  }
  assert.equal((await info(page)).source, 'streamed-video.svr');
  assert.deepEqual(page.problems, []);
  await page.close();
});
