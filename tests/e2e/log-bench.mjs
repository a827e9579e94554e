// The browser's side of the log reader's speed target: a one-hour 250 Hz PX4 log (900 000
// vehicle_attitude and 900 000 vehicle_angular_velocity messages, 78 MB) dropped on the app page
// shows its first frame within 3 s and then plays at the app's usual frame rate.
//
//   node log-bench.mjs BASE_URL [RUNS]        (run by `cargo xtask bench-web`, on both paths)
//
// The log is written in the page itself (the same flight as benches/log.rs: continuous loops and
// rolls) as a File, and dropped on the canvas as a user's drop would be. For each path (WebGPU
// and WebGL2, SwiftShader in headless Chromium) it prints the median over RUNS fresh pages of the
// time from the drop to the first frame drawn with the log, and the frame rate and CPU time per
// frame live, while the drift is integrated (a slice a frame), and after, all in the same page.
import { launch, openPage, waitForApp } from './lib.mjs';

const [base, runsArg = '3'] = process.argv.slice(2);
if (!base) {
  console.error('usage: node log-bench.mjs BASE_URL [RUNS]');
  process.exit(2);
}
const RUNS = Number(runsArg);

/// Writes the one-hour ULog in the page and keeps it as `window.__log` (a File).
function writeLog() {
  const RATE = 250;
  const N = 3600 * RATE;
  const text = (s) => new TextEncoder().encode(s);
  const parts = [];
  const message = (kind, payload) => {
    const m = new Uint8Array(3 + payload.length);
    new DataView(m.buffer).setUint16(0, payload.length, true);
    m[2] = kind.charCodeAt(0);
    m.set(payload, 3);
    parts.push(m);
  };
  const header = new Uint8Array(16);
  header.set([0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35, 0x01]);
  parts.push(header);
  message('B', new Uint8Array(40));
  message('F', text('vehicle_attitude:uint64_t timestamp;uint64_t timestamp_sample;float[4] q;'));
  message('F', text('vehicle_angular_velocity:uint64_t timestamp;uint64_t timestamp_sample;float[3] xyz;'));
  message('A', new Uint8Array([0, 0, 0, ...text('vehicle_attitude')]));
  message('A', new Uint8Array([0, 1, 0, ...text('vehicle_angular_velocity')]));
  const rates = (t) => [0.3 * Math.sin(0.2 * t), 0.5 + 0.1 * Math.sin(0.05 * t), 0.1 * Math.cos(0.1 * t)];
  const body = new Uint8Array(N * (3 + 34 + 3 + 30));
  const view = new DataView(body.buffer);
  let at = 0;
  let q = [1, 0, 0, 0];
  const dt = 1 / RATE;
  for (let i = 0; i < N; i++) {
    const t = i * dt;
    const us = BigInt(1_000_000 + Math.round(i * 1e6 / RATE));
    view.setUint16(at, 34, true); body[at + 2] = 68; view.setUint16(at + 3, 0, true);
    view.setBigUint64(at + 5, us, true); view.setBigUint64(at + 13, us, true);
    for (let k = 0; k < 4; k++) view.setFloat32(at + 21 + 4 * k, q[k], true);
    at += 37;
    const w = rates(t);
    view.setUint16(at, 30, true); body[at + 2] = 68; view.setUint16(at + 3, 1, true);
    view.setBigUint64(at + 5, us, true); view.setBigUint64(at + 13, us, true);
    for (let k = 0; k < 3; k++) view.setFloat32(at + 21 + 4 * k, w[k], true);
    at += 33;
    // The exact rotation of the interval at its mean rate: q ⊗ exp(½ ω dt).
    const w1 = rates(t + dt);
    const m = [0, 1, 2].map((k) => 0.5 * (w[k] + w1[k]));
    const rate = Math.hypot(...m);
    const half = 0.5 * rate * dt;
    const s = rate > 0 ? Math.sin(half) / rate : 0;
    const r = [Math.cos(half), m[0] * s, m[1] * s, m[2] * s];
    q = [
      q[0] * r[0] - q[1] * r[1] - q[2] * r[2] - q[3] * r[3],
      q[0] * r[1] + q[1] * r[0] + q[2] * r[3] - q[3] * r[2],
      q[0] * r[2] - q[1] * r[3] + q[2] * r[0] + q[3] * r[1],
      q[0] * r[3] + q[1] * r[2] - q[2] * r[1] + q[3] * r[0],
    ];
    const norm = Math.hypot(...q);
    q = q.map((c) => c / norm);
  }
  parts.push(body);
  window.__log = new File(parts, 'bench-1h.ulg');
  return window.__log.size;
}

/// Frames per second and eframe's CPU time per frame over `ms`.
function frameRate(ms) {
  return new Promise((resolve) => {
    const h = window.stereoflight;
    h.resetFrameStats();
    const f0 = JSON.parse(h.frameStats()).frames;
    const t0 = performance.now();
    setTimeout(() => {
      const s = JSON.parse(h.frameStats());
      resolve({ fps: (s.frames - f0) * 1000 / (performance.now() - t0), cpu_ms: s.mean_ms });
    }, ms);
  });
}

/// Drops `window.__log` on the canvas; resolves with the ms until the first frame drawn after
/// the log opened.
function dropAndTime() {
  return new Promise((resolve) => {
    const data = new DataTransfer();
    data.items.add(window.__log);
    const canvas = document.getElementById('app').shadowRoot.querySelector('canvas');
    const t0 = performance.now();
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
    }
    const poll = () => {
      if (JSON.parse(window.stereoflight.state()).log) {
        // The frame that opened it is done; the next one draws the log.
        requestAnimationFrame(() => resolve(performance.now() - t0));
        return;
      }
      requestAnimationFrame(poll);
    };
    requestAnimationFrame(poll);
  });
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
let failed = false;
for (const variant of ['webgpu', 'webgl']) {
  const browser = await launch(variant);
  const first = [];
  let rates = null;
  try {
    for (let run = 0; run < RUNS; run++) {
      const page = await openPage(browser, `${base}/index.html`);
      await waitForApp(page);
      await page.waitForTimeout(2000);
      const bytes = await page.evaluate(writeLog);
      const live = await page.evaluate(frameRate, 4000);
      first.push(await page.evaluate(dropAndTime));
      const integrating = await page.evaluate(frameRate, 4000);
      await page.waitForFunction(() => JSON.parse(window.stereoflight.state()).log.drift_progress === null,
        null, { timeout: 120_000, polling: 500 });
      const replaying = await page.evaluate(frameRate, 4000);
      rates ??= { bytes, live, integrating, replaying };
      if (page.errors.length) throw new Error(`console errors: ${page.errors.join(' | ')}`);
      await page.context().close();
    }
  } catch (e) {
    failed = true;
    console.log(`FAIL ${variant}: ${e.stack ?? e}`);
  } finally {
    await browser.close();
  }
  if (!rates) continue;
  const f = (x) => x.toFixed(1);
  console.log(`${variant}: one-hour log (${(rates.bytes / 1e6).toFixed(0)} MB) dropped → first frame: `
    + `median ${(median(first) / 1000).toFixed(2)} s of ${first.map((ms) => (ms / 1000).toFixed(2)).join(', ')} s`);
  console.log(`${variant}: frames live ${f(rates.live.fps)}/s (${f(rates.live.cpu_ms)} ms CPU), `
    + `while the drift is integrated ${f(rates.integrating.fps)}/s (${f(rates.integrating.cpu_ms)} ms), `
    + `replaying after ${f(rates.replaying.fps)}/s (${f(rates.replaying.cpu_ms)} ms): `
    + `replay / live frame rate ${(rates.replaying.fps / rates.live.fps).toFixed(2)}`);
}
process.exit(failed ? 1 : 0);
