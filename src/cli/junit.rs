//! A validation as a JUnit XML report, the format CI systems display: one test suite per scenario, one test case
//! per mode and compared model (`tip_NS`, `point_mass tip_NS`), each with the scenario run's time. A failing case
//! says what was measured against which tolerance; a scenario that could not be read, or a run that stopped, is
//! one errored case of its suite.

use super::validate::{ModeResult, ScenarioResult, Validation};
use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};
use std::time::Duration;

pub fn report(v: &Validation) -> String {
    let mut report = Report::new("helistab validate");
    for s in &v.scenarios {
        report.add_test_suite(suite(s));
    }
    report.set_time(Duration::from_secs_f64(
        v.scenarios.iter().map(|s| s.wall_s).sum(),
    ));
    report
        .to_string()
        .expect("a report of strings and numbers serialises")
}

fn suite(s: &ScenarioResult) -> TestSuite {
    let mut suite = TestSuite::new(s.scenario.as_str());
    let time = Duration::from_secs_f64(s.wall_s);
    suite.set_time(time);
    let classname = format!("helistab.{}", s.scenario);
    let case = |name: &str, status: TestCaseStatus| {
        let mut c = TestCase::new(name, status);
        c.set_classname(classname.as_str()).set_time(time);
        c
    };
    if s.modes.is_empty() {
        let mut status = TestCaseStatus::non_success(NonSuccessKind::Error);
        status
            .set_message(s.problems.join("; "))
            .set_type(if s.bad_input {
                "bad input"
            } else {
                "run failed"
            });
        suite.add_test_case(case("run", status));
        return suite;
    }
    // What stopped a run part way fails every mode; it is said once, in its own case.
    let stopped: Vec<&String> = s
        .problems
        .iter()
        .filter(|p| {
            !s.modes
                .iter()
                .any(|m| p.starts_with(&format!("{}: ", m.label)))
        })
        .collect();
    if !stopped.is_empty() {
        let mut status = TestCaseStatus::non_success(NonSuccessKind::Error);
        status
            .set_message(
                stopped
                    .iter()
                    .map(|p| p.as_str())
                    .collect::<Vec<_>>()
                    .join("; "),
            )
            .set_type("run stopped");
        suite.add_test_case(case("run", status));
    }
    for m in &s.modes {
        let status = if m.pass {
            TestCaseStatus::success()
        } else {
            let mut status = TestCaseStatus::non_success(NonSuccessKind::Failure);
            status
                .set_message(format!(
                    "{}: {}",
                    m.reason.unwrap_or("failed"),
                    measured(m).replace('\n', "; ")
                ))
                .set_type("agreement")
                .set_description(measured(m));
            status
        };
        let mut c = case(&m.label, status);
        let note = if m.expected_disagreement {
            "the scenario expects this mode to disagree: passing means it did\n"
        } else {
            ""
        };
        c.set_system_out(format!("{note}{}", measured(m)));
        suite.add_test_case(c);
    }
    suite
}

/// The measured agreement against its tolerances, one line each.
fn measured(m: &ModeResult) -> String {
    let t = &m.tolerance;
    let value = |v: Option<f64>| v.map_or("not defined".to_string(), |v| format!("{v:.3e}"));
    let mut lines = vec![format!(
        "max |ROS_sim - ROS_analytic| = {} against ros_max_abs = {:.3e}",
        value(m.ros_max_abs_diff),
        t.ros_max_abs
    )];
    if let Some(d) = m.onset_dangle_deg {
        lines.push(format!(
            "onset deck angle difference = {d:.4} deg against onset_angle_deg = {:.4}",
            t.onset_angle_deg
        ));
    }
    if let Some(d) = m.onset_dt_s {
        lines.push(match t.onset_time_s {
            Some(tol) => {
                format!("onset time difference = {d:.4} s against onset_time_s = {tol:.4}")
            }
            None => format!("onset time difference = {d:.4} s (not compared)"),
        });
    }
    lines.join("\n")
}
