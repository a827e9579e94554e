// The options of an instance (the app's URL keys), as the page's query string, and the
// checks of the values the API is given.

/// The options (and the element's attributes), in the order the documentation lists them.
export const OPTION_KEYS = ['maneuver', 'view', 'ui', 'threshold', 'attitude', 'aircraft', 'autoplay',
  'speed', 'log', 'scheme', 'hysteresis', 't', 'entry', 'goals', 'lesson', 'live', 'frame', 'system', 'width', 'height'];
export function queryOf(options) {
  const params = new URLSearchParams();
  for (const [key, value] of Object.entries(options)) {
    if (value === undefined || value === null) continue;
    const text = key === 'attitude' && typeof value === 'object' ? attitudeString(value)
      : key === 'goals' && typeof value === 'object' ? JSON.stringify(value) : String(value);
    params.set(key, text);
  }
  return params.toString();
}

/// At most this many characters of a value are quoted in a message (a 100 kB value once filled
/// the instance).
const QUOTED = 40;

/// `value` as a message quotes it.
export function quoted(value) {
  const text = String(value);
  return text.length <= QUOTED ? text : `${text.slice(0, QUOTED - 8)}… (${text.length} characters)`;
}

/// `value` as a finite number, from a number or a numeric string; otherwise an Error naming
/// `name`, the value and what is valid (`Number('abc')` would have gone on as NaN and been
/// reported as "Θ = NaN°").
export function finiteNumber(name, value, valid) {
  const number = typeof value === 'number' ? value
    : typeof value === 'string' && value.trim() !== '' ? Number(value) : NaN;
  if (!Number.isFinite(number)) {
    throw new Error(`${name} '${quoted(value)}' is not a finite number (valid: ${valid})`);
  }
  return number;
}

function attitudeString(a) {
  if (Array.isArray(a)) return a.join(',');
  return [a.psi_deg, a.theta_deg, a.phi_deg].join(',');
}
