// embed.html?maneuver=…&view=…: one stereoflight instance filling an <iframe>, for pages that
// cannot load modules. Options are the app's URL keys. `origin=https://your.site` restricts the
// postMessage interface to that parent origin (otherwise any parent may drive it); it is parsed
// once, as a URL, and normalised (a trailing slash or a path is dropped). A value that is no
// http(s) origin (empty, `file://…`, a typo) turns the interface off, with a notice in the frame:
// no message is accepted or sent.
//
// Messages to the frame (anything else is ignored):
//   { stereoflight: 1, id?, call: 'play' | 'pause' }
//   { stereoflight: 1, id?, call: 'runManeuver', name: 'hammerhead' }
//   { stereoflight: 1, id?, call: 'setAttitude', psi_deg, theta_deg, phi_deg }
//   { stereoflight: 1, id?, call: 'setThreshold', deg: 60 }
//   { stereoflight: 1, id?, call: 'state' }
//   { stereoflight: 1, id?, call: 'loadLog', url: 'flight.ulg' }   (or bytes: an ArrayBuffer)
//   { stereoflight: 1, id?, call: 'closeLog' }
//   { stereoflight: 1, id?, call: 'link' }       (result: a link to this moment in the app)
//   { stereoflight: 1, id?, call: 'snapshot' }   (result: a PNG Blob of the views)
//   { stereoflight: 1, id?, call: 'setGoals', goals: [...] }   (exercises; see the JS API)
// Replies and events from the frame, to the parent:
//   { stereoflight: 1, id, ok: true, result? } | { stereoflight: 1, id, ok: false, error }
//   { stereoflight: 1, event: 'state', state }   (at most 10 a second while running)
//   { stereoflight: 1, event: 'switch', switch: { t, from, to, theta_deg } }
//   { stereoflight: 1, event: 'loaded', log: { source, summary } }
//   { stereoflight: 1, event: 'error', error }
//   { stereoflight: 1, event: 'goal', goal: { lesson, index, id, prompt } }
//   { stereoflight: 1, event: 'ready' }
import { load, Instance, quoted } from './stereoflight.js';

const params = new URLSearchParams(window.location.search);
const { allowedOrigin, originProblem } = parseOrigin(params.get('origin'));
params.delete('origin');
const options = Object.fromEntries(params.entries());
const target = allowedOrigin ?? '*';

/// The `origin=` value as an origin, or what is wrong with it. null (no `origin=`): any parent.
export function parseOrigin(value) {
  if (value === null) return { allowedOrigin: null, originProblem: null };
  try {
    const url = new URL(value);
    if (url.protocol === 'http:' || url.protocol === 'https:') {
      return { allowedOrigin: url.origin, originProblem: null };
    }
  } catch {
    // Not a URL at all: said below.
  }
  return {
    allowedOrigin: null,
    originProblem: `'${quoted(value)}' is not an http(s) origin (e.g. origin=https://your.site); `
      + 'the postMessage interface is off',
  };
}

const CALLS = {
  play: { args: [], run: (v) => v.play() },
  pause: { args: [], run: (v) => v.pause() },
  runManeuver: { args: [['name', 'string']], run: (v, m) => v.runManeuver(m.name) },
  setAttitude: {
    args: [['psi_deg', 'number'], ['theta_deg', 'number'], ['phi_deg', 'number']],
    run: (v, m) => v.setAttitude(m),
  },
  setThreshold: { args: [['deg', 'number']], run: (v, m) => v.setThreshold(m.deg) },
  state: { args: [], run: (v) => v.state() },
  loadLog: { args: [], run: (v, m) => v.loadLog(m.bytes instanceof ArrayBuffer ? m.bytes : m.url) },
  closeLog: { args: [], run: (v) => v.closeLog() },
  link: { args: [], run: (v) => v.link() },
  snapshot: { args: [], run: (v) => v.snapshot() },
  setGoals: { args: [], run: (v, m) => v.setGoals(m.goals) },
};

function post(message) {
  if (originProblem) return;
  if (window.parent !== window) window.parent.postMessage({ stereoflight: 1, ...message }, target);
}

/// The call a message asks for, or null if the message is not one of ours (then it is ignored).
export function parseMessage(data) {
  if (typeof data !== 'object' || data === null || data.stereoflight !== 1) return null;
  const call = CALLS[data.call];
  if (!Object.hasOwn(CALLS, data.call ?? '')) return null;
  for (const [key, type] of call.args) {
    if (typeof data[key] !== type || (type === 'number' && !Number.isFinite(data[key]))) return null;
  }
  if (data.id !== undefined && typeof data.id !== 'string' && typeof data.id !== 'number') return null;
  return call;
}

await load();
const host = document.getElementById('instance');
const instance = new Instance(host, options);
instance.setVisible(true);
if (originProblem) instance.showNotices([...(instance.notices ?? []), { key: 'origin', message: originProblem }]);
let lastState = 0;
instance.on('state', (state) => {
  const now = performance.now();
  if (now - lastState < 100) return;
  lastState = now;
  post({ event: 'state', state });
});
instance.on('switch', (s) => post({ event: 'switch', switch: s }));
instance.on('loaded', (log) => post({ event: 'loaded', log }));
instance.on('error', (error) => post({ event: 'error', error }));
instance.on('goal', (goal) => post({ event: 'goal', goal }));

window.addEventListener('message', (event) => {
  if (originProblem || event.source !== window.parent) return;
  if (allowedOrigin && event.origin !== allowedOrigin) return;
  const call = parseMessage(event.data);
  if (!call) return;
  const id = event.data.id;
  const failed = (e) => post({ id, ok: false, error: e instanceof Error ? e.message : String(e) });
  try {
    const result = call.run(instance, event.data);
    if (result instanceof Promise) result.then((value) => post({ id, ok: true, result: value }), failed);
    else post({ id, ok: true, result });
  } catch (e) {
    failed(e);
  }
});
post({ event: 'ready' });
