// The web benchmark (`cargo xtask bench-web`): node bench.mjs BASE_URL PATH_TO_WASM
//
// Prints, for the release build: the .wasm transfer size gzipped; the cold load to the app's
// first frame on 127.0.0.1 in headless Chromium (a fresh browser context each time, so nothing
// is cached), measured in the page with performance.now() from navigation start; and the mean
// CPU time per frame with all views showing during a hammerhead (eframe's per-frame CPU time,
// also performance.now() in the page), on the WebGPU and the WebGL2 path.
//
// Both paths draw with SwiftShader here, in Chromium's GPU process on the same CPU cores as the
// page: on a 2-core machine that process keeps about 1.6 cores busy and the page's frame waits
// for a core, which performance.now() counts too. So the frame is measured twice: as it is, and
// with the GPU process's threads at the lowest priority (nice 19), when the page's time is close
// to its own CPU time. A third figure is the page's renderer process's CPU time (all threads,
// from /proc) per frame.
import { execSync } from 'node:child_process';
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

// CPU seconds so far of each Chromium process of a type ('renderer', 'gpu-process'), by pid.
function cpuSeconds(type) {
  const out = {};
  for (const pid of fs.readdirSync('/proc').filter((d) => /^[0-9]+$/.test(d))) {
    try {
      const cmdline = fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8');
      if (!cmdline.includes(`--type=${type}`)) continue;
      const fields = fs.readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
      out[pid] = (Number(fields[11]) + Number(fields[12])) / 100; // utime + stime, in ticks of 10 ms
    } catch { /* the process ended */ }
  }
  return out;
}

// All threads of the GPU process at nice 19 (only the software rasteriser lives there).
function niceGpuProcess() {
  for (const pid of Object.keys(cpuSeconds('gpu-process'))) {
    for (const tid of fs.readdirSync(`/proc/${pid}/task`)) execSync(`renice -n 19 -p ${tid} >/dev/null`);
  }
}

// The frame's CPU time over `seconds` of the running hammerhead: eframe's measure and the app's
// part (both performance.now()), the renderer process's CPU time per frame, and frames/s.
async function measure(page, seconds) {
  await page.evaluate(() => window.stereoflight.resetFrameStats());
  const cpu0 = cpuSeconds('renderer');
  const t0 = await page.evaluate(() => [performance.now(), JSON.parse(window.stereoflight.frameStats()).frames]);
  await page.waitForTimeout(seconds * 1000);
  const t1 = await page.evaluate(() => [performance.now(), JSON.parse(window.stereoflight.frameStats()).frames]);
  const cpu1 = cpuSeconds('renderer');
  const stats = await page.evaluate(() => JSON.parse(window.stereoflight.frameStats()));
  const frames = t1[1] - t0[1];
  // The page's renderer is the one that worked hardest meanwhile.
  const rendererS = Math.max(0, ...Object.keys(cpu1).map((p) => cpu1[p] - (cpu0[p] ?? cpu1[p])));
  return {
    mean: stats.mean_ms, app: stats.app_ms, fps: frames / ((t1[0] - t0[0]) / 1000),
    rendererMs: frames > 0 ? (rendererS * 1000) / frames : NaN, frames,
  };
}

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
    // V8 compiles the wasm first with its baseline compiler and optimises it in the background
    // for some seconds (on two cores, beside the software GPU): the steady frame comes after.
    await page.waitForTimeout(8000);
    await page.evaluate(() => window.stereoflight.runManeuver('hammerhead'));
    await page.waitForTimeout(1000);
    const plain = await measure(page, 6);
    niceGpuProcess();
    const niced = await measure(page, 6);
    const state = await page.evaluate(() => JSON.parse(window.stereoflight.state()));
    console.log(`${backend}: cold load to first frame ${median(loads).toFixed(0)} ms (median of ${loads.length}: ${loads.map((x) => x.toFixed(0)).join(', ')}; goal ≤ 1000 ms)`);
    const line = (m) => `${m.mean.toFixed(2)} ms for the whole frame, of which the app's own part (lab, UI layout, scenes, render passes) ${m.app.toFixed(2)} ms; renderer process CPU ${m.rendererMs.toFixed(1)} ms a frame; ${m.fps.toFixed(1)} frames/s (${m.frames} frames)`;
    console.log(`${backend}: CPU time per frame during the hammerhead, all views (goal ≤ 4 ms):`);
    console.log(`  as it is:                    ${line(plain)}`);
    console.log(`  GPU process at nice 19:      ${line(niced)}`);
    console.log(`  (phase at the end: '${state.phase}')`);
    await context.close();
  } finally {
    await browser.close();
  }
}
