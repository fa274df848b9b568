//! A deterministic mutation test over shipped inputs (a scenario, the weighing, the hover, a limits file, a trial):
//! every number of a file set in turn to 0, 1e-300 (a tiny positive value, which passes a check for > 0 and then
//! divides), −1, ±1e308, NaN and ±inf, every line deleted and every line doubled, and the command run on the
//! result; a type's URDF likewise, its numbers set to tiny values, under a short oleo scenario. The same over the trial's CSV records (cells of the first and last rows, a
//! column deleted, rows swapped, doubled or cut) and over `ros` cases (every number of a case, every key deleted).
//! The contract, whatever the input: exit 0, 1 or 2 — never a panic (101), an abort or a signal, never a hang; an
//! exit 2 says why in one line naming the file; nothing is left under a temporary name; no NaN or null number in
//! what is written.

use crate::util::repo;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A run that takes longer than this has hung (the slowest mutant takes well under a second).
const HANG: Duration = Duration::from_secs(60);

/// The values every number is set to.
const VALUES: [&str; 8] = ["0", "1e-300", "-1", "1e308", "-1e308", "nan", "inf", "-inf"];

/// The mutants of `text`: each number replaced by each of VALUES, each line deleted, each line doubled.
fn mutants(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        if line.trim_start().starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let others = |f: &dyn Fn(&mut Vec<String>)| {
            let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            f(&mut l);
            l.join("\n") + "\n"
        };
        out.push((
            format!("line {} deleted", i + 1),
            others(&|l| {
                l.remove(i);
            }),
        ));
        out.push((
            format!("line {} doubled", i + 1),
            others(&|l| l.insert(i, lines[i].to_string())),
        ));
        // The value part only (after `=`), so that keys and table names stay.
        let Some(eq) = line.find('=') else { continue };
        for (start, len) in numbers(&line[eq + 1..]) {
            for v in VALUES {
                let mut changed = line.to_string();
                changed.replace_range(eq + 1 + start..eq + 1 + start + len, v);
                out.push((
                    format!(
                        "line {}: {} → {v}",
                        i + 1,
                        &line[eq + 1 + start..eq + 1 + start + len]
                    ),
                    others(&|l| l[i] = changed.clone()),
                ));
            }
        }
    }
    out
}

/// (start, length) of each number in `s` outside quotes.
fn numbers(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let (mut out, mut i, mut quoted) = (Vec::new(), 0, false);
    while i < b.len() {
        let c = b[i];
        if c == b'"' {
            quoted = !quoted;
        }
        if !quoted
            && (c.is_ascii_digit() || (c == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit)))
        {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b"._+-".contains(&b[i])) {
                i += 1;
            }
            out.push((start, i - start));
            continue;
        }
        if c == b'#' && !quoted {
            break;
        }
        i += 1;
    }
    out
}

/// `text` with its quoted relative file names made absolute against `dir`, so the mutant can live elsewhere.
fn absolute_paths(text: &str, dir: &Path) -> String {
    let mut out = String::new();
    for (k, part) in text.split('"').enumerate() {
        if k > 0 {
            out.push('"');
        }
        let is_file = k % 2 == 1
            && [".urdf", ".toml", ".csv"].iter().any(|e| part.ends_with(e))
            && !part.starts_with('/');
        if is_file {
            out.push_str(&dir.join(part).display().to_string());
        } else {
            out.push_str(part);
        }
    }
    out
}

/// Runs `helistab COMMAND FILE [--out DIR]`, killing it after HANG; returns (exit code or None if killed by a
/// signal, stdout, stderr).
fn run(command: &str, file: &Path, out: Option<&Path>) -> (Option<i32>, String, String) {
    let mut c = Command::new(env!("CARGO_BIN_EXE_helistab"));
    c.arg(command).arg(file);
    if let Some(o) = out {
        c.arg("--out").arg(o);
    }
    if command == "run" {
        c.arg("--no-rrd");
    }
    let mut child = c
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let (mut stdout, mut stderr) = (String::new(), String::new());
            std::io::Read::read_to_string(child.stdout.as_mut().unwrap(), &mut stdout).unwrap();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut stderr).unwrap();
            return (status.code(), stdout, stderr);
        }
        if started.elapsed() > HANG {
            child.kill().unwrap();
            child.wait().unwrap();
            return (
                Some(-999),
                String::new(),
                format!("hung for more than {HANG:?}"),
            );
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// The failures of `command` on every mutant of `input`, and how many mutants exited 0, 1 and 2.
fn check(command: &str, input: &str, has_out: bool) -> (Vec<String>, [usize; 3]) {
    let original = repo(input);
    let dir = original.parent().unwrap().to_path_buf();
    let text = absolute_paths(&std::fs::read_to_string(&original).unwrap(), &dir);
    let tmp = tempfile::tempdir().unwrap();
    let name = original.file_name().unwrap().to_string_lossy().into_owned();
    let mut failures = Vec::new();
    let mut exits = [0usize; 3];
    let all = mutants(&text);
    assert!(all.len() > 20, "{input}: {} mutants", all.len());
    for (k, (what, mutant)) in all.iter().enumerate() {
        let file: PathBuf = tmp.path().join(format!("m{k}-{name}"));
        std::fs::write(&file, mutant).unwrap();
        let out = tmp.path().join(format!("out{k}"));
        let (code, stdout, stderr) = run(command, &file, has_out.then_some(out.as_path()));
        if let Some(c @ 0..=2) = code {
            exits[c as usize] += 1;
        }
        let table = |f: &str| std::fs::read_to_string(out.join(f)).unwrap_or_default();
        let non_finite = match code {
            // The calibrations print numbers only: a `null` is a number that went non-finite.
            Some(0) if !has_out && (stdout.contains("null") || stdout.contains("NaN")) => {
                Some(format!(
                    "a non-finite number in the output: {}",
                    stdout.replace('\n', " ")
                ))
            }
            // The trial's table is numbers only, and every estimate it gives has its standard error.
            Some(0) if command == "trial" && table("trial.csv").contains("NaN") => {
                Some("NaN in trial.csv".into())
            }
            Some(0) if command == "trial" => serde_json::from_str(&table("trial_summary.json"))
                .ok()
                .and_then(|s| estimate_without_se(&s)),
            // A run's table holds finite numbers only, up to where it stopped.
            Some(0) | Some(1)
                if command == "run"
                    && (table("timeseries.csv").contains("NaN")
                        || table("timeseries.csv").contains("inf")) =>
            {
                Some("a non-finite number in timeseries.csv".into())
            }
            _ => None,
        };
        let one_error = |e: &str| e.starts_with("error: ");
        let problem = verdict(code, &stderr, non_finite, (&one_error, "starting `error:`"));
        let leftovers: Vec<String> = walkdir_tmp(&out);
        if let Some(p) = problem {
            failures.push(format!("{command} {input}, {what}: {p}"));
        } else if !leftovers.is_empty() {
            failures.push(format!("{command} {input}, {what}: left {leftovers:?}"));
        }
        let _ = std::fs::remove_file(&file);
        let _ = std::fs::remove_dir_all(&out);
    }
    (failures, exits)
}

/// What is wrong with one mutant's run, if anything: exit 0 or 1 with finite outputs (`non_finite` says what was
/// not), or exit 2 with one line of stderr that `line` accepts (`expected` says what it wants); anything else (a
/// panic, a hang, a signal) is wrong.
fn verdict(
    code: Option<i32>,
    stderr: &str,
    non_finite: Option<String>,
    (line, expected): (&dyn Fn(&str) -> bool, &str),
) -> Option<String> {
    match code {
        Some(0) | Some(1) => non_finite,
        Some(2) if stderr.lines().count() == 1 && line(stderr) => None,
        Some(2) => Some(format!("exit 2 without one line {expected}: {stderr:?}")),
        other => Some(format!(
            "exit {other:?}: {}",
            stderr.lines().take(3).collect::<Vec<_>>().join(" / ")
        )),
    }
}

/// The mutants of a CSV record: each cell of the first and the last data row set to each of VALUES and emptied,
/// each column deleted, the first two data rows swapped (time order), a row doubled, the file cut mid-row.
fn csv_mutants(text: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let columns = lines[0].split(',').count();
    let join = |l: &[String]| l.join("\n") + "\n";
    let owned = || lines.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let mut out = Vec::new();
    for row in [1, lines.len() - 1] {
        for col in 0..columns {
            for v in VALUES.iter().chain(&[""]) {
                let mut l = owned();
                let mut cells: Vec<&str> = lines[row].split(',').collect();
                cells[col] = v;
                l[row] = cells.join(",");
                out.push((format!("row {row} column {col} → {v:?}"), join(&l)));
            }
        }
    }
    for col in 0..columns {
        let l: Vec<String> = lines
            .iter()
            .map(|line| {
                let mut cells: Vec<&str> = line.split(',').collect();
                cells.remove(col);
                cells.join(",")
            })
            .collect();
        out.push((format!("column {col} deleted"), join(&l)));
    }
    let mut l = owned();
    l.swap(1, 2);
    out.push(("rows 1 and 2 swapped".into(), join(&l)));
    let mut l = owned();
    l.insert(1, lines[1].to_string());
    out.push(("row 1 doubled".into(), join(&l)));
    let cut = text.len() / 2;
    let cut = (cut..text.len())
        .find(|&i| text.is_char_boundary(i))
        .unwrap();
    out.push(("cut mid-file".into(), text[..cut].to_string()));
    out.push(("header only".into(), format!("{}\n", lines[0])));
    out
}

/// The failures of `trial` on every mutant of one of the synthetic trial's CSV records.
fn check_trial_csv(csv: &str) -> (Vec<String>, [usize; 3]) {
    let dir = repo("scenarios/trials/s76_synthetic");
    let tmp = tempfile::tempdir().unwrap();
    let text = absolute_paths(
        &std::fs::read_to_string(dir.join("trial.toml")).unwrap(),
        &dir,
    );
    let original = std::fs::read_to_string(dir.join(csv)).unwrap();
    let (mut failures, mut exits) = (Vec::new(), [0usize; 3]);
    for (k, (what, mutant)) in csv_mutants(&original).iter().enumerate() {
        let file = tmp.path().join(format!("m{k}-{csv}"));
        std::fs::write(&file, mutant).unwrap();
        let trial = tmp.path().join(format!("m{k}-trial.toml"));
        let pointed = text.replace(
            &dir.join(csv).display().to_string(),
            &file.display().to_string(),
        );
        std::fs::write(&trial, pointed).unwrap();
        let out = tmp.path().join(format!("out{k}"));
        let (code, _, stderr) = run("trial", &trial, Some(&out));
        if let Some(c @ 0..=2) = code {
            exits[c as usize] += 1;
        }
        let summary = std::fs::read_to_string(out.join("trial_summary.json")).unwrap_or_default();
        let table = std::fs::read_to_string(out.join("trial.csv")).unwrap_or_default();
        let non_finite = match code {
            Some(0) if table.contains("NaN") => Some("NaN in trial.csv".to_string()),
            Some(0) if summary.contains("NaN") => Some("NaN in trial_summary.json".to_string()),
            Some(0) => serde_json::from_str(&summary)
                .ok()
                .and_then(|s| estimate_without_se(&s)),
            _ => None,
        };
        let names = |e: &str| e.contains(csv);
        let expected = format!("naming {csv}");
        let problem = verdict(code, &stderr, non_finite, (&names, &expected));
        if let Some(p) = problem {
            failures.push(format!("trial, {csv} {what}: {p}"));
        } else if !walkdir_tmp(&out).is_empty() {
            failures.push(format!("trial, {csv} {what}: left a temporary file"));
        }
    }
    (failures, exits)
}

/// The first standard error that is null beside its estimate, a number, in a trial summary: `x_se_u` (or `x_se`)
/// stands beside `x_u` (`x`), `std_error_kg` beside `mass_kg`.
fn estimate_without_se(v: &serde_json::Value) -> Option<String> {
    match v {
        serde_json::Value::Object(map) => map.iter().find_map(|(k, se)| {
            let estimate = if k == "std_error_kg" {
                Some("mass_kg".to_string())
            } else if let Some((head, unit)) = k.split_once("_se_") {
                Some(format!("{head}_{unit}"))
            } else {
                k.strip_suffix("_se").map(String::from)
            };
            match estimate.and_then(|e| map.get(&e)) {
                Some(x) if x.is_number() && se.is_null() => {
                    Some(format!("{k} is null beside a number"))
                }
                _ => estimate_without_se(se),
            }
        }),
        serde_json::Value::Array(a) => a.iter().find_map(estimate_without_se),
        _ => None,
    }
}

/// Files under `dir` with a temporary name.
fn walkdir_tmp(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.to_string_lossy().ends_with(".tmp") {
                out.push(p.display().to_string());
            }
        }
    }
    out
}

#[test]
fn mutated_inputs_exit_0_1_or_2_with_one_line_and_never_panic() {
    let mut failures = Vec::new();
    for (command, input, has_out) in [
        (
            "run",
            "scenarios/reference/dynamic_roll_deck_frame.toml",
            true,
        ),
        ("cgz", "scenarios/trials/s76_weighing.toml", false),
        ("mpog-lift", "scenarios/trials/s76_hover.toml", false),
        ("limits", "scenarios/limits/reference_still.toml", true),
        ("trial", "scenarios/trials/s76_synthetic/trial.toml", true),
    ] {
        let (f, exits) = check(command, input, has_out);
        // Not vacuous: some mutants are accepted and some refused.
        assert!(
            exits[0] > 0 && exits[2] > 0,
            "{command} {input}: exits 0/1/2 {exits:?}"
        );
        println!("{command} {input}: exits 0/1/2 {exits:?}");
        failures.extend(f);
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The trial's CSV records mutated cell by cell and row by row (see `csv_mutants`).
#[test]
fn mutated_trial_records_exit_0_1_or_2_with_one_line_naming_the_record() {
    let mut failures = Vec::new();
    for csv in ["loads.csv", "mru.csv", "wind.csv"] {
        let (f, exits) = check_trial_csv(csv);
        assert!(exits[2] > 0, "{csv}: exits 0/1/2 {exits:?}");
        println!("trial {csv}: exits 0/1/2 {exits:?}");
        failures.extend(f);
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// `ros` cases mutated: every number of the documented case set to each of VALUES, and every key deleted, all in
/// one array (one process). Every result is either an error string or numbers that are all finite: no `null`
/// where a number belongs (the nulls allowed are an absent `id`, `error`, `slide_error`, the sliding fields beside
/// a `slide_error`, and a centre's absent wheel or point).
#[test]
fn mutated_ros_cases_give_errors_or_finite_numbers() {
    let case = r#"{"id": "c", "geometry": {"FR": 5.0, "LY": 1.22, "CGX": 4.0, "CGY": 0.0, "CGZ": 1.6}, "mass": 5000.0, "mu": 0.65, "specific_force": [0.0, 1.0, -9.81], "forces": [{"label": "lift", "force": [0.0, 0.0, 9810.0], "point": [4.0, 0.0, 3.5]}], "moments": [[0.0, 0.0, 1200.0]]}"#;
    let mut cases = Vec::new();
    for (start, len) in numbers(case) {
        for v in VALUES {
            let mut m = case.to_string();
            m.replace_range(
                start..start + len,
                if v == "nan" || v.ends_with("inf") {
                    "\"x\""
                } else {
                    v
                },
            );
            cases.push(m);
        }
        // JSON has no NaN or infinity: the nearest a file can say is an overflowing literal.
        let mut m = case.to_string();
        m.replace_range(start..start + len, "1e999");
        cases.push(m);
    }
    let value: serde_json::Value = serde_json::from_str(case).unwrap();
    for key in value.as_object().unwrap().keys() {
        let mut v = value.clone();
        v.as_object_mut().unwrap().remove(key);
        cases.push(v.to_string());
    }
    let input = format!("[{}]", cases.join(",\n"));
    let out = crate::util::helistab_with_stdin(&["ros", "--cases", "-"], &input);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let results: Vec<serde_json::Value> = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(results.len(), cases.len());
    let (mut errors, mut failures) = (0, Vec::new());
    for (k, r) in results.iter().enumerate() {
        if r["error"].is_string() {
            errors += 1;
            continue;
        }
        let sliding_undefined = r["slide_error"].is_string();
        let mut stack = vec![("".to_string(), r)];
        while let Some((path, v)) = stack.pop() {
            match v {
                serde_json::Value::Null => {
                    let allowed = path == ".id"
                        || path == ".error"
                        || path == ".slide_error"
                        || path.ends_with(".wheel")
                        || path.ends_with(".point")
                        || (sliding_undefined && path.starts_with(".ros_slide"));
                    if !allowed {
                        failures.push(format!("case {k}: null at {path}: {}", cases[k]));
                    }
                }
                serde_json::Value::Object(m) => {
                    stack.extend(m.iter().map(|(key, x)| (format!("{path}.{key}"), x)))
                }
                serde_json::Value::Array(a) => stack.extend(
                    a.iter()
                        .enumerate()
                        .map(|(i, x)| (format!("{path}[{i}]"), x)),
                ),
                _ => {}
            }
        }
    }
    assert!(
        errors > 0 && errors < results.len(),
        "{errors} of {} errors",
        results.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A type's URDF with each number of its attributes set to a tiny positive value (1e-300, and 1e-12 for a
/// near-singular inertia), under 5 s of the oleo sea-state scenario: refused at its element (exit 2, naming the
/// URDF), or run to finite outputs — never a panic, never a run that blows up on a mass or inertia that no body
/// has.
#[test]
fn a_urdf_with_tiny_values_is_refused_at_its_element_or_runs() {
    let dir = repo("scenarios/s76");
    let scenario = std::fs::read_to_string(dir.join("foinaven_like_aligned_mpog_oleo.toml"))
        .unwrap()
        .replacen("duration_s = 120.0", "duration_s = 5.0", 1);
    let urdf_path = repo("scenarios/helicopters/s76.urdf");
    let named = "\"../helicopters/s76.urdf\"";
    assert!(scenario.contains(named) && scenario.contains("duration_s = 5.0"));
    let urdf = std::fs::read_to_string(&urdf_path).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let (mut failures, mut exits) = (Vec::new(), [0usize; 3]);
    let mut k = 0;
    for (start, len) in quoted_numbers(&urdf) {
        for v in ["1e-300", "1e-12"] {
            k += 1;
            let mut mutant = urdf.clone();
            mutant.replace_range(start..start + len, v);
            let file = tmp.path().join(format!("m{k}.urdf"));
            std::fs::write(&file, &mutant).unwrap();
            let toml = tmp.path().join(format!("m{k}.toml"));
            let pointed = scenario.replace(named, &format!("{:?}", file.display().to_string()));
            std::fs::write(&toml, absolute_paths(&pointed, &dir)).unwrap();
            let out = tmp.path().join(format!("out{k}"));
            let (code, _, stderr) = run("run", &toml, Some(&out));
            if let Some(c @ 0..=2) = code {
                exits[c as usize] += 1;
            }
            let what = format!("{} → {v} at byte {start}", &urdf[start..start + len]);
            let names =
                |e: &str| e.contains(&format!("m{k}.urdf")) || e.contains(&format!("m{k}.toml"));
            let problem = match code {
                Some(1) => Some(format!(
                    "a failed run, not a refused input: {}",
                    stderr.trim()
                )),
                _ => verdict(code, &stderr, None, (&names, "naming the URDF")),
            };
            if let Some(p) = problem {
                failures.push(format!("s76.urdf, {what}: {p}"));
            }
            let _ = std::fs::remove_dir_all(&out);
        }
    }
    println!("s76.urdf: exits 0/1/2 {exits:?}");
    assert!(exits[2] > 0, "{exits:?}");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// (start, length) of each number inside an XML attribute's quotes.
fn quoted_numbers(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let (mut out, mut i, mut quoted) = (Vec::new(), 0, false);
    while i < b.len() {
        let c = b[i];
        if c == b'"' {
            quoted = !quoted;
            i += 1;
            continue;
        }
        let starts =
            c.is_ascii_digit() || (c == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word =
            i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'.');
        if quoted && starts && !after_word {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || b".eE+-".contains(&b[i])) {
                i += 1;
            }
            out.push((start, i - start));
        } else {
            i += 1;
        }
    }
    out
}
