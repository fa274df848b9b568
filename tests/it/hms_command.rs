//! `helistab hms` on MRU and anemometer records: the shipped example against the HMS of the same deck computed
//! from the deck-motion source itself, the faults a record carries, and a record followed as it is written.

use crate::util::{helistab, read_json, repo, verify_rrd};
use std::io::Write;
use std::path::Path;

/// The last row of an `hms.csv` as (column, cell) pairs.
fn last_row(csv: &Path) -> Vec<(String, String)> {
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let last = lines.last().unwrap();
    header
        .into_iter()
        .zip(last.split(',').map(String::from))
        .collect()
}

fn cell(row: &[(String, String)], name: &str) -> f64 {
    let v = &row.iter().find(|(c, _)| c == name).unwrap().1;
    v.parse().unwrap_or_else(|_| panic!("{name} = {v:?}"))
}

/// The example's MRU sits 35 m forward of and 6 m below the helideck centre and its records are rounded as a
/// logger writes; carried to the centre (the rigid-body transfer with α from the 2 Hz rates), they must give the
/// HMS of the deck-motion source evaluated at the centre itself at the same instants, worked here without the
/// monitor: the largest 10·atan(MMS) rounded, 2·RMS of the vertical velocity, the largest inclination and the
/// largest distance from the mean level over the last 20 minutes. Measured: MSI 43.1 and SHR 1.1 from both, the
/// inclination within 1e-3°, the heave within 1 mm. The bounds are the rounding step of MSI and SHR (a logger's
/// 0.001 m/s² can move a value across a rounding boundary), 0.01° and 5 mm.
#[test]
fn the_example_record_gives_the_hms_of_its_deck_at_the_centre() {
    let out = tempfile::tempdir().unwrap();
    let o = helistab(&[
        "hms".as_ref(),
        repo("scenarios/hms/hms.toml").as_os_str(),
        "--out".as_ref(),
        out.path().as_os_str(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let row = last_row(&out.path().join("hms.csv"));

    let scenario = helistab::scenario::load(&repo("examples/hms_record/generator.toml")).unwrap();
    let end = scenario.duration_s;
    let (mut msi, mut incl, mut sum_v2) = (0.0f64, 0.0f64, 0.0);
    let mut heave = Vec::new();
    let rest_z = scenario
        .deck_motion
        .state(0.0)
        .iso_world_deck
        .translation
        .vector
        .z;
    let mut k = ((end - 1200.0) * 2.0) as usize + 1;
    while k as f64 / 2.0 <= end {
        let t = k as f64 / 2.0;
        let s = scenario.deck_motion.state(t);
        // The centre is the deck frame's origin.
        let f = s
            .iso_world_deck
            .rotation
            .inverse_transform_vector(&(scenario.g_world - s.a_o_world));
        let mms = f.xy().norm() / f.z.abs();
        msi = msi.max((10.0 * mms.atan().to_degrees() * 10.0).round() / 10.0);
        let a = s.attitude();
        incl = incl.max((a.pitch.tan().hypot(a.roll.tan())).atan().to_degrees());
        sum_v2 += s.v_o_world.z.powi(2);
        heave.push(s.iso_world_deck.translation.vector.z - rest_z);
        k += 1;
    }
    let shr = (2.0 * (sum_v2 / heave.len() as f64).sqrt() * 10.0).round() / 10.0;
    let mean = heave.iter().sum::<f64>() / heave.len() as f64;
    let heave_max = heave.iter().map(|h| (h - mean).abs()).fold(0.0, f64::max);
    let got = |name: &str| cell(&row, name);
    assert!(
        (got("msi") - msi).abs() <= 0.1 + 1e-9,
        "MSI {} against {msi}",
        got("msi")
    );
    assert!(
        (got("shr_m_s") - shr).abs() <= 0.1 + 1e-9,
        "SHR {} against {shr}",
        got("shr_m_s")
    );
    assert!(
        (got("inclination_max_deg") - incl).abs() < 0.01,
        "{} against {incl}",
        got("inclination_max_deg")
    );
    assert!(
        (got("heave_max_m") - heave_max).abs() < 5e-3,
        "{} against {heave_max}",
        got("heave_max_m")
    );

    let summary = read_json(&out.path().join("hms_summary.json"));
    assert_eq!(
        summary["data_quality"].as_array().unwrap().len(),
        0,
        "{summary}"
    );
    assert!(out.path().join("plots/msi_wsi.svg").is_file());
    assert!(out.path().join("plots/hms_time.svg").is_file());
    verify_rrd(&out.path().join("recording.rrd"));
    // Valid from 99 % of the 20-min window: off before, a status after.
    let s = &summary["landing_status_s"];
    assert!((s["off"].as_f64().unwrap() - 1188.0).abs() <= 1.0, "{s}");
}

/// Writes a copy of the example's records into `dir` with `edit` applied to the MRU's data rows (index, fields),
/// and an HMS file pointing at them.
fn edited_copy(dir: &Path, edit: impl Fn(usize, &mut Vec<String>) -> bool) -> std::path::PathBuf {
    let text = std::fs::read_to_string(repo("scenarios/hms/mru.csv")).unwrap();
    let mut out = String::new();
    let mut k = 0;
    for line in text.lines() {
        if line.starts_with('#') || line.starts_with("time_s") {
            out.push_str(line);
            out.push('\n');
            continue;
        }
        let mut f: Vec<String> = line.split(',').map(String::from).collect();
        if edit(k, &mut f) {
            out.push_str(&f.join(","));
            out.push('\n');
        }
        k += 1;
    }
    std::fs::write(dir.join("mru.csv"), out).unwrap();
    std::fs::copy(
        repo("scenarios/hms/anemometer.csv"),
        dir.join("anemometer.csv"),
    )
    .unwrap();
    let hms = std::fs::read_to_string(repo("scenarios/hms/hms.toml")).unwrap();
    let path = dir.join("hms.toml");
    std::fs::write(&path, hms).unwrap();
    path
}

/// A record's faults switch the status off over what they leave uncovered, and hms_summary.json says where and
/// why: NaN cells (rows 3000–3009, 5 s), a 40 s gap (rows 5000–5079), a roll channel stuck for 60 s (rows
/// 7000–7119) and a clock that goes back (row 9000 written again). The 40 s gap leaves the 20-min window under
/// 99 % covered, so the status stays off until the gap (and the stuck minute after it) has left it.
#[test]
fn faults_gaps_and_a_stuck_channel_turn_the_status_off_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let mut repeat = None;
    let path = edited_copy(dir.path(), |k, f| {
        if (3000..3010).contains(&k) {
            f[7] = "NaN".into();
        }
        if (7000..7120).contains(&k) {
            f[7] = "1.234".into();
        }
        !(5000..5080).contains(&k)
    });
    // The clock going back: row 9000 again after row 9001.
    let text = std::fs::read_to_string(dir.path().join("mru.csv")).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    let data_start = lines.iter().position(|l| l.starts_with("time_s")).unwrap() + 1;
    let i = data_start + 9000 - 80;
    repeat.get_or_insert(lines[i].to_string());
    let again = repeat.unwrap();
    lines.insert(i + 2, &again);
    std::fs::write(dir.path().join("mru.csv"), lines.join("\n") + "\n").unwrap();

    let out = dir.path().join("out");
    let o = helistab(&[
        "hms".as_ref(),
        path.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let s = read_json(&out.join("hms_summary.json"));
    let spans = s["data_quality"].as_array().unwrap();
    let find = |kind: &str, column: &str| {
        spans
            .iter()
            .find(|x| x["kind"] == kind && x["column"] == column)
            .unwrap_or_else(|| panic!("no {kind} on {column}: {spans:?}"))
    };
    let nan = find("fault", "roll_deg");
    assert_eq!(nan["rows"], 10);
    assert!(nan["reason"].as_str().unwrap().contains("NaN"));
    let gap = spans
        .iter()
        .find(|x| {
            x["kind"] == "gap" && x["to_s"].as_f64().unwrap() - x["from_s"].as_f64().unwrap() > 30.0
        })
        .unwrap_or_else(|| panic!("no 40 s gap: {spans:?}"));
    let width = gap["to_s"].as_f64().unwrap() - gap["from_s"].as_f64().unwrap();
    assert!((width - 40.5).abs() < 1e-9, "{gap}");
    let stuck = find("stuck", "roll_deg");
    assert!(
        stuck["reason"].as_str().unwrap().contains("bit-identical"),
        "{stuck}"
    );
    let back = find("fault", "time_s");
    assert!(
        back["reason"]
            .as_str()
            .unwrap()
            .contains("strictly increasing"),
        "{back}"
    );

    // Off through the gap (stale after 2 s) and after it until the gap leaves the window (40 s > 1 % of 20 min).
    let csv = std::fs::read_to_string(out.join("hms.csv")).unwrap();
    let status_at = |t: f64| {
        let line = csv
            .lines()
            .find(|l| l.starts_with(&format!("{t},")))
            .unwrap();
        let f: Vec<&str> = line.split(',').collect();
        (f[18].to_string(), line.to_string())
    };
    let gap_from = gap["from_s"].as_f64().unwrap();
    assert_eq!(status_at((gap_from + 10.0).round()).0, "off");
    let (light, line) = status_at((gap_from + 600.0).round());
    assert_eq!(light, "off", "{line}");
    assert!(line.contains("99 %"), "{line}");
    // The stuck minute (3500–3560 s) leaves the window last, at 4760 s.
    let (light, _) = status_at(4800.0);
    assert_ne!(light, "off");
}

/// A record that cannot be read at all (a cell of text) exits 2 naming the file, line and column; nothing is
/// written.
#[test]
fn an_unreadable_cell_exits_2_naming_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let path = edited_copy(dir.path(), |k, f| {
        if k == 10 {
            f[2] = "0.0x1".into();
        }
        true
    });
    let out = dir.path().join("out");
    let o = helistab(&[
        "hms".as_ref(),
        path.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    // A comment line and the header, then data row 10 on line 13.
    assert!(
        o.stderr.contains("mru.csv")
            && o.stderr.contains("line 13")
            && o.stderr.contains("f_y_m_s2"),
        "{}",
        o.stderr
    );
    assert!(!out.join("hms.csv").exists() && !out.join("hms_summary.json").exists());
}

/// `--follow` on records still being written: the rows written so far are processed as they come, a row half
/// written is not read early, and SIGINT ends it with complete outputs.
#[test]
fn following_a_record_being_written_processes_it_as_it_comes() {
    let dir = tempfile::tempdir().unwrap();
    let mru_text = std::fs::read_to_string(repo("scenarios/hms/mru.csv")).unwrap();
    let wind_text = std::fs::read_to_string(repo("scenarios/hms/anemometer.csv")).unwrap();
    // The first 200 s of each, then the rest written while the command runs.
    let split = |text: &str, rows: usize| {
        let lines: Vec<&str> = text.lines().collect();
        let header = lines.iter().position(|l| l.starts_with("time_s")).unwrap();
        (
            lines[..=header + rows].join("\n") + "\n",
            lines[header + rows + 1..header + 2 * rows]
                .to_vec()
                .join("\n")
                + "\n",
        )
    };
    let (mru_a, mru_b) = split(&mru_text, 400);
    let (wind_a, wind_b) = split(&wind_text, 800);
    std::fs::write(dir.path().join("mru.csv"), &mru_a).unwrap();
    std::fs::write(dir.path().join("anemometer.csv"), &wind_a).unwrap();
    let hms = std::fs::read_to_string(repo("scenarios/hms/hms.toml")).unwrap();
    std::fs::write(dir.path().join("hms.toml"), hms).unwrap();
    let out = dir.path().join("out");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_helistab"))
        .args(["hms", "hms.toml", "--follow", "--out"])
        .arg(&out)
        .current_dir(dir.path())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let append = |name: &str, text: &str| {
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .open(dir.path().join(name))
            .unwrap();
        f.write_all(text.as_bytes()).unwrap();
    };
    // The second half in two writes, the first ending mid-row.
    let (m1, m2) = mru_b.split_at(mru_b.len() / 2 + 3);
    append("mru.csv", m1);
    append("anemometer.csv", &wind_b);
    std::thread::sleep(std::time::Duration::from_millis(800));
    append("mru.csv", m2);
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let pid = child.id().to_string();
    std::process::Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .unwrap();
    let o = child.wait_with_output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    // A status line per update, up to the records' last full second (400 s) less the staleness.
    let lines = stdout.lines().filter(|l| l.contains("MSI")).count();
    assert!((396..=400).contains(&lines), "{lines} status lines");
    let csv = std::fs::read_to_string(out.join("hms.csv")).unwrap();
    assert_eq!(csv.lines().count() - 1, lines);
    let s = read_json(&out.join("hms_summary.json"));
    assert_eq!(s["data_quality"].as_array().unwrap().len(), 0, "{s}");
}

/// The rows and entities `rerun rrd stats` counts in a recording.
fn rrd_counts(rerun: &std::ffi::OsStr, rrd: &Path) -> (u64, u64) {
    let o = std::process::Command::new(rerun)
        .args([
            std::ffi::OsStr::new("rrd"),
            "stats".as_ref(),
            rrd.as_os_str(),
        ])
        .env("RERUN_ANALYTICS", "0")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    let count = |key: &str| -> u64 {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{key} =")))
            .unwrap_or_else(|| panic!("no {key} in {text}"));
        // Thousands are grouped with a (narrow) space.
        let digits: String = line
            .split('=')
            .nth(1)
            .unwrap()
            .chars()
            .filter(char::is_ascii_digit)
            .collect();
        digits.parse().unwrap()
    };
    (count("num_rows"), count("num_entity_paths"))
}

/// `--connect` streams the recording to a running viewer as well as to the file: a `rerun` gRPC server saving what
/// it receives gets the same rows and entities as `recording.rrd` holds. Needs the `rerun` command
/// (`pip install rerun-sdk==0.36.3`); CI has it.
#[test]
fn connect_streams_the_recording_to_a_viewer_too() {
    let rerun = std::env::var_os("HELISTAB_RERUN").unwrap_or_else(|| "rerun".into());
    let dir = tempfile::tempdir().unwrap();
    let received = dir.path().join("received.rrd");
    let port = 9800 + (std::process::id() % 150) as u16;
    let server = std::process::Command::new(&rerun)
        .args(["--port", &port.to_string(), "--save"])
        .arg(&received)
        .env("RERUN_ANALYTICS", "0")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn();
    let mut server = match server {
        Ok(s) => s,
        Err(e) if std::env::var_os("HELISTAB_REQUIRE_RRD_VERIFY").is_none() => {
            eprintln!("note: no `rerun` command ({e}): --connect not tested");
            return;
        }
        Err(e) => panic!("`rerun` cannot run: {e}"),
    };
    std::thread::sleep(std::time::Duration::from_secs(3));
    let out = dir.path().join("out");
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let o = helistab(&[
        "hms".as_ref(),
        repo("scenarios/hms/hms.toml").as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
        "--connect".as_ref(),
        url.as_ref(),
    ]);
    std::thread::sleep(std::time::Duration::from_secs(2));
    server.kill().unwrap();
    server.wait().unwrap();
    assert_eq!(o.code, 0, "{}", o.stderr);
    verify_rrd(&out.join("recording.rrd"));
    assert_eq!(
        rrd_counts(&rerun, &received),
        rrd_counts(&rerun, &out.join("recording.rrd"))
    );
}

/// A viewer URL that is not one exits 2 before anything is read.
#[test]
fn a_bad_viewer_url_exits_2() {
    let o = helistab(&[
        "hms",
        "scenarios/hms/hms.toml",
        "--connect",
        "http://localhost:9876",
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains("--connect") && o.stderr.contains("scheme"),
        "{}",
        o.stderr
    );
}

/// Writes a still deck's MRU record (2 Hz, a last digit of noise on every channel, the bow at 100°) and an
/// anemometer's (4 Hz, 30 kt ± 0.1 relative, ± 1° about 30° off the bow for the first 300 s, from 20° off the port bow
/// after), `seconds` long, with an HMS file whose `[hms]` table is `hms_table`.
fn steady_records(dir: &Path, seconds: usize, hms_table: &str) -> std::path::PathBuf {
    let mut mru = String::from(
        "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s,roll_deg,pitch_deg,heading_deg,heave_m,heave_rate_m_s\n",
    );
    for k in 0..=2 * seconds {
        let e = if k % 2 == 0 { 0.001 } else { -0.001 };
        mru += &format!(
            "{},{e},{e},{},{e},{e},{e},{e},{e},{},{e},{e}\n",
            k as f64 / 2.0,
            -9.81 + e,
            100.0 + e
        );
    }
    let mut wind = String::from("time_s,speed_kn,from_deg,w_kn\n");
    for k in 0..=4 * seconds {
        let t = k as f64 / 4.0;
        let e = if k % 2 == 0 { 0.1 } else { -0.1 };
        // The direction's noise in quadrature with the speed's, so that the vector mean keeps its direction.
        let d = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
        let from = if t < 300.0 { 30.0 } else { -20.0 } + d;
        wind += &format!("{t},{},{from},0\n", 30.0 + e);
    }
    std::fs::write(dir.join("mru.csv"), mru).unwrap();
    std::fs::write(dir.join("anemometer.csv"), wind).unwrap();
    let path = dir.join("steady.toml");
    std::fs::write(
        &path,
        format!(
            "[mru]\nfile = \"mru.csv\"\nlever_arm_deck_m = [0.0, 0.0, 0.0]\n\n\
             [anemometer]\nfile = \"anemometer.csv\"\nlever_arm_deck_m = [0.0, 0.0, 0.0]\nspeed_unit = \"knots\"\n\
             columns = {{ speed = \"speed_kn\", w = \"w_kn\" }}\nheight_m = 20.0\n\n[hms]\nhelideck_height_m = 30.0\n{hms_table}\n"
        ),
    )
    .unwrap();
    path
}

fn rows_at(csv: &Path, times: &[f64]) -> Vec<Vec<(String, String)>> {
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows: Vec<&str> = lines.collect();
    times
        .iter()
        .map(|t| {
            let line = rows
                .iter()
                .find(|l| l.starts_with(&format!("{t},")))
                .unwrap();
            header
                .iter()
                .cloned()
                .zip(line.split(',').map(String::from))
                .collect()
        })
        .collect()
}

fn text_cell(row: &[(String, String)], name: &str) -> String {
    row.iter().find(|(c, _)| c == name).unwrap().1.clone()
}

/// A steady 30 kt wind read at 20 m is 30·(40/20)^0.13 kt at a 30 m helideck + 10 m, and WSI is 100 × that / 43 kt;
/// the on-deck status of a helicopter that touched down heading 125° magnetic (130° true with +5° of declination),
/// 30° to starboard of the bow: the wind from 30° off the bow is on its nose (blue); from 20° off the port bow it is
/// 50° off the nose at 32.8 kt (red, r ≥ 45° and V ≥ 20 kt); off after the lift-off.
#[test]
fn a_steady_wind_gives_its_power_law_wsi_and_the_on_deck_status_turns_with_the_wind() {
    let dir = tempfile::tempdir().unwrap();
    let path = steady_records(
        dir.path(),
        700,
        "touchdown = { t_s = 100.0, heading_deg = 125.0, reference = \"magnetic\", lift_off_s = 650.0 }\n\
         magnetic_declination_deg = 5.0",
    );
    let out = dir.path().join("out");
    let o = helistab(&[
        "hms".as_ref(),
        path.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let rows = rows_at(&out.join("hms.csv"), &[250.0, 500.0, 640.0, 660.0]);
    let v10 = 30.0 * (40.0f64 / 20.0).powf(0.13);
    let wsi = cell(&rows[2], "wsi_pct");
    assert!(
        (wsi - 100.0 * v10 / 43.0).abs() < 1e-6,
        "WSI {wsi} against {}",
        100.0 * v10 / 43.0
    );
    assert!((cell(&rows[2], "wind_mean_10min_kt") - v10).abs() < 1e-6);
    assert_eq!(text_cell(&rows[0], "on_deck_status"), "blue");
    assert!((cell(&rows[0], "wind_from_2min_deg") - 30.0).abs() < 1e-9);
    assert_eq!(text_cell(&rows[1], "on_deck_status"), "red");
    assert_eq!(text_cell(&rows[3], "on_deck_status"), "off");
    let s = read_json(&out.join("hms_summary.json"));
    assert!(
        (s["touchdown"]["nose_from_bow_deg"].as_f64().unwrap() - 30.0).abs() < 1e-2,
        "{s}"
    );
    // Shorter than the 20-min window: the landing status stays off, and says why.
    assert_eq!(text_cell(&rows[2], "landing_status"), "off");
    assert!(text_cell(&rows[2], "off_reason").contains("motion window"));
}

/// With the S-76 at MPOG's own MSI/WSI limit (docs/limits.md) the shipped example's deck — MSI 43.7, WSI 67 %,
/// past the generic line and amber there — is blue: the type's curve at that WSI is near 200. The curve read from
/// the `limits.json` that `helistab limits` writes gives the same display as the one computed from the limits file.
#[test]
fn a_type_specific_limit_replaces_the_generic_line() {
    let dir = tempfile::tempdir().unwrap();
    let run = |file: &Path, out: &Path| {
        let o = helistab(&[
            "hms".as_ref(),
            file.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
        ]);
        assert_eq!(o.code, 0, "{}", o.stderr);
        read_json(&out.join("hms_summary.json"))
    };
    let generic = run(&repo("scenarios/hms/hms.toml"), &dir.path().join("generic"));
    assert_eq!(generic["msi_wsi_limit"]["kind"], "generic");
    assert!(generic["landing_status_s"]["amber"].as_f64().unwrap() > 4000.0);
    let typed = run(
        &repo("scenarios/hms/hms_s76.toml"),
        &dir.path().join("typed"),
    );
    assert_eq!(typed["msi_wsi_limit"]["kind"], "type");
    assert_eq!(typed["landing_status_s"]["amber"], 0.0);
    assert_eq!(
        typed["landing_status_s"]["blue"],
        generic["landing_status_s"]["amber"].as_f64().unwrap() + 30.0
    );
    // From limits.json.
    let limits_out = dir.path().join("limits");
    let o = helistab(&[
        "limits".as_ref(),
        repo("scenarios/limits/s76_mpog.toml").as_os_str(),
        "--out".as_ref(),
        limits_out.as_os_str(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let text = std::fs::read_to_string(repo("scenarios/hms/hms_s76.toml"))
        .unwrap()
        .replace(
            "../limits/s76_mpog.toml",
            &limits_out.join("limits.json").display().to_string(),
        )
        .replace(
            "\"mru.csv\"",
            &format!("{:?}", repo("scenarios/hms/mru.csv").display().to_string()),
        )
        .replace(
            "\"anemometer.csv\"",
            &format!(
                "{:?}",
                repo("scenarios/hms/anemometer.csv").display().to_string()
            ),
        );
    let file = dir.path().join("from_json.toml");
    std::fs::write(&file, text).unwrap();
    let from_json = run(&file, &dir.path().join("json"));
    assert_eq!(from_json["landing_status_s"], typed["landing_status_s"]);
    assert_eq!(
        from_json["msi_wsi_limit"]["points"],
        typed["msi_wsi_limit"]["points"]
    );
}
