//! `timeseries.csv`: one row per step (columns documented in the README).

use crate::error::HarnessError;
use crate::modes::Mode;
use crate::runner::Run;
use crate::summary::write_atomic;
use helistab_analytic::Fidelity;
use std::fmt::Write;
use std::path::Path;

pub fn write_csv(run: &Run, path: &Path) -> Result<(), HarnessError> {
    let mut s = String::with_capacity(run.samples.len() * 400);
    s.push_str("step,t_s,t_mid_s,deck_roll_deg,deck_pitch_deg,mms,a_z_m_s2");
    for fid in ["point_mass", "rigid_body", "sim"] {
        for mode in Mode::ALL {
            let _ = write!(s, ",ros_{}_{}", mode.name(), fid);
        }
    }
    for w in ["N", "P", "S"] {
        let _ = write!(
            s,
            ",normal_{w}_n,friction_x_{w}_n,friction_y_{w}_n,gap_{w}_m,slip_{w}_m"
        );
    }
    s.push('\n');
    for smp in &run.samples {
        let a = &smp.analytic;
        let _ = write!(
            s,
            "{},{:.6},{:.6},{:.6},{:.6},{:.9},{:.9}",
            smp.sim.step,
            smp.sim.t,
            smp.sim.t_mid,
            a.attitude.roll.to_degrees(),
            a.attitude.pitch.to_degrees(),
            a.severity.mms,
            a.severity.a_z
        );
        for ros in [
            &a.ros[Fidelity::PointMass as usize],
            &a.ros[Fidelity::RigidBody as usize],
            &smp.ros_sim,
        ] {
            for mode in Mode::ALL {
                // An undefined ROS (sliding after a wheel unloaded) is an empty field.
                match ros.get(mode) {
                    Some(v) => {
                        let _ = write!(s, ",{v:.9}");
                    }
                    None => s.push(','),
                }
            }
        }
        for w in &smp.sim.wheels {
            let _ = write!(
                s,
                ",{:.4},{:.4},{:.4},{:.6e},{:.6e}",
                w.normal,
                w.friction_deck.x,
                w.friction_deck.y,
                w.gap,
                w.slip_deck.norm()
            );
        }
        s.push('\n');
    }
    write_atomic(path, s.as_bytes())
}
