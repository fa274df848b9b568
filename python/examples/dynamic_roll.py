"""The dynamic roll from Python, as a notebook would: run it, read its summary, plot its ROS.

    python python/examples/dynamic_roll.py      # from the repository's root; writes out/python/dynamic_roll/
"""

import matplotlib

matplotlib.use("Agg")  # a file, not a window; in a notebook leave this out
import matplotlib.pyplot as plt

import helistab

run = helistab.run("scenarios/reference/dynamic_roll.toml", out="out/python/dynamic_roll")
s = run.summary
print(f"{s['scenario']}: {s['steps']} steps, completed {s['completed']}, outcome {s['outcome']['kind']}")
for m in s["agreement"]["modes"]:
    onset = "—" if m["sim_onset_t"] is None else f"{m['sim_onset_t']:.3f} s"
    print(f"  {m['model']:>10} {m['mode']:<12} sim onset {onset:>9}  max|ΔROS| {m['ros_max_abs_diff']:.1e}")

ts = run.timeseries
fig, ax = plt.subplots(figsize=(9, 4.5))
for mode in ["tip_NS", "tip_NP", "tip_PS", "slide_exact"]:
    (line,) = ax.plot(ts["t_s"], ts[f"ros_{mode}_rigid_body"], label=f"{mode}, rigid-body model")
    ax.plot(ts["t_s"], ts[f"ros_{mode}_sim"], "--", color=line.get_color(), label=f"{mode}, simulation")
ax.axhline(0.0, color="black", linewidth=0.8)
# Once the helicopter is over, the simulation's ROS (read from its wheel loads) means nothing: keep the scale of
# the approach to the onset.
ax.set_ylim(-1.0, 2.5)
ax.set_xlabel("t, s")
ax.set_ylabel("ROS")
ax.set_title("dynamic_roll: the quasi-static ROS and the simulation's")
ax.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig(run.out_dir / "ros.png", dpi=120)
print(f"plot in {run.out_dir / 'ros.png'}")
