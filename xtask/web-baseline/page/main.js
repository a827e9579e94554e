// The baseline of the web benchmark: starts the one-triangle eframe app on the page's canvas
// and exposes it as `window.stereoflight`, with the same frameStats()/resetFrameStats()/
// backend() the benchmark reads from the app.
import init, { Baseline } from './pkg/web_baseline.js';

await init();
const handle = new Baseline();
window.stereoflight = handle;
await handle.start(document.getElementById('canvas'));
