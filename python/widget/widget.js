// The notebook widget's front end (anywidget): one stereoflight instance in the output cell,
// its WebAssembly module handed over by the kernel (the `_module` trait: the bytes of the wheel's
// own module, no network), its traits kept in step both ways, and its events sent to Python.
// `cargo xtask` bundles this file with web/stereoflight.js into stereoflight/static/widget.js.
import { mount, loadFrom } from '../../web/stereoflight.js';

/// The page options of a widget, from its traits.
function options(model) {
  const attitude = model.get('attitude');
  const out = {
    view: model.get('view'),
    ui: model.get('ui'),
    threshold: String(model.get('threshold_deg')),
    autoplay: model.get('autoplay') ? '1' : '0',
    width: '100%',
    height: `${model.get('height')}px`,
  };
  if (model.get('maneuver')) out.maneuver = model.get('maneuver');
  if (attitude && attitude.length === 3) out.attitude = attitude.join(',');
  const goals = model.get('goals');
  if (goals) out.goals = goals;
  return out;
}

/// How often the attitude and state traits follow the flight, ms.
const STATE_PERIOD_MS = 100;

async function render({ model, el }) {
  const host = document.createElement('div');
  host.className = 'stereoflight-widget';
  host.style.width = '100%';
  host.style.height = `${model.get('height')}px`;
  el.appendChild(host);
  const say = (event, body) => model.send({ event, ...body });
  try {
    const bytes = model.get('_module');
    await loadFrom(bytes.buffer ? new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength) : bytes);
  } catch (e) {
    host.textContent = `stereoflight could not start: ${e instanceof Error ? e.message : e}`;
    say('error', { message: host.textContent });
    return () => {};
  }
  let instance = null;
  let unsubscribe = [];
  // Set while a trait is written from the instance, so that its change is not sent back.
  let echo = false;
  let last = 0;

  const attach = async () => {
    for (const off of unsubscribe) off();
    instance?.destroy();
    instance = await mount(host, options(model));
    unsubscribe = [
      instance.on('switch', (s) => say('switch', { switch: s })),
      instance.on('goal', (g) => say('goal', { goal: g })),
      instance.on('loaded', (l) => say('loaded', { loaded: l })),
      instance.on('error', (message) => say('error', { message })),
      instance.on('state', (state) => {
        const now = performance.now();
        if (now - last < STATE_PERIOD_MS) return;
        last = now;
        publish(state);
      }),
    ];
    publish(instance.state());
    // A log asked for before this view was drawn (or before a redraw) is shown now.
    if (model.get('_log')?.byteLength) showLog();
  };
  const showLog = () => {
    const bytes = model.get('_log');
    if (!bytes?.byteLength) return instance.closeLog();
    const view = bytes.buffer ? new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength) : new Uint8Array(bytes);
    return instance.loadLog(new File([view], model.get('_log_name') || 'log')).catch(() => {});
  };
  // The state, the attitude it holds and the GPU path, written to the traits (and to Python).
  const publish = (state) => {
    echo = true;
    model.set('state', state);
    const e = state?.euler_deg;
    if (Array.isArray(e)) model.set('attitude', e);
    model.set('backend', instance.backend);
    model.save_changes();
    echo = false;
  };
  await attach();

  const fromPython = (name, apply) => model.on(`change:${name}`, () => {
    if (echo || !instance) return;
    try {
      apply(model.get(name));
      // A paused flight sends no state of its own: say what the change did.
      if (instance.paused) publish(instance.state());
    } catch (e) {
      say('error', { message: e instanceof Error ? e.message : String(e) });
    }
  });
  fromPython('attitude', (a) => instance.setAttitude({ psi_deg: a[0], theta_deg: a[1], phi_deg: a[2] }));
  fromPython('threshold_deg', (deg) => instance.setThreshold(deg));
  fromPython('goals', (goals) => instance.setGoals(goals || '[]'));
  fromPython('_runs', () => instance.runManeuver(model.get('maneuver')));
  fromPython('_log', () => showLog());
  for (const name of ['view', 'ui', 'height']) {
    fromPython(name, () => {
      host.style.height = `${model.get('height')}px`;
      attach();
    });
  }
  // Calls from Python that need no memory: {call}.
  model.on('msg:custom', (message) => {
    if (!instance || !message || typeof message.call !== 'string') return;
    try {
      if (message.call === 'play') instance.play();
      else if (message.call === 'pause') instance.pause();
      else say('error', { message: `unknown call '${message.call}'` });
    } catch (e) {
      say('error', { message: e instanceof Error ? e.message : String(e) });
    }
  });
  return () => {
    for (const off of unsubscribe) off();
    instance?.destroy();
    instance = null;
  };
}

export default { render };
