// The browser tests' one driver interface over two engines: the subset of Playwright's Page API
// the tests use (evaluate, locator(...).fill/click/..., mouse, keyboard.press, setInputFiles, selectOption,
// waitForFunction, on('console' | 'pageerror' | 'requestfailed'), keyboard.down/up, locator().first()).
//   chromium: Debian's chromium through playwright-core itself (headless, SwiftShader);
//   firefox:  Debian's firefox-esr through puppeteer-core over WebDriver BiDi, wrapped below in
//             the same names. Windowed: headless Firefox has no WebGL, so it needs a display
//             (scripts/test-web.sh runs it under xvfb-run).
// Neither downloads a browser.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { chromium } from 'playwright-core';
import puppeteer from 'puppeteer-core';

// The flags that work for WebGL in headless Chromium here (SwiftShader through ANGLE).
const kChromiumFlags = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
  '--disable-dev-shm-usage'];

// options: viewport {width, height}, hasTouch, isMobile, deviceScaleFactor (chromium only),
// chromiumArgs (more flags), firefoxPrefs (about:config values).
// Returns {engine, newPage(), close()}.
export async function launch(engine, options = {}) {
  const viewport = options.viewport || { width: 1200, height: 800 };
  if (engine === 'chromium') {
    const profile = mkdtempSync(join(tmpdir(), 'stripview-chromium-'));
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
      headless: true,
      args: [...kChromiumFlags, ...(options.chromiumArgs || [])],
      viewport,
      hasTouch: !!options.hasTouch,
      isMobile: !!options.isMobile,
      deviceScaleFactor: options.deviceScaleFactor,
    });
    // Playwright's 30 s default is short for a loaded 2-core CI machine: the 60 s Firefox has.
    context.setDefaultTimeout(60000);
    return {
      engine,
      profile,  // its processes' command lines name it (memory figures: bench/web/big-file-bench.mjs)
      newPage: () => context.newPage(),
      async close() {
        await context.close();
        rmSync(profile, { recursive: true, force: true });
      },
    };
  }
  if (engine === 'firefox') {
    if (!process.env.DISPLAY) throw new Error('firefox needs a display for WebGL: run under xvfb-run -a');
    const browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath: process.env.FIREFOX || '/usr/bin/firefox-esr',
      headless: false,
      defaultViewport: viewport,
      extraPrefsFirefox: options.firefoxPrefs || {},
    });
    return {
      engine,
      newPage: async () => new FirefoxPage(await browser.newPage()),
      close: () => browser.close(),
    };
  }
  throw new Error(`unknown browser engine '${engine}' (chromium or firefox)`);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A puppeteer page under Playwright's names (the part the tests use).
class FirefoxPage {
  constructor(page) {
    this.page = page;
    this.mouse = {
      move: (x, y, o = {}) => page.mouse.move(x, y, { steps: o.steps }),
      down: (o = {}) => page.mouse.down({ button: o.button || 'left' }),
      up: (o = {}) => page.mouse.up({ button: o.button || 'left' }),
      click: (x, y, o = {}) => page.mouse.click(x, y, { button: o.button || 'left' }),
      wheel: (deltaX, deltaY) => page.mouse.wheel({ deltaX, deltaY }),
    };
    this.keyboard = { press: (key) => page.keyboard.press(key), down: (key) => page.keyboard.down(key),
                      up: (key) => page.keyboard.up(key) };
  }
  on(event, handler) {
    this.page.on(event, handler);  // console messages (type(), text()), errors, requests (url()): the same shapes
  }
  goto(url) { return this.page.goto(url); }
  evaluate(fn, arg) { return this.page.evaluate(fn, arg); }
  waitForTimeout(ms) { return sleep(ms); }
  waitForFunction(fn, arg) { return this.page.waitForFunction(fn, { polling: 50, timeout: 60000 }, arg); }
  async setInputFiles(selector, path) {
    const input = await this.page.$(selector);
    await input.uploadFile(path);
  }
  async selectOption(selector, value) { await this.page.select(selector, value); }
  locator(selector) { return new FirefoxLocator(this.page, selector); }
  close() { return this.page.close(); }
}

class FirefoxLocator {
  constructor(page, selector) {
    this.page = page;
    this.selector = selector;
  }
  async handle() {
    const h = await this.page.$(this.selector);
    if (!h) throw new Error(`no element ${this.selector}`);
    return h;
  }
  on(fn, arg) { return this.page.$eval(this.selector, fn, arg); }
  // As Playwright's fill does for a range input: the value set, then input and change events.
  fill(value) {
    return this.on((el, v) => {
      el.focus();
      el.value = v;
      el.dispatchEvent(new Event('input', { bubbles: true }));
      el.dispatchEvent(new Event('change', { bubbles: true }));
    }, String(value));
  }
  async press(key) {
    await this.on((el) => el.focus());
    await this.page.keyboard.press(key);
  }
  async focus() { await this.on((el) => el.focus()); }
  textContent() { return this.on((el) => el.textContent); }
  inputValue() { return this.on((el) => el.value); }
  isChecked() { return this.on((el) => el.checked); }
  isVisible() {
    return this.page.evaluate((s) => {
      const el = document.querySelector(s);
      return !!el && el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden';
    }, this.selector);
  }
  first() { return this; }  // page.$ is the first match already
  async click() { await (await this.handle()).click(); }
  async check() { if (!(await this.isChecked())) await this.click(); }
  async uncheck() { if (await this.isChecked()) await this.click(); }
  async boundingBox() { return (await this.handle()).boundingBox(); }
  async screenshot() { return Buffer.from(await (await this.handle()).screenshot()); }
  async waitFor() { await this.page.waitForSelector(this.selector, { visible: true, timeout: 60000 }); }
}
