// stereoflight.d.ts — TypeScript declarations for stereoflight.js: the `mount()` function, the
// `Instance` it returns, the `<stereo-flight>` element and its attributes, and the events.
// The package's test checks that every value stereoflight.js exports, every public method of
// its classes, every attribute and every event is declared here, and nothing more.

/** A figure the autopilot flies. */
export type ManeuverName = 'loop' | 'hammerhead' | 'vertical-roll' | 'immelmann' | 'split-s' | 'cuban-eight';
/** The views an instance shows. */
export type ViewName = 'full' | 'sphere' | 'nadir' | 'zenith' | 'overview' | 'flight' | 'compare' | 'threshold' | 'adi';
/** How much of the app's own interface is drawn around the views. */
export type UiMode = 'full' | 'minimal' | 'none';
/** The chart a state is held in. */
export type ChartName = 'euler' | 'nadir' | 'zenith' | 'quaternion';
/** The attitude integration schemes. */
export type SchemeName = 'three-regime' | 'two-regime' | 'euler' | 'quaternion';
/** The built-in aircraft. */
export type AircraftName = 'extra300' | 'aerosonde';
/** The built-in lessons, by id. */
export type LessonId = 'sphere-and-symbol' | 'vertical-breaks-euler' | 'hammerhead-switching';
/** The events `on()` takes. */
export type EventName = keyof StereoFlightEventMap;

/** Euler angles in degrees: heading ψ, pitch θ, bank φ (numbers or numeric strings). */
export interface Attitude {
  psi_deg: number | string;
  theta_deg: number | string;
  phi_deg: number | string;
}

/** The quantities a goal's condition reads from the live state. */
export type GoalQuantity =
  | 'chart' | 'maneuver' | 'phase'
  | 'psi_deg' | 'theta_deg' | 'abs_theta_deg' | 'phi_deg'
  | 'lambda_n' | 'mu_n' | 'sigma_deg' | 'an_radius'
  | 'lambda_z' | 'mu_z' | 'delta_deg' | 'az_radius'
  | 'digits_lost' | 'nadir_digits_lost' | 'zenith_digits_lost' | 'chart_digits_lost'
  | 'altitude_m' | 'airspeed' | 't';

/** A condition on the live state: a test of one quantity, or a combination of conditions. */
export type GoalCondition =
  | { quantity: 'chart' | 'maneuver' | 'phase'; op: 'is' | 'is_not'; value: string }
  | { quantity: GoalQuantity; op: '<' | '<=' | '>' | '>='; value: number }
  | { quantity: GoalQuantity; op: 'within'; value: number; tolerance: number }
  | { all: GoalCondition[] }
  | { any: GoalCondition[] }
  | { then: GoalCondition[] };

/** One exercise: done when `when` has held for `hold_s` seconds (0–60, default 0). */
export interface Goal {
  id?: string;
  prompt: string;
  hint?: string;
  when: GoalCondition;
  hold_s?: number;
}

/** Goals chained into a lesson: each opens when the one before it is done (unless `chained` is false). */
export interface GoalLesson {
  title?: string;
  goals: Goal[];
  chained?: boolean;
}

/** Options of `mount()`: the app's page options, plus the instance's CSS size. */
export interface Options {
  maneuver?: ManeuverName;
  view?: ViewName;
  ui?: UiMode;
  /** Θ, the chart-switching threshold, 30–75 degrees. */
  threshold?: number | string;
  /** ψ,θ,φ in degrees: "15,0,35", [15, 0, 35] or an Attitude. */
  attitude?: string | [number, number, number] | Attitude;
  aircraft?: AircraftName;
  autoplay?: boolean | 0 | 1 | '0' | '1' | 'true' | 'false';
  /** Simulated seconds per second, 0.1–4 (0.25: the vertical in slow motion). */
  speed?: number | string;
  /** A flight log (ULog or CSV) to replay, by URL. */
  log?: string;
  scheme?: SchemeName;
  /** h, the hysteresis, 0–10 degrees. */
  hysteresis?: number | string;
  /** Seconds into `maneuver` to fly before showing it, 0–300 (a shared link's moment). */
  t?: number | string;
  /** Where `maneuver` was entered: "heading°,altitude m,north m,east m,clock s". */
  entry?: string;
  /** Exercises: a list of goals, a lesson, or their JSON text. */
  goals?: Goal[] | GoalLesson | string;
  /** A built-in lesson to follow from the start. */
  lesson?: LessonId;
  /** A live vehicle to follow from the start: a WebSocket carrying raw MAVLink, such as
   * `stereoflight bridge`'s `ws://127.0.0.1:8765/mavlink`. */
  live?: string;
  /** The body frame a live vehicle is shown in: by its type unless given. */
  frame?: BodyFrameName;
  /** The MAVLink system id to follow on the live link, 1–255: the first flight controller heard unless given. */
  system?: number | string;
  /** A CSS length (a number is pixels); otherwise the element's own CSS size. */
  width?: number | string;
  height?: number | string;
}

/** The `<stereo-flight>` element's attributes: the options, as text. */
export interface StereoFlightAttributes {
  maneuver?: ManeuverName;
  view?: ViewName;
  ui?: UiMode;
  threshold?: string;
  attitude?: string;
  aircraft?: AircraftName;
  autoplay?: string;
  speed?: string;
  log?: string;
  scheme?: SchemeName;
  hysteresis?: string;
  t?: string;
  entry?: string;
  goals?: string;
  lesson?: LessonId;
  live?: string;
  frame?: BodyFrameName;
  system?: string;
  width?: string;
  height?: string;
}

/** 'as-logged', 'tailsitter' (a VTOL tailsitter's fixed-wing frame), or `rotate:PSI,THETA,PHI` (degrees). */
export type BodyFrameName = 'as-logged' | 'tailsitter' | `rotate:${string}`;

/** A system heard on a live link. */
export interface LiveVehicle {
  system: number;
  /** MAV_TYPE from its heartbeat (1 fixed wing, 19/20/23 tailsitters), once heard. */
  vehicle_type: number | null;
  /** MAV_AUTOPILOT from its heartbeat, once heard. */
  autopilot: number | null;
  messages: number;
}

/** A live link's state as a reader reads it. */
export type LiveLinkStatus =
  /** Opening; `after`: why the link last closed, when this is a try again. */
  | { state: 'connecting'; after?: string }
  | { state: 'waiting'; for_s: number }
  | { state: 'live'; hz: number }
  | { state: 'no-data'; for_s: number }
  | { state: 'closed'; reason: string };

/** The live source followed. */
export interface LiveStatus {
  url: string;
  status: LiveLinkStatus | null;
  followed: number | null;
  vehicles: LiveVehicle[];
  frame: BodyFrameName;
  counts: {
    link: { bytes: number; frames: number; bytes_outside_frames: number; undecodable: number; lost_frames: number };
    attitude_quaternion: number;
    attitude_euler: number;
    samples: number;
    skipped: number;
    other_systems: number;
    let_go: number;
  };
  dropouts: number;
  last_message_age_s: number | null;
  /** Whether the attitude comes from ATTITUDE_QUATERNION (else ATTITUDE's Euler angles). */
  quaternion: boolean;
  notes: string[];
  /** Bytes let go while the page did not draw (a hidden tab). */
  dropped_bytes: number;
}

/** The attitude in every chart, and the flight around it, at one moment. */
export interface State {
  t: number;
  chart: ChartName;
  /** ψ θ φ, degrees. */
  euler_deg: [number, number, number];
  /** λ_n, μ_n, σ (σ in degrees); null nose-up. */
  nadir: [number, number, number] | null;
  /** λ_z, μ_z, δ (δ in degrees); null nose-down. */
  zenith: [number, number, number] | null;
  /** w x y z */
  quaternion: [number, number, number, number];
  phase: string;
  maneuver: ManeuverName | null;
  paused: boolean;
  /** Distance of the chart attitude from the shadow quaternion, rad. */
  shadow_error: number;
  /** sec²θ: how much the Euler chart amplifies errors here. */
  amplification: number;
  /** Decimal digits the Euler chart has lost here. */
  digits_lost: number;
  nadir_digits_lost: number | null;
  zenith_digits_lost: number | null;
  airspeed: number;
  altitude: number;
  /** Why the flight stopped on its own (ground contact, a non-finite state), or null. */
  halt: string | null;
  /** The log replayed, or null. */
  log: {
    name: string;
    samples: number;
    duration_s: number;
    time_scale: number;
    drift_progress: number;
    notes: string[];
  } | null;
  /** The gamepad or joystick flying, or null. */
  gamepad: { name: string; mapping: string; axes: number; buttons: number } | null;
  /** The on-screen touch controls. */
  touch: { shown: boolean; fingers: number };
}

/** A chart switch. */
export interface Switch {
  t: number;
  from: ChartName;
  to: ChartName;
  theta_deg: number;
}

/** A log opened: where it came from and what the analysis found (as `stereoflight log` prints them). */
export interface LoadedLog {
  source: {
    name: string;
    format: string;
    attitude_from: string;
    rates_from: string | null;
    start_time_s: number;
    notes: string[];
    [key: string]: unknown;
  };
  summary: {
    samples: number;
    duration_s: number;
    sample_rate_hz: number | null;
    switches: number;
    [key: string]: unknown;
  };
}

/** An exercise done. */
export interface GoalDone {
  /** The lesson's title ("Exercises" for a page's own goals). */
  lesson: string;
  index: number;
  id: string;
  prompt: string;
}

/** The lesson followed and how far the reader has come. */
export interface LessonProgress {
  title: string;
  goals: { id: string; prompt: string; hint: string | null; done: boolean; open: boolean }[];
}

/** A notice shown in an instance's notice box. */
export interface Notice {
  key: string;
  message: string;
}

/** What each event passes to its listeners. */
export interface StereoFlightEventMap {
  /** Every frame the simulation runs. */
  state: State;
  /** Each chart switch. */
  switch: Switch;
  /** A log opened. */
  loaded: LoadedLog;
  /** A log that could not be read, a GPU or start failure, or an internal error that stopped the instance. */
  error: string;
  /** An exercise done. */
  goal: GoalDone;
  /** The live link's state, URL or followed system changed (null: no longer following). */
  live: LiveStatus | null;
}

/** What `loadLog` reads: a URL (fetched), an ArrayBuffer, a typed array or a File/Blob. */
export type LogSource = string | URL | ArrayBuffer | ArrayBufferView | Blob;

/** Instances holding a GPU context at once; the others are parked. */
export declare const MAX_LIVE: number;
/** The options (and the element's attributes), in the order the documentation lists them. */
export declare const OPTION_KEYS: readonly (keyof Options)[];
/** The events `on()` takes. */
export declare const EVENTS: readonly EventName[];

/** Loads the WebAssembly module once per page (`mount` and the element call it). Rejects with an
 * Error saying what to change when the page is a file://, or the module is missing or not WebAssembly. */
export declare function load(): Promise<void>;
/** Loads the WebAssembly module once per page from its bytes, for a host that hands them over
 * itself instead of serving pkg/ (a notebook widget); later `load()` calls use it. */
export declare function loadFrom(bytes: BufferSource): Promise<void>;
/** `value` as messages quote it: whole when short, else its start and its length. */
export declare function quoted(value: unknown): string;
/** Stops the pointer events of touches at `canvas`, so the app reads each touch once (as touch events). */
export declare function touchesOnce(canvas: HTMLCanvasElement): void;

/**
 * How a running instance's handle is: `{ stopped }` (why) after a panic in the module,
 * `{ lost: true }` when its GPU device or context was lost (it is rebuilt from the simulation),
 * or `null`. Read the panic first: nothing else of a stopped handle should be called.
 */
export declare function health(handle: {
  panicMessage(): string | undefined;
  gpuLost(): boolean;
}): { stopped: string } | { lost: true } | null;

/** The largest log a page reads, in bytes (256 MiB); a larger one is refused with a message. */
export declare const MAX_LOG_BYTES: number;

/** The name and bytes of a log; an Error naming the source when it cannot be read. */
export declare function logBytes(source: LogSource): Promise<{ name: string; bytes: Uint8Array }>;
/** The page's WebSocket to the live vehicle a handle follows: opened to `handle.liveAddress()`,
 * its binary messages fed to the handle, reopened after a loss; nothing is sent on it. Instances
 * hold their own; the whole app's page makes one. */
export declare class LiveSocket {
  constructor(handle: {
    liveAddress(): string | undefined;
    liveLinkState(state: 'connecting' | 'open' | 'closed', reason: string): void;
    feedLive(bytes: Uint8Array): void;
    addNotice(key: string, message: string): void;
  });
  /** Opens, reopens or closes the socket as the handle's live source says. */
  follow(): void;
  /** Closes it for good. */
  close(): void;
  /** Text messages passed over. */
  readonly textMessages: number;
}

/** Mounts an instance in `element`. */
export declare function mount(element: HTMLElement, options?: Options): Promise<Instance>;

/** One live instance. Create it with `mount()` (or a `<stereo-flight>` element). */
export declare class Instance {
  private constructor(host: HTMLElement, options: Options);
  /** The element it draws in. */
  readonly host: HTMLElement;
  /** The log shown (what 'loaded' reported), or null for the live flight. */
  readonly log: LoadedLog | null;
  /** The notices shown last. */
  readonly notices: Notice[];
  /** Whether it holds a GPU context now. */
  readonly isLive: boolean;
  /** The GPU path it draws on, or '' while it holds no context. */
  readonly backend: 'WebGPU' | 'WebGL2' | '';
  /** Whether its simulation is paused now. */
  readonly paused: boolean;
  play(): void;
  pause(): void;
  /** Puts the aircraft at an attitude (the simulation pauses); throws an Error naming a bad value. */
  setAttitude(attitude: Attitude): void;
  runManeuver(name: ManeuverName): void;
  /** Θ in degrees, 30–75. */
  setThreshold(deg: number | string): void;
  /** Replays a log; rejects with an Error naming the problem (and the flight shown stays). */
  loadLog(source: LogSource): Promise<LoadedLog>;
  /** Back to the live flight. */
  closeLog(): void;
  /** Follows a live vehicle through the WebSocket at `url`, in place of the flight; throws an
   * Error naming a bad URL or frame. */
  connectLive(url: string, frame?: BodyFrameName): void;
  /** Stops following the live vehicle. */
  disconnectLive(): void;
  /** The live source now, or null. */
  liveStatus(): LiveStatus | null;
  /** Replaces the exercises; throws one Error naming every goal that cannot be used (the others still work). */
  setGoals(goals: Goal[] | GoalLesson | string): void;
  /** The lesson followed, or null. */
  goals(): LessonProgress | null;
  /** A link to this moment in the whole app (index.html beside stereoflight.js). */
  link(): string;
  /** The views as shown now, as a PNG; rejects when the instance is off screen or parked. */
  snapshot(): Promise<Blob>;
  /** The attitude in every chart, now. */
  state(): State;
  /** Listens to an event; returns a function that removes the listener. */
  on<K extends EventName>(event: K, callback: (value: StereoFlightEventMap[K]) => void): () => void;
  /** Stops it and frees everything; the host element is left empty. */
  destroy(): void;
  /** Tells it whether it is on screen (it follows an IntersectionObserver itself; a host that
   * knows better, such as an iframe that is all instance, says so). */
  setVisible(visible: boolean): void;
  /** Takes a GPU context and draws again (`force`: even when off screen). */
  wake(force?: boolean): Promise<void>;
  /** Gives up the GPU context; the flight is kept, paused. */
  park(): void;
  /** Shows notices in its notice box, replacing what it showed. */
  showNotices(notices: Notice[]): void;
}

/** `<stereo-flight maneuver="hammerhead" view="sphere" ui="minimal">`: the attributes are options. */
export declare class StereoFlightElement extends HTMLElement {
  static readonly observedAttributes: readonly (keyof StereoFlightAttributes)[];
  /** The instance drawing in it, once started (null after it is removed from the page). */
  readonly instance: Instance | null | undefined;
  connectedCallback(): void;
  disconnectedCallback(): void;
  attributeChangedCallback(name: string, oldValue: string | null, value: string | null): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'stereo-flight': StereoFlightElement;
  }
}
