// The web benchmark (`cargo xtask bench-web`):
//   node bench.mjs BASE_URL PATH_TO_WASM [BASELINE_URL BASELINE_WASM]
//
// With a baseline (the smallest eframe + wgpu app, one triangle, built with the same profile
// and wasm-opt: xtask/web-baseline), every figure is also measured for it in the same browser,
// loads alternating, and printed as stereoflight's ratio to it: on a software GPU an absolute
// time says more about the machine than about the program.
//
// Given another build of the app as the baseline (its page's URL and its .wasm), the same
// figures compare two trees, interleaved alike, the other one flying the hammerhead too.
//
// Prints, for the release build: the .wasm transfer size gzipped; the cold load to the app's
// first frame on 127.0.0.1 in headless Chromium (a fresh browser context each time, so nothing
// is cached), measured in the page with performance.now() from navigation start; and the mean
// CPU time per frame with all views showing during a hammerhead (eframe's per-frame CPU time,
// also performance.now() in the page), on the WebGPU and the WebGL2 path.
//
// Both paths draw with SwiftShader here, in Chromium's GPU process on the same CPU cores as the
// page: on a 2-core machine that process keeps about 1.6 cores busy and the page's frame waits
// for a core, which performance.now() counts too. So the frame is measured twice: steady (see
// STEADY_FLAGS below: all wasm optimised, the page's main thread alone on a core), and as it is, in
// a plain browser 9 s after load. Beside each, from /proc, the CPU time per frame of the page's
// main thread (the thread that runs the app: time it ran, not time it waited) and of its whole
// renderer process (with the compositor's threads).
import { execSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import zlib from 'node:zlib';
import { PNG } from 'pngjs';
import { launch, waitForApp, EXPECTED_BACKEND } from './lib.mjs';

const [base, wasmPath, baselineBase, baselineWasm] = process.argv.slice(2);
const wasm = fs.readFileSync(wasmPath);
const gzipped = zlib.gzipSync(wasm, { level: 9 }).length;
const js = fs.readFileSync(wasmPath.replace(/_bg\.wasm$/, '.js'));
const jsGzipped = zlib.gzipSync(js, { level: 9 }).length;
console.log(`wasm: ${(wasm.length / 1e6).toFixed(2)} MB raw, ${(gzipped / 1e6).toFixed(3)} MB gzipped (goal ≤ 2.2 MB); JS glue ${(jsGzipped / 1e3).toFixed(1)} kB gzipped`);
if (baselineWasm) {
  const b = fs.readFileSync(baselineWasm);
  const bz = zlib.gzipSync(b, { level: 9 }).length;
  console.log(`baseline wasm: ${(b.length / 1e6).toFixed(2)} MB raw, ${(bz / 1e6).toFixed(2)} MB gzipped; stereoflight / baseline ${(gzipped / bz).toFixed(2)}`);
}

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

// Whether a screenshot shows more than the page's background: over 2% of its pixels differ
// from its top-left pixel by more than 24 levels (the app's "Loading…" line alone stays under).
function nonBlank(buffer) {
  const png = PNG.sync.read(buffer);
  const d = png.data;
  let differing = 0;
  for (let i = 0; i < d.length; i += 16) {
    if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) differing += 1;
  }
  return differing > 0.02 * (d.length / 16);
}

// Milliseconds from the start of navigation to the first non-blank screenshot, taken one after
// another as fast as the browser gives them (what a user would see first, compositor included).
async function firstNonBlank(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  const start = Date.now();
  await page.goto(url);
  let ms = NaN;
  while (Date.now() - start < 60_000) {
    if (nonBlank(await page.screenshot())) {
      ms = Date.now() - start;
      break;
    }
  }
  await context.close();
  return ms;
}

// The cold load to the first frame in the page (performance.now() from navigation start).
async function coldLoad(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript(FIRST_FRAME);
  const page = await context.newPage();
  await page.goto(url);
  const ms = await page.evaluate(() => window.__firstFrame);
  await context.close();
  return ms;
}

// Every process's pid and command line (those that end meanwhile are left out).
function processes() {
  const out = [];
  for (const pid of fs.readdirSync('/proc').filter((d) => /^[0-9]+$/.test(d))) {
    try {
      out.push({ pid, cmdline: fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8') });
    } catch { /* the process ended */ }
  }
  return out;
}

// The machine's CPU time so far by kind, from /proc/stat (user, nice, system, idle, iowait, irq,
// softirq, steal…, in ticks).
function machineTicks() {
  return fs.readFileSync('/proc/stat', 'utf8').split('\n')[0].trim().split(/\s+/).slice(1).map(Number);
}

// The share of the machine's CPU time between two machineTicks() that the virtual machine's
// host took for itself (steal): while it is high, every figure here is slower than the code.
function stealShare(before, after) {
  const d = after.map((x, i) => x - before[i]);
  const total = d.reduce((a, b) => a + b, 0);
  return total > 0 ? d[7] / total : 0;
}

// CPU seconds (utime + stime, in ticks of 10 ms) of a /proc …/stat file.
function statSeconds(path) {
  const fields = fs.readFileSync(path, 'utf8').split(') ')[1].split(' ');
  return (Number(fields[11]) + Number(fields[12])) / 100;
}

// CPU seconds so far, by pid, of each Chromium process of a type ('renderer', 'gpu-process'):
// all its threads, or (`mainOnly`) its main thread alone, whose id is the process's (where the
// page's JavaScript and wasm run: time the thread ran, not time it waited for a core).
function cpuSeconds(type, mainOnly = false) {
  const out = {};
  for (const { pid, cmdline } of processes()) {
    if (!cmdline.includes(`--type=${type}`)) continue;
    try {
      out[pid] = statSeconds(mainOnly ? `/proc/${pid}/task/${pid}/stat` : `/proc/${pid}/stat`);
    } catch { /* the process ended */ }
  }
  return out;
}

// The frame's CPU time over `seconds` of the running hammerhead: eframe's measure and the app's
// part (both performance.now()), the renderer process's CPU time per frame, and frames/s.
async function measure(page, seconds) {
  await page.evaluate(() => window.stereoflight.resetFrameStats());
  const ticks0 = machineTicks();
  const cpu0 = cpuSeconds('renderer');
  const main0 = cpuSeconds('renderer', true);
  const t0 = await page.evaluate(() => [performance.now(), JSON.parse(window.stereoflight.frameStats()).frames]);
  await page.waitForTimeout(seconds * 1000);
  const t1 = await page.evaluate(() => [performance.now(), JSON.parse(window.stereoflight.frameStats()).frames]);
  const cpu1 = cpuSeconds('renderer');
  const steal = stealShare(ticks0, machineTicks());
  const main1 = cpuSeconds('renderer', true);
  const stats = await page.evaluate(() => JSON.parse(window.stereoflight.frameStats()));
  const frames = t1[1] - t0[1];
  // The page's renderer is the one that worked hardest meanwhile.
  const spent = (before, after, pid) => (after[pid] === undefined ? NaN : after[pid] - (before[pid] ?? after[pid]));
  const busiest = Object.keys(cpu1).sort((a, b) => spent(cpu0, cpu1, b) - spent(cpu0, cpu1, a))[0];
  const rendererS = busiest ? spent(cpu0, cpu1, busiest) : 0;
  const mainS = busiest ? spent(main0, main1, busiest) : NaN;
  const perFrame = (s) => (frames > 0 ? (s * 1000) / frames : NaN);
  return {
    mean: stats.mean_ms, app: stats.app_ms ?? NaN, fps: frames / ((t1[0] - t0[0]) / 1000),
    rendererMs: perFrame(rendererS), mainMs: perFrame(mainS), frames, steal,
  };
}

// The frame as a user gets it once the page has run a few seconds. V8 first runs wasm as its
// baseline compiler's code and optimises each function once it is hot; at 60 frames/s that takes
// a second or two, but at the 1–10 frames/s SwiftShader allows here it had not finished after
// 40 s at 1–5 frames/s (the frame kept 6.5–11 ms, against 4.8 ms with every function optimised
// at once), nor 9 s after load at 10 frames/s (10.4 against 3.9 ms). So the
// steady frame is measured in a browser that optimises all of the wasm before it runs
// (--no-wasm-dynamic-tiering), with the page's main thread alone on core 0 and everything else
// (the GPU process's software rasteriser above all, and the renderer's own compositor and I/O
// threads) on the other cores: performance.now() then counts the frame's CPU time, not time
// spent waiting for a core. What no pinning removes: this machine is a virtual machine whose
// host takes a varying share of its CPU (steal, 6 to 25% over eight 10 s windows in a row), and
// the same build's steady frame measured 3.6 to 9.4 ms over those windows; so each figure is
// printed with the host's steal share meanwhile.
const STEADY_FLAGS = ['--js-flags=--no-wasm-dynamic-tiering'];
const STEADY_RUNS = 3;

// Pins the main thread of Chromium's renderer processes to core 0, and every other thread of
// Chromium to the other cores.
function pinRenderer() {
  const cores = os.cpus().length;
  if (cores < 2) return false;
  for (const { pid, cmdline } of processes()) {
    if (!cmdline.includes('chrom') || cmdline.includes('node')) continue;
    try {
      execSync(`taskset -a -p -c 1-${cores - 1} ${pid} >/dev/null 2>&1`);
      // A process's main thread has the process's id.
      if (cmdline.includes('--type=renderer')) execSync(`taskset -p -c 0 ${pid} >/dev/null 2>&1`);
    } catch { /* the process ended */ }
  }
  return true;
}

// Opens `url` (the app's page, or with `app` false another's), waits `settle` ms, starts the
// hammerhead (the app only) and measures 10 s of frames.
async function hammerheadFrame(browser, variant, settle, before, url = `${base}/index.html`, app = true) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(url);
  const backend = await waitForApp(page);
  if (backend !== EXPECTED_BACKEND[variant]) throw new Error(`${url} on ${variant}: backend ${backend}`);
  const note = before ? before() : '';
  await page.waitForTimeout(settle);
  // Another build of the app given as the baseline (an A/B of two trees) flies it too.
  const flies = app || await page.evaluate(() => typeof window.stereoflight.runManeuver === 'function');
  if (flies) {
    await page.evaluate(() => window.stereoflight.runManeuver('hammerhead'));
    await page.waitForTimeout(1000);
  }
  const m = await measure(page, 10);
  m.phase = flies ? (await page.evaluate(() => JSON.parse(window.stereoflight.state()))).phase : '';
  m.note = note;
  await context.close();
  return { backend, m };
}

// The baseline's frame, measured as the app's.
const baselineFrame = async (browser, variant, settle, before) =>
  (await hammerheadFrame(browser, variant, settle, before, `${baselineBase}/index.html`, false)).m;

const line = (m) => `${m.mean.toFixed(2)} ms for the whole frame, of which the app's own part (model, UI layout, scenes, render passes) ${m.app.toFixed(2)} ms; CPU time of the page's main thread ${m.mainMs.toFixed(1)} ms a frame (all the renderer process's threads ${m.rendererMs.toFixed(1)} ms); ${m.fps.toFixed(1)} frames/s (${m.frames} frames, phase at the end '${m.phase}'); host's steal ${(100 * m.steal).toFixed(0)}%${m.note}`;

const ratio = (a, b) => (b > 0 ? (a / b).toFixed(2) : 'n/a');
const baseLine = (m) => `${m.mean.toFixed(2)} ms a frame${Number.isFinite(m.app) ? ` (the app's own part ${m.app.toFixed(2)} ms)` : ''}; main thread ${m.mainMs.toFixed(1)} ms a frame; ${m.fps.toFixed(1)} frames/s; host's steal ${(100 * m.steal).toFixed(0)}%${m.note}`;

for (const variant of ['webgpu', 'webgl']) {
  const loads = [];
  const baseLoads = [];
  const shots = [];
  const baseShots = [];
  const loadTicks = machineTicks();
  let loadSteal = 0;
  let backend;
  let plain;
  let basePlain;
  let browser = await launch(variant);
  try {
    // Alternating, so both see the same machine.
    for (let i = 0; i < 5; i++) {
      loads.push(await coldLoad(browser, `${base}/index.html`));
      if (baselineBase) baseLoads.push(await coldLoad(browser, `${baselineBase}/index.html`));
    }
    for (let i = 0; i < 3; i++) {
      shots.push(await firstNonBlank(browser, `${base}/index.html`));
      if (baselineBase) baseShots.push(await firstNonBlank(browser, `${baselineBase}/index.html`));
    }
    loadSteal = stealShare(loadTicks, machineTicks());
    ({ backend, m: plain } = await hammerheadFrame(browser, variant, 8000));
    if (baselineBase) basePlain = await baselineFrame(browser, variant, 8000);
  } finally {
    await browser.close();
  }
  browser = await launch(variant, STEADY_FLAGS);
  // Three of each, alternating: the baseline's frame is half a millisecond, which the VM's
  // host moves by tens of percent from one 10-s window to the next. Each figure is the run
  // with the median whole frame.
  const steadies = [];
  const baseSteadies = [];
  const pinned = () => (pinRenderer() ? '' : '; one core: not pinned');
  try {
    for (let i = 0; i < STEADY_RUNS; i++) {
      steadies.push((await hammerheadFrame(browser, variant, 3000, pinned)).m);
      if (baselineBase) baseSteadies.push(await baselineFrame(browser, variant, 3000, pinned));
    }
  } finally {
    await browser.close();
  }
  const byFrame = (ms) => [...ms].sort((a, b) => a.mean - b.mean)[Math.floor(ms.length / 2)];
  const steady = byFrame(steadies);
  const baseSteady = baselineBase ? byFrame(baseSteadies) : null;
  const frames = (ms) => ms.map((m) => m.mean.toFixed(2)).join(', ');
  const list = (xs) => xs.map((x) => x.toFixed(0)).join(', ');
  console.log(`${backend}: cold load to first frame ${median(loads).toFixed(0)} ms (median of ${loads.length}: ${list(loads)}; goal ≤ 1000 ms; host's steal ${(100 * loadSteal).toFixed(0)}%)`);
  console.log(`${backend}: first non-blank screenshot ${median(shots).toFixed(0)} ms (median of ${shots.length}: ${list(shots)})`);
  console.log(`${backend}: CPU time per frame during the hammerhead, all views (goal ≤ 4 ms):`);
  console.log(`  steady (all wasm optimised, main thread on its own core): ${line(steady)} (whole frame of each run: ${frames(steadies)} ms)`);
  console.log(`  as it is, 9 s after load:                                ${line(plain)}`);
  if (baselineBase) {
    console.log(`${backend} baseline (one triangle): cold load to first frame ${median(baseLoads).toFixed(0)} ms (${list(baseLoads)}); first non-blank screenshot ${median(baseShots).toFixed(0)} ms (${list(baseShots)})`);
    console.log(`  steady: ${baseLine(baseSteady)} (each run: ${frames(baseSteadies)} ms)`);
    console.log(`  as it is: ${baseLine(basePlain)}`);
    console.log(`${backend} ratios, stereoflight / baseline: load to first frame ${ratio(median(loads), median(baseLoads))}; first non-blank screenshot ${ratio(median(shots), median(baseShots))}; steady frame ${ratio(steady.mean, baseSteady.mean)}; frame as it is ${ratio(plain.mean, basePlain.mean)}`);
  }
}
