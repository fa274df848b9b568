//! `timeseries.csv`: one row per step (columns documented in the README). Numbers are written in their shortest
//! form that reads back to the same f64 (ryu): exact, and fast enough that writing costs little next to the run.

use crate::error::HarnessError;
use crate::modes::Mode;
use crate::runner::Run;
use crate::summary::write_atomic_with;
use helistab_analytic::Fidelity;
use std::fmt::Write;
use std::path::Path;

/// The header, in column order.
pub fn header() -> String {
    let mut s = String::from(
        "step,t_s,t_mid_s,deck_roll_deg,deck_pitch_deg,mms,a_z_m_s2,wind_speed_m_s,wind_beta_deg,lift_n",
    );
    for fid in ["point_mass", "rigid_body", "sim"] {
        for mode in Mode::ALL {
            s.push_str(&format!(",ros_{}_{}", mode.name(), fid));
        }
    }
    for w in ["N", "P", "S"] {
        s.push_str(&format!(
            ",normal_{w}_n,friction_x_{w}_n,friction_y_{w}_n,gap_{w}_m,slip_{w}_m"
        ));
    }
    s
}

struct Row<'a> {
    out: &'a mut String,
    buf: ryu::Buffer,
}

impl Row<'_> {
    fn num(&mut self, v: f64) {
        self.out.push(',');
        if v.is_finite() {
            self.out.push_str(self.buf.format_finite(v));
        }
    }
    fn opt(&mut self, v: Option<f64>) {
        match v {
            Some(v) => self.num(v),
            None => self.out.push(','),
        }
    }
}

pub fn write_csv(run: &Run, path: &Path) -> Result<(), HarnessError> {
    write_atomic_with(path, |out| {
        let mut line = header();
        line.push('\n');
        out.write_all(line.as_bytes())?;
        let mut row = Row {
            out: &mut line,
            buf: ryu::Buffer::new(),
        };
        for smp in &run.samples {
            row.out.clear();
            let a = &smp.analytic;
            let _ = write!(row.out, "{}", smp.sim.step);
            row.num(smp.sim.t);
            row.num(smp.sim.t_mid);
            row.num(a.attitude.roll.to_degrees());
            row.num(a.attitude.pitch.to_degrees());
            row.num(a.severity.mms);
            row.num(a.severity.a_z);
            row.opt(smp.air.map(|w| w.speed));
            row.opt(smp.air.map(|w| w.beta.to_degrees()));
            row.opt(smp.air.map(|w| w.lift));
            for ros in [
                &a.ros[Fidelity::PointMass as usize],
                &a.ros[Fidelity::RigidBody as usize],
                &smp.ros_sim,
            ] {
                for mode in Mode::ALL {
                    // An undefined ROS (sliding after a wheel unloaded) is an empty field.
                    row.opt(ros.get(mode));
                }
            }
            for w in &smp.sim.wheels {
                row.num(w.normal);
                row.num(w.friction_deck.x);
                row.num(w.friction_deck.y);
                row.num(w.gap);
                row.num(w.slip_deck.norm());
            }
            row.out.push('\n');
            out.write_all(row.out.as_bytes())?;
        }
        Ok(())
    })
}
