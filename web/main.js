// The whole app's page: one `Instance` filling the page, made with the page's own handle so that
// every URL key (maneuver, view, threshold, attitude, ui, autoplay, aircraft, log, live…) reaches
// the app as typed and a bad value is the app's own notice. The instance does the rest that an
// embedded one does: the log of `?log=URL` fetched here and replayed, the live vehicle's
// WebSocket, a lost GPU device or WebGL context drawn again from the simulation's CPU state, a
// panic shown as a message instead of a frozen picture, a browser with neither WebGPU nor WebGL2
// told what to try.
import { WebHandle } from './pkg/stereoflight.js';
import { Instance, load } from './stereoflight.js';

const status = document.getElementById('status');

async function main() {
  try {
    await load();
  } catch (e) {
    status.textContent = e instanceof Error ? e.message : String(e);
    status.className = 'failed';
    return;
  }
  const handle = new WebHandle(window.location.search);
  // For the page's own scripts and the browser tests: the running app's handle.
  window.stereoflight = handle;
  const query = new URLSearchParams(window.location.search);
  const options = { log: query.get('log') ?? undefined, autoplay: query.get('autoplay') ?? undefined };
  const app = new Instance(document.getElementById('app'), options, { handle });
  await app.wake(true);
  status.className = 'hidden';
}

main();
