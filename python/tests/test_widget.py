"""The notebook widget in a real JupyterLab and a real Jupyter Notebook 7, each started here with a
notebook of its own and opened in headless Chromium (tests/e2e/notebook.mjs drives it): a cell
makes a widget that draws,
setting its attitude from Python changes what it draws and what its state says, a
hammerhead's chart switches reach a Python callback, and a log loaded from Python is shown."""

import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request

import nbformat
import pytest

from conftest import REPO

CELLS = [
    # 0: a widget, shown; its switches collected by a Python callback.
    "import json\nimport stereoflight as sf\n"
    "switches = []\n"
    "w = sf.Widget(view='sphere', height=360, autoplay=False)\n"
    "w.on_switch(switches.append)\n"
    "w",
    # 1: an attitude from Python.
    "w.attitude = [30.0, 80.0, 10.0]",
    # 2: what the widget says it shows.
    "e = w.state.get('euler_deg') or [None, None, None]\n"
    "print(json.dumps({'ok': e[1] is not None and abs(e[1] - 80.0) < 0.5, 'euler_deg': e, 'backend': w.backend}))",
    # 3: a hammerhead.
    "w.run_maneuver('hammerhead')",
    # 4: the switches the callback heard.
    "print(json.dumps({'count': len(switches), 'first': switches[:1]}))",
    # 5: a flight log, read in the kernel and shown by the page.
    "loaded = []\nw.on_loaded(loaded.append)\n"
    f"w.load_log({str(REPO / 'tests' / 'logs' / 'jsbsim' / 'f16-loop.csv')!r})",
    # 6: what the page said it showed.
    "print(json.dumps({'count': len(loaded), 'samples': loaded[0]['summary']['samples'] if loaded else None}))",
]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# How each front end is started: JupyterLab, and Notebook 7 (built of JupyterLab's parts, with
# a page per notebook). Both expose the application to the page for the driver.
FRONTS = {
    "lab": ["jupyterlab", "--LabApp.expose_app_in_browser=True",
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"],
    "notebook": ["notebook", "--expose-app-in-browser"],
}


@pytest.fixture(scope="module")
def notebooks(tmp_path_factory):
    """The folder the servers serve: the widget's notebook, and a plain one (the baseline of the
    front end's own errors)."""
    if shutil.which("node") is None or not os.path.exists("/usr/bin/chromium") and not os.environ.get("CHROMIUM"):
        pytest.fail("the widget's test needs node and chromium (cargo xtask test installs them)")
    root = tmp_path_factory.mktemp("notebooks")
    # Its kernel named, so that the front end starts it without asking.
    kernel = {"name": "python3", "display_name": "Python 3", "language": "python"}
    for name, cells in (("widget.ipynb", CELLS), ("plain.ipynb", ["1 + 1"])):
        notebook = nbformat.v4.new_notebook(metadata={"kernelspec": kernel})
        notebook.cells = [nbformat.v4.new_code_cell(source) for source in cells]
        nbformat.write(notebook, root / name)
    return root


@pytest.fixture(scope="module")
def servers(notebooks):
    """Starts a front end's server the first time a test asks for it; all stop at the end."""
    started = {}

    def start(front):
        if front in started:
            return started[front]
        root = notebooks / front
        port, token = free_port(), secrets.token_hex(16)
        env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(root / "runtime"), JUPYTER_CONFIG_DIR=str(root / "config"))
        root.mkdir()
        log = open(root / "server.log", "w")
        server = subprocess.Popen(
            [sys.executable, "-m", *FRONTS[front], "--no-browser", "--ip=127.0.0.1", f"--port={port}",
             f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={notebooks}", "--allow-root"],
            stdout=log, stderr=subprocess.STDOUT, env=env,
        )
        started[front] = (server, log, f"http://127.0.0.1:{port}", token, root)
        deadline = time.time() + 120
        while True:
            try:
                urllib.request.urlopen(f"{started[front][2]}/api/status?token={token}", timeout=2)
                return started[front]
            except OSError:
                if server.poll() is not None or time.time() > deadline:
                    log.flush()
                    pytest.fail(f"{front} did not start:\n" + (root / "server.log").read_text()[-3000:])
                time.sleep(0.5)

    yield start
    for server, log, *_ in started.values():
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()


# JupyterLab on both GPU paths; Notebook 7, the same parts in another shell, on WebGL2.
@pytest.mark.parametrize("front, variant", [("lab", "webgl"), ("lab", "webgpu"), ("notebook", "webgl")])
def test_the_widget_draws_follows_python_and_calls_it_back(servers, front, variant):
    _, _, url, token, root = servers(front)
    shots = os.environ.get("STEREOFLIGHT_SHOTS", str(root / "shots"))
    done = subprocess.run(
        ["node", str(REPO / "tests" / "e2e" / "notebook.mjs"), url, token, "widget.ipynb", variant, shots,
         front, "plain.ipynb"],
        capture_output=True, text=True, timeout=600,
    )
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    assert lines, f"the driver printed no result:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    result = json.loads(lines[-1])
    checks = result["checks"]
    # Every error fails but those the front end also reports without the widget (the driver sets
    # those apart as front_errors).
    assert not result["errors"], result
    draws = checks["draws"]
    assert draws["variance"] > 50 and draws["colours"] > 20, checks
    attitude = checks["attitude"]
    assert attitude["ok"], checks
    assert attitude["backend"] == {"webgl": "WebGL2", "webgpu": "WebGPU"}[variant], checks
    assert checks["attitude_picture"] != draws, checks
    assert checks["switches"]["count"] > 0, checks
    first = checks["switches"]["first"][0]
    assert (first["from"], first["to"]) == ("euler", "zenith"), checks
    assert checks["log"] == {"count": 1, "samples": 1921}, checks


def test_the_example_notebook_runs_top_to_bottom():
    nbclient = pytest.importorskip("nbclient")
    notebook = nbformat.read(REPO / "examples" / "notebook.ipynb", as_version=4)
    nbclient.NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
    printed = "".join(
        output.get("text", "")
        for cell in notebook.cells if cell.cell_type == "code"
        for output in cell.get("outputs", [])
    )
    # What the notebook teaches, as it ran: every digit of Euler angles lost at the vertical and
    # none of the zenith chart's, NaN rather than a zero from a matrix at the vertical, the loop's
    # four switches, and plain Euler angles ending far from the three-regime scheme.
    assert "θ =  90.0000°   digits lost: Euler 15.95   nadir   nan   zenith  0.00" in printed, printed
    assert "stereoflight ψ, θ, φ: [nan 90. nan] singular: True" in printed, printed
    for switch in ("euler → zenith", "zenith → euler", "euler → nadir", "nadir → euler"):
        assert switch in printed, printed
    errors = printed.split("end error: three-regime ")[1].split("\n")[0]
    three, plain = (float(part.split()[-1]) for part in errors.split(", plain Euler angles"))
    assert three < 1e-9 < 1e-4 < plain, errors
