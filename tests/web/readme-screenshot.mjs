// Takes the README's picture of the web viewer (docs/images/web-viewer.png): the demo chain at
// zoom 100, field coloured with its legend, a plate picked. Not a test; run by hand after
// building the viewer:   node tests/web/readme-screenshot.mjs [out.png]
import { join } from 'node:path';

import { info, repo, startBrowser, waitFor } from './support.mjs';

const out = process.argv[2] || join(repo, 'docs/images/web-viewer.png');
const browser = await startBrowser();
try {
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(`${browser.url}#zoom=100&time=0.6&view=iso&field=1&map=viridis`);
  await page.evaluate(() => window.stripview.ready);
  await waitFor(page, (i) => i.stats.frames > 0 && i.scan.done);
  // Closer in on the tight span, where the bending and the stretch show.
  const box = await page.locator('#canvas').boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await page.mouse.wheel(0, -500);
  await page.waitForTimeout(300);
  // Pick the plate under the view's centre.
  const cx = box.width / 2, cy = box.height / 2;
  let picked = -1;
  for (let r = 0; r < 200 && picked < 0; r += 4) {
    for (const [dx, dy] of [[0, r], [0, -r], [r, 0], [-r, 0]]) {
      picked = await page.evaluate(([x, y]) => window.stripview.pick(x, y), [cx + dx, cy + dy]);
      if (picked >= 0) break;
    }
  }
  const i = await info(page);
  await waitFor(page, (j) => j.stats.frames > i.stats.frames);
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
  console.log(`wrote ${out} (plate ${picked} picked)`);
} finally {
  await browser.close();
}
