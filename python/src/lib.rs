//! `helistab._helistab`: the Rust side of the Python package (`python/helistab/__init__.py` is its API). Every
//! function here calls the helistab crates as the CLI does; results cross as NumPy arrays (the ROS of many load
//! states) or as the JSON the CLI writes. Bad input raises `InputError` with the CLI's message; a long job runs with
//! the GIL released, in a thread the caller's Ctrl-C can stop.

use helistab::HarnessError;
use helistab_analytic::{
    normal_reactions_unchecked, ros_slide_exact, ros_slide_pivot, ros_slide_translation, Geometry,
    LoadState, PointForce, TipAxis, TipEvaluator, Wheel, YawSense,
};
use helistab_models::HelicopterModel;
use nalgebra::Vector3;
use numpy::{IntoPyArray, PyReadonlyArray2};
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::time::Duration;

create_exception!(
    _helistab,
    InputError,
    PyException,
    "Bad input: the file, line, key and value, as the CLI says it (its exit code 2)."
);
create_exception!(
    _helistab,
    RunStopped,
    PyException,
    "A run that stopped early; its outputs hold what was computed."
);

fn input_error(e: HarnessError) -> PyErr {
    InputError::new_err(e.to_string())
}

/// Runs `job` on its own thread with the GIL released; the caller's Ctrl-C (KeyboardInterrupt) asks it to stop as
/// the CLI's does, waits for it to write what it computed, and is raised.
fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    job: impl FnOnce() -> T + Send + 'static,
) -> PyResult<T> {
    py.detach(|| {
        let handle = std::thread::spawn(job);
        loop {
            if handle.is_finished() {
                return handle.join().map_err(|_| {
                    PyRuntimeError::new_err("helistab panicked: a bug, please report it")
                });
            }
            std::thread::sleep(Duration::from_millis(20));
            if let Err(e) = Python::attach(|py| py.check_signals()) {
                helistab::request_stop();
                let _ = handle.join();
                helistab::clear_stop();
                return Err(e);
            }
        }
    })
}

fn load_model(urdf: &str, params: Option<&str>) -> PyResult<HelicopterModel> {
    let params = params.map(PathBuf::from);
    HelicopterModel::load(&PathBuf::from(urdf), params.as_deref())
        .map_err(|e| input_error(HarnessError::from(e)))
}

/// The type: name, mass, CoG, inertia, wheels and the paper's geometry (FR, LY, CGX, CGY, CGZ), body frame.
#[pyfunction]
#[pyo3(signature = (urdf, params=None))]
fn load_helicopter<'py>(
    py: Python<'py>,
    urdf: &str,
    params: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let m = load_model(urdf, params)?;
    let g = m.geometry();
    let d = PyDict::new(py);
    d.set_item("name", &m.name)?;
    d.set_item("mass_kg", m.mass)?;
    let cog = g.p_cog_body();
    d.set_item("p_cog_body_m", [cog.x, cog.y, cog.z])?;
    let i = m.inertia_cog_body;
    let rows: Vec<[f64; 3]> = (0..3).map(|r| [i[(r, 0)], i[(r, 1)], i[(r, 2)]]).collect();
    d.set_item("inertia_cog_body_kg_m2", rows)?;
    let geometry = PyDict::new(py);
    for (k, v) in [
        ("FR", g.fr()),
        ("LY", g.ly()),
        ("CGX", cog.x),
        ("CGY", cog.y),
        ("CGZ", cog.z),
    ] {
        geometry.set_item(k, v)?;
    }
    d.set_item("geometry", geometry)?;
    let wheels = PyDict::new(py);
    for w in &m.wheels {
        let p = w.p_contact_body;
        let wd = PyDict::new(py);
        wd.set_item("p_contact_body_m", [p.x, p.y, p.z])?;
        wd.set_item("radius_m", w.radius)?;
        wheels.set_item(w.wheel.name(), wd)?;
    }
    d.set_item("wheels", wheels)?;
    d.set_item("has_aero", m.aero.is_some())?;
    d.set_item("has_tyres", m.tyres.is_some())?;
    d.set_item("has_oleos", m.oleos.is_some())?;
    Ok(d)
}

/// Per load state, what `ros --cases` gives: NaN where a value does not exist (sliding once a wheel is unloaded).
struct RosColumns {
    reactions: Vec<f64>,
    mms: Vec<f64>,
    tip: Vec<f64>,
    slide_pivot: Vec<f64>,
    slide_translation: Vec<f64>,
    slide_exact: Vec<f64>,
}

fn ros_rows(
    geometry: &Geometry,
    mass: f64,
    f_body: &[[f64; 3]],
    mu: f64,
    forces: &[PointForce],
    moments: &[Vector3<f64>],
    sliding: bool,
) -> RosColumns {
    let n = f_body.len();
    let mut c = RosColumns {
        reactions: Vec::with_capacity(3 * n),
        mms: Vec::with_capacity(n),
        tip: Vec::with_capacity(3 * n),
        slide_pivot: Vec::with_capacity(n),
        slide_translation: Vec::with_capacity(n),
        slide_exact: Vec::with_capacity(n),
    };
    // The external loads summed once: each state's tipping ROS is then three dot products (Eq. 1).
    let tip = TipEvaluator::new(geometry, mass, forces, moments);
    for f in f_body {
        let load = LoadState {
            mass,
            f_specific_body: Vector3::from(*f),
            forces,
            moments_body: moments,
        };
        // The state is valid once its normal load is positive: the inputs were checked finite by the caller.
        let a_z = -f[2];
        if a_z > 0.0 {
            let r = normal_reactions_unchecked(geometry, &load);
            c.reactions.extend(Wheel::ALL.map(|w| r.get(w)));
        } else {
            c.reactions.extend([f64::NAN; 3]);
        }
        // MotionSeverity's MMS, without the direction it also computes.
        c.mms.push(f[0].hypot(f[1]) / a_z);
        match tip.ros(&load.f_specific_body) {
            Ok(r) => c.tip.extend(TipAxis::ALL.map(|a| r.get(a))),
            Err(_) => c.tip.extend([f64::NAN; 3]),
        }
        if !sliding {
            continue;
        }
        let pivot = ros_slide_pivot(geometry, &load, mu).map(|p| {
            Wheel::ALL
                .into_iter()
                .flat_map(|w| YawSense::ALL.map(|s| p.get(w, s)))
                .fold(f64::INFINITY, f64::min)
        });
        c.slide_pivot.push(pivot.unwrap_or(f64::NAN));
        c.slide_translation
            .push(ros_slide_translation(geometry, &load, mu).unwrap_or(f64::NAN));
        c.slide_exact.push(
            ros_slide_exact(geometry, &load, mu)
                .map(|e| e.ros)
                .unwrap_or(f64::NAN),
        );
    }
    c
}

/// The ROS of `specific_force` (n × 3, body frame, m/s²) for the type `urdf`, with fixed `forces` ((force, point)
/// pairs, N and m) and `moments` (N·m), body frame.
#[pyfunction]
#[pyo3(signature = (urdf, params, specific_force, mu, forces, moments, sliding))]
#[allow(clippy::too_many_arguments)] // the Python function's keywords, one each
fn ros<'py>(
    py: Python<'py>,
    urdf: &str,
    params: Option<&str>,
    specific_force: PyReadonlyArray2<'py, f64>,
    mu: f64,
    forces: Vec<([f64; 3], [f64; 3])>,
    moments: Vec<[f64; 3]>,
    sliding: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let m = load_model(urdf, params)?;
    let view = specific_force.as_array();
    if view.ncols() != 3 {
        return Err(PyValueError::new_err(format!(
            "specific_force must have shape (n, 3) (got {:?})",
            view.shape()
        )));
    }
    if !(mu.is_finite() && mu >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "mu must be finite and ≥ 0 (got {mu})"
        )));
    }
    let f: Vec<[f64; 3]> = view
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], r[2]])
        .collect();
    if let Some(bad) = f.iter().position(|r| r.iter().any(|v| !v.is_finite())) {
        return Err(PyValueError::new_err(format!(
            "specific_force[{bad}] is not finite: {:?}",
            f[bad]
        )));
    }
    let finite = |v: &[f64; 3]| v.iter().all(|x| x.is_finite());
    if let Some(i) = forces.iter().position(|(f, p)| !(finite(f) && finite(p))) {
        return Err(PyValueError::new_err(format!(
            "forces[{i}] is not finite: {:?}",
            forces[i]
        )));
    }
    if let Some(i) = moments.iter().position(|m| !finite(m)) {
        return Err(PyValueError::new_err(format!(
            "moments[{i}] is not finite: {:?}",
            moments[i]
        )));
    }
    let forces: Vec<PointForce> = forces
        .into_iter()
        .map(|(force, point)| PointForce {
            force_body: Vector3::from(force),
            p_body: Vector3::from(point),
        })
        .collect();
    let moments: Vec<Vector3<f64>> = moments.into_iter().map(Vector3::from).collect();
    let geometry = m.geometry().clone();
    let mass = m.mass;
    let c = py.detach(|| ros_rows(&geometry, mass, &f, mu, &forces, &moments, sliding));
    let n = f.len();
    let d = PyDict::new(py);
    let shaped = |v: Vec<f64>, cols: usize| {
        numpy::ndarray::Array2::from_shape_vec((n, cols), v).expect("n rows of cols")
    };
    d.set_item("reactions", shaped(c.reactions, 3).into_pyarray(py))?;
    d.set_item("mms", c.mms.into_pyarray(py))?;
    d.set_item("tip", shaped(c.tip, 3).into_pyarray(py))?;
    if sliding {
        d.set_item("slide_pivot", c.slide_pivot.into_pyarray(py))?;
        d.set_item("slide_translation", c.slide_translation.into_pyarray(py))?;
        d.set_item("slide_exact", c.slide_exact.into_pyarray(py))?;
    }
    Ok(d)
}

/// `helistab limits FILE --out OUT`: the limits.json text.
#[pyfunction]
fn limits(py: Python<'_>, file: PathBuf, out: PathBuf) -> PyResult<String> {
    interruptible(py, move || -> Result<String, HarnessError> {
        use helistab::limits::{self, output, plots, Parts};
        let spec = limits::file::load(&file)?;
        let result = limits::compute(&spec, Parts::ALL);
        let json = output::to_json(&spec, &result);
        output::write_json(&out.join("limits.json"), &json)?;
        output::write_csv(&out.join("limits.csv"), &result)?;
        plots::write_all(&out.join("plots"), &spec, &result)?;
        Ok(serde_json::to_string(&json).expect("limits.json serialises"))
    })?
    .map_err(input_error)
}

/// `helistab run FILE --out OUT [--rrd RRD | --no-rrd]` with `overrides` ((dotted key, TOML value) pairs, as a
/// sweep's): the summary's JSON, and the failure's message when the run stopped early.
#[pyfunction]
#[pyo3(signature = (file, overrides, out, rrd))]
fn run(
    py: Python<'_>,
    file: PathBuf,
    overrides: Vec<(String, String)>,
    out: PathBuf,
    rrd: Option<PathBuf>,
) -> PyResult<(String, Option<String>)> {
    interruptible(py, move || -> Result<_, HarnessError> {
        let scenario = helistab::sweep::points::scenario_with(&file, &overrides)?;
        let model = scenario.helicopter()?;
        let outcome = helistab::pipeline::run_loaded(&scenario, &model, out, rrd.as_deref())?;
        let summary = serde_json::to_string(&outcome.summary).expect("the summary serialises");
        Ok((summary, outcome.failure.map(|e| e.to_string())))
    })?
    .map_err(input_error)
}

/// `helistab sweep FILE --out OUT --jobs JOBS`: sweep.json's text, and the points the sweep did not finish.
#[pyfunction]
fn sweep(py: Python<'_>, file: PathBuf, out: PathBuf, jobs: usize) -> PyResult<(String, usize)> {
    interruptible(py, move || -> Result<_, HarnessError> {
        let s = helistab::sweep::load(&file)?;
        let outcome = helistab::sweep::run(
            &s,
            &helistab::sweep::SweepOptions {
                out,
                jobs,
                shard: None,
                resume: false,
            },
        )?;
        let report = serde_json::to_string(&outcome.report).expect("the report serialises");
        Ok((report, outcome.remaining))
    })?
    .map_err(input_error)
}

/// `helistab trial FILE --out OUT`: its summary's JSON.
#[pyfunction]
fn trial(py: Python<'_>, file: PathBuf, out: PathBuf) -> PyResult<String> {
    interruptible(py, move || -> Result<_, HarnessError> {
        let summary = helistab::trial::command::run_trial(&file, Some(out))?;
        Ok(serde_json::to_string(&summary).expect("the summary serialises"))
    })?
    .map_err(input_error)
}

/// `helistab hms FILE --out OUT`: hms_summary.json's text.
#[pyfunction]
fn hms(py: Python<'_>, file: PathBuf, out: PathBuf) -> PyResult<String> {
    interruptible(py, move || -> Result<_, HarnessError> {
        let opts = helistab::hms::command::HmsOptions {
            out: Some(out),
            follow: false,
            connect: None,
        };
        let summary = helistab::hms::command::run_hms(&file, opts)?;
        Ok(serde_json::to_string(&summary).expect("the summary serialises"))
    })?
    .map_err(input_error)
}

#[pymodule]
fn _helistab(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("InputError", m.py().get_type::<InputError>())?;
    m.add("RunStopped", m.py().get_type::<RunStopped>())?;
    m.add_function(wrap_pyfunction!(load_helicopter, m)?)?;
    m.add_function(wrap_pyfunction!(ros, m)?)?;
    m.add_function(wrap_pyfunction!(limits, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(trial, m)?)?;
    m.add_function(wrap_pyfunction!(hms, m)?)?;
    Ok(())
}
