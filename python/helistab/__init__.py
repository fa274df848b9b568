"""helistab from Python: the exact Reserve of Stability (ROS) statics, runs, sweeps, trials and the HMS.

Everything here calls the same Rust crates as the ``helistab`` command line (nothing is implemented twice) and
returns what its files hold: dicts for the JSON, NumPy arrays (or a pandas DataFrame when pandas is installed) for
the tables. Units are SI; vectors are in the frames ``docs/conventions.md`` names (the body frame: origin at the
nose wheel's contact point N, x aft, y starboard, z up). See ``docs/python.md``.

Bad input raises :class:`InputError` with the command line's message (file, line, key, value). A run that stops
early raises :class:`RunStopped` with the partial :class:`Run` attached. Long calls release the GIL (two threads run
two scenarios at once) and Ctrl-C stops them, as it stops the command line, after their outputs are written.
"""

from __future__ import annotations

import csv
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Dict, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _helistab
from ._helistab import InputError, RunStopped

__all__ = [
    "Helicopter",
    "InputError",
    "Run",
    "RunStopped",
    "Sweep",
    "hms",
    "limits",
    "ros",
    "run",
    "sweep",
    "trial",
]

PathLike = Union[str, "os.PathLike[str]"]


def _out_dir(out: Optional[PathLike], name: str) -> Path:
    """``out``, or a fresh temporary folder (kept: the outputs are the caller's)."""
    if out is not None:
        return Path(out)
    return Path(tempfile.mkdtemp(prefix=f"helistab-{name}-"))


def _table(path: Path):
    """A CSV as a pandas DataFrame when pandas is installed, else a dict of NumPy arrays (text columns stay text)."""
    try:
        import pandas as pd  # noqa: PLC0415

        return pd.read_csv(path)
    except ImportError:
        pass
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns: Dict[str, Any] = {}
    for k, name in enumerate(header):
        cells = [r[k] if k < len(r) else "" for r in body]
        try:
            columns[name] = np.array([float(c) if c != "" else np.nan for c in cells])
        except ValueError:
            columns[name] = np.array(cells, dtype=object)
    return columns


class Helicopter:
    """A helicopter type from its URDF and, optionally, its parameters file (aerodynamics, tyres, oleos).

    Attributes: ``name``, ``mass_kg``, ``p_cog_body_m``, ``inertia_cog_body_kg_m2`` (3 × 3, about the CoG),
    ``geometry`` (the paper's FR, LY, CGX, CGY, CGZ, m), ``wheels`` (per N, P, S: contact point and radius),
    ``has_aero``, ``has_tyres``, ``has_oleos``.
    """

    def __init__(self, urdf: PathLike, params: Optional[PathLike], info: Mapping[str, Any]):
        self.urdf = str(urdf)
        self.params = None if params is None else str(params)
        self.name: str = info["name"]
        self.mass_kg: float = info["mass_kg"]
        self.p_cog_body_m = np.array(info["p_cog_body_m"])
        self.inertia_cog_body_kg_m2 = np.array(info["inertia_cog_body_kg_m2"])
        self.geometry: Dict[str, float] = dict(info["geometry"])
        self.wheels: Dict[str, Dict[str, Any]] = dict(info["wheels"])
        self.has_aero: bool = info["has_aero"]
        self.has_tyres: bool = info["has_tyres"]
        self.has_oleos: bool = info["has_oleos"]

    @classmethod
    def load(cls, urdf: PathLike, params: Optional[PathLike] = None) -> "Helicopter":
        """Loads the type (raises :class:`InputError` on a bad file)."""
        p = None if params is None else os.fspath(params)
        return cls(urdf, params, _helistab.load_helicopter(os.fspath(urdf), p))

    def __repr__(self) -> str:
        return f"Helicopter({self.name!r}, {self.mass_kg} kg)"


def ros(
    heli: Helicopter,
    specific_force: Any,
    *,
    mu: float,
    forces: Iterable[Tuple[Sequence[float], Sequence[float]]] = (),
    moments: Iterable[Sequence[float]] = (),
    sliding: bool = True,
) -> Dict[str, np.ndarray]:
    """The ROS of many load states at once, as ``helistab ros --cases`` gives each.

    ``specific_force``: shape ``(n, 3)`` (or ``(3,)``), the specific force g − a in the body frame, m/s²
    (``docs/conventions.md``); ``mu``: the deck's friction coefficient; ``forces``: fixed (force, point) pairs, N and
    m, body frame (rotor lift, fuselage drag); ``moments``: fixed moments, N·m, body frame.

    Returns arrays: ``reactions`` (n, 3) N, P, S in N; ``mms`` (n,); ``tip`` (n, 3) the tipping ROS about N–S,
    N–P and P–S; with ``sliding``: ``slide_pivot`` (the least over the six pivot-and-sense cases),
    ``slide_translation`` and ``slide_exact`` (n,), NaN where sliding is undefined (a wheel unloaded).
    """
    f = np.ascontiguousarray(np.atleast_2d(np.asarray(specific_force, dtype=np.float64)))
    fs = [(tuple(map(float, a)), tuple(map(float, b))) for a, b in forces]
    ms = [tuple(map(float, m)) for m in moments]
    return _helistab.ros(heli.urdf, heli.params, f, float(mu), fs, ms, bool(sliding))


def _toml_document(doc: Mapping[str, Any]) -> str:
    """A limits file's dict as TOML: its top-level values, then a ``[table]`` per dict (a dict inside a table is an
    inline table, as ``{ from = 0, to = 355, step = 5 }``). A string naming a file relative to the working folder
    is made absolute, as the file would have been written there."""

    def value(v: Any) -> str:
        if isinstance(v, Mapping):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        if isinstance(v, str) and Path(v).exists():
            return json.dumps(str(Path(v).resolve()))
        if isinstance(v, (list, tuple)):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return _toml(v)

    lines = [f"{k} = {value(v)}" for k, v in doc.items() if not isinstance(v, Mapping)]
    for name, table in doc.items():
        if isinstance(table, Mapping):
            lines.append(f"\n[{name}]")
            lines.extend(f"{k} = {value(v)}" for k, v in table.items())
    return "\n".join(lines) + "\n"


def limits(file: Union[PathLike, Mapping[str, Any]], *, out: Optional[PathLike] = None) -> Dict[str, Any]:
    """``helistab limits FILE``: the content of ``limits.json`` (outputs written into ``out``, by default a
    temporary folder, its path in the result's ``"out_dir"``). ``file`` is a limits file, or its content as a dict
    (``docs/limits.md``): a table per dict, relative paths taken from the working folder."""
    d = _out_dir(out, "limits")
    if isinstance(file, Mapping):
        name = str(file.get("name", "limits"))
        written = d / f"{name}.toml"
        d.mkdir(parents=True, exist_ok=True)
        written.write_text(_toml_document({k: v for k, v in file.items() if k != "name"}))
        file = written
    result = json.loads(_helistab.limits(os.fspath(file), os.fspath(d)))
    result["out_dir"] = str(d)
    return result


class Run:
    """A finished (or stopped) run: ``summary`` (``summary.json`` as a dict), ``timeseries`` (``timeseries.csv``:
    a DataFrame with pandas, else a dict of arrays), ``out_dir`` and ``recording`` (the .rrd path, or None)."""

    def __init__(self, summary: Dict[str, Any], out_dir: Path, recording: Optional[Path]):
        self.summary = summary
        self.out_dir = out_dir
        self.recording = recording
        self._timeseries = None

    @property
    def timeseries(self):
        if self._timeseries is None:
            self._timeseries = _table(self.out_dir / "timeseries.csv")
        return self._timeseries

    def __repr__(self) -> str:
        return f"Run({self.summary.get('scenario')!r}, completed={self.summary.get('completed')})"


def _toml(v: Any) -> str:
    """A Python value as the TOML value a sweep would write."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, np.integer, np.floating)):
        return repr(float(v)) if isinstance(v, (float, np.floating)) else str(int(v))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    raise TypeError(f"no TOML value for {v!r}")


def run(
    scenario: PathLike,
    *,
    overrides: Optional[Mapping[str, Any]] = None,
    record: Union[bool, PathLike, None] = None,
    out: Optional[PathLike] = None,
) -> Run:
    """``helistab run SCENARIO``: one scenario end to end.

    ``overrides``: values set at the scenario's dotted keys before it is read, as a sweep sets them
    (``{"deck_motion.amplitude_deg": 30.0, "loading.cg_shift_body_m[2]": 0.05}``); ``record``: True writes
    ``recording.rrd`` into the output folder, a path writes it there, None or False writes none; ``out``: the output
    folder (default: a temporary one).
    """
    d = _out_dir(out, "run")
    rrd: Optional[Path]
    if record is True:
        rrd = d / "recording.rrd"
    elif record is None or record is False:
        rrd = None
    else:
        rrd = Path(record)
    pairs = [(k, _toml(v)) for k, v in (overrides or {}).items()]
    summary, failure = _helistab.run(
        os.fspath(scenario), pairs, os.fspath(d), None if rrd is None else os.fspath(rrd)
    )
    result = Run(json.loads(summary), d, rrd)
    if failure is not None:
        err = RunStopped(failure)
        err.run = result
        raise err
    return result


class Sweep:
    """A finished sweep: ``report`` (``sweep.json``), ``points`` (``points.csv``: a DataFrame with pandas, else a dict
    of arrays) and ``out_dir``."""

    def __init__(self, report: Dict[str, Any], out_dir: Path):
        self.report = report
        self.out_dir = out_dir
        self.points = _table(out_dir / "points.csv")


def sweep(file: PathLike, *, jobs: Optional[int] = None, out: Optional[PathLike] = None) -> Sweep:
    """``helistab sweep FILE --jobs JOBS``: every point run (``jobs`` threads, by default one per core)."""
    d = _out_dir(out, "sweep")
    n = jobs if jobs is not None else (os.cpu_count() or 1)
    report, remaining = _helistab.sweep(os.fspath(file), os.fspath(d), int(n))
    result = Sweep(json.loads(report), d)
    if remaining:
        err = RunStopped(f"the sweep stopped with {remaining} points not run; resume it with the CLI's --resume")
        err.run = result
        raise err
    return result


def trial(file: PathLike, *, out: Optional[PathLike] = None) -> Dict[str, Any]:
    """``helistab trial FILE``: its summary (``trial_summary.json``) as a dict, with ``"out_dir"``."""
    d = _out_dir(out, "trial")
    result = json.loads(_helistab.trial(os.fspath(file), os.fspath(d)))
    result["out_dir"] = str(d)
    return result


def hms(file: PathLike, *, out: Optional[PathLike] = None) -> Dict[str, Any]:
    """``helistab hms FILE``: ``hms_summary.json`` as a dict, and ``"table"``, ``hms.csv`` (MSI, WSI, SHR and the
    status light per update), with ``"out_dir"``."""
    d = _out_dir(out, "hms")
    result = json.loads(_helistab.hms(os.fspath(file), os.fspath(d)))
    result["table"] = _table(d / "hms.csv")
    result["out_dir"] = str(d)
    return result
