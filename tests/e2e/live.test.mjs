// A live vehicle in the browser: pymavlink streams JSBSim's F-16 over UDP into
// `stereoflight bridge`, and the app's page follows it through the bridge's WebSocket
// (`?live=ws://…`): the views and state() follow, the Live panel says the rate, a killed
// vehicle shows "no data", a restarted one (its clock back at boot) is followed again, and the
// page never sends the bridge a byte.
//
//   STEREOFLIGHT_BIN=target/ci/stereoflight PYMAVLINK_PYTHON=target/tools/pymavlink/bin/python \
//     node live.test.mjs BASE_URL webgpu|webgl [SHOTS_DIR]
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { assert, launch, openPage, state, suite, until, waitForApp } from './lib.mjs';

const { base, variant, shots, check, finish } = suite('live.test.mjs', 'live ');
const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const bin = process.env.STEREOFLIGHT_BIN;
const python = process.env.PYMAVLINK_PYTHON;
if (!bin || !python) {
  console.error('live.test.mjs needs STEREOFLIGHT_BIN (the stereoflight binary) and PYMAVLINK_PYTHON (a python with pymavlink)');
  process.exit(2);
}

function freePort() {
  return new Promise((resolve) => {
    const server = net.createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'stereoflight-live-e2e-'));
const samples = path.join(dir, 'f16.json');
const made = spawnSync(bin, ['log', path.join(root, 'tests/logs/jsbsim/f16-loop.csv'), '--out', samples]);
if (made.status !== 0) {
  console.error(`cannot make the samples: ${made.stderr}`);
  process.exit(2);
}

/// The vehicle: the F-16 from its start, in real time, for `seconds` of flight.
function vehicle(udp, seconds) {
  return spawn(python, [path.join(root, 'tests/mavlink/vehicle.py'), '--samples', samples,
    '--to', `udpout:127.0.0.1:${udp}`, '--speed', '1', '--stop-after', String(seconds)],
  { stdio: ['ignore', 'ignore', 'inherit'] });
}

const liveStatus = (page) => page.evaluate(() => JSON.parse(window.stereoflight.liveStatus()));

await check('a vehicle through the bridge is followed live, lost and found again', async () => {
  const udp = await freePort();
  const ws = await freePort();
  const bridge = spawn(bin, ['bridge', `udpin:127.0.0.1:${udp}`, '--listen', `127.0.0.1:${ws}`],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let bridgeOut = '';
  bridge.stdout.on('data', (d) => { bridgeOut += d; });
  let sender = null;
  const browser = await launch(variant);
  try {
    await sleep(500);
    sender = vehicle(udp, 20);
    const page = await openPage(browser, `${base}/index.html?live=ws://127.0.0.1:${ws}/mavlink`);
    await waitForApp(page);
    await until(page, () => {
      const s = JSON.parse(window.stereoflight.liveStatus());
      return s && s.status && s.status.state === 'live' && JSON.parse(window.stereoflight.state()).phase === 'log';
    }, null, 'the page to follow the vehicle', 60_000);
    // It keeps up: the last message is fresh and the shown time moves on with the vehicle.
    const first = await state(page);
    let freshest = Infinity;
    for (let i = 0; i < 10; i += 1) {
      await sleep(150);
      const s = await liveStatus(page);
      freshest = Math.min(freshest, s.last_message_age_s);
    }
    const later = await state(page);
    assert(later.t > first.t + 1, `the shown time moved from ${first.t} to ${later.t}`);
    assert(freshest < 0.1, `the freshest message shown was ${freshest} s old`);
    const status = await liveStatus(page);
    assert(status.status.hz > 100, `the rate shown: ${JSON.stringify(status.status)}`);
    assert(status.vehicles[0].vehicle_type === 1, JSON.stringify(status.vehicles));
    assert(status.counts.link.bytes_outside_frames === 0, JSON.stringify(status.counts));
    await page.screenshot({ path: `${shots}/${variant}-live-following.png` });
    // The vehicle stops: "no data".
    sender.kill('SIGKILL');
    sender = null;
    await until(page, () => JSON.parse(window.stereoflight.liveStatus()).status.state === 'no-data',
      null, 'no data once the vehicle stopped', 10_000);
    await page.screenshot({ path: `${shots}/${variant}-live-no-data.png` });
    const stopped = (await state(page)).t;
    // It starts again, its clock back at its boot time: followed on from where it stopped.
    sender = vehicle(udp, 8);
    await until(page, (t) => JSON.parse(window.stereoflight.liveStatus()).status.state === 'live'
      && JSON.parse(window.stereoflight.state()).t > t + 1, stopped, 'the restarted vehicle', 30_000);
    const notes = (await liveStatus(page)).notes;
    assert(notes.some((n) => n.includes('clock went back')), JSON.stringify(notes));
    // Back to the simulation.
    await page.evaluate(() => window.stereoflight.disconnectLive());
    await until(page, () => window.stereoflight.liveStatus() === 'null'
      && JSON.parse(window.stereoflight.state()).phase !== 'log', null, 'the simulation again', 10_000);
    assert(page.errors.length === 0, page.errors.join('\n'));
  } finally {
    sender?.kill('SIGKILL');
    await browser.close();
    bridge.kill('SIGINT');
    await new Promise((r) => bridge.on('exit', r));
  }
  const summary = JSON.parse(bridgeOut.trim().split('\n').pop());
  assert(summary.stats.pages_served >= 1, bridgeOut);
  assert(summary.stats.page_messages_dropped === 0, `the page sent the bridge ${summary.stats.page_messages_dropped} messages`);
});

fs.rmSync(dir, { recursive: true, force: true });
finish();
