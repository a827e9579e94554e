// The WebAssembly module, loaded once per page, checked against its hash when the package
// carries one, with a message saying what to change when it cannot start; and the health of a
// running handle.
import init from '../pkg/stereoflight.js';

/// The WebAssembly module's subresource-integrity hash: written in by `cargo xtask dist` (empty in
/// the repository's web/, which is served as it is built), so a package whose script tag carries
/// an `integrity` covers the module it fetches too.
const WASM_INTEGRITY = '';

/// What to change when the WebAssembly module comes from a server that does not say it is one
/// (it still runs, compiled after it has downloaded); null when it came as `application/wasm`.
let problem = null;

/// What the server should change, once the module has loaded (see above); null when nothing.
export function serverProblem() {
  return problem;
}

let wasm = null;
/// Loads the WebAssembly module once per page. Rejects with an Error saying what to change when
/// the page is opened from a file, the module is missing, or it is not WebAssembly.
export function load() {
  wasm ??= start();
  return wasm;
}

/// Loads the WebAssembly module once per page from its bytes (an ArrayBuffer, a typed array or
/// a DataView), for a host that hands them over itself instead of serving pkg/ (a notebook's
/// widget, whose script has no URL of its own to fetch beside).
export function loadFrom(bytes) {
  wasm ??= init({ module_or_path: bytes });
  return wasm;
}

async function start() {
  const url = new URL('../pkg/stereoflight_bg.wasm', import.meta.url);
  if (url.protocol === 'file:') {
    throw new Error('stereoflight cannot start from a file:// page: browsers do not let a page opened '
      + 'from disk fetch its WebAssembly module. Serve the folder over http instead, e.g. run '
      + '`python3 -m http.server` in it and open http://localhost:8000/');
  }
  let response;
  try {
    response = await fetch(url, WASM_INTEGRITY ? { integrity: WASM_INTEGRITY } : {});
  } catch (e) {
    // A fetch with an integrity fails alike for a missing file and a changed one: ask again
    // without it to tell which.
    const plain = WASM_INTEGRITY ? await fetch(url, { method: 'HEAD' }).catch(() => null) : null;
    if (plain?.ok) {
      throw new Error(`stereoflight's WebAssembly module ${url.href} fails its integrity check: it is `
        + 'not the file this stereoflight.js was packaged with. Copy the whole package again '
        + '(stereoflight.js and pkg/ together).');
    }
    if (plain) response = plain;
    else {
      const why = e instanceof Error ? e.message : String(e);
      throw new Error(`stereoflight cannot fetch its WebAssembly module ${url.href} (${why}); `
        + 'it must be served from pkg/ beside stereoflight.js');
    }
  }
  if (!response.ok) {
    throw new Error(`stereoflight's WebAssembly module ${url.href} answered HTTP ${response.status}: `
      + 'copy the package\'s pkg/ folder beside stereoflight.js');
  }
  const type = (response.headers.get('Content-Type') ?? '').split(';')[0].trim().toLowerCase();
  if (type === 'application/wasm') {
    await init({ module_or_path: response });
    return;
  }
  const bytes = new Uint8Array(await response.arrayBuffer());
  const magic = bytes.length >= 4 && bytes[0] === 0 && bytes[1] === 0x61 && bytes[2] === 0x73 && bytes[3] === 0x6d;
  if (!magic) {
    throw new Error(`stereoflight's WebAssembly module ${url.href} is not WebAssembly: the server sent `
      + `${bytes.length} bytes of '${type || 'no type'}' (a page of its own for a missing file?). `
      + 'Copy the package\'s pkg/ folder beside stereoflight.js.');
  }
  problem = `the server sends ${url.pathname} as '${type || 'no type'}', not 'application/wasm', `
    + 'so the browser compiles it only after it has downloaded. Give .wasm files the type '
    + 'application/wasm (nginx: types { application/wasm wasm; }; Apache: AddType application/wasm .wasm)';
  console.warn(`stereoflight: ${problem}`);
  await init({ module_or_path: bytes });
}

/// How a running instance's handle is: `{ stopped: why }` after a panic in the module (then
/// its state may be unreadable, and nothing else of it should be called), `{ lost: true }`
/// when its GPU device or context was lost (it is rebuilt from the simulation's CPU state), or
/// `null`. The panic is read before anything else: a second one would replace its message.
export function health(handle) {
  const panic = handle.panicMessage();
  if (panic) return { stopped: panic.trim() };
  try {
    return handle.gpuLost() ? { lost: true } : null;
  } catch (e) {
    return { stopped: e instanceof Error ? e.message : String(e) };
  }
}
