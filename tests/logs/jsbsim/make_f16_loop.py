"""Flies JSBSim's F-16 through a loop and lets JSBSim write its own CSV output.

    pip install jsbsim==1.3.3 && python3 make_f16_loop.py

writes f16-loop.csv beside this script: JSBSim's `<output type="CSV">` with its <rates> and
<position> groups (P Q R, ψ θ φ, the local quaternion, altitude) and two properties, at 50 Hz,
from trimmed level flight at 10 000 ft and 450 kt: full back stick (the F-16's g-limited pitch
command) through the loop, then stick neutral.
"""

import os
import jsbsim

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "f16-loop.csv")
DIRECTIVE = os.path.join(HERE, "f16-loop-output.xml")

with open(DIRECTIVE, "w") as f:
    f.write(f"""<?xml version="1.0"?>
<output name="{OUT}" type="CSV" rate="50">
  <rates> ON </rates>
  <position> ON </position>
  <property> velocities/vt-fps </property>
  <property> aero/alpha-deg </property>
</output>
""")

fdm = jsbsim.FGFDMExec(None)
fdm.set_debug_level(0)
fdm.load_model("f16")
fdm.set_output_directive(DIRECTIVE)
fdm["ic/h-sl-ft"] = 10000
fdm["ic/vc-kts"] = 450
fdm["ic/psi-true-deg"] = 30
fdm["ic/gamma-deg"] = 0
fdm.run_ic()
fdm["propulsion/set-running"] = -1
fdm["fcs/throttle-cmd-norm"] = 1.0
fdm.do_trim(1)
highest = -90.0
while fdm.get_sim_time() < 32.0:
    t = fdm.get_sim_time()
    fdm["fcs/elevator-cmd-norm"] = -0.6 if 2.0 < t < 26.0 else 0.0
    fdm.run()
    highest = max(highest, fdm["attitude/theta-deg"])
os.remove(DIRECTIVE)
print(f"wrote {OUT}; highest pitch {highest:.4f} deg")
