// The browser's side of the live source's speed target: a pymavlink vehicle streaming the 250 Hz
// loop of tests/logs (HEARTBEAT, ATTITUDE_QUATERNION, ATTITUDE, LOCAL_POSITION_NED,
// GLOBAL_POSITION_INT, VFR_HUD: about 1 250 messages a second) through `stereoflight bridge` into
// the app's page (`?live=ws://…`), on the WebGPU and the WebGL2 path.
//
//   STEREOFLIGHT_BIN=… PYMAVLINK_PYTHON=… node live-bench.mjs BASE_URL   (cargo xtask bench-web)
//
// For each path it prints eframe's CPU time per frame (performance.now() in the page, as
// bench.mjs and log-bench.mjs measure it) while the messages arrive, and again in the same page
// once the vehicle has stopped (the same views of the same samples, no new messages): the
// difference is what decoding, following and analysing the messages adds to a frame, and divided
// by the messages a frame took, what one message costs. A message waits in the socket's queue
// for the next frame, which draws it: it is on screen at most a frame interval and a frame's
// time after it arrived, which the script prints from the same figures.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launch, openPage, waitForApp } from './lib.mjs';
import { freePort, root, sleep, vehicleSamples } from './live_vehicle.mjs';

const [base] = process.argv.slice(2);
const bin = process.env.STEREOFLIGHT_BIN;
const python = process.env.PYMAVLINK_PYTHON;
if (!base || !bin || !python) {
  console.error('usage: STEREOFLIGHT_BIN=… PYMAVLINK_PYTHON=… node live-bench.mjs BASE_URL');
  process.exit(2);
}
const { dir, samples } = vehicleSamples(bin, 'tests/logs/ulog/loop-250hz.ulg', 'stereoflight-live-bench-');

/// Over `ms`: frames per second, eframe's mean CPU time per frame, and the messages a second the
/// page took.
function measure(ms) {
  return new Promise((resolve) => {
    const h = window.stereoflight;
    h.resetFrameStats();
    const f0 = JSON.parse(h.frameStats()).frames;
    const m0 = JSON.parse(h.liveStatus()).counts.link.frames;
    const t0 = performance.now();
    setTimeout(() => {
      const s = JSON.parse(h.frameStats());
      const seconds = (performance.now() - t0) / 1000;
      resolve({
        fps: (s.frames - f0) / seconds,
        cpu_ms: s.mean_ms,
        messages_per_s: (JSON.parse(h.liveStatus()).counts.link.frames - m0) / seconds,
      });
    }, ms);
  });
}

let failed = false;
for (const variant of ['webgpu', 'webgl']) {
  const udp = await freePort();
  const ws = await freePort();
  const bridge = spawn(bin, ['bridge', `udpin:127.0.0.1:${udp}`, '--listen', `127.0.0.1:${ws}`],
    { stdio: ['ignore', 'ignore', 'ignore'] });
  await sleep(500);
  const vehicle = spawn(python, [path.join(root, 'tests/mavlink/vehicle.py'), '--samples', samples,
    '--to', `udpout:127.0.0.1:${udp}`, '--speed', '1'], { stdio: ['ignore', 'ignore', 'inherit'] });
  const browser = await launch(variant);
  try {
    const page = await openPage(browser, `${base}/index.html?live=ws://127.0.0.1:${ws}/mavlink`);
    await waitForApp(page);
    await page.waitForFunction(() => JSON.parse(window.stereoflight.liveStatus())?.status?.state === 'live',
      null, { timeout: 60_000, polling: 100 });
    await sleep(2000);
    const streaming = await page.evaluate(measure, 4000);
    vehicle.kill('SIGKILL');
    await page.waitForFunction(() => JSON.parse(window.stereoflight.liveStatus()).status.state === 'no-data',
      null, { timeout: 10_000, polling: 100 });
    const still = await page.evaluate(measure, 4000);
    if (page.errors.length) throw new Error(`console errors: ${page.errors.join(' | ')}`);
    const f = (x, d = 2) => x.toFixed(d);
    const added = streaming.cpu_ms - still.cpu_ms;
    const perFrame = streaming.messages_per_s / streaming.fps;
    console.log(`${variant}: ${f(streaming.messages_per_s, 0)} messages/s, ${f(perFrame, 0)} a frame: `
      + `frame ${f(streaming.cpu_ms)} ms CPU (${f(streaming.fps, 1)}/s); no new messages ${f(still.cpu_ms)} ms `
      + `(${f(still.fps, 1)}/s); added ${f(added)} ms a frame (${f(streaming.cpu_ms / still.cpu_ms)}×), `
      + `${f(1000 * added / perFrame, 1)} µs a message (at 60 frames/s: ${f(added / perFrame * streaming.messages_per_s / 60)} ms a frame); `
      + `a message on screen within ${f(1000 / streaming.fps + streaming.cpu_ms, 0)} ms of its arrival`);
  } catch (e) {
    failed = true;
    console.log(`FAIL ${variant}: ${e.stack ?? e}`);
  } finally {
    vehicle.kill('SIGKILL');
    await browser.close();
    bridge.kill('SIGINT');
  }
}
fs.rmSync(dir, { recursive: true, force: true });
process.exit(failed ? 1 : 0);
