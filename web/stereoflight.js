// stereoflight.js — live stereoflight instances in any page, without a build step.
//
//   import { mount } from './stereoflight.js';
//   const v = await mount(document.querySelector('#here'), { maneuver: 'hammerhead', view: 'sphere' });
//   v.on('switch', (s) => console.log(s.from, '→', s.to));
//
// or, with no script of your own: <script type="module" src="stereoflight.js"></script> and
//   <stereo-flight maneuver="hammerhead" view="sphere" ui="minimal"></stereo-flight>
//
// The WebAssembly module loads once per page; every instance is independent. Options are the
// app's URL keys — maneuver, view, ui, threshold, attitude, aircraft, autoplay, log — plus width
// and height (CSS lengths; otherwise the element's own CSS size). A bad option shows a small
// notice inside that instance, naming the valid values, and it runs on the default.
//
// A real flight: `log="flight.ulg"` (a URL), `mount(el, { log })`, or `instance.loadLog(url |
// ArrayBuffer | typed array | File)`, or a ULog or CSV dropped on the instance. The file is read
// in this page and never sent anywhere; 'loaded' reports its source and summary, 'error' what
// was wrong with it (and the flight shown stays).
//
// Instances start when scrolled into view and pause when they leave it. At most MAX_LIVE hold a
// GPU context at once (browsers cap live WebGL contexts at about 16); the others are parked —
// flight and settings kept, context released — and wake when they are seen again. No instance
// takes the page's scrolling or keyboard until it is clicked.
//
// The module is a few files under stereoflight/ (the loader, the options, log sources, the GPU
// context budget, the instance, the element); this one is what a page imports.
export { MAX_LIVE } from './stereoflight/budget.js';
export { mount, StereoFlightElement } from './stereoflight/element.js';
export { EVENTS, Instance, touchesOnce } from './stereoflight/instance.js';
export { health, load, loadFrom } from './stereoflight/loader.js';
export { LiveSocket } from './stereoflight/live_socket.js';
export { logBytes, MAX_LOG_BYTES } from './stereoflight/log_source.js';
export { OPTION_KEYS, quoted } from './stereoflight/options.js';
