// `mount()` and the `<stereo-flight>` element, whose attributes are an instance's options.
import { Instance, STYLE } from './instance.js';
import { load } from './loader.js';
import { OPTION_KEYS, quoted } from './options.js';

const GLOBAL_ATTRIBUTES = new Set(['id', 'class', 'style', 'title', 'lang', 'dir', 'hidden',
  'tabindex', 'slot', 'part', 'role', 'translate', 'inert']);

/// Mounts an instance in `element` with `options` (see the top of this file).
export async function mount(element, options = {}) {
  if (!(element instanceof HTMLElement)) throw new Error('mount(element, options): element must be an HTML element');
  if (typeof options !== 'object' || options === null) throw new Error('mount(element, options): options must be an object');
  await load();
  return new Instance(element, options);
}

/// <stereo-flight maneuver="hammerhead" view="sphere" ui="minimal"> — attributes are options.
export class StereoFlightElement extends HTMLElement {
  static observedAttributes = OPTION_KEYS;

  connectedCallback() {
    this.#remount();
  }

  disconnectedCallback() {
    this.instance?.destroy();
    this.instance = null;
  }

  attributeChangedCallback(name, oldValue, value) {
    if (!this.instance || oldValue === value) return;
    const i = this.instance;
    try {
      if (name === 'maneuver' && value) return i.runManeuver(value);
      if (name === 'log') {
        if (value) i.loadLog(value).catch(() => {});
        else i.closeLog();
        return;
      }
      if (name === 'threshold' && value) return i.setThreshold(value);
      if (name === 'goals') return i.setGoals(value ?? '[]');
      if (name === 'attitude' && value) {
        const parts = value.split(',');
        if (parts.length !== 3) {
          throw new Error(`'${quoted(value)}' is not ψ,θ,φ in degrees (e.g. 15,0,35)`);
        }
        const [psi_deg, theta_deg, phi_deg] = parts;
        return i.setAttitude({ psi_deg, theta_deg, phi_deg });
      }
    } catch (e) {
      // A bad value for a live change: show it like a bad starting value.
      return i.showNotices([{ key: name, message: e instanceof Error ? e.message : String(e) }]);
    }
    this.#remount();
  }

  /// The attributes as options; the page's own global attributes are not options.
  #options() {
    const options = {};
    for (const { name, value } of this.attributes) {
      if (GLOBAL_ATTRIBUTES.has(name) || name.startsWith('data-') || name.startsWith('aria-')) continue;
      options[name] = value;
    }
    return options;
  }

  async #remount() {
    const generation = (this.generation ?? 0) + 1;
    this.generation = generation;
    try {
      await load();
    } catch (e) {
      // Said inside the element (its fallback content, if any, is replaced), and in the console.
      const message = e instanceof Error ? e.message : String(e);
      console.error(message);
      const root = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
      root.innerHTML = `<style>${STYLE}</style><div class="failed" role="alert"></div>`;
      root.querySelector('.failed').textContent = message;
      return;
    }
    if (this.generation !== generation || !this.isConnected) return;
    this.instance?.destroy();
    this.instance = new Instance(this, this.#options());
  }
}

if (!customElements.get('stereo-flight')) customElements.define('stereo-flight', StereoFlightElement);
