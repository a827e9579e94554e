// The lesson's own script: the Fig. 1 and exercise sliders drive their instances through the JS
// API, the hammerhead's caption lists its chart switches as they happen, and the exercises tick
// as their goals are done.
const fig1 = document.getElementById('fig1');
const controls = document.getElementById('fig1-controls');

/// Sliders ψ θ φ in `form` drive `element`'s attitude.
function slidersDrive(form, element) {
  form.addEventListener('input', () => {
    const v = (name) => Number(form.elements[name].value);
    for (const input of form.querySelectorAll('input')) {
      input.nextElementSibling.textContent = `${input.value}°`;
    }
    element.instance?.setAttitude({ psi_deg: v('psi'), theta_deg: v('theta'), phi_deg: v('phi') });
  });
}
slidersDrive(controls, fig1);
slidersDrive(document.getElementById('exercise-controls'), document.getElementById('exercises'));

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

// The exercises: each goal done ticks its item.
whenMounted(document.getElementById('exercises'), (instance) => {
  const list = document.getElementById('exercise-list');
  instance.on('goal', (goal) => {
    list.querySelector(`[data-goal="${goal.id}"]`)?.classList.add('done');
  });
});
