//! The analysed trial as time series on the loads' clock: what `trial.csv`, the SVG plots and the recording show.

use super::analysis::TrialSample;
use std::io::Write;

/// The tipping axes in the order of the ROS series.
pub const AXES: [&str; 3] = ["NS", "NP", "PS"];

/// One analysed trial. ROS and FLAT series are 1 s moving averages; loads, FZT, FGZ and LIFT are per sample.
pub struct TrialSeries<'a> {
    pub name: String,
    /// The fitted mass (or the type's), kg: FGZ_mod = m·a_z.
    pub mass_kg: f64,
    pub samples: &'a [TrialSample],
    /// ROS_exp and ROS_mod per axis ([`AXES`]).
    pub ros_exp: &'a [Vec<f64>],
    pub ros_mod: &'a [Vec<f64>],
    /// FLAT_exp and FLAT_mod, N (> 0 to starboard).
    pub flat_exp: &'a [f64],
    pub flat_mod: &'a [f64],
}

impl TrialSeries<'_> {
    pub fn t(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.t).collect()
    }

    /// The lateral residual FLAT_exp − FLAT_mod, N.
    pub fn flat_residual(&self) -> Vec<f64> {
        self.flat_exp
            .iter()
            .zip(self.flat_mod)
            .map(|(e, m)| e - m)
            .collect()
    }

    /// FZT_exp = Σ F_R, N.
    pub fn fzt_exp(&self) -> Vec<f64> {
        self.samples.iter().map(TrialSample::total_load).collect()
    }

    /// FGZ_mod = m·a_z, N.
    pub fn fgz_mod(&self) -> Vec<f64> {
        self.samples.iter().map(|s| self.mass_kg * s.a_z).collect()
    }

    /// LIFT_exp = FGZ_mod − FZT_exp over MPOG, NaN elsewhere, N.
    pub fn lift_exp(&self) -> Vec<f64> {
        self.samples
            .iter()
            .map(|s| {
                if s.mpog {
                    s.lift(self.mass_kg)
                } else {
                    f64::NAN
                }
            })
            .collect()
    }

    /// Streams `trial.csv` to `out`: LIFT_exp is empty outside MPOG.
    pub fn write_csv(&self, out: &mut dyn Write) -> std::io::Result<()> {
        out.write_all(
            b"t_s,fzt_exp_n,fgz_mod_n,lift_exp_n,ros_exp_NS,ros_exp_NP,ros_exp_PS,ros_mod_NS,ros_mod_NP,ros_mod_PS,flat_exp_n,flat_mod_n,mpog\n",
        )?;
        let (fzt, fgz, lift) = (self.fzt_exp(), self.fgz_mod(), self.lift_exp());
        for (j, s) in self.samples.iter().enumerate() {
            write!(out, "{},{},{},", s.t, fzt[j], fgz[j])?;
            if lift[j].is_finite() {
                write!(out, "{}", lift[j])?;
            }
            for k in 0..3 {
                write!(out, ",{}", self.ros_exp[k][j])?;
            }
            for k in 0..3 {
                write!(out, ",{}", self.ros_mod[k][j])?;
            }
            writeln!(
                out,
                ",{},{},{}",
                self.flat_exp[j],
                self.flat_mod[j],
                u8::from(s.mpog)
            )?;
        }
        Ok(())
    }
}
