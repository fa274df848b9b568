"""The reference speed beside helistab's: MuJoCo's bare mj_step loop on the same scene, and helistab's whole run.

The scene: the reference type (mass, inertia and wheel spheres from its URDF, through `import helistab`) standing on
a deck hinged about a roll axis `--pivot-depth-m` below it and driven kinematically (its angle and rate set before
every step) in a harmonic roll; μ 0.65, 1 ms step, elliptic friction cones, impratio 100. Nothing else: no model
of the ROS, no comparison, no output. Then `helistab run` of the same 60 s roll at its default settings, without a
recording, and the ratio of their real-time factors (docs/performance.md, "Beside MuJoCo").

    pip install mujoco==4.0.0 ./python        # into the venv of docs/python.md
    python tools/mujoco_bare_step.py          # from the repository's root, after cargo build --release
"""

import argparse
import math
import subprocess
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np

import helistab

ROOT = Path(__file__).resolve().parents[1]


def scene(heli: helistab.Helicopter, mu: float, pivot_depth_m: float) -> str:
    """MJCF in helistab's body frame (x aft, y starboard, z up), the deck's surface at z = 0, N above the origin."""
    cog = heli.p_cog_body_m
    inertia = heli.inertia_cog_body_kg_m2
    full = " ".join(f"{v:.9g}" for v in [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]])
    wheels = []
    for name, w in heli.wheels.items():
        p = np.asarray(w["p_contact_body_m"]) - cog
        r = w["radius_m"]
        wheels.append(
            f'<geom name="{name}" type="sphere" size="{r}" pos="{p[0]} {p[1]} {p[2] + r}" '
            f'friction="{mu} 0.005 0.0001" mass="0"/>'
        )
    return f"""
<mujoco model="reference_on_a_hinged_deck">
  <option timestep="0.001" cone="elliptic" impratio="100" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="deck" pos="0 0 {-pivot_depth_m}">
      <joint name="roll" type="hinge" axis="-1 0 0" pos="0 0 0"/>
      <geom type="box" size="20 20 0.05" pos="0 0 {pivot_depth_m - 0.05}" mass="1e6" friction="{mu} 0.005 0.0001"/>
    </body>
    <body name="helicopter" pos="{cog[0]} {cog[1]} {cog[2]}">
      <freejoint/>
      <inertial pos="0 0 0" mass="{heli.mass_kg}" fullinertia="{full}"/>
      {''.join(wheels)}
    </body>
  </worldbody>
</mujoco>"""


def main() -> None:
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--duration-s", type=float, default=60.0)
    a.add_argument("--amplitude-deg", type=float, default=8.0)
    a.add_argument("--period-s", type=float, default=8.0)
    a.add_argument("--pivot-depth-m", type=float, default=10.0)
    a.add_argument("--helistab", default=str(ROOT / "target" / "release" / "helistab"))
    args = a.parse_args()

    heli = helistab.Helicopter.load(ROOT / "scenarios" / "helicopters" / "reference.urdf")
    model = mujoco.MjModel.from_xml_string(scene(heli, 0.65, args.pivot_depth_m))
    data = mujoco.MjData(model)
    amp, w = math.radians(args.amplitude_deg), 2.0 * math.pi / args.period_s
    steps = round(args.duration_s / model.opt.timestep)
    # Settle on the level deck first (not timed), as helistab starts in equilibrium.
    for _ in range(500):
        mujoco.mj_step(model, data)
    data.time = 0.0
    start = time.perf_counter()
    for _ in range(steps):
        t = data.time
        data.qpos[0] = amp * math.sin(w * t)
        data.qvel[0] = amp * w * math.cos(w * t)
        mujoco.mj_step(model, data)
    mj_wall = time.perf_counter() - start
    mj_rtf = args.duration_s / mj_wall
    # The timing means something only if the helicopter stood: its CoG still about its height above the deck.
    deck = data.body("deck")
    cog_deck = deck.xmat.reshape(3, 3).T @ (data.body("helicopter").xpos - deck.xpos)
    height = cog_deck[2] - args.pivot_depth_m
    if abs(height - heli.p_cog_body_m[2]) > 0.05:
        raise SystemExit(f"the helicopter did not stand on the MuJoCo deck (CoG {height:.3f} m above it)")
    print(f"MuJoCo {mujoco.__version__}: {steps} steps of 1 ms in {mj_wall:.3f} s, {mj_rtf:.0f}x real time")

    with tempfile.TemporaryDirectory() as tmp:
        text = (
            f'helicopter = "{ROOT}/scenarios/helicopters/reference.urdf"\nmu = 0.65\n'
            f"duration_s = {args.duration_s}\n[deck_motion]\nkind = \"harmonic\"\naxis = \"roll\"\n"
            f"amplitude_deg = {args.amplitude_deg}\nperiod_s = {args.period_s}\n"
            f"pivot_deck_m = [0.0, 0.0, {-args.pivot_depth_m}]\n"
        )
        file = Path(tmp) / "harmonic_roll_60s.toml"
        file.write_text(text)
        start = time.perf_counter()
        p = subprocess.run(
            [args.helistab, "run", str(file), "--no-rrd", "--out", str(Path(tmp) / "out")],
            capture_output=True, text=True,
        )
        hs_wall = time.perf_counter() - start
    if p.returncode != 0:
        raise SystemExit(p.stderr)
    hs_rtf = args.duration_s / hs_wall
    print(f"helistab run (default settings, whole run, no recording): {hs_wall:.3f} s, {hs_rtf:.0f}x real time")
    print(f"ratio helistab / MuJoCo bare step: {hs_rtf / mj_rtf:.2f}")


if __name__ == "__main__":
    main()
