//! One load case of `helistab ros --cases`: its schema, its evaluation by the analytic model, and its result (the
//! schema of both is in `docs/commands.md`). Frame: the helicopter body frame (origin N, x aft, y starboard, z up).

use helistab_analytic::{
    f_grav, normal_reactions, orientation_factor, ros_direct, ros_slide_exact, ros_slide_pivot,
    ros_slide_translation, ros_terms, Centre, Geometry, LoadState, MotionSeverity, PointForce,
    TipAxis, Wheel, YawSense,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use serde_json::Value;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct GeometryJson {
    FR: f64,
    LY: f64,
    CGX: f64,
    CGY: f64,
    CGZ: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ForceJson {
    #[serde(default)]
    #[allow(dead_code)]
    label: Option<String>,
    force: [f64; 3],
    point: [f64; 3],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseJson {
    #[serde(default)]
    id: Value,
    geometry: GeometryJson,
    mass: f64,
    mu: f64,
    specific_force: [f64; 3],
    #[serde(default)]
    forces: Vec<ForceJson>,
    #[serde(default)]
    moments: Vec<[f64; 3]>,
}

/// A case's result: its id, and either why it could not be evaluated or everything evaluated.
#[derive(Debug, Serialize)]
pub struct CaseResult {
    pub id: Value,
    pub error: Option<String>,
    /// Where in the case's text it failed to parse: (line, column), from 1.
    #[serde(skip)]
    pub position: Option<(usize, usize)>,
    #[serde(flatten)]
    evaluated: Option<Evaluated>,
}

#[derive(Debug, Serialize)]
struct Evaluated {
    reactions: PerWheel<f64>,
    mms: f64,
    a_h: f64,
    a_z: f64,
    theta_h: f64,
    orientation_factor: PerAxis<f64>,
    f_grav: PerAxis<f64>,
    ros_tip: PerAxis<f64>,
    ros_tip_terms: PerAxis<Terms>,
    slide_error: Option<String>,
    ros_slide_pivot: Option<Pivots>,
    ros_slide_translation: Option<f64>,
    ros_slide_exact: Option<Exact>,
}

#[derive(Debug, Serialize)]
#[allow(non_snake_case)]
struct PerWheel<T> {
    N: T,
    P: T,
    S: T,
}

#[derive(Debug, Serialize)]
#[allow(non_snake_case)]
struct PerAxis<T> {
    NS: T,
    NP: T,
    PS: T,
}

#[derive(Debug, Serialize)]
struct Terms {
    motion: f64,
    forces: Vec<f64>,
    moments: Vec<f64>,
}

/// The pivot modes, "+" for rotation about +z (the tail swinging to starboard).
#[derive(Debug, Serialize)]
struct Pivots {
    #[serde(rename = "N+")]
    n_pos: f64,
    #[serde(rename = "N-")]
    n_neg: f64,
    #[serde(rename = "P+")]
    p_pos: f64,
    #[serde(rename = "P-")]
    p_neg: f64,
    #[serde(rename = "S+")]
    s_pos: f64,
    #[serde(rename = "S-")]
    s_neg: f64,
}

#[derive(Debug, Serialize)]
struct Exact {
    ros: f64,
    u_star: f64,
    centre: Centred,
    friction: PerWheel<[f64; 2]>,
    equilibrium_residual: f64,
    duality_gap: f64,
}

#[derive(Debug, Serialize)]
struct Centred {
    kind: &'static str,
    wheel: Option<&'static str>,
    point: Option<[f64; 2]>,
}

/// The heaviest case evaluated, kg (a hundred times the heaviest helicopter): beyond it m·g overflows long before
/// anything physical is meant. The other inputs are only required finite: the statics are homogeneous, and
/// `limits` re-evaluates its roots at very large MMS.
const MAX_MASS_KG: f64 = 1e6;

/// Case `index` (from 0) of a file, given as its JSON text: its result, or `{"id", "error"}`.
pub fn evaluate_case(index: usize, case: &str) -> CaseResult {
    let parsed = serde_json::from_str::<CaseJson>(case);
    // A case that does not parse is read again, loosely, for its id.
    let id = match &parsed {
        Ok(c) => c.id.clone(),
        Err(_) => serde_json::from_str::<Value>(case)
            .ok()
            .and_then(|v| v.get("id").cloned())
            .unwrap_or(Value::Null),
    };
    let position = parsed.as_ref().err().map(|e| (e.line(), e.column()));
    match parsed.map_err(without_position).and_then(|c| evaluate(&c)) {
        Ok(evaluated) => CaseResult {
            id,
            error: None,
            position,
            evaluated: Some(evaluated),
        },
        Err(e) => CaseResult {
            id,
            error: Some(format!("case {index}: {e}")),
            position,
            evaluated: None,
        },
    }
}

/// serde_json's message without its position, which is in the case's own text (the caller knows where the case
/// is in its file).
pub(crate) fn without_position(e: serde_json::Error) -> String {
    let text = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    text.strip_suffix(&suffix).unwrap_or(&text).to_string()
}

/// `v`, if it is finite: no result holds a NaN (which JSON would write as null).
fn finite(name: impl std::fmt::Display, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} is not finite ({v}): inputs too large"))
    }
}

fn check_inputs(c: &CaseJson) -> Result<(), String> {
    if !(c.mass.is_finite() && c.mass > 0.0 && c.mass <= MAX_MASS_KG) {
        return Err(format!(
            "mass must be in (0, {MAX_MASS_KG:e}] kg (got {})",
            c.mass
        ));
    }
    if !(c.mu.is_finite() && c.mu >= 0.0) {
        return Err(format!("mu must be finite and ≥ 0 (got {})", c.mu));
    }
    // Named only when one is not finite: this runs for every case.
    let input = |name: std::fmt::Arguments, v: f64| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(format!("{name} must be finite (got {v})"))
        }
    };
    for (k, v) in c.specific_force.iter().enumerate() {
        input(format_args!("specific_force[{k}]"), *v)?;
    }
    for (i, f) in c.forces.iter().enumerate() {
        for k in 0..3 {
            input(format_args!("forces[{i}].force[{k}]"), f.force[k])?;
            input(format_args!("forces[{i}].point[{k}]"), f.point[k])?;
        }
    }
    for (i, m) in c.moments.iter().enumerate() {
        for (k, v) in m.iter().enumerate() {
            input(format_args!("moments[{i}][{k}]"), *v)?;
        }
    }
    Ok(())
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// `f` of each tipping axis, in the order N–S, N–P, P–S.
fn per_axis<T>(mut f: impl FnMut(TipAxis) -> Result<T, String>) -> Result<PerAxis<T>, String> {
    Ok(PerAxis {
        NS: f(TipAxis::NS)?,
        NP: f(TipAxis::NP)?,
        PS: f(TipAxis::PS)?,
    })
}

fn per_wheel<T>(mut f: impl FnMut(Wheel) -> Result<T, String>) -> Result<PerWheel<T>, String> {
    Ok(PerWheel {
        N: f(Wheel::N)?,
        P: f(Wheel::P)?,
        S: f(Wheel::S)?,
    })
}

fn evaluate(c: &CaseJson) -> Result<Evaluated, String> {
    check_inputs(c)?;
    let g = &c.geometry;
    let geometry = Geometry::tricycle(g.FR, g.LY, g.CGX, g.CGY, g.CGZ)
        .map_err(|e| format!("geometry: {e}"))?;
    let forces: Vec<PointForce> = c
        .forces
        .iter()
        .map(|f| PointForce {
            force_body: v3(f.force),
            p_body: v3(f.point),
        })
        .collect();
    let moments: Vec<Vector3<f64>> = c.moments.iter().map(|m| v3(*m)).collect();
    let load = LoadState {
        mass: c.mass,
        f_specific_body: v3(c.specific_force),
        forces: &forces,
        moments_body: &moments,
    };
    let reactions = normal_reactions(&geometry, &load).map_err(|e| e.to_string())?;
    let reactions = per_wheel(|w| {
        finite(
            format_args!("the reaction at {}", w.name()),
            reactions.get(w),
        )
    })?;
    let sev = MotionSeverity::from_specific_force(&load.f_specific_body);
    let ros_tip = per_axis(|axis| {
        let ros = ros_direct(&geometry, &load, axis).map_err(|e| e.to_string())?;
        finite(format_args!("ros_tip {}", axis.name()), ros)
    })?;
    let ros_tip_terms = per_axis(|axis| {
        let mut f_terms = vec![0.0; forces.len()];
        let mut m_terms = vec![0.0; moments.len()];
        let t = ros_terms(&geometry, &load, axis, &mut f_terms, &mut m_terms)
            .map_err(|e| e.to_string())?;
        let name = || format!("ros_tip_terms {}", axis.name());
        if let Some(v) = f_terms.iter().chain(&m_terms).find(|v| !v.is_finite()) {
            finite(name(), *v)?;
        }
        Ok(Terms {
            motion: finite(format_args!("ros_tip_terms {}", axis.name()), t.motion)?,
            forces: f_terms,
            moments: m_terms,
        })
    })?;
    let mut out = Evaluated {
        reactions,
        mms: finite("mms", sev.mms)?,
        a_h: finite("a_h", sev.a_h)?,
        a_z: finite("a_z", sev.a_z)?,
        theta_h: finite("theta_h", sev.theta_h)?,
        orientation_factor: per_axis(|axis| {
            finite(
                "orientation_factor",
                orientation_factor(&geometry, axis, sev.theta_h),
            )
        })?,
        f_grav: per_axis(|axis| finite("f_grav", f_grav(&geometry, axis)))?,
        ros_tip,
        ros_tip_terms,
        slide_error: None,
        ros_slide_pivot: None,
        ros_slide_translation: None,
        ros_slide_exact: None,
    };
    // Sliding is undefined once a wheel is unloaded: reported as a value, the tipping results still stand.
    match sliding(&geometry, &load, c.mu) {
        Ok((pivots, translation, exact)) => {
            out.ros_slide_pivot = Some(pivots);
            out.ros_slide_translation = Some(translation);
            out.ros_slide_exact = Some(exact);
        }
        Err(e) => out.slide_error = Some(e),
    }
    Ok(out)
}

fn sliding(geometry: &Geometry, load: &LoadState, mu: f64) -> Result<(Pivots, f64, Exact), String> {
    let p = ros_slide_pivot(geometry, load, mu).map_err(|e| e.to_string())?;
    let pivot = |w: Wheel, s: YawSense| finite("ros_slide_pivot", p.get(w, s));
    let [pos, neg] = YawSense::ALL;
    let pivots = Pivots {
        n_pos: pivot(Wheel::N, pos)?,
        n_neg: pivot(Wheel::N, neg)?,
        p_pos: pivot(Wheel::P, pos)?,
        p_neg: pivot(Wheel::P, neg)?,
        s_pos: pivot(Wheel::S, pos)?,
        s_neg: pivot(Wheel::S, neg)?,
    };
    let translation = ros_slide_translation(geometry, load, mu).map_err(|e| e.to_string())?;
    let exact = ros_slide_exact(geometry, load, mu).map_err(|e| e.to_string())?;
    let centre = match exact.centre {
        Centre::Wheel(w) => {
            let p = geometry.p_wheel_body(w);
            Centred {
                kind: "wheel",
                wheel: Some(w.name()),
                point: Some([p.x, p.y]),
            }
        }
        Centre::Interior(p) => Centred {
            kind: "interior",
            wheel: None,
            point: Some([
                finite("the exact centre", p.x)?,
                finite("the exact centre", p.y)?,
            ]),
        },
        Centre::Translation => Centred {
            kind: "translation",
            wheel: None,
            point: None,
        },
    };
    let friction = per_wheel(|w| {
        let f = exact.friction_body[w.index()];
        Ok([
            finite("the exact friction", f.x)?,
            finite("the exact friction", f.y)?,
        ])
    })?;
    let exact = Exact {
        ros: finite("ros_slide_exact", exact.ros)?,
        u_star: finite("u_star", exact.u_star)?,
        centre,
        friction,
        equilibrium_residual: finite("equilibrium_residual", exact.equilibrium_residual)?,
        duality_gap: finite("duality_gap", exact.duality_gap)?,
    };
    Ok((pivots, finite("ros_slide_translation", translation)?, exact))
}
