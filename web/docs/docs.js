// The lesson's own script: the Fig. 1 sliders drive their instance through the JS API, and the
// hammerhead's caption lists its chart switches as they happen.
const fig1 = document.getElementById('fig1');
const controls = document.getElementById('fig1-controls');

function setFromSliders() {
  const v = (name) => Number(controls.elements[name].value);
  for (const input of controls.querySelectorAll('input')) {
    input.nextElementSibling.textContent = `${input.value}°`;
  }
  fig1.instance?.setAttitude({ psi_deg: v('psi'), theta_deg: v('theta'), phi_deg: v('phi') });
}
controls.addEventListener('input', setFromSliders);

function whenMounted(element, then) {
  const poll = () => (element.instance ? then(element.instance) : setTimeout(poll, 100));
  poll();
}

whenMounted(document.getElementById('hammerhead'), (instance) => {
  const log = document.getElementById('switch-log');
  const seen = [];
  instance.on('switch', (s) => {
    seen.push(`${s.from} → ${s.to} at θ = ${s.theta_deg.toFixed(1)}°`);
    log.textContent = seen.slice(-4).join('; ');
  });
});

// The real flight's caption: what the analysis of its log found.
whenMounted(document.getElementById('real-flight'), (instance) => {
  const caption = document.getElementById('real-flight-summary');
  const show = ({ summary }) => {
    const drift = Object.fromEntries(summary.drift.map((d) => [d.scheme, d.final_rad]));
    const drifts = drift.euler === undefined ? ''
      : `; drift of the logged rates after the flight: three-regime ${drift['three-regime'].toExponential(1)} rad, `
        + `plain Euler ${drift.euler.toExponential(1)} rad`;
    caption.textContent = `${summary.samples} samples over ${summary.duration_s.toFixed(1)} s; `
      + `${summary.switches} chart switches; Euler angles lose up to `
      + `${summary.worst_euler.digits_lost.toFixed(1)} digits (θ = ${summary.worst_euler.theta_deg.toFixed(2)}°)${drifts}.`;
  };
  if (instance.log) show(instance.log);
  instance.on('loaded', show);
  instance.on('error', (message) => { caption.textContent = message; });
});
