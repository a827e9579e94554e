// One instance: its WebAssembly handle, its canvas in a shadow root, the events it emits, its
// notices, and its part in the page's budget of GPU contexts. An embedded instance (`mount`, the
// element) lives inside someone else's page; the whole app's page (`main.js`) is an instance too,
// made with `{ handle }`, which fills the page and acts as the page.
import { WebHandle } from '../pkg/stereoflight.js';
import { holds, inTurn, release as releaseContext, take } from './budget.js';
import { LiveSocket } from './live_socket.js';
import { health, serverProblem } from './loader.js';
import { logBytes } from './log_source.js';
import { finiteNumber, queryOf, quoted } from './options.js';

/// The events `on()` takes.
export const EVENTS = ['state', 'switch', 'loaded', 'error', 'goal', 'live'];
export const STYLE = `
  :host { display: block; position: relative; width: 100%; height: 360px; overflow: hidden;
          background: #0b1018; border-radius: 6px; contain: layout paint; }
  .frame { position: absolute; inset: 0; }
  canvas { display: block; width: 100%; height: 100%; touch-action: none; outline: none; }
  .frame:focus-within::after { content: ''; position: absolute; inset: 0; pointer-events: none;
          outline: 3px solid #ffb347; outline-offset: -3px; }
  .frame.whole:focus-within::after { content: none; }
  .shield { position: absolute; inset: 0; cursor: pointer; background: transparent; border: 0;
          padding: 0; margin: 0; width: 100%; height: 100%; }
  .shield span { position: absolute; right: 8px; bottom: 8px; padding: 2px 8px; border-radius: 4px;
          font: 12px system-ui, sans-serif; color: #f2f5f8; background: rgba(0,0,0,0.75); }
  .shield:focus-visible { outline: 3px solid #ffb347; outline-offset: -3px; }
  .shield.returning { pointer-events: none; }
  .shield.returning span { display: none; }
  .shield.returning:focus-visible span { display: block; }
  .sr { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%);
          white-space: nowrap; }
  .parked { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center;
          font: 14px system-ui, sans-serif; color: #9fb0c4; }
  .notice { position: absolute; left: 6px; right: 6px; top: 6px; padding: 6px 8px; border-radius: 4px;
          max-height: calc(100% - 24px); overflow: auto;
          font: 12px/1.4 system-ui, sans-serif; color: #ffe3d0; background: rgba(90,50,20,0.92); }
  .notice button { float: right; font: inherit; color: inherit; background: none; border: 1px solid
          currentColor; border-radius: 3px; cursor: pointer; }
  .failed { position: absolute; inset: 0; display: flex; align-items: center; padding: 1em;
          font: 14px/1.5 system-ui, sans-serif; color: #ffe3d0; background: #4a2418; }
  .whole .failed { justify-content: center; padding: 1em max(1em, calc(50% - 20em)); font-size: 16px; }
`;

/// Lets a finger reach the app once, as touches. A browser sends a touch both as pointer
/// events (`pointerType` "touch") and as touch events, and eframe reads both: each tap was two
/// presses and two releases, so a toggle (Panels, Teach) flipped twice and stayed as it was.
/// The pointer events of touches are stopped at the canvas, before eframe's listeners (a
/// capture listener on the target runs first); the mouse's and the pen's pass.
export function touchesOnce(canvas) {
  for (const type of ['pointerdown', 'pointerup', 'pointermove', 'pointercancel']) {
    canvas.addEventListener(type, (event) => {
      if (event.pointerType === 'touch') event.stopImmediatePropagation();
    }, { capture: true });
  }
}

/// The whole app's page beside the script at `scriptUrl`, or 'index.html' where the script has
/// no hierarchical location (a blob: or data: module).
function appBeside(scriptUrl) {
  try {
    return new URL('../index.html', scriptUrl).href;
  } catch {
    return 'index.html';
  }
}

/// Why no GPU path started, for a message that says what to try.
function noGpuPath(error) {
  const gpu = 'gpu' in navigator ? 'WebGPU has no adapter here' : 'this browser has no WebGPU';
  let gl = 'WebGL2 is not available';
  try {
    if (document.createElement('canvas').getContext('webgl2')) gl = 'WebGL2 failed to start';
  } catch {
    // No WebGL2 context can be made: as said.
  }
  return `stereoflight cannot draw in this browser: ${gpu}, and ${gl}. `
    + `Try a current Chrome, Edge, Firefox or Safari with hardware acceleration on. (${error})`;
}

/// One instance. Embedded ones are made by `mount` and the element.
export class Instance {
  #host;
  // The whole app's page rather than an instance in someone else's: see the constructor.
  #whole;
  #options;
  #listeners;
  #visible = false;
  #userPaused;
  #destroyed = false;
  #lastUsed = 0;
  #switchesSeen = 0;
  // The log shown (what 'loaded' reported), null for the live flight; the notices shown last.
  #log = null;
  #notices = [];
  #root;
  #frame;
  #announcer;
  #labelled = 0;
  #handle;
  #canvas = null;
  #observer;
  #frameRequest = 0;
  #attaching = null;
  #waking = null;
  #wakeForced = false;
  #stopped = false;
  #noticeBox = null;
  #live;
  #liveSeen = '';

  /// The element it draws in.
  get host() {
    return this.#host;
  }

  /// The log shown (what 'loaded' reported), or null for the live flight.
  get log() {
    return this.#log;
  }

  /// The notices shown last.
  get notices() {
    return this.#notices;
  }

  /// The GPU path it draws on ('WebGPU' or 'WebGL2'), or '' while it holds no context.
  get backend() {
    return this.isLive ? this.#call('backend', () => this.#handle.backend()) : '';
  }

  /// Whether its simulation is paused now.
  get paused() {
    return this.#call('paused', () => this.#handle.paused());
  }

  /// An instance in `host` with `options` (the app's URL keys). `page` is for the whole app's
  /// page only: `{ handle }`, the `WebHandle` that page made from its own URL, every key read
  /// by the app as typed and a bad one shown as the app's own notice. That instance acts as the
  /// page: it has the keys from the start (no click-to-interact button, Tab and Escape not
  /// caught), the app shows the notices and takes dropped files itself, and its links are to
  /// that page. Of `options` it reads `log` and `autoplay` only.
  constructor(host, options, page = null) {
    this.#host = host;
    this.#whole = page !== null;
    this.#options = { ...options };
    this.#listeners = new Map(EVENTS.map((e) => [e, new Set()]));
    this.#userPaused = options.autoplay === false || options.autoplay === 0
      || options.autoplay === '0' || options.autoplay === 'false';
    this.#root = host.shadowRoot ?? host.attachShadow({ mode: 'open' });
    // The frame holds the canvas (or a message); the live region beside it says what a
    // screen reader should hear: chart switches and exercises done, not every frame.
    this.#root.innerHTML = `<style>${STYLE}</style><div class="frame"></div>`
      + '<div class="sr" role="status" aria-live="polite"></div>';
    this.#frame = this.#root.querySelector('.frame');
    this.#frame.classList.toggle('whole', this.#whole);
    this.#announcer = this.#root.querySelector('.sr');
    // Tab and Escape always leave an embedded instance: caught on the way down (egui's canvas
    // and its hidden text field never see them), so egui cannot hold the page's focus.
    if (!this.#whole) {
      this.#root.addEventListener('keydown', (event) => {
        if (event.key !== 'Tab' && event.key !== 'Escape') return;
        event.stopPropagation();
        if (event.key === 'Escape') this.#root.activeElement?.blur();
      }, true);
    }
    // Reduced motion: nothing moves until the reader presses play.
    const still = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
    if (still) {
      options = { ...options, autoplay: 0 };
      this.#options.autoplay = 0;
      this.#userPaused = true;
    }
    if (this.#whole) {
      this.#handle = page.handle;
      if (still) this.#handle.pause();
    } else {
      if (options.width) host.style.width = cssLength(options.width);
      if (options.height) host.style.height = cssLength(options.height);
      this.#handle = new WebHandle(queryOf(this.#options));
      // A link from an instance opens the whole app, beside this script (where the script has
      // a location of its own: a notebook's widget is a blob without one, and links relative).
      this.#handle.setLinkBase(appBeside(import.meta.url));
    }
    // A live vehicle's WebSocket, opened when the app follows one (`live=`, connectLive()).
    this.#live = new LiveSocket(this.#handle);
    // An embedded instance shows the notices in its own small box, not in the app as well.
    const notices = this.#whole ? [] : JSON.parse(this.#handle.takeNotices());
    if (serverProblem()) notices.push({ key: 'server', message: serverProblem() });
    this.showNotices(notices);
    if (!this.#whole) this.#acceptDrops();
    if (this.#options.log) this.loadLog(this.#options.log).catch(() => {});
    this.#observer = new IntersectionObserver((entries) => {
      for (const entry of entries) this.setVisible(entry.isIntersecting);
    }, { rootMargin: '100px' });
    this.#observer.observe(host);
    this.#frameRequest = requestAnimationFrame(this.#tick);
  }

  /// Runs `body` for the API method `what`: after `destroy()` it throws "this instance was
  /// destroyed" (the handle's memory is gone), and whatever it throws is an `Error` whose
  /// `message` names the bad value (the wasm side throws plain strings).
  #call(what, body) {
    if (this.#destroyed) throw new Error(`stereoflight: this instance was destroyed; ${what}() cannot be called`);
    try {
      return body();
    } catch (e) {
      throw e instanceof Error ? e : new Error(String(e));
    }
  }

  /// Starts the simulation (and remembers that the reader wants it running).
  play() {
    this.#call('play', () => {
      this.#userPaused = false;
      this.#handle.play();
    });
  }

  pause() {
    this.#call('pause', () => {
      this.#userPaused = true;
      this.#handle.pause();
    });
  }

  /// `{psi_deg, theta_deg, phi_deg}` (numbers, or numeric strings); throws an Error naming the
  /// bad value.
  setAttitude(attitude) {
    this.#call('setAttitude', () => {
      if (typeof attitude !== 'object' || attitude === null) {
        throw new Error(`setAttitude needs {psi_deg, theta_deg, phi_deg}, got ${quoted(attitude)}`);
      }
      const angle = (key) => finiteNumber(key, attitude[key], 'an angle in degrees');
      this.#handle.setAttitude(angle('psi_deg'), angle('theta_deg'), angle('phi_deg'));
    });
  }

  /// A figure by name (loop, hammerhead, vertical-roll, immelmann, split-s, cuban-eight).
  runManeuver(name) {
    this.#call('runManeuver', () => {
      this.#handle.runManeuver(quoted(name));
      this.#userPaused = false;
    });
  }

  /// Θ in degrees, 30–75.
  setThreshold(deg) {
    this.#call('setThreshold', () => {
      this.#handle.setThreshold(finiteNumber('threshold', deg, '30 to 75 degrees'));
    });
  }

  /// Replays a flight log instead of the live flight: a URL (fetched), an ArrayBuffer, a typed
  /// array or a File. Resolves to `{source, summary}` and emits 'loaded' with it; a file that
  /// cannot be read rejects with an Error naming the problem, shows it as a notice and emits
  /// 'error', and the flight shown stays.
  async loadLog(source) {
    if (this.#destroyed) throw new Error('stereoflight: this instance was destroyed; loadLog() cannot be called');
    try {
      const { name, bytes } = await logBytes(source);
      const result = this.#call('loadLog', () => JSON.parse(this.#handle.loadLog(name, bytes)));
      this.#switchesSeen = 0;
      // The log now shown: its source and summary (null again after closeLog()).
      this.#log = result;
      if (!this.#userPaused && this.isLive) this.#handle.play();
      this.#emit('loaded', result);
      return result;
    } catch (e) {
      const error = e instanceof Error ? e : new Error(String(e));
      if (!this.#destroyed) this.showNotices([{ key: 'log', message: error.message }]);
      this.#emit('error', error.message);
      throw error;
    }
  }

  /// Follows a live vehicle through the WebSocket at `url` (`ws://…`, e.g. `stereoflight
  /// bridge`'s), in `frame` ('as-logged', 'tailsitter', 'rotate:PSI,THETA,PHI'; by the
  /// vehicle's type unless given), in place of the flight; throws an Error naming a bad URL or
  /// frame. 'live' reports the link's state as it changes.
  connectLive(url, frame) {
    this.#call('connectLive', () => {
      this.#handle.connectLive(quoted(url), frame === undefined || frame === null ? undefined : quoted(frame));
      this.#live.follow();
      if (!this.#userPaused && this.isLive) this.#handle.play();
    });
  }

  /// Stops following the live vehicle: back to the flight, as it was.
  disconnectLive() {
    this.#call('disconnectLive', () => {
      this.#handle.disconnectLive();
      this.#live.follow();
    });
  }

  /// The live source now: `{url, status, followed, vehicles, frame, counts, dropouts,
  /// last_message_age_s, quaternion, notes}`, or null.
  liveStatus() {
    return this.#call('liveStatus', () => JSON.parse(this.#handle.liveStatus()));
  }

  /// Back to the live flight, as it was.
  closeLog() {
    this.#call('closeLog', () => {
      this.#handle.closeLog();
      this.#switchesSeen = 0;
      this.#log = null;
    });
  }

  /// A ULog or CSV dropped anywhere on the instance is replayed (the page's own drop handling
  /// does not see it).
  #acceptDrops() {
    const wants = (event) => [...(event.dataTransfer?.types ?? [])].includes('Files');
    this.#frame.addEventListener('dragover', (event) => {
      if (!wants(event)) return;
      event.preventDefault();
      event.stopPropagation();
      event.dataTransfer.dropEffect = 'copy';
    }, true);
    this.#frame.addEventListener('drop', (event) => {
      if (!wants(event)) return;
      event.preventDefault();
      event.stopPropagation();
      const file = event.dataTransfer.files[0];
      if (file) this.loadLog(file).catch(() => {});
    }, true);
  }

  /// Replaces the exercises with `goals` (a list of goals, `{title, goals, chained}`, or their
  /// JSON text). A goal that cannot be used is shown as a notice and thrown as one Error naming
  /// every such goal, after the others are set (they still work).
  setGoals(goals) {
    this.#call('setGoals', () => {
      const text = typeof goals === 'string' ? goals : JSON.stringify(goals ?? null);
      const notices = JSON.parse(this.#handle.setGoals(text));
      if (notices.length) {
        this.showNotices(notices);
        throw new Error(notices.map((n) => n.message).join('; '));
      }
    });
  }

  /// The exercises followed: `{title, goals: [{id, prompt, hint, done, open}]}`, or null.
  goals() {
    return this.#call('goals', () => JSON.parse(this.#handle.goals()));
  }

  /// A link to this moment in the whole app (`index.html` beside this script, with the
  /// options that show it again, paused): what its "Copy link" copies.
  link() {
    return this.#call('link', () => this.#handle.link());
  }

  /// The views as they are shown now (with their labels and overlays), as a PNG Blob. Rejects
  /// with an Error when the instance is not drawn (off screen, or parked for want of GPU
  /// contexts: scroll it into view first).
  async snapshot() {
    this.#call('snapshot', () => {
      if (!this.isLive) {
        throw new Error('stereoflight: snapshot() needs the instance drawn, and it is off screen or parked; scroll it into view first');
      }
      this.#handle.requestSnapshot();
    });
    const start = performance.now();
    while (performance.now() - start < 10_000) {
      await new Promise((resolve) => requestAnimationFrame(resolve));
      const png = this.#call('snapshot', () => this.#handle.takeSnapshot());
      if (png) return new Blob([png], { type: 'image/png' });
    }
    throw new Error('stereoflight: snapshot() got no frame within 10 s');
  }

  /// The attitude in every chart, the active chart, the phase and t, now.
  state() {
    return this.#call('state', () => JSON.parse(this.#handle.state()));
  }

  /// 'state' (every frame the simulation runs: attitude in every chart, chart, phase, t),
  /// 'switch' (each chart switch: t, from, to, theta_deg), 'loaded' (a log opened: its source
  /// and summary), 'error' (a log that could not be read, a GPU or start failure, or an internal
  /// error that stopped the instance), 'goal' (an exercise done: lesson, index, id, prompt).
  /// Returns a function that removes the listener.
  on(event, callback) {
    const set = this.#listeners.get(event);
    if (!set) throw new Error(`unknown event '${event}' (valid: ${EVENTS.join(', ')})`);
    if (typeof callback !== 'function') throw new Error(`on('${event}', …) needs a function`);
    set.add(callback);
    return () => set.delete(callback);
  }

  /// Whether this instance holds a GPU context now.
  get isLive() {
    return holds(this);
  }

  /// Stops it and frees everything; the host element is left empty. Safe at any moment: while
  /// the app is still being attached to its canvas (an async call into the module that holds
  /// the handle), the handle is released when that call has ended, not under it — freeing it
  /// then was "attempted to take ownership of Rust value while it was borrowed", and left the
  /// module unusable for every later instance.
  destroy() {
    if (this.#destroyed) return;
    this.#destroyed = true;
    cancelAnimationFrame(this.#frameRequest);
    this.#observer.disconnect();
    this.#live.close();
    this.#noticeBox = null;
    this.#root.innerHTML = '';
    const release = () => {
      releaseContext(this);
      const canvas = this.#canvas;
      this.#canvas = null;
      try {
        this.#handle.park();
        canvas?.getContext('webgl2')?.getExtension('WEBGL_lose_context')?.loseContext();
        this.#handle.free();
      } catch (e) {
        console.error('stereoflight: releasing a destroyed instance failed', e);
      }
    };
    if (this.#attaching) this.#attaching.then(release, release);
    else release();
  }

  #emit(event, value) {
    for (const callback of this.#listeners.get(event)) {
      try {
        callback(value);
      } catch (e) {
        console.error(`stereoflight: a '${event}' listener threw`, e);
      }
    }
  }

  #tick = () => {
    if (this.#destroyed || this.#stopped) return;
    this.#frameRequest = requestAnimationFrame(this.#tick);
    // The socket stays open while the instance is parked: its bytes wait for the next frame.
    this.#live.follow();
    if (!this.isLive) return;
    try {
      // A panic in the wasm aborts where it happens, without unwinding, and can leave the app's
      // state unreadable; the instances on a page share the module, and each one's runner
      // records every panic in it. So after one, every instance stops with its message, read
      // before anything else is called (a second panic would replace it).
      const now = health(this.#handle);
      if (now?.stopped) throw new Error(now.stopped);
      this.#follow(now?.lost === true);
    } catch (e) {
      const why = e instanceof Error ? e.message : String(e);
      this.#stopped = true;
      cancelAnimationFrame(this.#frameRequest);
      releaseContext(this);
      this.#showFailure(`stereoflight stopped on an internal error (${why}). Reload the page to start it again.`);
      this.#emit('error', why);
    }
  };

  /// One frame's bookkeeping: a lost device, and the 'state' and 'switch' events.
  #follow(lost) {
    if (lost) {
      this.#rebuild();
      return;
    }
    const done = JSON.parse(this.#handle.takeGoalsDone());
    for (const goal of done) {
      this.#announce(`Exercise done: ${goal.prompt}`);
      this.#emit('goal', goal);
    }
    this.#describe();
    this.#followLive();
    const running = !this.#handle.paused();
    if (running && this.#listeners.get('state').size) this.#emit('state', this.state());
    {
      const count = this.#handle.switchCount();
      if (count !== this.#switchesSeen) {
        const log = JSON.parse(this.#handle.switches());
        // A figure starts a fresh log: then every entry is new. A replayed log scrubbed back
        // has fewer switches up to its playhead, none of them new.
        const back = count < this.#switchesSeen;
        const replaying = back && JSON.parse(this.#handle.state()).log !== null;
        const fresh = replaying ? [] : back ? log : log.slice(this.#switchesSeen);
        this.#switchesSeen = count;
        for (const s of fresh) {
          this.#announce(`Switched to the ${s.to} chart at θ ${s.theta_deg.toFixed(0)}°`);
          this.#emit('switch', s);
        }
      }
    }
  }

  /// 'live' when the live link's state, URL or followed system changes.
  #followLive() {
    if (!this.#listeners.get('live').size && !this.#liveSeen) return;
    const status = JSON.parse(this.#handle.liveStatus());
    const seen = status ? `${status.url} ${status.status?.state} ${status.followed}` : '';
    if (seen === this.#liveSeen) return;
    this.#liveSeen = seen;
    if (status?.status?.state === 'live') this.#announce(`Live: following ${status.url}`);
    this.#emit('live', status);
  }

  /// Says `text` once through the live region (a screen reader speaks it when it can).
  #announce(text) {
    this.#announcer.textContent = text;
  }

  /// The canvas's text alternative, following the state at most once a second.
  #describe() {
    const now = performance.now();
    if (!this.#canvas || now - this.#labelled < 1000) return;
    this.#labelled = now;
    const s = JSON.parse(this.#handle.state());
    const [psi, theta, phi] = s.euler_deg.map((a) => Math.round(a));
    const nose = theta === 0 ? 'nose level' : `nose ${Math.abs(theta)}° ${theta > 0 ? 'up' : 'down'}`;
    const what = s.log ? `replaying ${s.log.name}` : s.maneuver ? `flying a ${s.maneuver}` : 'flying by hand';
    this.#canvas.setAttribute('aria-label', `stereoflight, ${what}: ${nose}, heading ${psi}°, bank ${phi}°, `
      + `held in the ${s.chart} chart${s.paused ? ', paused' : ''}`);
  }

  /// Draws again on a fresh canvas and GPU context, from the simulation's CPU state, after the
  /// device or the context was lost (a driver reset, a GPU process crash, a context the browser
  /// took back); a flight that was running runs on.
  #rebuild() {
    const running = !this.#handle.paused();
    this.park();
    this.wake(true).then(() => {
      if (running && !this.#destroyed && this.isLive) this.#handle.play();
    });
  }

  setVisible(visible) {
    this.#visible = visible;
    if (visible) {
      this.#lastUsed = performance.now();
      this.wake().then(() => {
        if (!this.#destroyed && !this.#userPaused && this.#visible && this.isLive) this.#handle.play();
      });
    } else if (this.isLive) {
      this.#handle.pause();
    }
  }

  /// Takes a GPU context (parking the least recently seen hidden instance if the page is at
  /// its limit) and draws on a fresh canvas. Wakes take turns (see `wakeTurn`); a
  /// wake asked for because the instance came into view is dropped if it has left the view
  /// by its turn, unless a reader's click or a lost device asked for it too (`force`).
  wake(force = false) {
    if (this.isLive || this.#destroyed || this.#stopped) return Promise.resolve();
    this.#wakeForced ||= force;
    if (!this.#waking) {
      let attached;
      const turn = inTurn(() => {
        const wanted = this.#wakeForced || this.#visible;
        this.#wakeForced = false;
        if (!this.isLive && !this.#destroyed && wanted) attached = this.#attachNow();
      });
      this.#waking = turn.then(() => attached).finally(() => {
        this.#waking = null;
      });
    }
    return this.#waking;
  }

  async #attachNow() {
    take(this, {
      visible: () => this.#visible,
      lastUsed: () => this.#lastUsed,
      park: () => this.park(),
    });
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', 'stereoflight: attitude on the sphere S and the stereographic planes');
    // A lost WebGL context is given back by the browser when kept (the default is to drop it
    // for good), and drawn on again from the CPU state.
    canvas.addEventListener('webglcontextlost', (event) => event.preventDefault());
    canvas.addEventListener('webglcontextrestored', () => {
      if (this.#canvas === canvas && !this.#destroyed && !this.#stopped) this.#rebuild();
    });
    this.#frame.innerHTML = '';
    touchesOnce(canvas);
    this.#canvas = canvas;
    if (this.#whole) {
      // The whole page: the keys are the app's from the start.
      canvas.tabIndex = 0;
      this.#frame.append(canvas);
    } else {
      this.#shield(canvas);
    }
    try {
      this.#attaching = this.#handle.attach(canvas);
      try {
        await this.#attaching;
      } finally {
        this.#attaching = null;
      }
      // Destroyed meanwhile: destroy() releases the handle once this call has ended.
      if (this.#destroyed) return;
      if (this.#whole) {
        canvas.focus({ preventScroll: true });
        return;
      }
      // eframe's hidden text field (it takes typed text and the phone keyboard's): named, and
      // out of the Tab order (eframe focuses it itself), so Tab leaves the instance.
      for (const input of this.#root.querySelectorAll('input')) {
        input.setAttribute('aria-label', 'stereoflight text input');
        input.tabIndex = -1;
      }
    } catch (e) {
      releaseContext(this);
      if (this.#destroyed) return;
      this.#showFailure(noGpuPath(e));
      this.#emit('error', String(e));
    }
  }

  /// An embedded instance's canvas is not focusable until clicked (or its button pressed): the
  /// page keeps its keyboard and its scrolling.
  #shield(canvas) {
    canvas.tabIndex = -1;
    // A button over the picture: Tab reaches it, Enter or a click hands the instance the keys.
    const shield = document.createElement('button');
    shield.type = 'button';
    shield.className = 'shield';
    shield.setAttribute('aria-label', 'Click to interact (then: Space play or pause, 1–6 figures, '
      + 'arrows fly, Shift+arrows orbit, Page Up/Down zoom, H all keys, Tab or Escape to leave)');
    shield.innerHTML = '<span>click to interact</span>';
    shield.addEventListener('click', () => {
      shield.remove();
      canvas.tabIndex = 0;
      canvas.focus({ preventScroll: true });
    });
    // One Tab stop an instance: the button while the instance does not have the keys, the
    // canvas (with its focus ring) while it does. When the keys leave, the button comes back
    // for the keyboard only: a pointer that has interacted once goes straight to the canvas.
    canvas.addEventListener('focus', () => shield.remove());
    canvas.addEventListener('focusout', (event) => {
      if (event.relatedTarget && this.#root.contains(event.relatedTarget)) return;
      canvas.tabIndex = -1;
      shield.classList.add('returning');
      if (canvas.isConnected && !shield.isConnected) this.#frame.append(shield);
    });
    this.#frame.append(canvas, shield);
  }

  /// Replaces the picture with a readable message.
  #showFailure(text) {
    this.#frame.innerHTML = '';
    const failed = document.createElement('div');
    failed.className = 'failed';
    failed.textContent = text;
    this.#frame.append(failed);
  }

  /// Gives up the GPU context; the flight is kept, paused.
  park() {
    if (!this.isLive) return;
    releaseContext(this);
    this.#handle.park();
    const canvas = this.#canvas;
    this.#canvas = null;
    if (canvas) {
      const gl = canvas.getContext('webgl2');
      gl?.getExtension('WEBGL_lose_context')?.loseContext();
    }
    this.#frame.innerHTML = '<div class="parked">paused — scroll here or click to resume</div>';
    this.#frame.firstChild.addEventListener('click', () => {
      this.#lastUsed = performance.now();
      this.wake(true).then(() => {
        if (!this.#destroyed && this.isLive) this.#handle.play();
      });
    });
  }

  /// Shows `notices` in the instance's one notice box, which replaces what it showed before (a
  /// run of live attribute changes once stacked a box on a box); the whole app's page shows
  /// them in the app, beside its own.
  showNotices(notices) {
    if (!notices.length) return;
    if (this.#whole) {
      for (const n of notices) this.#handle.addNotice(n.key, n.message);
      this.#notices = notices;
      return;
    }
    this.#noticeBox?.remove();
    const box = document.createElement('div');
    box.className = 'notice';
    box.setAttribute('role', 'status');
    const close = document.createElement('button');
    close.textContent = 'OK';
    close.addEventListener('click', () => {
      box.remove();
      if (this.#noticeBox === box) this.#noticeBox = null;
    });
    box.append(close);
    for (const n of notices) {
      const line = document.createElement('div');
      line.textContent = `${n.key}: ${n.message}`;
      box.append(line);
    }
    this.#root.append(box);
    this.#noticeBox = box;
    this.#notices = notices;
  }
}

function cssLength(v) {
  return typeof v === 'number' || /^\d+(\.\d+)?$/.test(String(v)) ? `${v}px` : String(v);
}
