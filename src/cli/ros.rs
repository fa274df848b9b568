//! `helistab ros --cases FILE.json`: evaluate many load states with the analytic model, print JSON.
//!
//! Input: a JSON array of cases; output: a JSON array of results in the same order. A bad case gives a result
//! with an `"error"` string and the others still evaluate; only an unreadable file (or one that is not a JSON
//! array) is an error of the command. Frame: the helicopter body frame (origin N, x aft, y starboard, z up). The
//! schema is in `docs/commands.md`.

use crate::error::HarnessError;
use helistab_analytic::normal_reactions;
use helistab_analytic::ros_slide_translation;
use helistab_analytic::TipAxis;
use helistab_analytic::{f_grav, orientation_factor};
use helistab_analytic::{ros_direct, ros_terms};
use helistab_analytic::{ros_slide_exact, Centre};
use helistab_analytic::{ros_slide_pivot, YawSense};
use helistab_analytic::{Geometry, LoadState, MotionSeverity, PointForce, Wheel};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use serde_json::{json, Map, Value};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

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

#[derive(Debug, Serialize)]
struct Centred {
    kind: &'static str,
    wheel: Option<&'static str>,
    point: Option<[f64; 2]>,
}

#[derive(clap::Args)]
pub struct Args {
    /// Cases file (JSON); `-` reads stdin.
    #[arg(long)]
    cases: PathBuf,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    super::print_json(&evaluate_file(&args.cases)?)
}

/// Reads the cases from `path` (`-` for stdin) and returns the results as a JSON array.
pub fn evaluate_file(path: &Path) -> Result<Value, HarnessError> {
    let text = if path == Path::new("-") {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut std::io::stdin(), &mut bytes).map_err(|source| {
            HarnessError::Read {
                file: path.to_path_buf(),
                source,
            }
        })?;
        crate::io::text_of(path, bytes)?
    } else {
        crate::io::read_text(path)?
    };
    let cases: Vec<Value> = serde_json::from_str(&text).map_err(|e| HarnessError::Scenario {
        file: path.to_path_buf(),
        message: format!(
            "line {}, column {}: not a JSON array of cases: {e}",
            e.line(),
            e.column()
        ),
    })?;
    Ok(Value::Array(
        cases
            .iter()
            .enumerate()
            .map(|(i, c)| evaluate_case(i, c))
            .collect(),
    ))
}

/// One case: its result, or `{"id", "error"}`.
pub fn evaluate_case(index: usize, case: &Value) -> Value {
    let id = case.get("id").cloned().unwrap_or(Value::Null);
    match serde_json::from_value::<CaseJson>(case.clone())
        .map_err(|e| e.to_string())
        .and_then(|c| evaluate(&c))
    {
        Ok(v) => v,
        Err(e) => json!({"id": id, "error": format!("case {index}: {e}")}),
    }
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// The heaviest case evaluated, kg (a hundred times the heaviest helicopter): beyond it m·g overflows long before
/// anything physical is meant. The other inputs are only required finite: the statics are homogeneous, and
/// `limits` re-evaluates its roots at very large MMS.
const MAX_MASS_KG: f64 = 1e6;

fn finite(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} must be finite (got {v})"))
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
    for (k, v) in c.specific_force.iter().enumerate() {
        finite(&format!("specific_force[{k}]"), *v)?;
    }
    for (i, f) in c.forces.iter().enumerate() {
        for k in 0..3 {
            finite(&format!("forces[{i}].force[{k}]"), f.force[k])?;
            finite(&format!("forces[{i}].point[{k}]"), f.point[k])?;
        }
    }
    for (i, m) in c.moments.iter().enumerate() {
        for (k, v) in m.iter().enumerate() {
            finite(&format!("moments[{i}][{k}]"), *v)?;
        }
    }
    Ok(())
}

fn evaluate(c: &CaseJson) -> Result<Value, String> {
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
    for w in Wheel::ALL {
        finite(
            &format!("the reaction at {} (inputs too large)", w.name()),
            reactions.get(w),
        )?;
    }
    let sev = MotionSeverity::from_specific_force(&load.f_specific_body);

    let mut ros_tip = Map::new();
    let mut terms = Map::new();
    let mut o_f = Map::new();
    let mut fg = Map::new();
    for axis in TipAxis::ALL {
        ros_tip.insert(
            axis.name().into(),
            json!(ros_direct(&geometry, &load, axis).map_err(|e| e.to_string())?),
        );
        let mut f_terms = vec![0.0; forces.len()];
        let mut m_terms = vec![0.0; moments.len()];
        let t = ros_terms(&geometry, &load, axis, &mut f_terms, &mut m_terms)
            .map_err(|e| e.to_string())?;
        terms.insert(
            axis.name().into(),
            json!({"motion": t.motion, "forces": f_terms, "moments": m_terms}),
        );
        o_f.insert(
            axis.name().into(),
            json!(orientation_factor(&geometry, axis, sev.theta_h)),
        );
        fg.insert(axis.name().into(), json!(f_grav(&geometry, axis)));
    }
    let mut out = json!({
        "id": c.id,
        "error": null,
        "reactions": {"N": reactions.get(Wheel::N), "P": reactions.get(Wheel::P), "S": reactions.get(Wheel::S)},
        "mms": sev.mms, "a_h": sev.a_h, "a_z": sev.a_z, "theta_h": sev.theta_h,
        "orientation_factor": o_f, "f_grav": fg,
        "ros_tip": ros_tip,
        "ros_tip_terms": terms,
        "slide_error": null,
    });
    // Sliding is undefined once a wheel is unloaded: reported as a value, the tipping results still stand.
    let sliding = (|| -> Result<Value, String> {
        let pivots = ros_slide_pivot(&geometry, &load, c.mu).map_err(|e| e.to_string())?;
        let mut pivot_map = Map::new();
        for w in Wheel::ALL {
            for s in YawSense::ALL {
                pivot_map.insert(
                    format!("{}{}", w.name(), s.symbol()),
                    json!(pivots.get(w, s)),
                );
            }
        }
        let trans = ros_slide_translation(&geometry, &load, c.mu).map_err(|e| e.to_string())?;
        let exact = ros_slide_exact(&geometry, &load, c.mu).map_err(|e| e.to_string())?;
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
                point: Some([p.x, p.y]),
            },
            Centre::Translation => Centred {
                kind: "translation",
                wheel: None,
                point: None,
            },
        };
        let fr = |w: Wheel| {
            [
                exact.friction_body[w.index()].x,
                exact.friction_body[w.index()].y,
            ]
        };
        Ok(json!({
            "ros_slide_pivot": pivot_map,
            "ros_slide_translation": trans,
            "ros_slide_exact": {
                "ros": exact.ros, "u_star": exact.u_star, "centre": centre,
                "friction": {"N": fr(Wheel::N), "P": fr(Wheel::P), "S": fr(Wheel::S)},
                "equilibrium_residual": exact.equilibrium_residual, "duality_gap": exact.duality_gap,
            },
        }))
    })();
    let obj = out.as_object_mut().expect("an object");
    match sliding {
        Ok(Value::Object(s)) => obj.extend(s),
        Ok(_) => unreachable!(),
        Err(e) => {
            obj.insert("slide_error".into(), json!(e));
            for k in [
                "ros_slide_pivot",
                "ros_slide_translation",
                "ros_slide_exact",
            ] {
                obj.insert(k.into(), Value::Null);
            }
        }
    }
    Ok(out)
}
