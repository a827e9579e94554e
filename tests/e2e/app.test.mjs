// Browser end-to-end tests of the app, on one path: `node app.test.mjs BASE_URL webgpu|webgl SHOTS`.
// Run by `cargo xtask test` against its own server. Every step saves a screenshot in SHOTS.
//
// What it checks: the page loads without console errors on the expected backend, its instance
// holding the keys from the start, and still under prefers-reduced-motion until play; (WebGL2)
// a browser with neither GPU path is told what to try; the canvas
// is not blank and the sphere view is drawn; keys change the attitude; the hammerhead button
// flies the figure and the readouts pass zenith, then nadir; a bad URL parameter shows a notice
// and the app runs on defaults; phones at their own device scale fly, scroll, pinch and tap by
// touch; (WebGL2) a lost context is rebuilt without losing the flight; a ULog dropped on the
// page is replayed, the views following it, and a bad file is a notice; a gamepad, through a
// fake Gamepad API, flies a pull-up, a figure, and a take-over.
import fs from 'node:fs';
import { devices } from 'playwright-core';
import { launch, openPage, waitForApp, state, widget, pixelStats, countColour, suite,
  assert, EXPECTED_BACKEND } from './lib.mjs';

const { base, variant, shots, check, finish } = suite('app.test.mjs', '');

async function shot(page, name) {
  const buffer = await page.screenshot({ path: `${shots}/${variant}-${name}.png` });
  return buffer;
}

/// Drops the file at `path` (relative to this script) on the app's canvas, as a user dragging it
/// from the desktop would: dragenter, dragover and drop with a DataTransfer holding it.
async function dropFile(page, path, name) {
  const b64 = fs.readFileSync(new URL(path, import.meta.url)).toString('base64');
  await page.evaluate(({ b64, name }) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const data = new DataTransfer();
    data.items.add(new File([bytes], name));
    const canvas = document.getElementById('app').shadowRoot.querySelector('canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
    }
  }, { b64, name });
}

/// Polls the app's state until `predicate(state)` holds; returns that state.
async function until(page, predicate, what, timeout = 60_000) {
  const t0 = Date.now();
  let last = null;
  while (Date.now() - t0 < timeout) {
    last = await state(page);
    if (predicate(last)) return last;
    await page.waitForTimeout(50);
  }
  throw new Error(`timed out after ${timeout / 1000} s waiting for ${what}; last state ${JSON.stringify(last)}`);
}

const browser = await launch(variant);
try {
  // At four times real time (speed=4) wherever a check waits for the flight to get somewhere.
  const page = await openPage(browser, `${base}/index.html?speed=4`);

  await check('loads on the expected backend without console errors', async () => {
    const backend = await waitForApp(page);
    assert(backend === EXPECTED_BACKEND[variant],
      `backend is '${backend}', expected '${EXPECTED_BACKEND[variant]}'`);
    await page.waitForTimeout(1500);
    assert(page.errors.length === 0, `console errors: ${page.errors.join(' | ')}`);
    // The page is an instance that acts as the page: the canvas has the keys from the start,
    // with no click-to-interact button over it and no notice box of its own.
    const page_ = await page.evaluate(() => {
      const root = document.getElementById('app').shadowRoot;
      return { focused: root.activeElement?.tagName ?? null, shield: !!root.querySelector('.shield'),
        box: !!root.querySelector('.notice'), status: getComputedStyle(document.getElementById('status')).display };
    });
    assert(page_.focused === 'CANVAS' && !page_.shield && !page_.box && page_.status === 'none',
      `the page's instance: ${JSON.stringify(page_)}`);
  });

  await check('the canvas is not blank and shows the sphere', async () => {
    const buffer = await shot(page, '1-loaded');
    const all = pixelStats(buffer);
    assert(all.variance > 200 && all.colours > 80, `canvas looks blank: ${JSON.stringify(all)}`);
    const sphere = await widget(page, 'view:sphere');
    const inSphere = pixelStats(buffer, sphere);
    assert(inSphere.variance > 100 && inSphere.colours > 25,
      `the sphere view looks empty: ${JSON.stringify(inSphere)}`);
    // The view's own background colour (palette::BACKGROUND) fills most of the sphere view.
    const png = buffer;
    assert(countColour(png, [11, 16, 24], 6) > 1000, 'no pixel of the views\' background colour');
  });

  await check('keys change the attitude', async () => {
    const main = await widget(page, 'view:main');
    await page.mouse.click(main.x + main.w / 2, main.y + main.h / 2);
    const before = await state(page);
    await page.keyboard.down('ArrowRight');
    const rolled = await until(page, (s) => Math.abs(s.euler_deg[2] - before.euler_deg[2]) > 15,
      'a roll of more than 15° while → is held', 30_000);
    await page.keyboard.up('ArrowRight');
    await shot(page, '2-rolled');
    assert(rolled.phase === 'manual', `the keyboard should fly manually, phase is ${rolled.phase}`);
    await page.keyboard.down('ArrowDown');
    const pitched = await until(page, (s) => Math.abs(s.euler_deg[1] - rolled.euler_deg[1]) > 5
      || Math.abs(s.euler_deg[0] - rolled.euler_deg[0]) > 5, 'the nose to move while ↓ is held', 30_000);
    await page.keyboard.up('ArrowDown');
    assert(pitched.t > rolled.t, 'the clock should run');
  });

  await check('the hammerhead button flies the figure: zenith, then nadir', async () => {
    const button = await widget(page, 'figure:hammerhead');
    await page.mouse.click(button.x + button.w / 2, button.y + button.h / 2);
    const started = await until(page, (s) => s.maneuver === 'hammerhead', 'the hammerhead to start', 10_000);
    assert(started.chart === 'euler', `the figure starts level, chart ${started.chart}`);
    // A frame advances the flight at most 0.1 s, so at 1–5 frames/s (SwiftShader, on a slow
    // day) the up line comes after 10–50 s and the down line after 30–150 s: the limits leave
    // room for both.
    const up = await until(page, (s) => s.chart === 'zenith', 'the zenith chart (the up line)', 300_000);
    assert(up.euler_deg[1] > 60, `zenith chart below Θ: θ = ${up.euler_deg[1]}`);
    await page.waitForTimeout(700);
    await shot(page, '3-zenith');
    const down = await until(page, (s) => s.chart === 'nadir', 'the nadir chart (the down line)', 300_000);
    assert(down.euler_deg[1] < -60, `nadir chart above −Θ: θ = ${down.euler_deg[1]}`);
    await page.waitForTimeout(300);
    await shot(page, '4-nadir');
    const switches = await page.evaluate(() => JSON.parse(window.stereoflight.switches()));
    const path = switches.map((s) => s.to).join(' ');
    assert(path.startsWith('zenith euler nadir'), `switch log ${path}`);
    assert(page.errors.length === 0, `console errors: ${page.errors.join(' | ')}`);
  });

  await check('a gamepad (a fake navigator.getGamepads) flies a pull-up, starts a figure and takes over', async () => {
    // The page's Gamepad API answers with window.__pads, which the test moves like a pilot.
    const init = () => {
      const button = (pressed) => ({ pressed, touched: pressed, value: pressed ? 1 : 0 });
      window.__pads = [];
      window.__setPad = (axes, pressed = [], mapping = 'standard', id = 'Xbox 360 Controller (XInput STANDARD GAMEPAD)') => {
        window.__pads = [{ id, index: 0, connected: true, mapping, timestamp: performance.now(), axes,
          buttons: Array.from({ length: 17 }, (_, i) => button(pressed.includes(i))) }];
      };
      navigator.getGamepads = () => window.__pads;
    };
    const p = await openPage(browser, `${base}/index.html?speed=4`, {}, init);
    await waitForApp(p);
    await p.evaluate(() => window.__setPad([0, 0, 0, 0]));
    const plugged = await until(p, (s) => s.gamepad !== null, 'the pad to be seen', 20_000);
    assert(plugged.gamepad.name.startsWith('Xbox 360') && plugged.gamepad.mapping === 'standard',
      `gamepad: ${JSON.stringify(plugged.gamepad)}`);
    // Left stick pulled back: the nose comes up.
    await p.evaluate(() => window.__setPad([0, 0.8, 0, 0]));
    const pulled = await until(p, (s) => s.euler_deg[1] > plugged.euler_deg[1] + 20,
      'θ to rise 20° with the stick back', 120_000);
    assert(pulled.phase === 'manual', `phase ${pulled.phase}`);
    await shot(p, '12-gamepad-pull-up');
    const device = await widget(p, 'device');
    assert(device.w > 20, 'the device is named in the top bar');
    const header = await widget(p, 'controls-header');
    await p.mouse.click(header.x + header.w / 2, header.y + header.h / 2);
    await p.waitForTimeout(500);
    await shot(p, '13-controls-panel');
    // Centred, then X: the hammerhead; then B: the pilot has it again.
    await p.evaluate(() => window.__setPad([0, 0, 0, 0]));
    await p.waitForTimeout(300);
    await p.evaluate(() => window.__setPad([0, 0, 0, 0], [2]));
    await until(p, (s) => s.maneuver === 'hammerhead', 'X to start the hammerhead', 20_000);
    await p.evaluate(() => window.__setPad([0, 0, 0, 0]));
    await p.waitForTimeout(300);
    await p.evaluate(() => window.__setPad([0, 0, 0, 0], [1]));
    await until(p, (s) => s.maneuver === null, 'B to take over from the autopilot', 20_000);
    // Unplugged mid-flight: the flight goes on.
    const before = await state(p);
    await p.evaluate(() => { window.__pads = []; });
    const gone = await until(p, (s) => s.gamepad === null && s.t > before.t + 0.5, 'the flight to go on unplugged', 60_000);
    assert(gone.halt === null, `halted: ${gone.halt}`);
    // A broken driver: one axis, NaN on it. A notice names it; nothing stops.
    await p.evaluate(() => window.__setPad([NaN], [], '', 'Broken Wheel'));
    await until(p, (s) => s.gamepad !== null, 'the odd device', 20_000);
    await p.waitForTimeout(500);
    const notices = await p.evaluate(() => JSON.parse(window.stereoflight.notices()));
    assert(notices.some((n) => n.key.includes('Broken Wheel') && n.message.includes('NaN')),
      `notices: ${JSON.stringify(notices)}`);
    assert(p.errors.length === 0, `console errors: ${p.errors.join(' | ')}`);
    await p.context().close();
  });

  await check('a flown hammerhead saved as a file, dropped on another page, replays and flies again to the bit', async () => {
    const p = await openPage(browser, `${base}/index.html?maneuver=hammerhead&speed=4`, { acceptDownloads: true });
    await waitForApp(p);
    await until(p, (s) => s.t > 3, 'three seconds of the hammerhead', 120_000);
    await p.evaluate(() => window.stereoflight.pause());
    const save = await widget(p, 'save-flight');
    const [download] = await Promise.all([
      p.waitForEvent('download', { timeout: 30_000 }),
      p.mouse.click(save.x + save.w / 2, save.y + save.h / 2),
    ]);
    const path = `${shots}/${variant}-flight.csv`;
    await download.saveAs(path);
    const absolute = fs.realpathSync(path);
    assert(download.suggestedFilename() === 'stereoflight-extra300-flight.csv', download.suggestedFilename());
    const text = fs.readFileSync(path, 'utf8');
    assert(text.startsWith('# stereoflight flight recording\n'), text.slice(0, 80));
    const rows = text.trimEnd().split('\n').length - 3;
    await shot(p, '14-saved');
    await p.context().close();
    // The friend's page: the file dropped on it.
    const q = await openPage(browser, `${base}/index.html`);
    await waitForApp(q);
    await dropFile(q, absolute, 'flight.csv');
    const opened = await until(q, (s) => s.log !== null, 'the recording to open', 60_000);
    assert(opened.log.samples === rows, `${opened.log.samples} samples for ${rows} rows`);
    assert(opened.log.notes.includes(`flown again from its controls: all ${rows} states equal to the last bit`),
      `notes: ${JSON.stringify(opened.log.notes)}`);
    await shot(q, '15-friend-replays');
    assert(q.errors.length === 0, `console errors: ${q.errors.join(' | ')}`);
    await q.context().close();
  });

  await check('a link copied in one page shows the same moment, to the digit, in another', async () => {
    const a = await openPage(browser, `${base}/index.html?maneuver=hammerhead&view=overview&threshold=55&speed=4`,
      { acceptDownloads: true });
    await waitForApp(a);
    await until(a, (s) => s.t > 4, 'four seconds of the hammerhead', 120_000);
    await a.evaluate(() => window.stereoflight.pause());
    await a.waitForTimeout(200);
    const here = await state(a);
    const link = await a.evaluate(() => window.stereoflight.link());
    assert(link.startsWith(`${base}/index.html?maneuver=hammerhead&t=`) && link.includes('view=overview')
      && link.includes('threshold=55') && link.includes('speed=4') && link.includes('autoplay=0'), link);
    const copy = await widget(a, 'copy-link');
    assert(copy.w > 20, 'the Copy link button');
    // Save picture: a PNG of the views, downloaded.
    const picture = await widget(a, 'save-picture');
    const [download] = await Promise.all([
      a.waitForEvent('download', { timeout: 30_000 }),
      a.mouse.click(picture.x + picture.w / 2, picture.y + picture.h / 2),
    ]);
    const png = `${shots}/${variant}-views.png`;
    await download.saveAs(png);
    const bytes = fs.readFileSync(png);
    assert(download.suggestedFilename() === 'stereoflight-views.png'
      && bytes.subarray(1, 4).toString() === 'PNG' && bytes.length > 20_000,
    `${download.suggestedFilename()}: ${bytes.length} bytes`);
    await a.context().close();
    const b = await openPage(browser, link);
    await waitForApp(b);
    await b.waitForTimeout(500);
    const there = await state(b);
    for (const key of ['t', 'chart', 'euler_deg', 'nadir', 'zenith', 'quaternion', 'phase', 'maneuver', 'paused']) {
      assert(JSON.stringify(there[key]) === JSON.stringify(here[key]),
        `${key}: ${JSON.stringify(here[key])} there ${JSON.stringify(there[key])}`);
    }
    await shot(b, '16-link-opened');
    assert((await b.evaluate(() => JSON.parse(window.stereoflight.notices()))).length === 0, 'no notice');
    await b.context().close();
    // A link with a moment out of range: a notice, and the figure from its start.
    const c = await openPage(browser, `${base}/index.html?maneuver=loop&t=9999&entry=0,50,0,0,0`);
    await waitForApp(c);
    const notices = await c.evaluate(() => JSON.parse(window.stereoflight.notices()));
    assert(notices.some((n) => n.key === 't') && notices.some((n) => n.key === 'entry'), JSON.stringify(notices));
    assert((await state(c)).maneuver === 'loop', 'the loop flies anyway');
    await c.context().close();
  });

  for (const name of ['Pixel 7', 'iPhone 14']) {
    await check(`${name} at its device scale: the canvas at its pixel ratio, the touch stick pitches up, a swipe beside the views scrolls to every view, the controls stay off the top bar, a pinch zooms`, async () => {
      // Playwright's own descriptor: its viewport, its device scale (2.625, 3), touch on.
      const { defaultBrowserType, ...descriptor } = devices[name];
      const p = await openPage(browser, `${base}/index.html`, descriptor);
      await waitForApp(p);
      await p.waitForTimeout(800);
      const dpr = descriptor.deviceScaleFactor;
      const size = await p.evaluate(() => {
        const c = document.getElementById('app').shadowRoot.querySelector('canvas');
        return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight, dpr: window.devicePixelRatio };
      });
      assert(size.dpr === dpr, `devicePixelRatio ${size.dpr}, expected ${dpr}`);
      assert(Math.abs(size.w / (size.cw * dpr) - 1) < 0.02 && Math.abs(size.h / (size.ch * dpr) - 1) < 0.02,
        `the canvas is not at the pixel ratio: ${JSON.stringify(size)}`);
      const cdp = await p.context().newCDPSession(p);
      const touches = (type, points) => cdp.send('Input.dispatchTouchEvent', {
        type, touchPoints: points.map(([x, y, id]) => ({ x, y, id, radiusX: 2, radiusY: 2, force: 1 })),
      });
      // The stick, where the finger is.
      const stick = await widget(p, 'touch-stick');
      const start = await state(p);
      const [cx, cy] = [stick.x + stick.w / 2, stick.y + stick.h / 2];
      await touches('touchStart', [[cx, cy, 1]]);
      await touches('touchMove', [[cx, cy + stick.h / 3, 1]]);
      const up = await until(p, (s) => s.euler_deg[1] > start.euler_deg[1] + 15, 'θ to rise 15° with the touch stick pulled', 120_000);
      assert(up.phase === 'manual', `phase ${up.phase}`);
      await shot(p, `17-phone-touch-stick-${name.replace(' ', '-')}`);
      await touches('touchEnd', []);
      // One-finger swipes in the gutter beside the views scroll the page until every view and
      // the plot have been on screen; the touch controls never lie over the top bar. At this
      // scale in software each touch waits up to a second for its frame: a swipe is four moves,
      // and the swipes stop once everything has been seen.
      const gutter = await widget(p, 'scroll gutter');
      const central = await widget(p, 'central');
      const names = ['view:main', 'view:sphere', 'view:nadir', 'view:zenith', 'plots'];
      const seen = new Set();
      const x = gutter.x + gutter.w / 2;
      for (let swipe = 0; swipe < 10; swipe++) {
        for (const n of names) {
          const r = await p.evaluate((k) => window.stereoflight.widgetRect(k), n);
          if (r && r[1] < central.y + central.h && r[1] + r[3] > central.y) seen.add(n);
        }
        if (swipe > 0 && names.every((n) => seen.has(n))) break;
        const s = await p.evaluate(() => window.stereoflight.widgetRect('touch-stick'));
        assert(!s || s[1] >= central.y - 0.5, `swipe ${swipe}: the touch stick (y ${s && s[1]}) lies over the top bar (${central.y})`);
        const before = await widget(p, 'view:main');
        const [y0, y1] = [central.y + central.h * 0.8, central.y + central.h * 0.3];
        await touches('touchStart', [[x, y0, 4]]);
        for (let k = 1; k <= 4; k++) {
          await touches('touchMove', [[x, y0 + (y1 - y0) * k / 4, 4]]);
          await p.waitForTimeout(16);
        }
        await touches('touchEnd', []);
        await p.waitForTimeout(400);
        if (swipe === 0) {
          const after = await widget(p, 'view:main');
          assert(after.y < before.y - 100, `a swipe beside the views did not scroll: ${before.y} → ${after.y}`);
          await shot(p, `19-phone-scrolled-${name.replace(' ', '-')}`);
        }
      }
      for (const n of names) assert(seen.has(n), `${n} was never on screen: ${[...seen]}`);
      // Two fingers spread on the view most on screen now: it zooms, the flight paused.
      await p.evaluate(() => window.stereoflight.pause());
      let best = null;
      for (const n of ['view:nadir', 'view:zenith', 'view:sphere']) {
        const r = await widget(p, n);
        const top = Math.max(r.y, central.y);
        const bottom = Math.min(r.y + r.h, central.y + central.h);
        if (!best || bottom - top > best.bottom - best.top) best = { r, top, bottom };
      }
      assert(best.bottom - best.top > 120, `no plane view on screen to pinch: ${JSON.stringify(best)}`);
      const yv = (best.top + best.bottom) / 2;
      const xv = best.r.x + best.r.w / 2;
      await p.waitForTimeout(300);
      const region = { x: best.r.x, y: best.top, width: best.r.w, height: best.bottom - best.top };
      const before = await p.screenshot({ clip: region });
      await touches('touchStart', [[xv - 20, yv, 2], [xv + 20, yv, 3]]);
      for (let k = 1; k <= 4; k++) {
        await touches('touchMove', [[xv - 20 - 12 * k, yv, 2], [xv + 20 + 12 * k, yv, 3]]);
        await p.waitForTimeout(30);
      }
      await touches('touchEnd', []);
      // The paused app draws the pinch's frames as they come; at this scale a frame can take
      // a second under software rendering, so the picture is compared until it changes.
      let changed = false;
      for (let k = 0; k < 20 && !changed; k++) {
        await p.waitForTimeout(400);
        changed = Buffer.compare(before, await p.screenshot({ clip: region })) !== 0;
      }
      assert(changed, 'the pinch did not change the view');
      assert((await state(p)).paused, 'the pinch started the flight');
      assert(p.errors.length === 0, `console errors: ${p.errors.join(' | ')}`);
      await p.context().close();
    });
  }

  for (const name of ['Pixel 7', 'iPhone 14']) {
    await check(`${name} at its device scale: every button of the top bar and the panels answers one tap`, async () => {
      const { defaultBrowserType, ...descriptor } = devices[name];
      const p = await openPage(browser, `${base}/index.html`, { ...descriptor, acceptDownloads: true });
      await p.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: base });
      await waitForApp(p);
      await p.evaluate(() => window.stereoflight.pause());
      await p.waitForTimeout(800);
      const cdp = await p.context().newCDPSession(p);
      const touches = (type, points) => cdp.send('Input.dispatchTouchEvent', {
        type, touchPoints: points.map(([x, y, id]) => ({ x, y, id, radiusX: 2, radiusY: 2, force: 1 })),
      });
      const tap = async (what) => {
        const r = await widget(p, what);
        await touches('touchStart', [[r.x + r.w / 2, r.y + r.h / 2, 9]]);
        await p.waitForTimeout(80);
        await touches('touchEnd', []);
      };
      // A tap, and the wait for what it does. Software rendering at this scale on a loaded
      // machine can stall a frame past egui's 0.8 s for a click: a tap whose effect has not
      // come in 2.5 s is tapped again (at most twice more), and the tries are printed. A
      // toggle that flipped twice fails its check.
      const tapUntil = async (what, done) => {
        for (let tries = 1; tries <= 3; tries++) {
          await p.waitForTimeout(400);
          await tap(what);
          const t0 = Date.now();
          while (Date.now() - t0 < 2500) {
            if (await done()) {
              if (tries > 1) console.log(`     (${variant}, ${name}: '${what}' answered the tap on try ${tries})`);
              return true;
            }
            await p.waitForTimeout(100);
          }
        }
        return false;
      };
      const shown = async (what) => (await p.evaluate((k) => window.stereoflight.widgetRect(k), what)) != null;
      const height = descriptor.viewport.height;
      const tag = name.replace(' ', '-');
      assert(await tapUntil('play', async () => !(await state(p)).paused), 'a tap on Play did not play');
      assert(await tapUntil('play', async () => (await state(p)).paused), 'a second tap on Play did not pause');
      // Panels: a strip of almost half the screen; the figure buttons in it fly their figure.
      const central = async () => (await widget(p, 'central')).y;
      assert(await tapUntil('panels', async () => (await central()) > height * 0.35),
        `after a tap on Panels the panels should be open: central at ${await central()} of ${height}`);
      await p.waitForTimeout(500);
      assert((await central()) > height * 0.35, 'the panels closed by themselves after a tap');
      await shot(p, `18-phone-panels-${tag}`);
      assert(await tapUntil('figure:hammerhead', async () => (await state(p)).maneuver === 'hammerhead'),
        'a tap on Hammerhead did not fly it');
      await p.evaluate(() => window.stereoflight.pause());
      // Teach: its section opens first in the panels, in sight; a second tap puts it back at
      // their end, out of sight.
      const teachFirst = async () => (await widget(p, 'teach-section')).y < (await central());
      assert(!(await teachFirst()), 'the Teach section is first before Teach is tapped');
      assert(await tapUntil('teach', teachFirst), 'a tap on Teach did not open its section');
      await shot(p, `20-phone-teach-${tag}`);
      assert(await tapUntil('teach', async () => !(await teachFirst())), 'a second tap on Teach did not close it');
      assert(await tapUntil('panels', async () => (await central()) < height * 0.2), 'a tap on Panels did not close them');
      // The keys window opens and closes.
      assert(await tapUntil('help', () => shown('help-window')), 'a tap on ? did not open the keys');
      await shot(p, `21-phone-keys-${tag}`);
      assert(await tapUntil('help', async () => !(await shown('help-window'))), 'a second tap on ? did not close the keys');
      // Copy link puts this moment's link on the clipboard.
      await p.evaluate(() => navigator.clipboard.writeText(''));
      const link = await p.evaluate(() => window.stereoflight.link());
      const clipboard = () => p.evaluate(() => navigator.clipboard.readText());
      assert(await tapUntil('copy-link', async () => (await clipboard()) !== ''), 'a tap on Copy link copied nothing');
      assert((await clipboard()) === link, `copied ${await clipboard()}, the link is ${link}`);
      // Save picture downloads a PNG; Open log asks for a file.
      let download = null;
      p.on('download', (d) => { download = d; });
      assert(await tapUntil('save-picture', async () => download !== null), 'a tap on Save picture saved nothing');
      assert(download.suggestedFilename() === 'stereoflight-views.png', download.suggestedFilename());
      let chooser = null;
      p.on('filechooser', (c) => { chooser = c; });
      assert(await tapUntil('open-log', async () => chooser !== null), 'a tap on Open log asked for no file');
      assert(p.errors.length === 0, `console errors: ${p.errors.join(' | ')}`);
      await p.context().close();
    });
  }

  if (variant === 'webgl') {
    await check('a browser with neither WebGPU nor WebGL2 is told so, and what to try', async () => {
      // This path has no WebGPU adapter; WebGL2 is taken away before the page's scripts run.
      const p = await openPage(browser, `${base}/index.html`, {}, () => {
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return type === 'webgl2' || type === 'webgl' ? null : getContext.call(this, type, ...rest);
        };
      });
      await p.waitForFunction(() => document.getElementById('app').shadowRoot?.querySelector('.failed'),
        null, { timeout: 60_000, polling: 100 });
      const text = await p.evaluate(() => document.getElementById('app').shadowRoot.querySelector('.failed').textContent);
      assert(/WebGPU/.test(text) && text.includes('WebGL2 is not available') && text.includes('Try a current'),
        `the page says: ${text}`);
      await shot(p, '5a-no-gpu-path');
      await p.context().close();
    });
    await check('a lost WebGL context is rebuilt without losing the flight', async () => {
      const before = await state(page);
      await page.evaluate(() => {
        const gl = document.getElementById('app').shadowRoot.querySelector('canvas').getContext('webgl2');
        const ext = gl && gl.getExtension('WEBGL_lose_context');
        if (!ext) throw new Error('no WEBGL_lose_context');
        ext.loseContext();
        setTimeout(() => ext.restoreContext(), 300);
      });
      await page.waitForTimeout(3000);
      const after = await until(page, (s) => s.t > before.t + 0.5, 'the clock to run on after the rebuild', 30_000);
      assert(after.t > before.t, 'the flight went on from where it was');
      const buffer = await shot(page, '5-context-restored');
      const stats = pixelStats(buffer);
      assert(stats.variance > 200 && stats.colours > 80, `blank after the rebuild: ${JSON.stringify(stats)}`);
    });
  }
  if (variant === 'webgpu') {
    await check('a lost WebGPU device is rebuilt without losing the flight', async () => {
      // The page's devices are kept as they are created, so the test can destroy the app's one:
      // the same loss a driver reset or a GPU process crash gives.
      const p = await openPage(browser, `${base}/index.html?maneuver=loop`, {}, () => {
        window.__devices = [];
        const request = GPUAdapter.prototype.requestDevice;
        GPUAdapter.prototype.requestDevice = async function (...args) {
          const device = await request.apply(this, args);
          window.__devices.push(device);
          return device;
        };
      });
      await waitForApp(p);
      await p.waitForTimeout(1500);
      const before = await state(p);
      const devices = await p.evaluate(() => {
        window.__devices.at(-1).destroy();
        return window.__devices.length;
      });
      await p.waitForFunction((n) => window.__devices.length > n, devices,
        { timeout: 30_000, polling: 100 });
      // Right after the rebuild the flight is where it was (a fresh start would be at t = 0).
      const rebuilt = await state(p);
      assert(rebuilt.t >= before.t && rebuilt.maneuver === before.maneuver,
        `the flight was lost: before ${JSON.stringify(before)}, after ${JSON.stringify(rebuilt)}`);
      await until(p, (s) => s.t > rebuilt.t + 0.3, 'the clock to run on after the rebuild', 30_000);
      assert(await p.evaluate(() => window.stereoflight.backend()) === 'WebGPU', 'still on WebGPU');
      await p.waitForTimeout(1500);
      const buffer = await shot(p, '5-device-restored');
      const stats = pixelStats(buffer);
      assert(stats.variance > 200 && stats.colours > 80, `blank after the rebuild: ${JSON.stringify(stats)}`);
      await p.context().close();
    });
  }
  await page.context().close();

  await check('prefers-reduced-motion: the page waits for play', async () => {
    const p = await openPage(browser, `${base}/index.html?maneuver=loop`, { reducedMotion: 'reduce' });
    await waitForApp(p);
    await p.waitForTimeout(1000);
    const still = await state(p);
    assert(still.paused && still.t === 0, `the page ran without play: ${JSON.stringify({ paused: still.paused, t: still.t })}`);
    await p.evaluate(() => window.stereoflight.play());
    await until(p, (s) => s.t > 0.2, 'the loop to fly after play', 30_000);
    await p.context().close();
  });

  await check('a bad URL parameter shows its notice and the app runs on defaults', async () => {
    const bad = await openPage(browser, `${base}/index.html?view=bogus&threshold=99&maneuver=loop`);
    await waitForApp(bad);
    await bad.waitForTimeout(1000);
    const notices = await bad.evaluate(() => JSON.parse(window.stereoflight.notices()));
    const keys = notices.map((n) => n.key).sort().join(',');
    assert(keys === 'threshold,view', `notices ${JSON.stringify(notices)}`);
    const view = notices.find((n) => n.key === 'view').message;
    assert(view.includes('bogus') && view.includes('sphere') && view.includes('compare'),
      `the view notice should name the bad value and the valid ones: ${view}`);
    const buffer = await shot(bad, '6-bad-parameter');
    // The notice is drawn in the app in its own colour (ui::Workbench::notices_overlay).
    assert(countColour(buffer, [90, 50, 20], 8) > 2000, 'the notice is not visible in the canvas');
    const s = await state(bad);
    assert(s.maneuver === 'loop', 'the valid parameters are still applied');
    await bad.context().close();
  });

  await check('a huge value and thousands of unknown keys give short, folded notices with OK on screen', async () => {
    const unknown = Array.from({ length: 3000 }, (_, i) => `k${i}=1`).join('&');
    const huge = await openPage(browser, `${base}/index.html?view=${'x'.repeat(20000)}&${unknown}`);
    await waitForApp(huge);
    await huge.waitForTimeout(800);
    const notices = await huge.evaluate(() => JSON.parse(window.stereoflight.notices()));
    assert(notices.length === 2, `${notices.length} notices`);
    for (const n of notices) assert(n.message.length < 300, `a notice of ${n.message.length} characters`);
    assert(notices.some((n) => n.message.includes('3000 in all')), JSON.stringify(notices));
    const rect = await huge.evaluate(() => window.stereoflight.widgetRect('notices'));
    const height = await huge.evaluate(() => document.getElementById('app').shadowRoot.querySelector('canvas').clientHeight);
    assert(rect && rect[3] > 0 && rect[1] + rect[3] < height, `the notices at [${rect}] leave the ${height}-px canvas`);
    await shot(huge, '6b-folded-notices');
    assert(huge.errors.length === 0, `console errors: ${huge.errors.join(' | ')}`);
    await huge.context().close();
  });

  await check('a 5-s gap between frames (a hidden tab) piles up no steps', async () => {
    const p = await openPage(browser, `${base}/index.html?view=sphere&ui=none&maneuver=loop`);
    await waitForApp(p);
    await p.waitForTimeout(1500);
    // A hidden tab gets no frames; holding the page's only thread for 5 s makes the same gap in
    // every browser (CDP's page freeze did not stop the frames on the CI machine's Chromium).
    // The clock and the frame counter are read together, so the check holds at any frame rate:
    // one frame advances the clock at most 0.1 s (app.rs), so the 5 s are never caught up.
    const sample = () => p.evaluate(() => ({
      t: JSON.parse(window.stereoflight.state()).t,
      frames: JSON.parse(window.stereoflight.frameStats()).frames,
      wall: performance.now(),
    }));
    const before = await sample();
    await p.evaluate(() => {
      const start = performance.now();
      while (performance.now() - start < 5000) { /* the gap */ }
    });
    await p.waitForTimeout(1000);
    const after = await sample();
    const advanced = after.t - before.t;
    const frames = after.frames - before.frames;
    const wall = (after.wall - before.wall) / 1000;
    console.log(`    ${advanced.toFixed(2)} s of flight in ${frames} frames over ${wall.toFixed(1)} s`);
    assert(frames > 0 && advanced > 0, 'the clock runs again after the gap');
    assert(advanced <= 0.1 * frames + 1e-6,
      `the clock caught up after the gap: ${advanced} s in ${frames} frames`);
    assert(advanced < wall - 4, `the 5 s of the gap were flown: ${advanced} s in ${wall} s`);
    await p.context().close();
  });

  await check('teach mode keeps every view on screen and drawn, each explanation under its view', async () => {
    for (const viewport of [{ width: 1280, height: 720 }, { width: 1600, height: 1000 }]) {
      const p = await openPage(browser, `${base}/index.html`, { viewport });
      await waitForApp(p);
      await p.waitForTimeout(1500);
      const names = ['view:main', 'view:sphere', 'view:nadir', 'view:zenith'];
      const before = {};
      for (const n of names) before[n] = await widget(p, n);
      const button = await widget(p, 'teach');
      await p.mouse.click(button.x + button.w / 2, button.y + button.h / 2);
      await p.waitForTimeout(2000);
      const buffer = await shot(p, `9-teach-${viewport.width}`);
      const rects = [];
      for (const n of names) {
        const r = await widget(p, n);
        rects.push([n, r]);
        assert(r.x >= 0 && r.y >= 0 && r.x + r.w <= viewport.width + 0.5 && r.y + r.h <= viewport.height + 0.5,
          `${viewport.width}×${viewport.height}: in teach mode ${n} ${JSON.stringify(r)} is off the page`);
        assert(r.w >= before[n].w - 1 && r.h >= before[n].h - 41,
          `${viewport.width}×${viewport.height}: ${n} shrank from ${JSON.stringify(before[n])} to ${JSON.stringify(r)}`);
        const stats = pixelStats(buffer, r);
        assert(stats.variance > 50 && stats.colours > 12, `${n} looks undrawn in teach mode: ${JSON.stringify(stats)}`);
      }
      for (let i = 0; i < rects.length; i++) {
        for (let j = i + 1; j < rects.length; j++) {
          const [a, ra] = rects[i];
          const [b, rb] = rects[j];
          const w = Math.min(ra.x + ra.w, rb.x + rb.w) - Math.max(ra.x, rb.x);
          const h = Math.min(ra.y + ra.h, rb.y + rb.h) - Math.max(ra.y, rb.y);
          assert(w <= 1 || h <= 1, `in teach mode ${a} and ${b} overlap`);
        }
      }
      await p.context().close();
    }
  });

  await check('a 390-px phone at DPR 3 lays out without a resize loop', async () => {
    const phone = await openPage(browser, `${base}/index.html`, {
      viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true,
    });
    await waitForApp(phone);
    await phone.waitForTimeout(1500);
    const size = () => phone.evaluate(() => {
      const c = document.getElementById('app').shadowRoot.querySelector('canvas');
      return [c.width, c.height, c.clientWidth, c.clientHeight, window.devicePixelRatio];
    });
    await shot(phone, '7-phone');
    const a = await size();
    await phone.waitForTimeout(1000);
    const b = await size();
    assert(JSON.stringify(a) === JSON.stringify(b), `the canvas keeps resizing: ${a} then ${b}`);
    // One egui point is one CSS pixel whatever the canvas's pixel ratio: the main view spans
    // the page's width but the scroll gutter, and the canvas has the device's pixels.
    const main = await widget(phone, 'view:main');
    assert(main.w > 340 && main.w <= 370, `the main view is ${main.w} points wide on a 390-px page`);
    const [w, , cw] = await size();
    assert(Math.abs(w / (cw * 3) - 1) < 0.02, `the canvas is ${w} pixels for ${cw} CSS pixels at DPR 3`);
    const buffer = await phone.screenshot();
    const stats = pixelStats(buffer);
    assert(stats.variance > 200 && stats.colours > 60, `the phone page looks blank: ${JSON.stringify(stats)}`);
    await phone.setViewportSize({ width: 844, height: 390 });
    await phone.waitForTimeout(1500);
    const c = await size();
    assert(c[2] === 844, `the canvas did not follow the rotation: ${c}`);
    await shot(phone, '8-phone-landscape');
    assert(phone.errors.length === 0, `console errors: ${phone.errors.join(' | ')}`);
    await phone.context().close();
  });

  await check('saved gamepad settings are read at load (inverted pitch), and unreadable ones are a notice', async () => {
    const padInit = (saved) => {
      localStorage.setItem('stereoflight.input', saved);
      window.__pads = [];
      navigator.getGamepads = () => window.__pads;
      window.__pull = (y) => {
        window.__pads = [{ id: 'Test Pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard',
          axes: [0, y, 0, 0], buttons: Array.from({ length: 17 }, () => ({ pressed: false, value: 0 })) }];
      };
    };
    const pad = (pitch) => ({ pitch, roll: { axis: 0, invert: false }, yaw: { axis: 2, invert: false },
      throttle: { axis: 3, invert: true }, shape: { dead_zone: 0.08, expo: 0.3 }, throttle_mode: 'Rate' });
    const saved = JSON.stringify({ gamepad: pad({ axis: 1, invert: true }), joystick: pad({ axis: 1, invert: false }) });
    const q = await openPage(browser, `${base}/index.html`, {}, `(${padInit})(${JSON.stringify(saved)})`);
    await waitForApp(q);
    const start = await state(q);
    await q.evaluate(() => window.__pull(0.8));
    await until(q, (s) => s.euler_deg[1] < start.euler_deg[1] - 15, 'the nose to go down: pitch is inverted', 120_000);
    assert((await q.evaluate(() => JSON.parse(window.stereoflight.notices()))).length === 0, 'no notice');
    await q.context().close();
    const r = await openPage(browser, `${base}/index.html`, {}, `(${padInit})(${JSON.stringify('{"gamepad": 3}')})`);
    await waitForApp(r);
    await r.waitForTimeout(500);
    const notices = await r.evaluate(() => JSON.parse(window.stereoflight.notices()));
    assert(notices.some((n) => n.key === 'controls' && n.message.includes('using the defaults')),
      `notices: ${JSON.stringify(notices)}`);
    await r.context().close();
  });

  await check('a ULog dropped on the page is replayed: the views follow the log, and back to live', async () => {
    const p = await openPage(browser, `${base}/index.html`);
    await waitForApp(p);
    await p.waitForTimeout(1000);
    const live = await state(p);
    const before = await shot(p, '9-before-drop');
    const t0 = Date.now();
    await dropFile(p, '../logs/ulog/loop-250hz.ulg', 'loop-250hz.ulg');
    const opened = await until(p, (s) => s.log !== null, 'the dropped log to open', 30_000);
    const openMs = Date.now() - t0;
    assert(opened.phase === 'log' && opened.log.samples === 5241 && opened.log.name === 'loop-250hz.ulg',
      `the log shown: ${JSON.stringify(opened)}`);
    // Up to the vertical: the zenith chart holds it after 3.02 s of the log.
    const up = await until(p, (s) => s.t > 3.5 && s.chart === 'zenith', 'the log to climb into the zenith chart');
    const buffer = await shot(p, '10-log-zenith');
    const sphere = await widget(p, 'view:sphere');
    const changed = pixelStats(buffer, sphere).variance;
    assert(changed > 100, `the sphere view looks empty while replaying: ${changed}`);
    assert(Buffer.compare(before, buffer) !== 0, 'the picture did not change');
    const switches = await p.evaluate(() => JSON.parse(window.stereoflight.switches()));
    assert(switches.length >= 1 && switches[0].from === 'euler' && switches[0].to === 'zenith'
      && Math.abs(switches[0].t - 3.016) < 1e-9, `switches: ${JSON.stringify(switches)}`);
    console.log(`     (${variant}: dropped log shown after ${openMs} ms, at log t = ${up.t.toFixed(2)} s)`);
    // Back to the live flight, where it was.
    await p.evaluate(() => window.stereoflight.closeLog());
    const back = await until(p, (s) => s.log === null, 'the live flight');
    assert(back.phase !== 'log' && back.t >= live.t, `back: ${JSON.stringify(back)}`);
    assert(p.errors.length === 0, `console errors: ${p.errors.join(' | ')}`);
    // A file that is no log: a notice naming it, and the live flight runs on.
    await dropFile(p, '../logs/README.md', 'notes.md');
    await until(p, () => true, 'a frame');
    await p.waitForTimeout(1000);
    const notices = await p.evaluate(() => JSON.parse(window.stereoflight.notices()));
    const log = notices.find((n) => n.key === 'log');
    assert(log && log.message.includes('notes.md'), `notices: ${JSON.stringify(notices)}`);
    assert((await state(p)).log === null, 'a bad file opened something');
    await shot(p, '11-bad-drop');
    await p.context().close();
  });
} finally {
  await browser.close();
}

finish();
