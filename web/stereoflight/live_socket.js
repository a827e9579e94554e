// The page's WebSocket to a live vehicle: opened to the URL the app follows
// (`handle.liveAddress()`: a `live=` option, `connectLive()`, or the app's own Connect), its
// binary messages handed to the app as they come, reopened after a loss while the app still
// follows it, closed when it stops. Read-only: nothing is ever sent on it.

const RETRY_FIRST_MS = 250;
const RETRY_MOST_MS = 2000;

export class LiveSocket {
  #handle;
  #url = null;
  #socket = null;
  #retry = RETRY_FIRST_MS;
  #timer = 0;
  #textMessages = 0;

  constructor(handle) {
    this.#handle = handle;
  }

  /// Opens, reopens or closes the socket as the app's live source says; call it every frame.
  follow() {
    const wanted = this.#handle.liveAddress() ?? null;
    if (wanted === this.#url) return;
    this.#drop();
    this.#url = wanted;
    this.#retry = RETRY_FIRST_MS;
    if (wanted) this.#open();
  }

  /// Closes the socket for good (the instance is destroyed).
  close() {
    this.#url = null;
    this.#drop();
  }

  #drop() {
    clearTimeout(this.#timer);
    this.#timer = 0;
    const socket = this.#socket;
    this.#socket = null;
    if (socket) {
      socket.onopen = socket.onmessage = socket.onclose = socket.onerror = null;
      socket.close();
    }
  }

  #open() {
    const url = this.#url;
    this.#handle.liveLinkState('connecting', '');
    let socket;
    try {
      socket = new WebSocket(url);
    } catch (e) {
      this.#closed(url, e instanceof Error ? e.message : String(e));
      return;
    }
    socket.binaryType = 'arraybuffer';
    this.#socket = socket;
    socket.onopen = () => {
      this.#retry = RETRY_FIRST_MS;
      this.#handle.liveLinkState('open', '');
    };
    socket.onmessage = (event) => {
      if (typeof event.data === 'string') {
        // MAVLink comes in binary messages; a text one is passed over, said once.
        this.#textMessages += 1;
        if (this.#textMessages === 1) {
          this.#handle.addNotice('live', `${url} sent a text message (${event.data.length} characters); `
            + 'MAVLink comes in binary messages, so text is passed over');
        }
        return;
      }
      this.#handle.feedLive(new Uint8Array(event.data));
    };
    socket.onclose = (event) => {
      if (this.#socket !== socket) return;
      this.#socket = null;
      const reason = event.reason
        || (event.code === 1006 ? 'the connection was lost, or refused' : `closed (code ${event.code})`);
      this.#closed(url, reason);
    };
  }

  /// Says why, and tries again later while the app still follows `url`.
  #closed(url, reason) {
    this.#handle.liveLinkState('closed', reason);
    if (this.#url !== url) return;
    this.#timer = setTimeout(() => {
      this.#timer = 0;
      if (this.#url === url && !this.#socket) this.#open();
    }, this.#retry);
    this.#retry = Math.min(this.#retry * 2, RETRY_MOST_MS);
  }

  /// Text messages passed over.
  get textMessages() {
    return this.#textMessages;
  }
}
