// embed.html?maneuver=…&view=…: one stereoflight instance filling an <iframe>, for pages that
// cannot load modules. Options are the app's URL keys. `origin=https://your.site` restricts the
// postMessage interface to that parent origin (otherwise any parent may drive it).
//
// Messages to the frame (anything else is ignored):
//   { stereoflight: 1, id?, call: 'play' | 'pause' }
//   { stereoflight: 1, id?, call: 'runManeuver', name: 'hammerhead' }
//   { stereoflight: 1, id?, call: 'setAttitude', psi_deg, theta_deg, phi_deg }
//   { stereoflight: 1, id?, call: 'setThreshold', deg: 60 }
//   { stereoflight: 1, id?, call: 'state' }
// Replies and events from the frame, to the parent:
//   { stereoflight: 1, id, ok: true, result? } | { stereoflight: 1, id, ok: false, error }
//   { stereoflight: 1, event: 'state', state }   (at most 10 a second while running)
//   { stereoflight: 1, event: 'switch', switch: { t, from, to, theta_deg } }
//   { stereoflight: 1, event: 'ready' }
import { load, Instance } from './stereoflight.js';

const params = new URLSearchParams(window.location.search);
const allowedOrigin = params.get('origin');
params.delete('origin');
const options = Object.fromEntries(params.entries());
const target = allowedOrigin ?? '*';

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
};

function post(message) {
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
let lastState = 0;
instance.on('state', (state) => {
  const now = performance.now();
  if (now - lastState < 100) return;
  lastState = now;
  post({ event: 'state', state });
});
instance.on('switch', (s) => post({ event: 'switch', switch: s }));

window.addEventListener('message', (event) => {
  if (event.source !== window.parent) return;
  if (allowedOrigin && event.origin !== allowedOrigin) return;
  const call = parseMessage(event.data);
  if (!call) return;
  const id = event.data.id;
  try {
    const result = call.run(instance, event.data);
    post({ id, ok: true, result });
  } catch (e) {
    post({ id, ok: false, error: String(e) });
  }
});
post({ event: 'ready' });
