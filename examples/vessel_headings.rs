//! Writes the shipped FPSO-like response table at other wave headings, `scenarios/vessels/fpso_like_rao_<χ>.csv`,
//! from `fpso_like_rao.csv` (bow-quartering seas, taken as χ = 150°, 180° being head seas). Long-wave scaling of
//! each motion with the heading, as illustrative as the table itself: roll, sway ∝ |sin χ| (the wave slope across
//! the hull), pitch, surge ∝ |cos χ| (along it), yaw ∝ |sin 2χ|, heave unchanged; phases unchanged.
//!
//!     cargo run --release --example vessel_headings

use std::fmt::Write as _;
use std::path::Path;

/// The shipped table's wave heading, degrees (180 = head seas).
const TABLE_HEADING_DEG: f64 = 150.0;
/// The headings written.
const HEADINGS_DEG: [f64; 2] = [165.0, 120.0];

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/vessels");
    let text = std::fs::read_to_string(dir.join("fpso_like_rao.csv")).expect("the shipped table");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().expect("a header");
    let columns: Vec<&str> = header.split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse().expect("a number"))
                .collect()
        })
        .collect();
    for chi in HEADINGS_DEG {
        let ratio =
            |f: fn(f64) -> f64| f(chi.to_radians()).abs() / f(TABLE_HEADING_DEG.to_radians()).abs();
        let factor = |column: &str| match column {
            "roll_amp" | "sway_amp" => ratio(f64::sin),
            "pitch_amp" | "surge_amp" => ratio(f64::cos),
            "yaw_amp" => ratio(|x| (2.0 * x).sin()),
            _ => 1.0,
        };
        let mut out = format!(
            "# ILLUSTRATIVE response table of the FPSO-like vessel of fpso_like_rao.csv at a wave heading of {chi}°\n\
             # (180° = head seas; that table is taken as 150°), written by examples/vessel_headings.rs: long-wave\n\
             # scaling of its amplitudes, roll and sway by |sin χ|, pitch and surge by |cos χ|, yaw by |sin 2χ|, heave\n\
             # and the phases unchanged. Not any real vessel's data.\n{header}\n"
        );
        for row in &rows {
            let cells: Vec<String> = row
                .iter()
                .zip(&columns)
                .map(|(v, c)| format!("{:.4}", v * factor(c)))
                .collect();
            writeln!(out, "{}", cells.join(",")).expect("a string takes it");
        }
        let file = dir.join(format!("fpso_like_rao_{chi:.0}.csv"));
        std::fs::write(&file, out).expect("the vessels folder is writable");
        println!("wrote {}", file.display());
    }
}
