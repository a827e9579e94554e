// A live vehicle in the browser: pymavlink streams JSBSim's F-16 over UDP into
// `stereoflight bridge`, and the app's page follows it through the bridge's WebSocket
// (`?live=ws://…`): the views and state() follow, the Live panel says the rate, a killed
// vehicle shows "no data", a restarted one (its clock back at boot) is followed again, and the
// page never sends the bridge a byte. The app served from another origin (Playwright answers
// for that host with the app's own files) is refused by the bridge unless `--allow-origin`
// names it. A WebSocket that sends text between the MAVLink (a Node `ws` server forwarding the
// vehicle's datagrams) is said once in a notice and passed over, and the vehicle followed.
//
//   STEREOFLIGHT_BIN=target/ci/stereoflight PYMAVLINK_PYTHON=target/tools/pymavlink/bin/python \
//     node live.test.mjs BASE_URL webgpu|webgl [SHOTS_DIR]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import dgram from 'node:dgram';
import { WebSocketServer } from 'ws';
import { assert, launch, newContext, openPage, pixelStats, state, suite, until, waitForApp } from './lib.mjs';
import { freePort, root, sleep, vehicleSamples } from './live_vehicle.mjs';

const { base, variant, shots, check, finish } = suite('live.test.mjs', 'live ');
const bin = process.env.STEREOFLIGHT_BIN;
const python = process.env.PYMAVLINK_PYTHON;
if (!bin || !python) {
  console.error('live.test.mjs needs STEREOFLIGHT_BIN (the stereoflight binary) and PYMAVLINK_PYTHON (a python with pymavlink)');
  process.exit(2);
}

const { dir, samples } = vehicleSamples(bin, 'tests/logs/jsbsim/f16-loop.csv', 'stereoflight-live-e2e-');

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

/// A bridge from UDP on a free port to a WebSocket on another, its summary line read at the end.
async function startBridge(extra = []) {
  const udp = await freePort();
  const ws = await freePort();
  const child = spawn(bin, ['bridge', `udpin:127.0.0.1:${udp}`, '--listen', `127.0.0.1:${ws}`, ...extra],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  child.stdout.on('data', (d) => { out += d; });
  await sleep(500);
  return {
    udp,
    url: `ws://127.0.0.1:${ws}/mavlink`,
    stop: async () => {
      child.kill('SIGINT');
      await new Promise((r) => child.on('exit', r));
      return JSON.parse(out.trim().split('\n').pop());
    },
  };
}

/// The app's page as a page of `origin` would have it: every request to that origin answered
/// with the file of the same path from the test's server. Chromium lets a public page reach a
/// loopback address only with the user's leave (Local Network Access, a prompt); it is given,
/// so what refuses a page is the bridge.
async function openFrom(browser, origin, pathAndQuery) {
  const context = await newContext(browser);
  try {
    await context.grantPermissions(['local-network-access'], { origin });
  } catch (e) {
    // A Chromium from before Local Network Access knows no such permission, and blocks nothing.
    if (!String(e).includes('Unknown permission')) throw e;
  }
  await context.route(`${origin}/**`, async (route) => {
    const { pathname, search } = new URL(route.request().url());
    const response = await route.fetch({ url: `${base}${pathname}${search}` });
    await route.fulfill({ response });
  });
  const page = await context.newPage();
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(`[pageerror] ${e}`));
  await page.goto(`${origin}${pathAndQuery}`);
  return page;
}

await check('a page of another origin is refused by the bridge, one it allows follows', async () => {
  const refusing = await startBridge();
  const allowing = await startBridge(['--allow-origin', 'https://docs.example.org']);
  const senders = [vehicle(refusing.udp, 30), vehicle(allowing.udp, 30)];
  const summaries = [];
  const browser = await launch(variant);
  try {
    const foreign = await openFrom(browser, 'https://docs.example.org', `/index.html?live=${refusing.url}`);
    await waitForApp(foreign);
    // Refused at the handshake: the page says the link closed and tries again, and never
    // follows; the bridge counts each refusal.
    await until(foreign, () => JSON.parse(window.stereoflight.liveStatus())?.status?.state === 'closed',
      null, 'the refused page to say the link closed', 20_000);
    await sleep(2000);
    const status = await liveStatus(foreign);
    assert(status.counts.link.frames === 0, `a refused page got frames: ${JSON.stringify(status.counts)}`);
    // Between its tries it still says why: closed, or connecting again after the close.
    const why = status.status.reason ?? status.status.after ?? '';
    assert(why.includes('refused'), `the page's status: ${JSON.stringify(status.status)}`);
    assert((await state(foreign)).phase !== 'log', 'a refused page follows nothing');
    await foreign.screenshot({ path: `${shots}/${variant}-live-foreign-refused.png` });
    // The same page, with the bridge that allows its origin, follows the vehicle.
    const allowed = await openFrom(browser, 'https://docs.example.org', `/index.html?live=${allowing.url}`);
    await waitForApp(allowed);
    await until(allowed, () => JSON.parse(window.stereoflight.liveStatus())?.status?.state === 'live',
      null, 'the allowed page to follow the vehicle', 60_000);
  } finally {
    senders.forEach((s) => s.kill('SIGKILL'));
    await browser.close();
    // Stopped whatever happened above, so that a failed check leaves no bridge running.
    summaries.push(await refusing.stop(), await allowing.stop());
  }
  const [refused, letIn] = summaries;
  assert(refused.stats.refused_origin >= 1 && refused.stats.clients === 0, JSON.stringify(refused));
  assert(letIn.stats.refused_origin === 0 && letIn.stats.pages_served >= 1, JSON.stringify(letIn));
});

await check('text on the WebSocket is said once and passed over, the MAVLink followed', async () => {
  // A WebSocket server that is not the bridge: the vehicle's datagrams as binary messages, with
  // a text message before them and after every hundredth.
  const udp = dgram.createSocket('udp4');
  await new Promise((r) => udp.bind(0, '127.0.0.1', r));
  const wss = new WebSocketServer({ host: '127.0.0.1', port: 0 });
  await new Promise((r) => wss.on('listening', r));
  const url = `ws://127.0.0.1:${wss.address().port}/mavlink`;
  let datagrams = 0;
  let received = 0;
  wss.on('connection', (socket) => {
    socket.send('{"hello": "this server speaks text too"}');
    socket.on('message', () => { received += 1; });
  });
  udp.on('message', (bytes) => {
    datagrams += 1;
    for (const client of wss.clients) {
      client.send(bytes, { binary: true });
      if (datagrams % 100 === 0) client.send(`status ${datagrams}`);
    }
  });
  const sender = vehicle(udp.address().port, 20);
  const browser = await launch(variant);
  try {
    // The attitude indicator alone, as a ground station would show it.
    const page = await openPage(browser, `${base}/index.html?live=${url}&view=adi&ui=none`);
    await waitForApp(page);
    await until(page, () => JSON.parse(window.stereoflight.liveStatus())?.status?.state === 'live'
      && JSON.parse(window.stereoflight.state()).phase === 'log', null, 'the page to follow the vehicle', 60_000);
    await until(page, () => JSON.parse(window.stereoflight.liveStatus()).counts.samples > 500,
      null, 'samples after the text messages', 30_000);
    const adi = pixelStats(await page.screenshot({ path: `${shots}/${variant}-live-adi.png` }));
    assert(adi.variance > 50 && adi.colours > 20, `the indicator drew: ${JSON.stringify(adi)}`);
    const notices = JSON.parse(await page.evaluate(() => window.stereoflight.notices()));
    const said = notices.filter((n) => n.message.includes('sent a text message'));
    assert(said.length === 1, `the text was said once: ${JSON.stringify(notices)}`);
    const status = await liveStatus(page);
    assert(status.counts.link.bytes_outside_frames === 0, `text reached the decoder: ${JSON.stringify(status.counts)}`);
    assert(received === 0, `the page sent the server ${received} messages`);
    assert(page.errors.length === 0, page.errors.join('\n'));
  } finally {
    sender.kill('SIGKILL');
    await browser.close();
    wss.close();
    udp.close();
  }
});

fs.rmSync(dir, { recursive: true, force: true });
finish();
