// The page's budget of GPU contexts: at most MAX_LIVE instances hold one at once (browsers cap
// live WebGL contexts at about 16); when another wakes, the least recently seen hidden one is
// parked. And the turns wakes take.

/// Instances holding a GPU context at once.
export const MAX_LIVE = 8;

/// The instances holding a context, each with how to ask it whether it is on screen, when it was
/// last seen, and to park.
const live = new Map();

/// Whether `instance` holds a context.
export function holds(instance) {
  return live.has(instance);
}

/// Gives `instance` a context: when the page is at its limit the least recently seen hidden
/// instance is parked first (else the least recently seen one). `seen` has `visible()`,
/// `lastUsed()` and `park()` of the instance.
export function take(instance, seen) {
  if (live.size >= MAX_LIVE) {
    const byAge = [...live.entries()].sort(([, a], [, b]) => a.lastUsed() - b.lastUsed());
    const hidden = byAge.filter(([, s]) => !s.visible());
    (hidden[0] ?? byAge[0])[1].park();
  }
  live.set(instance, seen);
}

/// `instance` gives its context up.
export function release(instance) {
  live.delete(instance);
}

/// Wakes start one at a time, two frames apart. Starting a context blocks the page (on WebGL2
/// the shader programs are compiled and linked synchronously): four instances scrolled into view
/// together held a software-rendered page 2–3 s between two frames, and 1 s when staggered. A
/// start does not wait for the one before it to finish: WebGPU's device requests are
/// asynchronous, and waiting for each in turn left the instance in the middle of the view
/// blank for up to 12 s.
let wakeTurn = Promise.resolve();
const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));

/// Runs `start` in the next turn, and lets the turn after it come two frames later; resolves
/// when `start` has run (not when what it started has ended).
export function inTurn(start) {
  const turn = wakeTurn.then(start);
  wakeTurn = turn.then(nextFrame).then(nextFrame);
  return turn;
}
