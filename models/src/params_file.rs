//! A type's parameters file (TOML): the force models and the undercarriage (oleos, tyres) of a type, which a URDF cannot say.
//!
//! The file says what a URDF cannot (section 5): its keys, units and limits are the table in
//! `docs/scenario-format.md` ("Parameters file").
//!
//! The force points come from the URDF's frames (`main_rotor_hub`, `centre_of_pressure`, `tail_rotor_hub`).

use crate::error::ModelError;
use crate::forces::fuselage_drag::FuselageDrag;
use crate::forces::lift_mpog::LiftMpog;
use crate::forces::rotor_controls::{RotorControls, RotorRotation};
use crate::forces::AeroModel;
use crate::helicopter::HelicopterModel;
use serde::Deserialize;
use std::path::Path;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ParamsFile {
    /// The type's D-value (overall length with the rotors turning, CAP 437), m: the default helideck size.
    d_value_m: Option<f64>,
    drag: DragFile,
    lift_mpog: LiftFile,
    rotor: RotorFile,
    oleo: Option<crate::oleo::PerWheel<crate::oleo::OleoFile>>,
    tyre: Option<crate::oleo::PerWheel<crate::oleo::TyreFile>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DragFile {
    a_side_m2: f64,
    rw_0: f64,
    rw_90: f64,
    r_x: Option<f64>,
    r_y: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LiftFile {
    l_u_n_per_m_s: f64,
    l_alpha_n_per_m_s_deg: f64,
    r0_n: f64,
    r1_n: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RotorFile {
    torque_n_m: f64,
    rotation: RotationFile,
    control_x_n: f64,
    control_y_n: f64,
    #[serde(default)]
    control_pedal_n: f64,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "snake_case")]
enum RotationFile {
    CounterClockwise,
    Clockwise,
}

/// Reads a parameters file and attaches the force models (and the oleos, if any) to `model` (whose URDF must have the three frames).
pub(crate) fn attach(path: &Path, model: &mut HelicopterModel) -> Result<(), ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        file: path.to_path_buf(),
        source,
    })?;
    let raw: ParamsFile = toml::from_str(&text).map_err(|e| ModelError::Toml {
        file: path.to_path_buf(),
        message: crate::toml_lines::describe(&text, &e),
    })?;
    let bad = |key: &str, msg: String| {
        ModelError::invalid(path, crate::toml_lines::located(&text, key), msg)
    };
    let non_negative = |key: &str, v: f64| {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(bad(key, format!("must be ≥ 0 (got {v})")))
        }
    };
    let finite = |key: &str, v: f64| {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(bad(key, format!("must be finite (got {v})")))
        }
    };
    if let Some(d) = raw.d_value_m {
        // A helicopter's overall length: from a few metres to the largest rotorcraft's 40.
        if !(d.is_finite() && (3.0..=60.0).contains(&d)) {
            return Err(bad("d_value_m", format!("must be in [3, 60] m (got {d})")));
        }
        model.d_value_m = Some(d);
    }
    let a_side = non_negative("drag.a_side_m2", raw.drag.a_side_m2)?;
    if a_side == 0.0 {
        return Err(bad("drag.a_side_m2", "must be > 0 (got 0)".into()));
    }
    let mut drag = FuselageDrag::new(
        a_side,
        non_negative("drag.rw_0", raw.drag.rw_0)?,
        non_negative("drag.rw_90", raw.drag.rw_90)?,
    );
    if let Some(r) = raw.drag.r_x {
        drag.r_x = non_negative("drag.r_x", r)?;
    }
    if let Some(r) = raw.drag.r_y {
        drag.r_y = non_negative("drag.r_y", r)?;
    }
    let l = &raw.lift_mpog;
    // Each constant checked at its own key, then their relation U_L = (R_1 − R_0)/L_U > 0 (Eq. 15) at R_1's: lift
    // grows with the wind below U_L (L_U > 0), so R_1 must exceed R_0.
    let l_u = finite("lift_mpog.l_u_n_per_m_s", l.l_u_n_per_m_s)?;
    let l_alpha = finite("lift_mpog.l_alpha_n_per_m_s_deg", l.l_alpha_n_per_m_s_deg)?;
    let r0 = finite("lift_mpog.r0_n", l.r0_n)?;
    let r1 = finite("lift_mpog.r1_n", l.r1_n)?;
    if l_u <= 0.0 {
        return Err(bad(
            "lift_mpog.l_u_n_per_m_s",
            format!("must be > 0: the lift grows with the wind below U_L (got {l_u})"),
        ));
    }
    if r1 <= r0 {
        return Err(bad(
            "lift_mpog.r1_n",
            format!("must exceed r0_n = {r0} N for U_L = (R_1 − R_0)/L_U > 0 (Eq. 15) (got {r1})"),
        ));
    }
    let lift = LiftMpog::new(l_u, l_alpha.to_degrees(), r0, r1).map_err(|m| bad("lift_mpog", m))?;
    let f = &model.frames;
    let missing = |name: &str| {
        ModelError::invalid(
            &model.source,
            format!("link \"{name}\""),
            format!("needed by the force models of {}", path.display()),
        )
    };
    let p_hub_body = f.p_hub_body.ok_or_else(|| missing("main_rotor_hub"))?;
    let n_mast_body = f.n_mast_body.ok_or_else(|| missing("main_rotor_hub"))?;
    let p_cop_body = f.p_cop_body.ok_or_else(|| missing("centre_of_pressure"))?;
    let p_tail_rotor_body = f
        .p_tail_rotor_body
        .ok_or_else(|| missing("tail_rotor_hub"))?;
    if (p_tail_rotor_body.x - p_hub_body.x).abs() < 1e-3 {
        return Err(ModelError::invalid(
            &model.source,
            "link \"tail_rotor_hub\"",
            "must not be level with the main-rotor hub along x (its side force needs a lever arm)",
        ));
    }
    let rotor = RotorControls {
        torque: non_negative("rotor.torque_n_m", raw.rotor.torque_n_m)?,
        rotation: match raw.rotor.rotation {
            RotationFile::CounterClockwise => RotorRotation::CounterClockwise,
            RotationFile::Clockwise => RotorRotation::Clockwise,
        },
        p_tail_rotor_body,
        p_mast_body: p_hub_body,
        k_x: finite("rotor.control_x_n", raw.rotor.control_x_n)?,
        k_y: finite("rotor.control_y_n", raw.rotor.control_y_n)?,
        k_pedal: finite("rotor.control_pedal_n", raw.rotor.control_pedal_n)?,
    };
    model.oleos = raw
        .oleo
        .as_ref()
        .map(|o| o.oleos(path, &text))
        .transpose()?;
    model.tyres = raw
        .tyre
        .as_ref()
        .map(|t| t.tyres(path, &text))
        .transpose()?;
    model.aero = Some(AeroModel {
        drag,
        lift,
        rotor,
        p_cop_body,
        p_hub_body,
        n_mast_body,
    });
    Ok(())
}
