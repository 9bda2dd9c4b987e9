// The viewer in a browser with WebGL turned off (chromium --disable-webgl --disable-3d-apis,
// firefox-esr with webgl.disabled): one plain sentence in place of the view saying what is
// missing and what to try, the exact failure in the status line. STRIPVIEW_BROWSER picks the
// engine (support.mjs).
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { engine, startBrowser } from './support.mjs';

let browser;

before(async () => {
  browser = await startBrowser({ chromiumArgs: ['--disable-webgl', '--disable-3d-apis'],
                                 firefoxPrefs: { 'webgl.disabled': true } });
});

after(async () => {
  await browser?.close();
});

for (const query of ['', '?webgl=2']) {
  test(`${engine}, WebGL off${query ? ', WebGL 2 asked' : ''}: the view says what is missing and what to try`, async () => {
    const page = await browser.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${browser.url}${query}`);
    await page.locator('#unavailable').waitFor();
    const text = await page.locator('#unavailable').textContent();
    assert.match(text, /needs WebGL/);
    assert.match(text, /hardware acceleration/);
    assert.match(text, /another browser/);
    assert.equal((text.match(/[.!?](\s|$)/g) || []).length, 1, `one sentence: ${text}`);
    assert.equal(await page.evaluate(() => document.getElementById('canvas')), null, 'no canvas in its place');
    assert.equal(await page.locator('#panel').isVisible(), false, 'no controls for a view that is not there');
    const status = await page.locator('#status').textContent();
    assert.match(status, /^No WebGL: emscripten_webgl_create_context\(#canvas, WebGL (2 or )?1\): the browser gave no WebGL context/);
    assert.doesNotMatch(status, /EMSCRIPTEN_RESULT/);
    // The page's API says so too (ready rejects with the same reason).
    const why = await page.evaluate(() => window.stripview.ready.then(() => 'started', (e) => e.message));
    assert.match(why, /no WebGL context/);
    await page.close();
  });
}
