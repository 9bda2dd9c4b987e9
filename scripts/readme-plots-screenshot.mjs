// Takes docs/web-viewer.md's picture of the web viewer's plots panel (docs/images/web-viewer-plots.png):
// the demo chain coloured by strain, three plates' strain and stress over the run (one picked
// by a click on the view, two added from the chain map), the chain map of strain by plate and
// the time line in both. Not a test; run by hand after building the viewer:
//   node scripts/readme-plots-screenshot.mjs [out.png]
import { join } from 'node:path';

import { info, repo, startBrowser, waitFor } from '../tests/web/support.mjs';

const out = process.argv[2] || join(repo, 'docs/images/web-viewer-plots.png');
const browser = await startBrowser({ viewport: { width: 1400, height: 1000 } });
try {
  const page = await browser.context.newPage();
  await page.goto(`${browser.url}#zoom=100&time=0.6&view=iso&colorby=strain&map=viridis&pulleys=off`);
  await page.evaluate(() => window.stripview.ready);
  await waitFor(page, (i) => i.stats.frames > 0 && i.scan.done);
  await page.waitForFunction(() => window.stripview.chainMap.done(), null, { timeout: 120000 });
  // Three plates through the chain map (a click picks the plate under it), then both quantities.
  const m = await page.evaluate(() => window.stripview.chainMap.info());
  const box = await page.locator('#chain-map').boundingBox();
  const plates = [120, 400, 760];
  for (const [k, plate] of plates.entries()) {
    const x = m.area.x0 + ((plate + 0.5) / m.columns) * (m.area.x1 - m.area.x0);
    const y = m.area.y0 + 0.5 * (m.area.y1 - m.area.y0);
    if (k === 0) await page.mouse.click(box.x + x, box.y + y);
    else await page.evaluate((list) => window.stripview.plots.setPlates(list), plates.slice(0, k + 1));
  }
  await page.evaluate(() => window.stripview.plots.setQuantities(['strain', 'field:stress']));
  await page.waitForFunction(() => window.stripview.plots.done(), null, { timeout: 120000 });
  const f0 = (await info(page)).stats.frames;
  await page.evaluate(() => window.stripview.set('time', 0.6));
  // The hover readout of a cell.
  await page.mouse.move(box.x + m.area.x0 + 0.3 * (m.area.x1 - m.area.x0), box.y + m.area.y0 + 0.4 * (m.area.y1 - m.area.y0));
  // The view drawn at that time, then its composite on the page.
  await waitFor(page, (i) => i.stats.frames > f0 && !i.dirty, 120000);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: out });
  console.log(`wrote ${out} (plates ${plates.join(', ')})`);
} finally {
  await browser.close();
}
