// Browser end-to-end tests of embedding, on one path:
// `node embed.test.mjs BASE_URL webgpu|webgl SHOTS`. Run by `cargo xtask test`.
//
// The docs page renders every instance; scrolling starts and pauses them; the JS API calls take
// effect and events arrive; a page with 20 instances stays responsive and none crashes (at most
// MAX_LIVE hold a context, the rest are parked); bad attributes show their notices; the iframe
// path works; the page's CSP (script-src 'self' 'wasm-unsafe-eval') holds; the
// lesson's real flight replays from its `log` attribute, and loadLog takes URLs, bytes, Files
// and drops, with 'loaded' and 'error' events.
import fs from 'node:fs';
import { launch, newContext, openPage, pixelStats, suite, assert, until, EXPECTED_BACKEND } from './lib.mjs';

const { base, variant, shots, check, finish } = suite('embed.test.mjs', 'embed ');

const live = (id) => {
  const el = document.getElementById(id);
  return el && el.instance && el.instance.isLive && el.instance.backend !== '';
};

/// Scrolls an element into the middle of the view. Not Playwright's scrollIntoViewIfNeeded: that
/// first waits for the element to keep its box over two animation frames, and a page drawing
/// several instances in software gets a frame a second or slower, so it ran out of time in CI.
async function bringIntoView(page, selector) {
  await page.evaluate((s) => document.querySelector(s).scrollIntoView({ block: 'center' }), selector);
}

/// Screenshot statistics of one element.
async function elementStats(page, selector, name) {
  const box = await page.locator(selector).boundingBox();
  const buffer = await page.screenshot({ path: `${shots}/${variant}-${name}.png` });
  const viewport = page.viewportSize();
  const rect = { x: box.x, y: box.y, w: Math.min(box.width, viewport.width), h: Math.min(box.height, viewport.height - box.y) };
  return pixelStats(buffer, rect);
}

const browser = await launch(variant);
try {
  const page = await openPage(browser, `${base}/docs/index.html`);
  const violations = [];
  await page.exposeFunction('__cspViolation', (v) => violations.push(v));
  await page.evaluate(() => document.addEventListener('securitypolicyviolation',
    (e) => window.__cspViolation(`${e.violatedDirective}: ${e.blockedURI}`)));

  await check('the docs page renders every instance as it is scrolled into view', async () => {
    for (const id of ['fig1', 'nadir-loop', 'hammerhead', 'compare']) {
      await bringIntoView(page, `#${id}`);
      await until(page, live, id, `#${id} to draw`);
      await page.waitForTimeout(1200);
      const stats = await elementStats(page, `#${id}`, `docs-${id}`);
      assert(stats.variance > 100 && stats.colours > 30, `#${id} looks blank: ${JSON.stringify(stats)}`);
      const backend = await page.evaluate((i) => document.getElementById(i).instance.backend, id);
      assert(backend === EXPECTED_BACKEND[variant], `#${id} drew on ${backend}`);
    }
  });

  await check('scrolling away pauses an instance and scrolling back resumes it', async () => {
    await bringIntoView(page, '#hammerhead');
    const t0 = await page.evaluate(() => document.getElementById('hammerhead').instance.state().t);
    await until(page, (t) => document.getElementById('hammerhead').instance.state().t > t + 0.3, t0,
      'the hammerhead to run while in view');
    await page.evaluate(() => window.scrollTo(0, 0));
    await until(page, () => document.getElementById('hammerhead').instance.paused, null,
      'the hammerhead to pause out of view', 10_000);
    const tPaused = await page.evaluate(() => document.getElementById('hammerhead').instance.state().t);
    await page.waitForTimeout(800);
    const tLater = await page.evaluate(() => document.getElementById('hammerhead').instance.state().t);
    assert(tLater === tPaused, `the clock ran out of view: ${tPaused} → ${tLater}`);
    await bringIntoView(page, '#hammerhead');
    await until(page, (t) => document.getElementById('hammerhead').instance.state().t > t + 0.2, tPaused,
      'the hammerhead to run again in view', 20_000);
  });

  if (variant === 'webgl') {
    await check('a lost WebGL context is drawn again on a fresh canvas, the flight running on', async () => {
      await bringIntoView(page, '#hammerhead');
      await until(page, live, 'hammerhead', '#hammerhead to draw');
      const before = await page.evaluate(() => {
        const instance = document.getElementById('hammerhead').instance;
        const canvas = document.getElementById('hammerhead').shadowRoot.querySelector('canvas');
        window.__lostCanvas = canvas;
        const ext = canvas.getContext('webgl2')?.getExtension('WEBGL_lose_context');
        if (!ext) throw new Error('no WEBGL_lose_context');
        ext.loseContext();
        setTimeout(() => ext.restoreContext(), 300);
        return instance.state().t;
      });
      await until(page, (t) => {
        const el = document.getElementById('hammerhead');
        const canvas = el.shadowRoot.querySelector('canvas');
        return canvas && canvas !== window.__lostCanvas && el.instance.isLive && el.instance.state().t > t + 0.3;
      }, before, 'a fresh canvas and the clock running on', 30_000);
      const stats = await elementStats(page, '#hammerhead', 'docs-hammerhead-restored');
      assert(stats.variance > 100 && stats.colours > 30, `blank after the rebuild: ${JSON.stringify(stats)}`);
    });
  }

  await check('the JS API calls take effect and events arrive', async () => {
    await bringIntoView(page, '#fig1');
    await until(page, live, 'fig1', '#fig1 to draw');
    const euler = await page.evaluate(() => {
      const v = document.getElementById('fig1').instance;
      v.setAttitude({ psi_deg: 30, theta_deg: 89.9, phi_deg: -20 });
      return v.state();
    });
    assert(Math.abs(euler.euler_deg[1] - 89.9) < 1e-6 && euler.chart === 'zenith',
      `setAttitude: ${JSON.stringify(euler)}`);
    const threshold = await page.evaluate(() => {
      const v = document.getElementById('fig1').instance;
      v.setThreshold(75);
      let error = null;
      try { v.setThreshold(99); } catch (e) { error = String(e); }
      return error;
    });
    assert(threshold && threshold.includes('99') && threshold.includes('30'), `setThreshold(99): ${threshold}`);
    await page.evaluate(() => {
      const v = document.getElementById('fig1').instance;
      window.__got = { state: 0, switches: [] };
      v.on('state', () => { window.__got.state += 1; });
      v.on('switch', (s) => window.__got.switches.push(s.to));
      v.runManeuver('hammerhead');
    });
    const events = await until(page, () => window.__got.switches.length > 0 && window.__got, null,
      'a switch event from the hammerhead', 300_000);
    assert(events.state > 5, `state events: ${events.state}`);
    assert(events.switches[0] === 'zenith', `switch events: ${JSON.stringify(events.switches)}`);
    const badName = await page.evaluate(() => {
      try { document.getElementById('fig1').instance.runManeuver('barrel-roll'); return null; } catch (e) { return String(e); }
    });
    assert(badName && badName.includes('barrel-roll') && badName.includes('hammerhead'), `runManeuver('barrel-roll'): ${badName}`);
    const paused = await page.evaluate(() => {
      const v = document.getElementById('fig1').instance;
      v.pause();
      return v.paused;
    });
    assert(paused, 'pause()');
  });

  await check('snapshot() gives a PNG Blob of the views, and link() a link that shows the moment', async () => {
    await bringIntoView(page, '#fig1');
    await until(page, live, 'fig1', '#fig1 to draw');
    const got = await page.evaluate(async () => {
      const v = document.getElementById('fig1').instance;
      const blob = await v.snapshot();
      const bytes = new Uint8Array(await blob.arrayBuffer());
      const view = new DataView(bytes.buffer);
      const rect = v.host.getBoundingClientRect();
      return {
        type: blob.type, size: blob.size, signature: Array.from(bytes.slice(1, 4)),
        width: view.getUint32(16), height: view.getUint32(20),
        cssWidth: rect.width, cssHeight: rect.height, dpr: window.devicePixelRatio, link: v.link(),
        bytes: Array.from(bytes),
      };
    });
    fs.writeFileSync(`${shots}/${variant}-snapshot.png`, Buffer.from(got.bytes));
    assert(got.type === 'image/png' && String.fromCharCode(...got.signature) === 'PNG', JSON.stringify(got));
    // The instance is all view (ui minimal or none): the picture is its canvas, at device pixels.
    assert(Math.abs(got.width - got.cssWidth * got.dpr) <= 2 && Math.abs(got.height - got.cssHeight * got.dpr) <= 2,
      `picture ${got.width}×${got.height} for an instance of ${got.cssWidth}×${got.cssHeight} CSS px at DPR ${got.dpr}`);
    assert(got.size > 5_000, `a PNG of ${got.size} bytes looks empty`);
    assert(got.link.includes('/index.html?') && got.link.includes('autoplay=0'), got.link);
    // Parked (no GPU context), it says what to do.
    const error = await page.evaluate(async () => {
      const v = document.getElementById('fig1').instance;
      v.park();
      let message = null;
      try { await v.snapshot(); } catch (e) { message = e.message; }
      v.wake(true);
      return message;
    });
    assert(error && error.includes('scroll it into view'), `parked: ${error}`);
  });

  await check('a student completes the page\'s exercises with the sliders: goal events and ticks, in order', async () => {
    await bringIntoView(page, '#exercises');
    await until(page, live, 'exercises', '#exercises to draw');
    await page.evaluate(() => {
      window.__goals = [];
      document.getElementById('exercises').instance.on('goal', (g) => window.__goals.push(g.id));
    });
    const slide = (values) => page.evaluate((values) => {
      const form = document.getElementById('exercise-controls');
      for (const [name, value] of Object.entries(values)) form.elements[name].value = value;
      form.dispatchEvent(new Event('input'));
    }, values);
    const ticked = (id) => page.evaluate((id) =>
      document.querySelector(`#exercise-list [data-goal="${id}"]`).classList.contains('done'), id);
    assert(!(await ticked('below')), 'ticked before anything was done');
    await slide({ theta: 85 });
    await page.waitForTimeout(800);
    assert(!(await ticked('steep')), 'the second exercise opens only after the first');
    await slide({ theta: -30 });
    await until(page, () => document.querySelector('#exercise-list [data-goal="below"]').classList.contains('done'),
      null, 'the first tick', 20_000).catch(async (e) => {
      const v = await page.evaluate(() => { const i = document.getElementById('exercises').instance; return JSON.stringify({ g: i.goals(), s: i.state().euler_deg, live: i.isLive }); });
      throw new Error(`${e.message} ${v}`);
    });
    await slide({ theta: 85 });
    await until(page, () => window.__goals.length >= 2, null, 'the second goal', 20_000);
    await slide({ theta: 89.9, psi: 40, phi: 10 });
    await until(page, () => window.__goals.length >= 3, null, 'the third goal', 20_000);
    const got = await page.evaluate(() => ({
      events: window.__goals,
      goals: document.getElementById('exercises').instance.goals(),
    }));
    assert(got.events.join(',') === 'below,steep,delta', `goal events ${JSON.stringify(got.events)}`);
    assert(got.goals.goals.every((g) => g.done), JSON.stringify(got.goals));
    assert(await ticked('delta'), 'the last tick');
    const spoken = await page.evaluate(() =>
      document.getElementById('exercises').shadowRoot.querySelector('[role=status]').textContent);
    assert(spoken.startsWith('Exercise done: At θ = 89.9°'), `announced: ${spoken}`);
    await elementStats(page, '#exercises', 'exercises-done');
    // A bad goal set from the page: the Error names it, the good one still works.
    const error = await page.evaluate(() => {
      const v = document.getElementById('exercises').instance;
      try {
        v.setGoals([{ prompt: 'bad', when: { quantity: 'colour', op: 'is', value: 'red' } },
          { id: 'level', prompt: 'Level', when: { quantity: 'abs_theta_deg', op: '<', value: 5 } }]);
        return null;
      } catch (e) { return { message: e.message, goals: v.goals().goals.map((g) => g.id) }; }
    });
    assert(error && error.message.includes('colour') && error.message.includes('theta_deg')
      && error.goals.join(',') === 'level', `setGoals with a bad goal: ${JSON.stringify(error)}`);
  });

  await check('a built-in lesson (lesson="vertical-breaks-euler") is completed through the JS API: events and marks in order', async () => {
    await page.evaluate(() => {
      const el = document.createElement('stereo-flight');
      el.id = 'builtin-lesson';
      el.setAttribute('lesson', 'vertical-breaks-euler');
      el.setAttribute('attitude', '0,0,0');
      el.setAttribute('autoplay', '0');
      el.setAttribute('ui', 'minimal');
      el.setAttribute('view', 'sphere');
      document.body.append(el);
    });
    await bringIntoView(page, '#builtin-lesson');
    await until(page, live, 'builtin-lesson', '#builtin-lesson to draw');
    const marks = () => page.evaluate(() => document.getElementById('builtin-lesson').instance.goals());
    const before = await marks();
    assert(before.title === 'Why the vertical breaks Euler angles' && before.goals.length === 4
      && before.goals.every((g) => !g.done) && before.goals[0].open && !before.goals[1].open,
    `the lesson at the start: ${JSON.stringify(before)}`);
    await page.evaluate(() => {
      window.__builtin = [];
      document.getElementById('builtin-lesson').instance.on('goal', (g) => window.__builtin.push(g));
    });
    const attitude = (psi_deg, theta_deg, phi_deg) => page.evaluate((a) =>
      document.getElementById('builtin-lesson').instance.setAttitude(a), { psi_deg, theta_deg, phi_deg });
    await attitude(0, 85, 0);
    await until(page, () => window.__builtin.length >= 1, null, 'θ ≥ 80° done', 20_000);
    const one = await marks();
    assert(one.goals[0].done && !one.goals[1].done && one.goals[1].open, `after one: ${JSON.stringify(one)}`);
    await attitude(0, 89.9, 0);
    await until(page, () => window.__builtin.length >= 3, null, 'the digits and the zenith chart', 20_000);
    await attitude(40, 89.9, 10);
    await until(page, () => window.__builtin.length >= 4, null, 'δ = 30°', 20_000);
    const got = await page.evaluate(() => ({
      events: window.__builtin.map((g) => `${g.lesson}/${g.index}/${g.id}`),
      goals: document.getElementById('builtin-lesson').instance.goals(),
    }));
    const lesson = 'Why the vertical breaks Euler angles';
    assert(got.events.join(',') === ['steep', 'digits', 'zenith', 'delta'].map((id, i) => `${lesson}/${i}/${id}`).join(','),
      `goal events ${JSON.stringify(got.events)}`);
    assert(got.goals.goals.every((g) => g.done), JSON.stringify(got.goals));
    const stats = await elementStats(page, '#builtin-lesson', 'builtin-lesson-done');
    assert(stats.variance > 100, `#builtin-lesson looks blank: ${JSON.stringify(stats)}`);
    // A lesson that does not exist: a notice naming the valid ones.
    const notice = await page.evaluate(async () => {
      const el = document.getElementById('builtin-lesson');
      el.setAttribute('lesson', 'loops');
      await new Promise((resolve) => setTimeout(resolve, 500));
      return el.shadowRoot.querySelector('.notice')?.textContent ?? '';
    });
    assert(notice.includes("unknown lesson 'loops'") && notice.includes('hammerhead-switching'), `notice: ${notice}`);
    await page.evaluate(() => document.getElementById('builtin-lesson').remove());
  });

  await check('accessibility: axe-core finds no WCAG 2.1 A/AA violation; Tab reaches, enters and leaves an instance; switches are announced', async () => {
    // axe-core from npm, run in the page (evaluate is not subject to the page's CSP).
    const axe = fs.readFileSync(new URL('./node_modules/axe-core/axe.min.js', import.meta.url), 'utf8');
    await page.evaluate(axe);
    const result = await page.evaluate(() => window.axe.run(document, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
    }));
    const violations = result.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
    assert(violations.length === 0, `axe-core: ${violations.join(' | ')}`);
    // The keyboard: Tab to an instance's button, Enter gives it the keys, Tab leaves it.
    await bringIntoView(page, '#fig1');
    await until(page, live, 'fig1', '#fig1 to draw');
    const walk = await page.evaluate(() => {
      const host = document.getElementById('fig1');
      const button = host.shadowRoot.querySelector('button.shield');
      if (!button) return { error: 'no interact button (already interacted?)' };
      button.focus();
      const focusedButton = host.shadowRoot.activeElement === button;
      button.click();
      const canvas = host.shadowRoot.querySelector('canvas');
      const focusedCanvas = host.shadowRoot.activeElement === canvas;
      return { focusedButton, focusedCanvas, label: canvas.getAttribute('aria-label'), role: canvas.getAttribute('role') };
    });
    assert(walk.focusedButton && walk.focusedCanvas && walk.role === 'img', `keyboard path: ${JSON.stringify(walk)}`);
    await page.keyboard.press('Tab');
    const after = await page.evaluate(() => {
      const host = document.getElementById('fig1');
      const inner = host.shadowRoot.activeElement;
      return { inside: inner !== null, inner: inner?.tagName, active: document.activeElement?.id || document.activeElement?.tagName };
    });
    assert(!after.inside, `Tab stayed inside the instance: ${JSON.stringify(after)}`);
    // One Tab stop an instance, before and after it had the keys; a focus ring while it has them.
    const stops = await page.evaluate(async () => {
      // The instance's own stops: its picture's button or canvas and eframe's text field (a
      // notice's OK button, where one is shown, is a stop of its own).
      const tabbable = (host) => [...host.shadowRoot.querySelectorAll('.frame button, canvas, input')]
        .filter((e) => e.tabIndex >= 0 && !e.disabled).length;
      const counts = [...document.querySelectorAll('stereo-flight')].filter((h) => h.instance?.isLive)
        .map((h) => ({ id: h.id, stops: tabbable(h) }));
      const host = document.getElementById('fig1');
      const shield = host.shadowRoot.querySelector('button.shield');
      shield?.click();
      const canvas = host.shadowRoot.querySelector('canvas');
      // (The keys go to the canvas or to eframe's text field beside it: the ring is the frame's.)
      const ring = getComputedStyle(host.shadowRoot.querySelector('.frame'), '::after').outlineStyle;
      const inside = tabbable(host);
      canvas.blur();
      return { counts, ring, inside, back: tabbable(host), returned: !!host.shadowRoot.querySelector('button.shield') };
    });
    assert(stops.counts.length > 0 && stops.counts.every((c) => c.stops === 1), `Tab stops per instance: ${JSON.stringify(stops.counts)}`);
    assert(stops.ring !== 'none', `no focus ring on the canvas that has the keys: ${stops.ring}`);
    assert(stops.inside === 1 && stops.back === 1 && stops.returned, `Tab stops while interacting and after: ${JSON.stringify(stops)}`);
    // The text alternative follows the state.
    await page.evaluate(() => document.getElementById('fig1').instance.setAttitude({ psi_deg: 15, theta_deg: 85, phi_deg: 0 }));
    const label = await until(page, () => {
      const text = document.getElementById('fig1').shadowRoot.querySelector('canvas').getAttribute('aria-label');
      return text.includes('nose 85° up') && text;
    }, null, 'the label to follow the attitude', 20_000);
    assert(label.includes('held in the zenith chart') && label.includes('heading 15°'), label);
    // A chart switch in flight is announced by the live region.
    await page.evaluate(() => document.getElementById('fig1').instance.runManeuver('hammerhead'));
    const spoken = await until(page, () => {
      const text = document.getElementById('fig1').shadowRoot.querySelector('[role=status]').textContent;
      return text.startsWith('Switched to the zenith chart') && text;
    }, null, 'the switch to be announced', 300_000);
    assert(spoken.includes('θ'), spoken);
    await page.evaluate(() => document.getElementById('fig1').instance.pause());
  });

  await check('prefers-reduced-motion: a figure waits for play', async () => {
    const context = await newContext(browser, { reducedMotion: 'reduce' });
    const p = await context.newPage();
    await p.goto(`${base}/docs/index.html`);
    await p.evaluate(() => document.getElementById('hammerhead').scrollIntoView({ block: 'center' }));
    await until(p, live, 'hammerhead', '#hammerhead to draw');
    await p.waitForTimeout(1500);
    const still = await p.evaluate(() => document.getElementById('hammerhead').instance.state());
    assert(still.paused && still.t < 0.1, `moved under reduced motion: ${JSON.stringify({ t: still.t, paused: still.paused })}`);
    await p.evaluate(() => document.getElementById('hammerhead').instance.play());
    await until(p, () => document.getElementById('hammerhead').instance.state().t > 0.5, null, 'play to run it', 30_000);
    await context.close();
  });

  await check('a real flight replays from its log attribute; loadLog takes a URL, bytes, a File and a drop', async () => {
    await bringIntoView(page, '#real-flight');
    await until(page, live, 'real-flight', '#real-flight to draw');
    const loaded = await until(page, () => {
      const v = document.getElementById('real-flight').instance;
      return v.log && { log: v.log, state: v.state(), caption: document.getElementById('real-flight-summary').textContent };
    }, null, 'the F-16 log to load from the attribute');
    assert(loaded.log.source.format === 'jsbsim-csv' && loaded.log.summary.samples === 1921
      && loaded.log.summary.switches === 3, `the attribute's log: ${JSON.stringify(loaded.log.summary)}`);
    assert(loaded.state.phase === 'log' && loaded.state.log.name === 'f16-loop.csv', JSON.stringify(loaded.state));
    assert(loaded.caption.includes('1921 samples') && loaded.caption.includes('3 chart switches'), loaded.caption);
    await page.waitForTimeout(1500);
    const stats = await elementStats(page, '#real-flight', 'docs-real-flight');
    assert(stats.variance > 100 && stats.colours > 30, `#real-flight looks blank: ${JSON.stringify(stats)}`);
    const got = await page.evaluate(async () => {
      const { mount } = await import('../stereoflight.js');
      const spare = document.createElement('div');
      spare.style.height = '200px';
      document.querySelector('main').append(spare);
      const v = await mount(spare, { view: 'sphere', ui: 'minimal' });
      const events = { loaded: [], error: [] };
      v.on('loaded', (l) => events.loaded.push(l.source.name));
      v.on('error', (e) => events.error.push(e));
      const out = { events };
      const url = '../logs/loop-250hz.ulg';
      out.url = (await v.loadLog(url)).summary.samples;
      const bytes = await (await fetch(url)).arrayBuffer();
      out.buffer = (await v.loadLog(bytes)).summary.switches;
      out.file = (await v.loadLog(new File([bytes], 'mine.ulg'))).source.name;
      const rejected = async (source) => {
        try { await v.loadLog(source); return null; } catch (e) { return { isError: e instanceof Error, message: e.message }; }
      };
      out.missing = await rejected('../logs/missing.ulg');
      out.empty = await rejected(new ArrayBuffer(0));
      out.wrong = await rejected(42);
      out.blank = await rejected('');
      out.huge = await rejected(new Uint8Array(400e6));
      // A crafted ULog (a subscription record of no bytes): a message, and the module lives on.
      const crafted = new Uint8Array([0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35, 0x01, 0, 0, 0, 0, 0, 0, 0, 0,
        40, 0, 0x42, ...new Array(40).fill(0), 0, 0, 0x41]);
      out.crafted = await rejected(crafted);
      out.stillShown = v.state().log.name;
      out.notice = v.host.shadowRoot.querySelector('.notice')?.textContent ?? '';
      // A file dropped on the instance.
      const data = new DataTransfer();
      data.items.add(new File([bytes], 'dropped.ulg'));
      const frame = v.host.shadowRoot.querySelector('.frame');
      const dropped = new Promise((resolve) => v.on('loaded', resolve));
      for (const type of ['dragenter', 'dragover', 'drop']) {
        frame.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }));
      }
      out.dropped = (await dropped).source.name;
      v.closeLog();
      out.closed = v.state().log;
      v.destroy();
      spare.remove();
      return out;
    });
    assert(got.url === 5241 && got.buffer === 4 && got.file === 'mine.ulg', `loads: ${JSON.stringify(got)}`);
    assert(got.missing?.isError && got.missing.message.includes('missing.ulg') && got.missing.message.includes('404'),
      `a missing URL: ${JSON.stringify(got.missing)}`);
    assert(got.empty?.message.includes('is empty'), `an empty buffer: ${JSON.stringify(got.empty)}`);
    assert(got.wrong?.message.includes('loadLog needs a URL'), `a number: ${JSON.stringify(got.wrong)}`);
    assert(got.blank?.message.includes("loadLog('') names no log"), `an empty URL: ${JSON.stringify(got.blank)}`);
    assert(got.huge?.message.includes('400000000 bytes') && got.huge.message.includes('256 MiB'),
      `a 400 MB buffer: ${JSON.stringify(got.huge)}`);
    assert(got.crafted?.message.includes('AddLoggedMessage too short'), `a crafted ULog: ${JSON.stringify(got.crafted)}`);
    assert(got.stillShown === 'mine.ulg', `a bad file replaced the log shown: ${got.stillShown}`);
    assert(got.notice.includes('log:'), `no notice for the bad file: ${got.notice}`);
    assert(got.events.error.length === 6, `error events: ${JSON.stringify(got.events.error)}`);
    assert(got.dropped === 'dropped.ulg', `the dropped file: ${got.dropped}`);
    assert(JSON.stringify(got.events.loaded) === JSON.stringify(['loop-250hz.ulg', 'log', 'mine.ulg', 'dropped.ulg']),
      `loaded events: ${JSON.stringify(got.events.loaded)}`);
    assert(got.closed === null, 'closeLog() went back to the live flight');
    // The browser logs the test's own missing URL as a failed load; nothing else may be there.
    page.errors = page.errors.filter((e) => !e.includes('404'));
    assert(page.errors.length === 0, `console errors: ${page.errors.join(' | ')}`);
  });

  await check('the JS API throws Error objects naming the bad value, and says when it was destroyed', async () => {
    const got = await page.evaluate(async () => {
      const v = document.getElementById('fig1').instance;
      const thrown = (f) => {
        try { f(); return null; } catch (e) { return { isError: e instanceof Error, message: e.message }; }
      };
      const out = {
        threshold: thrown(() => v.setThreshold(99)),
        thresholdText: thrown(() => v.setThreshold('abc')),
        attitude: thrown(() => v.setAttitude({ psi_deg: 0, theta_deg: 'x'.repeat(100000), phi_deg: 0 })),
        attitudeMissing: thrown(() => v.setAttitude(null)),
        maneuver: thrown(() => v.runManeuver('barrel-roll')),
      };
      const { mount } = await import('../stereoflight.js');
      const spare = document.createElement('div');
      spare.style.height = '120px';
      document.querySelector('main').append(spare);
      const w = await mount(spare, { view: 'sphere' });
      w.destroy();
      out.destroyed = ['state', 'play', 'pause'].map((m) => thrown(() => w[m]()));
      out.destroyedSet = thrown(() => w.setThreshold(60));
      spare.remove();
      return out;
    });
    for (const [name, e] of Object.entries(got)) {
      for (const one of Array.isArray(e) ? e : [e]) {
        assert(one && one.isError && typeof one.message === 'string' && one.message.length > 0,
          `${name}: ${JSON.stringify(one)}`);
      }
    }
    assert(got.threshold.message.includes('99') && got.threshold.message.includes('30'), JSON.stringify(got.threshold));
    assert(got.thresholdText.message.includes("'abc'") && !got.thresholdText.message.includes('NaN'),
      JSON.stringify(got.thresholdText));
    assert(got.attitude.message.includes('theta_deg') && got.attitude.message.length < 200, JSON.stringify(got.attitude).slice(0, 300));
    assert(got.maneuver.message.includes('barrel-roll') && got.maneuver.message.includes('hammerhead'), JSON.stringify(got.maneuver));
    for (const e of [...got.destroyed, got.destroyedSet]) {
      assert(e.message.includes('this instance was destroyed') && !e.message.includes('null pointer'), JSON.stringify(e));
    }
    assert(page.errors.length === 0, `console errors: ${page.errors.join(' | ')}`);
  });

  await check('destroy() at any moment of mount(), loadLog() or setVisible() is safe, and the page mounts again', async () => {
    const p = await openPage(browser, `${base}/docs/index.html`);
    const report = await p.evaluate(async () => {
      const { mount } = await import('../stereoflight.js');
      const main = document.querySelector('main');
      const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
      const rejections = [];
      window.addEventListener('unhandledrejection', (e) => rejections.push(String(e.reason)));
      const delays = [0, 1, 2, 3, 5, 8, 12, 20, 30, 50, 80, 120, 200, 300, 450, 650, 1000];
      for (const ms of delays) {
        const host = document.createElement('div');
        host.style.height = '160px';
        main.prepend(host);
        const v = await mount(host, { view: 'sphere', maneuver: 'hammerhead' });
        // A log fetched, and the instance seen and unseen, all in flight when it is destroyed.
        v.loadLog('../logs/loop-250hz.ulg').catch(() => {});
        v.setVisible(true);
        v.setVisible(false);
        v.setVisible(true);
        await sleep(ms);
        v.destroy();
        host.remove();
      }
      // mount() itself in flight.
      const host = document.createElement('div');
      host.style.height = '160px';
      main.prepend(host);
      const pending = mount(host, { view: 'sphere' });
      const early = await pending;
      early.destroy();
      await sleep(1500);
      // The module is alive: a new instance draws.
      const again = document.createElement('div');
      again.id = 'after-destroys';
      again.style.height = '220px';
      main.prepend(again);
      const w = await mount(again, { view: 'sphere' });
      again.instance = w;
      w.setVisible(true);
      return { rejections, t: w.state().t };
    });
    assert(report.rejections.length === 0, `unhandled rejections: ${report.rejections.join(' | ')}`);
    assert(Number.isFinite(report.t), `the new instance has no state: ${JSON.stringify(report)}`);
    await until(p, live, 'after-destroys', 'an instance mounted after the destroys to draw', 60_000);
    const stats = await elementStats(p, '#after-destroys', 'after-destroys');
    assert(stats.variance > 100 && stats.colours > 30, `the instance mounted after the destroys looks blank: ${JSON.stringify(stats)}`);
    assert(p.errors.length === 0, `errors: ${p.errors.join(' | ')}`);
    await p.context().close();
  });

  await check('the iframe answers validated messages and ignores others', async () => {
    await bringIntoView(page, '#iframe-demo');
    const got = await page.evaluate(() => new Promise((resolve) => {
      const frame = document.getElementById('iframe-demo');
      const seen = { replies: [], states: 0 };
      window.addEventListener('message', (e) => {
        if (e.source !== frame.contentWindow || !e.data || e.data.stereoflight !== 1) return;
        // A Blob (the snapshot's) as what it is, for the test to read.
        const blob = e.data.result instanceof Blob ? { size: e.data.result.size, type: e.data.result.type } : null;
        if (e.data.id !== undefined) seen.replies.push(blob ? { ...e.data, result: blob } : e.data);
        if (e.data.event === 'state') seen.states += 1;
      });
      const send = (m) => frame.contentWindow.postMessage(m, '*');
      const start = () => {
        send({ stereoflight: 1, id: 'bad-shape', call: 'setThreshold', deg: 'sixty' });
        send({ stereoflight: 1, id: 'unknown', call: 'eval', code: '1' });
        send({ hello: 'world', id: 'foreign' });
        send({ stereoflight: 1, id: 'fly', call: 'runManeuver', name: 'hammerhead' });
        send({ stereoflight: 1, id: 'bad-name', call: 'runManeuver', name: 'barrel-roll' });
        setTimeout(() => send({ stereoflight: 1, id: 'state', call: 'state' }), 3000);
        setTimeout(() => send({ stereoflight: 1, id: 'link', call: 'link' }), 3100);
        setTimeout(() => send({ stereoflight: 1, id: 'snapshot', call: 'snapshot' }), 3200);
        setTimeout(() => resolve(seen), 5500);
      };
      // The frame may still be loading its module.
      setTimeout(start, 2500);
    }));
    const ids = got.replies.map((r) => r.id).sort().join(',');
    assert(ids === 'bad-name,fly,link,snapshot,state', `replies ${JSON.stringify(got.replies)}`);
    const link = got.replies.find((r) => r.id === 'link');
    assert(link.ok && link.result.includes('/index.html?maneuver=hammerhead&t='), `link reply ${JSON.stringify(link)}`);
    const snapshot = got.replies.find((r) => r.id === 'snapshot');
    assert(snapshot.ok && snapshot.result.size > 5000
      && snapshot.result.type === 'image/png', `snapshot reply ${JSON.stringify(snapshot)} (${snapshot.result?.size} bytes)`);
    const fly = got.replies.find((r) => r.id === 'fly');
    assert(fly.ok === true, `runManeuver reply ${JSON.stringify(fly)}`);
    const bad = got.replies.find((r) => r.id === 'bad-name');
    assert(bad.ok === false && bad.error.includes('barrel-roll'), `bad name reply ${JSON.stringify(bad)}`);
    const state = got.replies.find((r) => r.id === 'state');
    assert(state.result.maneuver === 'hammerhead', `state reply ${JSON.stringify(state)}`);
    assert(got.states > 3, `state events from the frame: ${got.states}`);
    await elementStats(page, '#iframe-demo', 'docs-iframe');
    // One instance in the frame, not the page's element's and embed.js's own on one host.
    const inFrame = await page.evaluate(() => {
      const doc = document.getElementById('iframe-demo').contentDocument;
      const host = doc.getElementById('instance');
      return { elements: doc.querySelectorAll('stereo-flight').length,
        canvases: host.shadowRoot.querySelectorAll('canvas').length };
    });
    assert(inFrame.elements === 0 && inFrame.canvases === 1, `the frame holds ${JSON.stringify(inFrame)}`);
  });

  await check('the iframe\'s origin= is parsed once: a bad value turns the interface off with a notice', async () => {
    const p = await openPage(browser, `${base}/docs/index.html`);
    const origin = new URL(base).origin;
    const cases = { empty: '', junk: 'not a url', file: 'file:///etc', slash: `${origin}/`, path: `${origin}/some/page` };
    await p.evaluate((cases) => {
      const main = document.querySelector('main');
      for (const [id, value] of Object.entries(cases)) {
        main.insertAdjacentHTML('afterbegin',
          `<iframe id="o-${id}" style="width: 300px; height: 200px" src="../embed.html?view=sphere&origin=${encodeURIComponent(value)}"></iframe>`);
      }
    }, cases);
    // Each frame listens once its instance exists (its module may take seconds to load).
    await until(p, (ids) => ids.every((id) => document.getElementById(`o-${id}`).contentDocument
      ?.getElementById('instance')?.shadowRoot?.querySelector('.frame')), Object.keys(cases),
      'the five frames to start');
    const got = await p.evaluate((ids) => new Promise((resolve) => {
      const replies = Object.fromEntries(ids.map((id) => [id, 0]));
      window.addEventListener('message', (e) => {
        for (const id of ids) {
          if (e.source === document.getElementById(`o-${id}`).contentWindow && e.data?.stereoflight === 1
            && e.data.id !== undefined) replies[id] += 1;
        }
      });
      for (const id of ids) {
        const w = document.getElementById(`o-${id}`).contentWindow;
        for (let i = 0; i < 5; i++) w.postMessage({ stereoflight: 1, id: `q${i}`, call: 'state' }, '*');
      }
      setTimeout(() => {
        const notices = Object.fromEntries(ids.map((id) => {
          const host = document.getElementById(`o-${id}`).contentDocument.getElementById('instance');
          return [id, host?.shadowRoot?.querySelector('.notice')?.textContent ?? ''];
        }));
        resolve({ replies, notices });
      }, 2500);
    }), Object.keys(cases));
    for (const id of ['empty', 'junk', 'file']) {
      assert(got.replies[id] === 0, `origin ${id}: ${got.replies[id]} replies came back`);
      assert(got.notices[id].includes('origin') && got.notices[id].includes('off'), `origin ${id}: notice '${got.notices[id]}'`);
    }
    for (const id of ['slash', 'path']) {
      assert(got.replies[id] === 5, `origin ${id} (normalised to ${origin}): ${got.replies[id]} replies came back`);
      assert(got.notices[id] === '', `origin ${id}: notice '${got.notices[id]}'`);
    }
    // Uncaught errors in the frames (the old code threw a SyntaxError on every post) land here.
    assert(p.errors.length === 0, `errors: ${p.errors.join(' | ')}`);
    await p.context().close();
  });

  await check('the page\'s CSP holds and nothing logged an error', async () => {
    assert(violations.length === 0, `CSP violations: ${violations.join(' | ')}`);
    assert(page.errors.length === 0, `console errors: ${page.errors.join(' | ')}`);
    const csp = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]').content);
    assert(csp.includes("script-src 'self' 'wasm-unsafe-eval'"), `the docs page's CSP is ${csp}`);
  });
  await page.context().close();

  await check('each snippet of the docs page works when copied into a plain page next to web/', async () => {
    const docs = await openPage(browser, `${base}/docs/index.html`);
    const snippets = await docs.evaluate(() => ['element', 'api', 'iframe'].map(
      (n) => document.getElementById(`snippet-${n}`).textContent));
    await docs.context().close();
    for (const [i, snippet] of snippets.entries()) {
      // An author's site: /site/page.html holds the snippet, /site/web/ is the built web/ folder.
      const context = await newContext(browser, { viewport: { width: 1000, height: 700 } });
      await context.route(`${base}/site/**`, async (route) => {
        const path = new URL(route.request().url()).pathname;
        if (path === '/site/page.html') {
          return route.fulfill({ contentType: 'text/html',
            body: `<!doctype html><html><head><meta charset="utf-8"></head><body>${snippet}</body></html>` });
        }
        const inside = path.replace(/^\/site\/web\//, '/');
        return route.fulfill({ response: await route.fetch({ url: `${base}${inside}` }) });
      });
      const p = await context.newPage();
      const errors = [];
      p.on('pageerror', (e) => errors.push(String(e)));
      await p.goto(`${base}/site/page.html`);
      const frame = i === 2 ? await (await p.waitForSelector('iframe')).contentFrame() : p;
      await frame.waitForFunction(() => {
        const el = document.querySelector('stereo-flight') ?? document.getElementById('here')
          ?? document.getElementById('instance');
        const canvas = (el?.shadowRoot ?? document).querySelector('canvas');
        return canvas && canvas.width > 0 && canvas.height > 0;
      }, null, { timeout: 60_000, polling: 200 });
      await p.waitForTimeout(2500);
      const buffer = await p.screenshot({ path: `${shots}/${variant}-snippet-${i + 1}.png` });
      const stats = pixelStats(buffer);
      assert(stats.colours > 40, `snippet ${i + 1} shows nothing live: ${JSON.stringify(stats)}`);
      assert(errors.length === 0, `snippet ${i + 1} errors: ${errors.join(' | ')}`);
      await context.close();
    }
  });

  await check('bad attributes show notices and the instance runs on defaults', async () => {
    const p = await openPage(browser, `${base}/docs/index.html`);
    await p.evaluate(() => {
      const main = document.querySelector('main');
      main.insertAdjacentHTML('afterbegin',
        '<stereo-flight id="bad" view="bogus" threshold="99" maneuvre="loop" ui="minimal"></stereo-flight>'
        + '<stereo-flight id="good" view="sphere" ui="minimal" style="height: 200px"></stereo-flight>');
    });
    await until(p, live, 'bad', 'the bad instance to draw');
    await until(p, live, 'good', 'its neighbour to draw');
    const text = await p.evaluate(() => document.getElementById('bad').shadowRoot.querySelector('.notice').textContent);
    for (const want of ['bogus', 'sphere', 'threshold', '99', 'maneuvre']) {
      assert(text.includes(want), `the notice lacks '${want}': ${text}`);
    }
    await p.waitForTimeout(1000);
    await elementStats(p, '#bad', 'bad-attributes');
    const good = await p.evaluate(() => document.getElementById('good').shadowRoot.querySelector('.notice'));
    assert(good === null, 'the neighbour shows a notice it should not');
    // A live change to a bad value shows a notice too, and the instance keeps running.
    const after = await p.evaluate(() => {
      const el = document.getElementById('good');
      el.setAttribute('threshold', '12');
      return el.shadowRoot.querySelector('.notice')?.textContent ?? '';
    });
    assert(after.includes('12'), `live bad threshold: ${after}`);
    // More live changes replace the notice instead of stacking boxes, and name what was typed.
    const stacked = await p.evaluate(() => {
      const el = document.getElementById('good');
      el.setAttribute('threshold', 'abc');
      el.setAttribute('attitude', '1,2');
      el.setAttribute('threshold', 'x'.repeat(100000));
      el.setAttribute('threshold', 'abc');
      const boxes = el.shadowRoot.querySelectorAll('.notice');
      return { boxes: boxes.length, text: boxes[0]?.textContent ?? '' };
    });
    assert(stacked.boxes === 1, `${stacked.boxes} notice boxes`);
    assert(stacked.text.includes("'abc'") && !stacked.text.includes('NaN'), `notice: ${stacked.text}`);
    assert(stacked.text.length < 300, `notice of ${stacked.text.length} characters`);
    assert(p.errors.length === 0, `console errors: ${p.errors.join(' | ')}`);
    await p.context().close();
  });

  await check('20 instances on one page stay responsive and none crashes', async () => {
    // Every device the page asks for is counted: the instances share one (src/web/
    // shared_device.rs). With a device each, Chromium collecting the parked instances' devices
    // deadlocked the page in most runs of this check.
    const p = await openPage(browser, `${base}/docs/index.html`, {}, () => {
      window.__devicesRequested = 0;
      if (typeof GPUAdapter === 'undefined') return;
      const request = GPUAdapter.prototype.requestDevice;
      GPUAdapter.prototype.requestDevice = function (...args) {
        window.__devicesRequested++;
        return request.apply(this, args);
      };
    });
    await p.evaluate(() => {
      const main = document.querySelector('main');
      const views = ['sphere', 'nadir', 'zenith', 'overview', 'flight'];
      const figures = ['loop', 'hammerhead', 'vertical-roll', 'immelmann', 'split-s'];
      let html = '<div id="many">';
      for (let i = 0; i < 20; i++) {
        html += `<stereo-flight id="m${i}" view="${views[i % 5]}" maneuver="${figures[(i * 2) % 5]}" ui="minimal" style="height: 220px; margin: 8px 0"></stereo-flight>`;
      }
      main.insertAdjacentHTML('afterbegin', `${html}</div>`);
    });
    // Scroll down the page in steps; each step's instance must draw (its neighbours on screen
    // start too). Waking every one of the 20 in turn would only repeat the same check slowly.
    for (const i of [0, 4, 8, 12, 16, 19]) {
      await bringIntoView(p, `#m${i}`);
      await until(p, live, `m${i}`, `#m${i} to draw`, 60_000);
    }
    await p.waitForTimeout(500);
    const report = await p.evaluate(async () => {
      const els = [...document.querySelectorAll('#many stereo-flight')];
      const liveCount = els.filter((e) => e.instance.isLive).length;
      const states = els.map((e) => e.instance.state());
      // Responsiveness: how long the page takes to run a task and a frame.
      const t0 = performance.now();
      await new Promise((r) => setTimeout(r, 0));
      const task = performance.now() - t0;
      const frames = [];
      let last = performance.now();
      await new Promise((resolve) => {
        const f = () => {
          const now = performance.now();
          frames.push(now - last);
          last = now;
          if (frames.length < 20) requestAnimationFrame(f); else resolve();
        };
        requestAnimationFrame(f);
      });
      return { liveCount, finite: states.every((s) => Number.isFinite(s.t) && s.euler_deg.every(Number.isFinite)), task, worstFrame: Math.max(...frames) };
    });
    assert(report.finite, 'an instance has a broken state');
    assert(report.liveCount <= 8, `${report.liveCount} instances hold a context (limit 8)`);
    assert(report.task < 1000, `a task waited ${report.task} ms`);
    assert(report.worstFrame < 3000, `a frame took ${report.worstFrame} ms`);
    // A parked instance wakes when it is seen again, with its flight kept.
    const first = await p.evaluate(() => {
      const v = document.getElementById('m0').instance;
      return { live: v.isLive, t: v.state().t };
    });
    assert(!first.live, 'the first instance should have been parked by now');
    await bringIntoView(p, '#m0');
    await until(p, live, 'm0', 'the parked instance to wake');
    const woke = await p.evaluate(() => document.getElementById('m0').instance.state().t);
    assert(woke >= first.t, `the parked flight was lost: t ${first.t} → ${woke}`);
    const devices = await p.evaluate(() => window.__devicesRequested);
    const most = variant === 'webgpu' ? 1 : 0;
    assert(devices === most, `the page asked for ${devices} WebGPU devices (expected ${most}: one shared)`);
    // The others are paused (a paused instance asks for no frames), so the screenshot waits
    // on one instance's drawing, not eight.
    await p.evaluate(() => {
      for (const e of document.querySelectorAll('#many stereo-flight')) if (e.id !== 'm0') e.instance.pause();
    });
    await p.waitForTimeout(1200);
    const stats = await elementStats(p, '#m0', 'many-woken');
    assert(stats.variance > 100 && stats.colours > 30, `the woken #m0 looks blank: ${JSON.stringify(stats)}`);
    assert(p.errors.length === 0, `console errors: ${p.errors.join(' | ')}`);
    await p.context().close();
  });
} finally {
  await browser.close();
}

finish();
