//! The bad-input corpus: one scenario per error class under `tests/bad_input/` (CSV and parameter files it refers
//! to under `tests/bad_input/data/`). Each file's first line is `# expect: a | b | …`; `helistab run` on it must
//! exit 2 with one line on stderr that names the file it is about and contains every expected piece, and write
//! nothing. The pieces name the line of the offending key wherever it is written in a file (a missing key: the
//! table that lacks it; a CSV cell: its row and column).

use crate::util::repo;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

fn corpus() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_input");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_bad_input_class_exits_2_with_a_message_naming_file_key_and_value() {
    let files = corpus();
    assert!(files.len() >= 20, "the corpus has {} files", files.len());
    let mut failures = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let expect: Vec<&str> = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect:"))
            .expect("first line `# expect: …`")
            .split('|')
            .map(str::trim)
            .collect();
        let out = tempfile::tempdir().unwrap();
        let o = crate::util::helistab(&[
            OsString::from("run"),
            OsString::from(file),
            OsString::from("--out"),
            OsString::from(out.path().join("o")),
        ]);
        let stderr = o.stderr.clone();
        let name = file.file_name().unwrap().to_string_lossy();
        let mut problems = Vec::new();
        if Some(o.code) != Some(2) {
            problems.push(format!("exit code {:?}", Some(o.code)));
        }
        if stderr.lines().count() != 1 {
            problems.push("not one line".to_string());
        }
        // The message names the file it is about: the scenario, or the CSV / parameters / URDF file at fault.
        let names_a_file = stderr.contains(&*name)
            || expect
                .iter()
                .any(|e| e.ends_with(".csv") || e.ends_with(".toml") || e.ends_with(".urdf"));
        if !names_a_file {
            problems.push("does not name the file".to_string());
        }
        for e in &expect {
            if !stderr.contains(e) {
                problems.push(format!("lacks {e:?}"));
            }
        }
        if out.path().join("o").exists() {
            problems.push("wrote outputs".to_string());
        }
        if !problems.is_empty() {
            failures.push(format!(
                "{name}: {} — stderr: {}",
                problems.join(", "),
                stderr.trim()
            ));
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

/// Deck angles, their rates and a vessel's displacements are bounded to what a deck can do (90°, 90°/s, 100 m):
/// a roll amplitude of 1e6° used to run and blow up at step 1, a tilt rate of 1e9°/s at the end of the hold.
#[test]
fn deck_motions_beyond_what_a_deck_can_do_are_refused_at_their_keys() {
    for (file, from, to, key) in [
        (
            "reference/dynamic_roll",
            "amplitude_deg = 25.0",
            "amplitude_deg = 1e6",
            "deck_motion.amplitude_deg",
        ),
        (
            "reference/tilt_ramp_tip",
            "rate_deg_s = 0.5",
            "rate_deg_s = 1e9",
            "deck_motion.rate_deg_s",
        ),
        (
            "reference/heave_sway",
            "heave = [{ amplitude = 3.0",
            "heave = [{ amplitude = 3e3",
            "deck_motion.heave[0].amplitude",
        ),
        (
            "reference/heave_sway",
            "roll = [{ amplitude = 17.0",
            "roll = [{ amplitude = 170.0",
            "deck_motion.roll[0].amplitude",
        ),
    ] {
        let text = std::fs::read_to_string(repo(&format!("scenarios/{file}.toml"))).unwrap();
        assert!(text.contains(from), "{file} has {from}");
        let line = 1 + text.lines().position(|l| l.contains(from)).unwrap();
        let path = repo(&format!("scenarios/{file}.toml"));
        let e = helistab::scenario::parse(&path, text.replace(from, to))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&format!("line {line}: key `{key}`")) && e.contains("must be in"),
            "{e}"
        );
    }
}
