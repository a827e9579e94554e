// A flight log given to an instance: its name and bytes from a URL, an ArrayBuffer, a typed
// array or a File, read up to a bound.
import { quoted } from './options.js';

/// The largest log a page reads: 256 MiB. A one-hour PX4 log is 50–200 MB. The module holds a
/// copy of the bytes beside the page's while it reads them, and a page's memory is smaller than
/// a process's: a 400 MB file takes a page down. (The command line reads up to 768 MiB.)
export const MAX_LOG_BYTES = 256 * 1024 * 1024;

function tooLarge(what, size) {
  return new Error(`${what} is ${size} bytes; the largest log a page reads is ${MAX_LOG_BYTES} bytes `
    + '(256 MiB): cut it shorter, or read it with the command line (stereoflight log, up to 768 MiB)');
}

/// A response's body, read up to `MAX_LOG_BYTES` (a server that sends no length, or the wrong
/// one, cannot make the page hold more).
async function boundedBody(response, what) {
  const length = Number(response.headers.get('content-length'));
  if (Number.isFinite(length) && length > MAX_LOG_BYTES) throw tooLarge(what, length);
  if (!response.body) return new Uint8Array(await response.arrayBuffer());
  const reader = response.body.getReader();
  const chunks = [];
  let size = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    size += value.byteLength;
    if (size > MAX_LOG_BYTES) {
      reader.cancel().catch(() => {});
      throw tooLarge(what, `more than ${MAX_LOG_BYTES}`);
    }
    chunks.push(value);
  }
  const bytes = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) {
    bytes.set(c, at);
    at += c.byteLength;
  }
  return bytes;
}

/// The name and bytes of a log given as a URL (fetched), an ArrayBuffer, a typed array or a
/// File/Blob; an Error naming the source otherwise.
export async function logBytes(source) {
  if (typeof source === 'string' && source.trim() === '') {
    // new URL('') is the page itself: its HTML would be read as a CSV.
    throw new Error("loadLog('') names no log: give the URL of a .ulg or .csv file, an ArrayBuffer, a typed array or a File");
  }
  if (typeof source === 'string' || source instanceof URL) {
    const url = new URL(String(source), document.baseURI);
    let response;
    try {
      response = await fetch(url);
    } catch (e) {
      throw new Error(`cannot fetch log '${quoted(source)}': ${e instanceof Error ? e.message : e}`);
    }
    if (!response.ok) throw new Error(`cannot fetch log '${quoted(source)}': HTTP ${response.status}`);
    let name = 'log';
    try {
      name = decodeURIComponent(url.pathname.split('/').pop() || 'log');
    } catch {
      name = url.pathname.split('/').pop() || 'log';
    }
    return { name, bytes: await boundedBody(response, `log '${quoted(source)}'`) };
  }
  if (source instanceof ArrayBuffer) {
    if (source.byteLength > MAX_LOG_BYTES) throw tooLarge('the log', source.byteLength);
    return { name: 'log', bytes: new Uint8Array(source) };
  }
  if (ArrayBuffer.isView(source)) {
    if (source.byteLength > MAX_LOG_BYTES) throw tooLarge('the log', source.byteLength);
    return { name: 'log', bytes: new Uint8Array(source.buffer, source.byteOffset, source.byteLength) };
  }
  if (typeof Blob !== 'undefined' && source instanceof Blob) {
    const name = source.name || 'log';
    if (source.size > MAX_LOG_BYTES) throw tooLarge(`'${quoted(name)}'`, source.size);
    return { name, bytes: new Uint8Array(await source.arrayBuffer()) };
  }
  throw new Error(`loadLog needs a URL, an ArrayBuffer, a typed array or a File, got ${quoted(source)}`);
}
