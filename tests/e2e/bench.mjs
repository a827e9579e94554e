// The web benchmark (`cargo xtask bench-web`): node bench.mjs BASE_URL PATH_TO_WASM
//
// Prints, for the release build: the .wasm transfer size gzipped; the cold load to the app's
// first frame on 127.0.0.1 in headless Chromium (a fresh browser context each time, so nothing
// is cached), measured in the page with performance.now() from navigation start; and the mean
// CPU time per frame with all views showing during a hammerhead (eframe's per-frame CPU time,
// also performance.now() in the page), on the WebGPU and the WebGL2 path.
import fs from 'node:fs';
import zlib from 'node:zlib';
import { launch, waitForApp, EXPECTED_BACKEND } from './lib.mjs';

const [base, wasmPath] = process.argv.slice(2);
const wasm = fs.readFileSync(wasmPath);
const gzipped = zlib.gzipSync(wasm, { level: 9 }).length;
const js = fs.readFileSync(wasmPath.replace(/_bg\.wasm$/, '.js'));
const jsGzipped = zlib.gzipSync(js, { level: 9 }).length;
console.log(`wasm: ${(wasm.length / 1e6).toFixed(2)} MB raw, ${(gzipped / 1e6).toFixed(2)} MB gzipped (goal ≤ 2.5 MB); JS glue ${(jsGzipped / 1e3).toFixed(1)} kB gzipped`);

// Resolves in the page when the app has drawn its first frame, with performance.now().
const FIRST_FRAME = `
  window.__firstFrame = new Promise((resolve) => {
    const poll = () => {
      const h = window.stereoflight;
      if (h && JSON.parse(h.frameStats()).frames >= 1) resolve(performance.now());
      else requestAnimationFrame(poll);
    };
    requestAnimationFrame(poll);
  });`;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

for (const variant of ['webgpu', 'webgl']) {
  const browser = await launch(variant);
  try {
    const loads = [];
    for (let i = 0; i < 5; i++) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
      await context.addInitScript(FIRST_FRAME);
      const page = await context.newPage();
      await page.goto(`${base}/index.html`);
      loads.push(await page.evaluate(() => window.__firstFrame));
      await context.close();
    }
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await page.goto(`${base}/index.html`);
    const backend = await waitForApp(page);
    if (backend !== EXPECTED_BACKEND[variant]) throw new Error(`${variant}: backend ${backend}`);
    await page.evaluate(() => window.stereoflight.runManeuver('hammerhead'));
    await page.waitForTimeout(1000);
    await page.evaluate(() => window.stereoflight.resetFrameStats());
    const t0 = await page.evaluate(() => [performance.now(), JSON.parse(window.stereoflight.frameStats()).frames]);
    await page.waitForTimeout(6000);
    const t1 = await page.evaluate(() => [performance.now(), JSON.parse(window.stereoflight.frameStats()).frames]);
    const stats = await page.evaluate(() => JSON.parse(window.stereoflight.frameStats()));
    const state = await page.evaluate(() => JSON.parse(window.stereoflight.state()));
    const fps = (t1[1] - t0[1]) / ((t1[0] - t0[0]) / 1000);
    console.log(`${backend}: cold load to first frame ${median(loads).toFixed(0)} ms (median of ${loads.length}: ${loads.map((x) => x.toFixed(0)).join(', ')}; goal ≤ 1000 ms)`);
    console.log(`${backend}: CPU time per frame during the hammerhead, all views: ${stats.mean_ms.toFixed(2)} ms for the whole frame (goal ≤ 4 ms), of which the app's own part (lab, UI layout, scenes, render passes) ${stats.app_ms.toFixed(2)} ms; ${fps.toFixed(1)} frames/s in headless SwiftShader, phase '${state.phase}'`);
    await context.close();
  } finally {
    await browser.close();
  }
}
