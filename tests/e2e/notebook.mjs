// The notebook widget in a real JupyterLab or Jupyter Notebook 7: driven by
// python/tests/test_widget.py, which starts the server with a notebook of its own and reads this
// script's last line (JSON).
//
//   node notebook.mjs SERVER_URL TOKEN NOTEBOOK webgpu|webgl SHOTS_DIR [lab|notebook] [BASELINE]
//
// BASELINE names a notebook without the widget, opened first: the errors the front end reports
// there are its own (Notebook 7.7 throws one from its shortcuts' settings on every page), and are
// set apart as `front_errors` when they come again; any other error fails the run.
//
// Both front ends are built of JupyterLab's parts and expose the application as
// `window.jupyterapp` when started so (JupyterLab's `--LabApp.expose_app_in_browser`, Notebook's
// `--expose-app-in-browser`); their shells' current widget is the open notebook. They differ in
// the notebook's address: `/lab/tree/NAME` and `/notebooks/NAME`.
//
// Runs the notebook's cells one at a time (a kernel busy in a cell could not hear the widget's
// messages): the first makes and shows a widget, which must draw; the second sets its attitude
// from Python, which must change what it draws and what its `state` says; the third flies a
// hammerhead, whose chart switches must reach the Python callback; the fourth loads a log from
// Python, which the page must show and report.
import fs from 'node:fs';
import path from 'node:path';
import { launch, newContext, pixelStats } from './lib.mjs';

const LIMIT_S = 420;

const [base, token, notebook, variant, shots = 'shots', front = 'lab', baseline] = process.argv.slice(2);
const address = { lab: 'lab/tree', notebook: 'notebooks' }[front];
if (!address) throw new Error(`unknown front end ${JSON.stringify(front)} (valid: lab, notebook)`);
fs.mkdirSync(shots, { recursive: true });
const result = { front, variant, checks: {}, errors: [], front_errors: [] };
const t0 = Date.now();
/// Progress on stderr: where a slow or stuck run is.
const step = (what) => console.error(`${front} ${variant}: ${((Date.now() - t0) / 1000).toFixed(1)} s: ${what}`);
// The whole run is bounded: a stuck step still ends with what was found.
const watchdog = setTimeout(() => {
  result.errors.push(`the run took longer than ${LIMIT_S} s`);
  console.log(JSON.stringify(result));
  process.exit(1);
}, LIMIT_S * 1000);
const browser = await launch(variant);
try {
  const context = await newContext(browser, { viewport: { width: 1280, height: 1000 } });
  const page = await context.newPage();
  /// An error's first line, which names it (the rest is a stack of minified addresses).
  const headline = (text) => text.split('\n')[0];
  const own = new Set();
  let collect = (text) => own.add(headline(text));
  page.on('console', (m) => {
    if (m.type() === 'error') collect(m.text());
  });
  page.on('pageerror', (e) => collect(e.stack || String(e)));
  /// Opens a notebook and waits until it, its session and its kernel are ready and idle.
  /// Promises of the page are not awaited from here (Playwright's evaluate closed the page on
  /// JupyterLab's): they are polled.
  const open = async (name) => {
    await page.goto(`${base}/${address}/${name}?token=${token}`);
    // JupyterLab reopens the notebooks its workspace had open: the one asked for must be current.
    await page.waitForFunction((name) => {
      const nb = window.jupyterapp?.shell?.currentWidget;
      const kernel = nb?.sessionContext?.session?.kernel;
      return Boolean(nb?.context?.path === name && nb.context.isReady && nb.sessionContext.isReady
        && kernel?.status === 'idle');
    }, name, { timeout: 120_000, polling: 250 });
  };
  if (baseline) {
    step('opening the baseline notebook');
    await open(baseline);
    await page.waitForTimeout(2000);
    result.front_baseline = [...own];
  }
  collect = (text) => (own.has(headline(text)) ? result.front_errors : result.errors).push(text);
  step('opening the notebook');
  await open(notebook);

  const run = async (i) => {
    await page.evaluate((i) => {
      const nb = window.jupyterapp.shell.currentWidget;
      nb.content.activeCellIndex = i;
      window.jupyterapp.commands.execute('notebook:run-cell');
    }, i);
    // The kernel takes the cell before it is idle again.
    await page.waitForTimeout(300);
  };
  const idle = () => page.waitForFunction(() => window.jupyterapp.shell.currentWidget
    .sessionContext.session.kernel.status === 'idle', null, { timeout: 120_000, polling: 100 });
  /// The text a cell printed (its stream outputs), after it ran.
  const printed = (i) => page.evaluate((i) => {
    const cell = window.jupyterapp.shell.currentWidget.content.widgets[i];
    return cell.outputArea.model.toJSON()
      .map((o) => (o.output_type === 'stream' ? [o.text].flat().join('') : o.output_type === 'error' ? `${o.ename}: ${o.evalue}` : ''))
      .join('');
  }, i);
  /// Runs cell `i` again every `delayMs` until the JSON its last line prints satisfies `done`
  /// (at most `attempts` times); that JSON, or what it printed instead.
  const pollCell = async (i, attempts, delayMs, done) => {
    let found = null;
    for (let attempt = 0; attempt < attempts && !(found && done(found)); attempt += 1) {
      await page.waitForTimeout(delayMs);
      await run(i);
      await idle();
      const text = (await printed(i)).trim();
      try {
        found = JSON.parse(text.split('\n').pop());
      } catch {
        found = { text };
      }
    }
    return found;
  };
  const host = page.locator('.stereoflight-widget');
  const picture = async (name) => {
    const png = await host.screenshot();
    fs.writeFileSync(path.join(shots, `${front}-${variant}-${name}.png`), png);
    return png;
  };

  // 1. A widget that draws.
  step('kernel idle; running the widget cell');
  await run(0);
  await idle();
  await host.waitFor({ timeout: 120_000 });
  await host.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => {
    const h = document.querySelector('.stereoflight-widget');
    return h?.shadowRoot?.querySelector('canvas');
  }, null, { timeout: 120_000, polling: 250 });
  step('canvas attached');
  await page.waitForTimeout(3000);
  const first = pixelStats(await picture('drawn'));
  result.checks.draws = first;

  // 2. The attitude from Python: the state and the picture follow.
  step('setting the attitude');
  await run(1);
  await idle();
  const state = await pollCell(2, 40, 500, (s) => s.ok);
  result.checks.attitude = state;
  const after = pixelStats(await picture('attitude'));
  result.checks.attitude_picture = after;

  // 3. A hammerhead: its switches reach the Python callback.
  step(`state: ${JSON.stringify(state)}; flying the hammerhead`);
  await run(3);
  await idle();
  const switches = await pollCell(4, 120, 1000, (s) => s.count > 0);
  result.checks.switches = switches;
  step(`switches: ${JSON.stringify(switches)}`);
  await picture('hammerhead');

  // 4. A log from Python: the page shows it and says so.
  await run(5);
  await idle();
  result.checks.log = await pollCell(6, 60, 500, (s) => s.count > 0);
  step(`log: ${JSON.stringify(result.checks.log)}`);
  await picture('log');
} catch (e) {
  result.errors.push(e && e.stack ? e.stack : String(e));
} finally {
  await browser.close();
}
clearTimeout(watchdog);
console.log(JSON.stringify(result));
