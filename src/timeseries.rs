//! `timeseries.csv`: one row per step (columns documented in `docs/outputs.md`). Numbers are written in their shortest
//! form that reads back to the same f64 (ryu): exact, and fast enough that writing costs little next to the run.

use crate::error::HarnessError;
use crate::io::AtomicFile;
use crate::modes::Mode;
use crate::runner::Sample;
use helistab_analytic::Fidelity;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

/// The header, in column order.
pub fn header() -> String {
    let mut s = String::from(
        "step,t_s,t_mid_s,deck_roll_deg,deck_pitch_deg,deck_yaw_deg,deck_x_m,deck_y_m,deck_z_m,mms,a_z_m_s2,wind_speed_m_s,wind_beta_deg,lift_n",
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
    s.push_str(",hms_msi,hms_wsi_pct,hms_shr_m_s,hms_landing_status");
    s
}

/// timeseries.csv being written while the run goes on, a row per step, under a temporary name until
/// [`TimeseriesWriter::finish`] renames it into place.
pub struct TimeseriesWriter {
    file: AtomicFile,
    out: std::io::BufWriter<std::fs::File>,
    line: String,
    buf: ryu::Buffer,
}

impl TimeseriesWriter {
    /// The file with its header written.
    pub fn create(path: &Path) -> Result<Self, HarnessError> {
        let file = AtomicFile::new(path)?;
        let tmp = std::fs::File::create(file.tmp_path()).map_err(|e| error(&file, e))?;
        let mut w = TimeseriesWriter {
            out: std::io::BufWriter::new(tmp),
            file,
            line: header(),
            buf: ryu::Buffer::new(),
        };
        w.line.push('\n');
        w.out
            .write_all(w.line.as_bytes())
            .map_err(|e| error(&w.file, e))?;
        Ok(w)
    }

    /// Appends the row of step `smp`.
    pub fn row(&mut self, smp: &Sample) -> Result<(), HarnessError> {
        self.line.clear();
        let a = &smp.analytic;
        let _ = write!(self.line, "{}", smp.sim.step);
        self.num(smp.sim.t);
        self.num(smp.sim.t_mid);
        self.num(a.attitude.roll.to_degrees());
        self.num(a.attitude.pitch.to_degrees());
        self.num(a.attitude.yaw.to_degrees());
        for x in a.p_o_world.iter() {
            self.num(*x);
        }
        self.num(a.severity.mms);
        self.num(a.severity.a_z);
        // Empty without force models: there is no air at the helicopter to speak of.
        self.opt(smp.air.map(|w| w.speed));
        self.opt(smp.air.map(|w| w.beta.to_degrees()));
        self.opt(smp.air.map(|w| w.lift));
        for ros in [
            &a.ros[Fidelity::PointMass as usize],
            &a.ros[Fidelity::RigidBody as usize],
            &smp.ros_sim,
        ] {
            for mode in Mode::ALL {
                // An undefined ROS (sliding after a wheel unloaded) is an empty field.
                self.opt(ros.get(mode));
            }
        }
        for w in &smp.sim.wheels {
            self.num(w.normal);
            self.num(w.friction_deck.x);
            self.num(w.friction_deck.y);
            self.num(w.gap);
            self.num(w.slip_deck.norm());
        }
        // The deck's HMS display at its latest update: empty while a window is not valid.
        let h = smp.hms;
        self.opt(h.and_then(|h| h.msi));
        self.opt(h.and_then(|h| h.wsi_pct));
        self.opt(h.and_then(|h| h.shr_m_s));
        self.line.push(',');
        self.line
            .push_str(h.map_or("off", |h| h.landing_status.name()));
        self.line.push('\n');
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| error(&self.file, e))
    }

    /// Flushes the rows and renames the file into place.
    pub fn finish(mut self) -> Result<(), HarnessError> {
        self.out.flush().map_err(|e| error(&self.file, e))?;
        drop(self.out);
        self.file.commit()
    }

    fn num(&mut self, v: f64) {
        self.line.push(',');
        // The runner stops at a non-finite number (runner::non_finite_output): every number written is finite.
        self.line.push_str(self.buf.format(v));
    }

    fn opt(&mut self, v: Option<f64>) {
        match v {
            Some(v) => self.num(v),
            None => self.line.push(','),
        }
    }
}

fn error(file: &AtomicFile, e: std::io::Error) -> HarnessError {
    HarnessError::Write {
        file: file.target().to_path_buf(),
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// The deck-pose columns are the scenario's own motion at each row's `t_mid_s`: with the vessel's centre of
    /// motion at O, O moves by (−surge, sway, heave) in the world frame (x aft), and the angles are the harmonics'.
    #[test]
    fn the_deck_pose_columns_are_the_scenarios_motion_at_t_mid() {
        let dir = tempfile::tempdir().unwrap();
        let urdf =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/helicopters/reference.urdf");
        let file = dir.path().join("pose.toml");
        std::fs::write(
            &file,
            format!(
                "helicopter = {urdf:?}\nmu = 0.65\nduration_s = 0.1\n[deck_motion]\nkind = \"vessel\"\n\
                 centre_deck_m = [0.0, 0.0, 0.0]\nsurge = [{{ amplitude = 0.3, period_s = 7.0 }}]\n\
                 sway = [{{ amplitude = 0.2, period_s = 9.0, phase_deg = 30.0 }}]\n\
                 heave = [{{ amplitude = 0.5, period_s = 6.0 }}]\nroll = [{{ amplitude = 1.0, period_s = 8.0 }}]\n\
                 pitch = [{{ amplitude = 0.5, period_s = 10.0 }}]\nyaw = [{{ amplitude = 2.0, period_s = 11.0 }}]\n"
            ),
        )
        .unwrap();
        let scenario = crate::scenario::load(&file).unwrap();
        let model = scenario.helicopter().unwrap();
        let (run, samples) = crate::runner::run(&scenario, &model);
        assert!(run.failure.is_none());
        let csv_path = dir.path().join("timeseries.csv");
        let mut csv = TimeseriesWriter::create(&csv_path).unwrap();
        samples.iter().for_each(|s| csv.row(s).unwrap());
        csv.finish().unwrap();
        let text = std::fs::read_to_string(&csv_path).unwrap();
        let mut lines = text.lines();
        let names: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = |name: &str| names.iter().position(|n| *n == name).unwrap();
        let harmonic = |amplitude: f64, period: f64, phase_deg: f64, t: f64| {
            amplitude * (TAU * t / period + phase_deg.to_radians()).sin()
        };
        let mut rows = 0;
        for line in lines {
            let v: Vec<f64> = line
                .split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect();
            let t = v[col("t_mid_s")];
            let expect = [
                ("deck_x_m", -harmonic(0.3, 7.0, 0.0, t)),
                ("deck_y_m", harmonic(0.2, 9.0, 30.0, t)),
                ("deck_z_m", harmonic(0.5, 6.0, 0.0, t)),
                ("deck_roll_deg", harmonic(1.0, 8.0, 0.0, t)),
                ("deck_pitch_deg", harmonic(0.5, 10.0, 0.0, t)),
                ("deck_yaw_deg", harmonic(2.0, 11.0, 0.0, t)),
            ];
            // 1e-9 (m, degrees): the CSV's numbers read back exactly (ryu), and the angles come back from the
            // deck's quaternion through DeckAttitude, a round trip good to ~1e-15 rad; a wrong column, time
            // (t_s instead of t_mid_s, half a 1/240 s step later: ≥ 2e-4 here) or sign is off by far more.
            for (name, e) in expect {
                let got = v[col(name)];
                assert!(
                    (got - e).abs() < 1e-9,
                    "{name} at t = {t}: {got} against {e}"
                );
            }
            rows += 1;
        }
        assert_eq!(rows, samples.len());
        assert!(rows >= 20, "{rows} rows");
    }
}
