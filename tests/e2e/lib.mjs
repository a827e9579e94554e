// Shared by the browser tests and the web benchmark: launching Debian's chromium on the WebGPU
// or the WebGL2 path, and reading screenshots.
import fs from 'node:fs';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

// Without the background-networking flags Chromium keeps dialling out of a closed network.
const BASE = ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];

export const VARIANTS = {
  // SwiftShader's Vulkan gives headless Chromium a WebGPU adapter.
  webgpu: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader',
    '--use-angle=swiftshader'],
  // No flags: no WebGPU adapter, so the app falls back to WebGL2 (SwiftShader through ANGLE).
  webgl: [],
};

export const EXPECTED_BACKEND = { webgpu: 'WebGPU', webgl: 'WebGL2' };

export async function launch(variant, extraArgs = []) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: [...BASE, ...VARIANTS[variant], ...extraArgs],
  });
}

/// A browser context whose actions (screenshots above all) wait up to 120 s, not Playwright's
/// 30 s: a screenshot waits for the compositor's next frame, and on CI's two cores with several
/// instances drawing in software one can take longer than 30 s.
export async function newContext(browser, options = {}) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, ...options });
  context.setDefaultTimeout(120_000);
  return context;
}

/// Opens a page that records console errors and uncaught exceptions. `init`, if given, runs in
/// the page before its own scripts (Playwright's addInitScript).
export async function openPage(browser, url, options = {}, init = null) {
  const context = await newContext(browser, options);
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  page.errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') page.errors.push(`[console.error] ${m.text()}`);
  });
  page.on('pageerror', (e) => page.errors.push(`[pageerror] ${e}`));
  await page.goto(url);
  return page;
}

/// Waits until the app runs (its handle reports a backend), and returns the backend.
export async function waitForApp(page, timeout = 90_000) {
  await page.waitForFunction(() => window.stereoflight && window.stereoflight.backend() !== '',
    null, { timeout, polling: 100 });
  return page.evaluate(() => window.stereoflight.backend());
}

export async function state(page) {
  return page.evaluate(() => JSON.parse(window.stereoflight.state()));
}

/// A named widget's rectangle in page pixels.
export async function widget(page, name) {
  const r = await page.evaluate((n) => window.stereoflight.widgetRect(n), name);
  if (!r) throw new Error(`the app drew no widget '${name}'`);
  return { x: r[0], y: r[1], w: r[2], h: r[3] };
}

/// Colour statistics of a PNG (optionally of one rectangle of it): the variance of the
/// luminance and the number of distinct colours (5 bits a channel).
export function pixelStats(buffer, rect) {
  const png = PNG.sync.read(buffer);
  const x0 = Math.max(0, Math.floor(rect ? rect.x : 0));
  const y0 = Math.max(0, Math.floor(rect ? rect.y : 0));
  const x1 = Math.min(png.width, Math.ceil(rect ? rect.x + rect.w : png.width));
  const y1 = Math.min(png.height, Math.ceil(rect ? rect.y + rect.h : png.height));
  let n = 0, sum = 0, sum2 = 0;
  const colours = new Set();
  for (let y = y0; y < y1; y += 2) {
    for (let x = x0; x < x1; x += 2) {
      const i = (y * png.width + x) * 4;
      const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
      const l = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      n += 1; sum += l; sum2 += l * l;
      colours.add((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3));
    }
  }
  const mean = sum / Math.max(n, 1);
  return { variance: sum2 / Math.max(n, 1) - mean * mean, colours: colours.size, pixels: n };
}

/// How many pixels of a PNG lie within `tolerance` of an sRGB colour.
export function countColour(buffer, [r, g, b], tolerance = 12) {
  const png = PNG.sync.read(buffer);
  let count = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - r) <= tolerance && Math.abs(png.data[i + 1] - g) <= tolerance
      && Math.abs(png.data[i + 2] - b) <= tolerance) count += 1;
  }
  return count;
}

/// The command line of a test script (`node SCRIPT BASE_URL webgpu|webgl [SHOTS_DIR]`) and its
/// checks: `check(name, body)` runs one and reports it; `finish()` prints the closing count
/// (which `cargo xtask test` adds up) and exits.
export function suite(script, label) {
  const [base, variant, shots = 'shots'] = process.argv.slice(2);
  if (!base || !EXPECTED_BACKEND[variant]) {
    console.error(`usage: node ${script} BASE_URL webgpu|webgl [SHOTS_DIR]`);
    process.exit(2);
  }
  fs.mkdirSync(shots, { recursive: true });
  const results = [];
  // E2E_ONLY=text runs only the checks whose name contains it (for working on one check).
  const only = process.env.E2E_ONLY;
  async function check(name, body) {
    if (only && !name.includes(only)) return;
    const t0 = Date.now();
    try {
      await body();
      results.push(true);
      console.log(`ok   ${variant}: ${name} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
    } catch (e) {
      results.push(false);
      console.log(`FAIL ${variant}: ${name}: ${e && e.stack ? e.stack : e}`);
    }
  }
  function finish() {
    const failed = results.filter((ok) => !ok).length;
    console.log(`e2e ${label}${variant}: ${results.length - failed} passed, ${failed} failed`);
    process.exit(failed ? 1 : 0);
  }
  return { base, variant, shots, check, finish };
}

export function assert(condition, message) {
  if (!condition) throw new Error(message);
}

/// Waits until `fn()` in the page is truthy; returns its value.
export async function until(page, fn, arg, what, timeout = 60_000) {
  try {
    const handle = await page.waitForFunction(fn, arg, { timeout, polling: 100 });
    return handle.jsonValue();
  } catch (e) {
    throw new Error(`timed out waiting for ${what}: ${e.message.split('\n')[0]}`);
  }
}
