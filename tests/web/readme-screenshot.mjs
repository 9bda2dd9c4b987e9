// Takes the README's picture of the web viewer (docs/images/web-viewer.png): the demo chain at
// zoom 100, field coloured with its legend, a plate picked. Not a test; run by hand after
// building the viewer:   node tests/web/readme-screenshot.mjs [out.png]
import { join } from 'node:path';

import { repo, screenshot, startBrowser, waitFor } from './support.mjs';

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
  await page.mouse.wheel(0, -250);
  await page.waitForTimeout(300);
  // Pick a plate near the view's centre: the nearest pixel well inside the chain in an
  // offscreen render of the same view.
  const shot = await screenshot(page, Math.round(box.width), Math.round(box.height), { legend: false });
  const bg = shot.data.slice(0, 3);
  const fg = (x, y) => {
    const o = 4 * (y * shot.width + x);
    return Math.abs(shot.data[o] - bg[0]) + Math.abs(shot.data[o + 1] - bg[1]) + Math.abs(shot.data[o + 2] - bg[2]) > 80;
  };
  let best = null;
  for (let y = 4; y < shot.height - 4; y += 3)
    for (let x = 4; x < shot.width - 4; x += 3) {
      let inside = true;
      for (let dy = -3; dy <= 3 && inside; ++dy) for (let dx = -3; dx <= 3 && inside; ++dx) inside = fg(x + dx, y + dy);
      const r = Math.hypot(x - shot.width / 2, y - shot.height / 2);
      if (inside && (!best || r < best.r)) best = { x, y, r };
    }
  const picked = best ? await page.evaluate(([x, y]) => window.stripview.pick(x, y), [best.x + 0.5, best.y + 0.5]) : -1;
  await page.waitForTimeout(3000);  // the canvas shows the highlight from the next frame on
  await page.screenshot({ path: out });
  console.log(`wrote ${out} (plate ${picked} picked)`);
} finally {
  await browser.close();
}
