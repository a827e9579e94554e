// A typed use of the package: `npm install ./stereoflight-VERSION.tgz` and `tsc --noEmit`.
// The lines marked @ts-expect-error are mistakes the declarations must catch (tsc fails if they
// do not).
import { mount, EVENTS, type Goal, type State, type Switch } from 'stereoflight';

const goals: Goal[] = [
  { id: 'steep', prompt: 'Raise the nose past θ = 80°', when: { quantity: 'theta_deg', op: '>=', value: 80 }, hold_s: 0.5 },
  {
    id: 'zenith',
    prompt: 'Into the zenith chart, losing less than half a digit',
    when: { all: [
      { quantity: 'chart', op: 'is', value: 'zenith' },
      { quantity: 'chart_digits_lost', op: '<', value: 0.5 },
    ] },
  },
  { prompt: 'σ within 5° of 120°', when: { quantity: 'sigma_deg', op: 'within', value: 120, tolerance: 5 } },
];

export async function start(host: HTMLElement): Promise<() => void> {
  const v = await mount(host, { maneuver: 'hammerhead', view: 'overview', ui: 'minimal', threshold: 60, goals });
  const stop = v.on('switch', (s: Switch) => console.log(`${s.t.toFixed(2)} s: ${s.from} → ${s.to}`));
  v.on('state', (s: State) => {
    const [psi, theta, phi] = s.euler_deg;
    if (s.zenith) console.log(`ψ ${psi} θ ${theta} φ ${phi}; λz ${s.zenith[0]}`);
  });
  v.on('goal', (g) => console.log(`done: ${g.lesson} #${g.index} ${g.prompt}`));
  v.on('loaded', (log) => console.log(log.source.name, log.summary.samples));
  v.on('error', (message) => console.error(message.toUpperCase()));
  v.setAttitude({ psi_deg: 15, theta_deg: 89.9, phi_deg: 0 });
  v.runManeuver('vertical-roll');
  const progress = v.goals();
  if (progress) console.log(progress.goals.filter((g) => g.done).length, 'of', progress.goals.length);
  const picture: Blob = await v.snapshot();
  console.log(picture.size, v.link(), EVENTS.length);
  const element = document.createElement('stereo-flight');
  element.setAttribute('lesson', 'hammerhead-switching');
  document.body.append(element);
  console.log(element.instance?.isLive);

  // @ts-expect-error: not a figure
  v.runManeuver('barrel-roll');
  // @ts-expect-error: not an event
  v.on('landed', () => {});
  // @ts-expect-error: a switch has no `chart`
  v.on('switch', (s) => console.log(s.chart));
  // @ts-expect-error: not a view
  await mount(host, { view: 'side' });
  // @ts-expect-error: `within` needs a tolerance
  v.setGoals([{ prompt: 'x', when: { quantity: 'delta_deg', op: 'within', value: 30 } }]);
  // @ts-expect-error: not a quantity
  v.setGoals([{ prompt: 'x', when: { quantity: 'colour', op: '<', value: 1 } }]);
  return stop;
}
