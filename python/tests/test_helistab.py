"""The Python package against the command line, on the shipped examples: the same numbers, the same errors.

The CLI is the release build's `target/release/helistab` (or $HELISTAB_BIN); both come from one `cargo build`.
"""

import _thread
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import helistab

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("HELISTAB_BIN", str(ROOT / "target" / "release" / "helistab"))
HELI = ROOT / "scenarios" / "helicopters"


def cli(*args, cwd=ROOT):
    """Runs the CLI; its exit code, stdout and stderr."""
    p = subprocess.run([CLI, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_json(path):
    return json.loads(Path(path).read_text())


@pytest.fixture(scope="module")
def reference():
    return helistab.Helicopter.load(HELI / "reference.urdf", HELI / "reference.toml")


def test_helicopter_attributes_are_the_urdf_s(reference):
    assert reference.name == "reference"
    assert reference.mass_kg == 5000.0
    g = reference.geometry
    assert (g["FR"], g["LY"], g["CGX"], g["CGZ"]) == (5.0, 1.22, 4.0, 1.6)
    assert abs(g["CGY"]) < 1e-12
    assert set(reference.wheels) == {"N", "P", "S"}
    assert reference.inertia_cog_body_kg_m2.shape == (3, 3)
    assert reference.has_aero


def test_vectorised_ros_is_ros_cases_on_1000_random_states(tmp_path, reference):
    rng = np.random.default_rng(7)
    n = 1000
    f = np.column_stack(
        [rng.normal(0, 2.5, n), rng.normal(0, 2.5, n), -9.81 + rng.normal(0, 1.0, n)]
    )
    lift = ([0.0, 0.0, 9000.0], [4.0, 0.0, 3.5])
    drag = ([300.0, -1500.0, 0.0], [4.2, 0.0, 1.8])
    moment = [0.0, 0.0, 1200.0]
    got = helistab.ros(reference, f, mu=0.6, forces=[lift, drag], moments=[moment])
    cases = [
        {
            "id": i,
            "geometry": reference.geometry,
            "mass": reference.mass_kg,
            "mu": 0.6,
            "specific_force": list(map(float, f[i])),
            "forces": [{"force": lift[0], "point": lift[1]}, {"force": drag[0], "point": drag[1]}],
            "moments": [moment],
        }
        for i in range(n)
    ]
    file = tmp_path / "cases.json"
    file.write_text(json.dumps(cases))
    code, out, err = cli("ros", "--cases", file)
    assert code == 0, err
    results = json.loads(out)
    axes = ["NS", "NP", "PS"]
    # The same formulas; the tipping ROS by a different summation (the external loads summed once, TipEvaluator,
    # against ros_direct's moment sums), so they agree to rounding (~1e-15), not bit for bit: 1e-12 allows that.
    sliding_defined = 0
    for i, r in enumerate(results):
        assert r["error"] is None, r
        np.testing.assert_allclose(got["tip"][i], [r["ros_tip"][a] for a in axes], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got["reactions"][i], [r["reactions"][w] for w in "NPS"], rtol=1e-12)
        assert got["mms"][i] == pytest.approx(r["mms"], rel=1e-12)
        if r["ros_slide_exact"] is None:
            assert np.isnan(got["slide_exact"][i]) and np.isnan(got["slide_pivot"][i])
            continue
        sliding_defined += 1
        assert got["slide_pivot"][i] == pytest.approx(min(r["ros_slide_pivot"].values()), rel=1e-12, abs=1e-12)
        assert got["slide_translation"][i] == pytest.approx(r["ros_slide_translation"], rel=1e-12, abs=1e-12)
        assert got["slide_exact"][i] == pytest.approx(r["ros_slide_exact"]["ros"], rel=1e-12, abs=1e-12)
    # The states reach both sides: some with every wheel loaded (sliding defined), some tipping past ROS = 0.
    assert sliding_defined > 100
    assert (got["tip"] < 0).any() and (got["tip"] > 0).any()


def test_run_gives_the_cli_summary_and_its_time_series(tmp_path):
    scenario = ROOT / "scenarios" / "reference" / "tilt_ramp_tip.toml"
    code, _, err = cli("run", scenario, "--out", tmp_path / "cli", "--no-rrd")
    assert code == 0, err
    want = cli_json(tmp_path / "cli" / "summary.json")
    r = helistab.run(scenario, out=tmp_path / "py")
    assert r.recording is None and r.summary["steps"] == want["steps"]
    for key in ["analytic", "sim", "agreement", "outcome", "hms"]:
        assert r.summary[key] == want[key], key
    ts = r.timeseries
    assert len(ts["t_s"]) == want["steps"]
    # The ramp tips it: some tipping ROS of the rigid-body model goes below zero in the table.
    tip = [np.asarray(ts[f"ros_tip_{a}_rigid_body"]) for a in ("NS", "NP", "PS")]
    assert min(np.nanmin(t) for t in tip) < 0.0


def test_overrides_are_the_scenario_file_edited(tmp_path):
    scenario = ROOT / "scenarios" / "reference" / "tilt_ramp_tip.toml"
    text = scenario.read_text()
    assert "mu = 0.65" in text
    edited = scenario.parent / "_pytest_overridden.toml"
    edited.write_text(text.replace("mu = 0.65", "mu = 0.4", 1))
    try:
        code, _, err = cli("run", edited, "--out", tmp_path / "cli", "--no-rrd")
    finally:
        edited.unlink()
    assert code == 0, err
    want = cli_json(tmp_path / "cli" / "summary.json")
    r = helistab.run(scenario, overrides={"mu": 0.4, "duration_s": want["duration_s"]}, out=tmp_path / "py")
    assert r.summary["sim"] == want["sim"] and r.summary["analytic"] == want["analytic"]
    with pytest.raises(helistab.InputError, match="mu"):
        helistab.run(scenario, overrides={"mu": -1.0}, out=tmp_path / "bad")


def test_limits_is_the_cli_limits_json(tmp_path):
    file = ROOT / "scenarios" / "limits" / "s76_mpog.toml"
    code, _, err = cli("limits", file, "--out", tmp_path / "cli")
    assert code == 0, err
    want = cli_json(tmp_path / "cli" / "limits.json")
    got = helistab.limits(file, out=tmp_path / "py")
    assert got.pop("out_dir") == str(tmp_path / "py")
    for part in (want, got):
        part.pop("wall_s", None)
    assert got == want


def test_limits_from_a_dict_is_its_file_s(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT / "scenarios" / "limits")
    doc = {
        "helicopter": "../helicopters/s76.urdf",
        "helicopter_params": "../helicopters/s76.toml",
        "mu": 0.65,
        "rotors": {"state": "mpog"},
        "grid": {
            "rwd_deg": {"from": 0, "to": 90, "step": 30},
            "wind_m_s": {"from": 0, "to": 20, "step": 10},
            "theta_h_deg": {"from": 0, "to": 355, "step": 5},
            "a_z_g": 1.0,
            "mms_levels": [0.0, 0.1],
        },
    }
    # The same file written by hand next to the shipped ones (its paths relative to it).
    file = ROOT / "scenarios" / "limits" / "_pytest_s76_small.toml"
    file.write_text(
        'helicopter = "../helicopters/s76.urdf"\nhelicopter_params = "../helicopters/s76.toml"\nmu = 0.65\n'
        '[rotors]\nstate = "mpog"\n[grid]\nrwd_deg = { from = 0, to = 90, step = 30 }\n'
        "wind_m_s = { from = 0, to = 20, step = 10 }\ntheta_h_deg = { from = 0, to = 355, step = 5 }\n"
        "a_z_g = 1.0\nmms_levels = [0.0, 0.1]\n"
    )
    try:
        code, _, err = cli("limits", file, "--out", tmp_path / "cli")
    finally:
        file.unlink()
    assert code == 0, err
    want = cli_json(tmp_path / "cli" / "limits.json")
    got = helistab.limits(dict(doc, name="_pytest_s76_small"), out=tmp_path / "py")
    got.pop("out_dir")
    # Everything but where the file was (the dict's is written into the output folder) and the wall time.
    assert Path(got.pop("limits_file")).name == Path(want.pop("limits_file")).name
    for part in (want, got):
        part.pop("wall_s", None)
    assert got == want
    with pytest.raises(helistab.InputError, match="mu"):
        helistab.limits(dict(doc, mu=-1.0), out=tmp_path / "bad")


def test_sweep_points_and_report_are_the_cli_s(tmp_path):
    file = ROOT / "scenarios" / "sweeps" / "ci" / "generic_limit_check.toml"
    code, _, err = cli("sweep", file, "--out", tmp_path / "cli")
    assert code == 0, err
    want = cli_json(tmp_path / "cli" / "sweep.json")
    s = helistab.sweep(file, jobs=2, out=tmp_path / "py")
    for key in ["points", "counted", "confusion", "onset_probability", "limit_check"]:
        assert s.report[key] == want[key], key
    assert list(s.points["index"]) == list(range(want["points"]))


def test_trial_and_hms_are_the_cli_s(tmp_path):
    t = ROOT / "scenarios" / "trials" / "s76_synthetic" / "trial.toml"
    code, out, err = cli("trial", t, "--out", tmp_path / "cli_trial")
    assert code == 0, err
    got = helistab.trial(t, out=tmp_path / "py_trial")
    got.pop("out_dir")
    assert got == json.loads(out)
    h = ROOT / "scenarios" / "hms" / "hms.toml"
    code, out, err = cli("hms", h, "--out", tmp_path / "cli_hms")
    assert code == 0, err
    got = helistab.hms(h, out=tmp_path / "py_hms")
    table = got.pop("table")
    got.pop("out_dir")
    assert got == json.loads(out)
    assert len(table["t_s"]) > 1000


def test_bad_input_raises_with_the_cli_s_message(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (ROOT / "scenarios" / "reference" / "tilt_ramp_tip.toml").read_text()
    bad.write_text(text.replace("mu = 0.65", "mu = -0.2", 1).replace('"../', f'"{ROOT}/scenarios/'))
    code, _, err = cli("run", bad, "--out", tmp_path / "cli")
    assert code == 2
    with pytest.raises(helistab.InputError) as e:
        helistab.run(bad, out=tmp_path / "py")
    assert f"error: {e.value}" == err.strip()
    assert "bad.toml" in str(e.value) and "mu" in str(e.value)
    with pytest.raises(helistab.InputError):
        helistab.Helicopter.load(tmp_path / "missing.urdf")


def test_runs_release_the_gil_and_two_run_at_once(tmp_path):
    scenario = ROOT / "scenarios" / "reference" / "sea_state.toml"
    results = {}

    def one(k):
        results[k] = helistab.run(scenario, overrides={"duration_s": 60.0}, out=tmp_path / str(k))

    threads = [threading.Thread(target=one, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    # While both run, this thread keeps executing Python: the runs do not hold the GIL.
    ticks = 0
    while all(t.is_alive() for t in threads):
        ticks += 1
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert ticks > 10, ticks
    assert results[0].summary["sim"] == results[1].summary["sim"]


def test_ctrl_c_stops_a_run_after_its_outputs_are_written(tmp_path):
    scenario = ROOT / "scenarios" / "reference" / "sea_state.toml"
    # KeyboardInterrupt in the main thread, as Ctrl-C in a notebook raises it, half a second into the run.
    threading.Timer(0.5, _thread.interrupt_main).start()
    with pytest.raises(KeyboardInterrupt):
        helistab.run(scenario, out=tmp_path / "stopped")
    summary = cli_json(tmp_path / "stopped" / "summary.json")
    assert summary["completed"] is False
    assert 0 < summary["steps"] < 600 * 240
    # The next run is not stopped by the last one's request.
    r = helistab.run(scenario, overrides={"duration_s": 2.0}, out=tmp_path / "after")
    assert r.summary["completed"]


def test_the_readme_example_prints_the_summary_and_writes_the_plot(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    out = ROOT / "out" / "python" / "dynamic_roll"
    png = out / "ros.png"
    if png.exists():
        png.unlink()
    p = subprocess.run(
        [sys.executable, str(ROOT / "python" / "examples" / "dynamic_roll.py")],
        cwd=ROOT, capture_output=True, text=True, env=env,
    )
    assert p.returncode == 0, p.stderr
    summary = cli_json(out / "summary.json")
    assert f"{summary['steps']} steps" in p.stdout
    assert "tip_NP" in p.stdout
    assert png.stat().st_size > 10_000
