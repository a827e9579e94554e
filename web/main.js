// Starts the app on the page's canvas with the URL's options (maneuver, view, threshold,
// attitude, ui, autoplay, aircraft, log). A bad value shows a notice inside the app; a browser
// with neither WebGPU nor WebGL2 gets a readable message here instead of a blank canvas.
import { WebHandle } from './pkg/stereoflight.js';
import { health, LiveSocket, load, logBytes, touchesOnce } from './stereoflight.js';

const status = document.getElementById('status');
const canvas = document.getElementById('stereoflight-canvas');
touchesOnce(canvas);

function fail(message) {
  status.textContent = message;
  status.className = 'failed';
  canvas.style.display = 'none';
}

function hasWebGl2() {
  try {
    return !!document.createElement('canvas').getContext('webgl2');
  } catch {
    return false;
  }
}

async function main() {
  try {
    await load();
  } catch (e) {
    fail(e instanceof Error ? e.message : String(e));
    return;
  }
  const handle = new WebHandle(window.location.search);
  // For the page's own scripts and the browser tests: the running instance.
  window.stereoflight = handle;
  try {
    await handle.start(canvas);
  } catch (e) {
    const gpu = 'gpu' in navigator ? 'WebGPU has no adapter here' : 'this browser has no WebGPU';
    const gl = hasWebGl2() ? 'WebGL2 failed to start' : 'WebGL2 is not available';
    fail(`stereoflight cannot draw in this browser: ${gpu}, and ${gl}. ` +
      `Try a current Chrome, Edge, Firefox or Safari with hardware acceleration on. (${e})`);
    return;
  }
  status.className = 'hidden';
  canvas.focus();
  // ?log=URL: a flight log fetched by this page and replayed (it goes nowhere else); a ULog or
  // CSV dropped on the page is replayed by the app itself.
  const log = new URLSearchParams(window.location.search).get('log');
  if (log) {
    logBytes(log)
      .then(({ name, bytes }) => handle.loadLog(name, bytes))
      .catch((e) => handle.addNotice('log', e instanceof Error ? e.message : String(e)));
  }
  // A live vehicle's WebSocket, opened when the app follows one (`live=`, the Live panel's
  // Connect); its bytes go to the app as they come.
  const live = new LiveSocket(handle);
  live.follow();
  setInterval(() => live.follow(), 100);
  // A lost GPU device or WebGL context is rebuilt from the simulation's CPU state.
  canvas.addEventListener('webglcontextlost', (event) => event.preventDefault());
  canvas.addEventListener('webglcontextrestored', () => handle.restart());
  const watch = setInterval(() => {
    const now = health(handle);
    if (now?.lost) {
      handle.restart().catch((e) => fail(`the GPU was lost and could not be rebuilt: ${e}`));
    }
    if (!now?.stopped) return;
    // After a panic the app is stopped and its state may be unreadable: say so, once.
    clearInterval(watch);
    fail(`stereoflight stopped on an internal error (${now.stopped}). ` +
      'Reload the page to start again; the browser console has the details.');
  }, 500);
}

main();
