// Takes the README's picture of the web viewer (docs/images/web-viewer.png): the demo chain at
// zoom 100, field coloured with its legend, a plate picked (its strain over the run below).
// Not a test; run by hand after building the viewer:
//   node scripts/readme-screenshot.mjs [out.png]
import { join } from 'node:path';

import { info, repo, screenshot, startBrowser, waitFor } from '../tests/web/support.mjs';

const out = process.argv[2] || join(repo, 'docs/images/web-viewer.png');
const browser = await startBrowser();
try {
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto(`${browser.url}#zoom=100&time=0.6&view=iso&field=1&map=viridis`);
  await page.evaluate(() => window.stripview.ready);
  await waitFor(page, (i) => i.stats.frames > 0 && i.scan.done);
  // Closer in on the tight span, where the bending and the stretch show.
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  const camOf = () => page.evaluate(() => new URLSearchParams(window.stripview.state()).get('cam'));
  const cam = await camOf();
  await page.mouse.wheel(0, -250);
  await page.waitForFunction((c) => new URLSearchParams(window.stripview.state()).get('cam') !== c, cam);
  // Pick a plate near the view's centre: the nearest pixel well inside a plate in an
  // offscreen render of the same view (field coloured, where the pins and pulleys are grey).
  const shot = await screenshot(page, Math.round(box.width), Math.round(box.height), { legend: false });
  const fg = (x, y) => {
    const o = 4 * (y * shot.width + x), c = shot.data.slice(o, o + 3);
    return Math.max(...c) - Math.min(...c) > 60;
  };
  let best = null;
  for (let y = 4; y < shot.height - 4; y += 3)
    for (let x = 4; x < shot.width - 4; x += 3) {
      let inside = true;
      for (let dy = -1; dy <= 1 && inside; ++dy) for (let dx = -1; dx <= 1 && inside; ++dx) inside = fg(x + dx, y + dy);
      const r = Math.hypot(x - shot.width / 2, y - shot.height / 2);
      if (inside && (!best || r < best.r)) best = { x, y, r };
    }
  const f0 = (await info(page)).stats.frames;
  const picked = best ? await page.evaluate(([x, y]) => window.stripview.pick(x, y), [best.x + 0.5, best.y + 0.5]) : -1;
  if (picked < 0) throw new Error(`no plate picked (best pixel: ${JSON.stringify(best)})`);
  // The canvas shows the highlight from the next frame on: wait for it, then for its composite.
  await waitFor(page, (i) => i.stats.frames > f0 && !i.dirty, 120000);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: out });
  console.log(`wrote ${out} (plate ${picked} picked)`);
} finally {
  await browser.close();
}
