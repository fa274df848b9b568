//! `helistab ros --cases`: results in order, one per case, bad cases as error values, checked against hand
//! statics.

const CASES: &str = r#"[
 {"id": "level+lift", "geometry": {"FR": 5.0, "LY": 1.22, "CGX": 4.0, "CGY": 0.0, "CGZ": 1.6},
  "mass": 5000.0, "mu": 0.65, "specific_force": [0.0, 0.0, -9.81],
  "forces": [{"label": "lift", "force": [0.0, 0.0, 9810.0], "point": [4.0, 0.0, 3.5]}],
  "moments": [[0.0, 0.0, 1200.0]]},
 {"id": "bad", "geometry": {"FR": 5.0, "LY": 1.22, "CGX": 4.0, "CGY": 0.0, "CGZ": -1.6},
  "mass": 5000.0, "mu": 0.65, "specific_force": [0.0, 0.0, -9.81]},
 {"id": "typo", "geometry": {"FR": 5.0, "LY": 1.22, "CGX": 4.0, "CGY": 0.0, "CGZ": 1.6},
  "mass": 5000.0, "mu": 0.65, "specific_forse": [0.0, 0.0, -9.81]},
 {"id": "tipped", "geometry": {"FR": 5.0, "LY": 1.22, "CGX": 4.0, "CGY": 0.0, "CGZ": 1.6},
  "mass": 5000.0, "mu": 0.65, "specific_force": [0.0, 6.0, -6.0]}
]"#;

fn run_stdin(input: &str) -> (i32, serde_json::Value) {
    let out = crate::util::helistab_with_stdin(&["ros", "--cases", "-"], input);
    (
        out.code,
        serde_json::from_str(&out.stdout).unwrap_or(serde_json::Value::Null),
    )
}

#[test]
fn cases_evaluate_in_order_with_errors_as_values() {
    let (code, out) = run_stdin(CASES);
    assert_eq!(code, 0);
    let r = out.as_array().unwrap();
    assert_eq!(r.len(), 4);
    assert_eq!(r[0]["id"], "level+lift");
    assert!(r[0]["error"].is_null());
    // Hand statics: effective weight m·g − lift = 39240 N, lift through the CoG station: F_RN = 0.2·39240.
    let close =
        |v: &serde_json::Value, x: f64| (v.as_f64().unwrap() - x).abs() < 1e-9 * x.abs().max(1.0);
    assert!(close(&r[0]["reactions"]["N"], 7848.0) && close(&r[0]["reactions"]["P"], 15696.0));
    // ROS_NS = F_RP·d_P/(m·a_z·d_G) (Eq. 16) = 2/(CGX/FR)·15696/49050.
    assert!(close(&r[0]["ros_tip"]["NS"], 2.0 / 0.8 * 15696.0 / 49050.0));
    // 1 + Σ terms = ROS.
    let t = &r[0]["ros_tip_terms"]["NS"];
    let sum = 1.0
        + t["motion"].as_f64().unwrap()
        + t["forces"][0].as_f64().unwrap()
        + t["moments"][0].as_f64().unwrap();
    assert!(close(&r[0]["ros_tip"]["NS"], sum));
    assert_eq!(r[0]["ros_slide_exact"]["centre"]["kind"], "interior");
    assert!(r[1]["error"].as_str().unwrap().contains("CGZ"), "{}", r[1]);
    assert!(
        r[2]["error"].as_str().unwrap().contains("specific_forse"),
        "{}",
        r[2]
    );
    // Tipped: tipping ROS are values, sliding is undefined and says why.
    assert!(r[3]["error"].is_null() && r[3]["ros_tip"]["NS"].as_f64().unwrap() < 0.0);
    assert!(r[3]["slide_error"].as_str().unwrap().contains("unloaded"));
}

#[test]
fn an_unreadable_cases_file_is_bad_input() {
    let out = crate::util::helistab(&["ros", "--cases", "/nonexistent.json"]);
    assert_eq!(Some(out.code), Some(2));
    let (code, _) = run_stdin("{\"not\": \"an array\"}");
    assert_eq!(code, 2);
}

/// Inputs beyond a physical range are a case's error, not `null` numbers in its result.
#[test]
fn a_case_beyond_physical_ranges_is_an_error_not_nulls() {
    let case = |mass: &str, f: &str| {
        format!(
            r#"[{{"id": 1, "geometry": {{"FR": 5, "LY": 1.22, "CGX": 4, "CGY": 0, "CGZ": 1.6}}, "mass": {mass}, "mu": 0.6, "specific_force": [0, 0, {f}]}}]"#
        )
    };
    let (code, out) = run_stdin(&case("1e308", "-9.81"));
    assert_eq!(code, 0);
    assert!(
        out[0]["error"].as_str().unwrap().contains("mass must be"),
        "{out}"
    );
    // 1e300 m/s² on 5 t overflows the reactions: named, not null.
    let (_, out) = run_stdin(&case("5000", "-1e307"));
    assert!(
        out[0]["error"]
            .as_str()
            .unwrap()
            .contains("inputs too large"),
        "{out}"
    );
    let (_, out) = run_stdin(&case("5000", "-9.81"));
    assert!(
        out[0]["error"].is_null() && out[0]["reactions"]["N"].is_number(),
        "{out}"
    );
}

/// JSON Lines in, JSON Lines out, the same results as the array; a line that is not JSON is that case's error
/// naming the line, and the cases after it still evaluate; blank lines are skipped.
#[test]
fn json_lines_give_the_arrays_results_a_line_each() {
    let (_, array) = run_stdin(CASES);
    let array = array.as_array().unwrap().clone();
    let cases: Vec<serde_json::Value> = serde_json::from_str(CASES).unwrap();
    let mut lines: Vec<String> = cases.iter().map(|c| c.to_string()).collect();
    lines.insert(2, "{\"id\": \"cut\", \"geometry\":".to_string());
    lines.insert(1, String::new());
    let input = lines.join("\n");
    let out = crate::util::helistab_with_stdin(&["ros", "--jsonl", "--cases", "-"], &input);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let results: Vec<serde_json::Value> = out
        .stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(results.len(), 5, "{}", out.stdout);
    // The same results; an error names its line, and its case number counts the bad line.
    let message = |e: &str| {
        e.split_once("case ")
            .unwrap()
            .1
            .split_once(": ")
            .unwrap()
            .1
            .to_string()
    };
    for (k, (r, a)) in [&results[..2], &results[3..]]
        .concat()
        .iter()
        .zip(&array)
        .enumerate()
    {
        match (r["error"].as_str(), a["error"].as_str()) {
            (Some(r), Some(a)) => {
                assert!(
                    r.starts_with("line ") && message(r) == message(a),
                    "{r} | {a}"
                )
            }
            _ => assert_eq!(r, a, "case {k}"),
        }
    }
    // The bad line is case 2, on line 4 of the input (after a blank line).
    let e = results[2]["error"].as_str().unwrap();
    assert!(e.starts_with("line 4, column 25: case 2: "), "{e}");
    assert!(results[2].get("reactions").is_none(), "{}", results[2]);
}

/// An array cut short or broken part way is exit 2 naming the line and column; the cases before it are
/// evaluated and written, and the array is left unclosed, so that no reader takes the results for whole.
#[test]
fn a_broken_array_names_where_and_keeps_the_results_before_it() {
    let cases: Vec<serde_json::Value> = serde_json::from_str(CASES).unwrap();
    let input = format!("[\n{},\n{},\n{{\"id\": oops}}\n]", cases[0], cases[3]);
    let out = crate::util::helistab_with_stdin(&["ros", "--cases", "-"], &input);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr.contains("line 4, column") && out.stderr.lines().count() == 1,
        "{}",
        out.stderr
    );
    assert!(serde_json::from_str::<serde_json::Value>(&out.stdout).is_err());
    let written: Vec<serde_json::Value> =
        serde_json::from_str(&format!("{}]", out.stdout.trim_end())).unwrap();
    assert_eq!(written.len(), 2);
    assert_eq!(written[1]["id"], "tipped");
    // A byte-order mark is dropped, as in every other input.
    let (code, out) = run_stdin(&format!("\u{feff}{CASES}"));
    assert_eq!((code, out.as_array().map(Vec::len)), (0, Some(4)));
}
