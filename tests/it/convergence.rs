//! The simulation on fast decks (docs/convergence.md, fast decks): under the default settings — the deck frame at
//! 240 Hz × 4 on a moving deck — the reference type on a deck rolling at short periods, about axes at and below the
//! deck, matches the rigid-body model without chatter; and where a setting is not converged the run says so.

use crate::util::repo;
use helistab::summary::Summary;
use helistab_analytic::Fidelity;

/// The reference type, μ 0.65, on a deck rolling A·sin(2πt/T), starboard down first, about an axis `depth_m`
/// below the deck; the default solver unless `solver` says otherwise. Tolerances as `reference/dynamic_roll`'s
/// (2 ms, 0.05°, 1e-3 of ROS), settling 0.1 s as the validity study's.
fn roll(period_s: f64, depth_m: f64, amplitude_deg: f64, solver: &str) -> Summary {
    let urdf = repo("scenarios/helicopters/reference.urdf");
    let text = format!(
        "helicopter = {urdf:?}\nmu = 0.65\nduration_s = {}\n\n[deck_motion]\nkind = \"harmonic\"\naxis = \"roll\"\n\
         amplitude_deg = {amplitude_deg}\nperiod_s = {period_s}\npivot_deck_m = [0.0, 0.0, {}]\n\n[solver]\n{solver}\n\n\
         [agreement]\nsettle_s = 0.1\nonset_time_s = 0.002\nonset_angle_deg = 0.05\nros_max_abs = 1e-3\n",
        0.3 * period_s,
        -depth_m
    );
    let file = repo("scenarios/reference/fast_roll.toml");
    let scenario = helistab::scenario::parse(&file, text).unwrap();
    let model = scenario.helicopter().unwrap();
    let (run, cmp) = helistab::pipeline::simulate(&scenario, &model);
    helistab::summary::build(&scenario, &model, &run, &cmp)
}

fn not_converged(s: &Summary) -> Vec<&String> {
    s.sim
        .warnings
        .iter()
        .filter(|w| w.starts_with("not converged"))
        .collect()
}

/// Points where the kinematic deck at 960 Hz × 1 departs by 1.2e-3 to 2.1e-3 and chatters (6 s, 0 m; 4 s, 5 m,
/// 18°), and the fastest and deepest of the grid; the amplitudes put the rigid-body unload at T/6 (or, at 18°,
/// the validity study's own amplitude). Asserted: the residual within the scenarios' 1e-3 (measured 1.1e-4 to
/// 1.8e-4), the unload within 2 ms of the model's (−0.11 to +0.67 ms), a chatter below the convergence check's
/// 5e-5 (measured ≤ 0.03 N of the port wheel's force, 2e-6 in ROS), and no warning.
#[test]
fn fast_decks_are_converged_under_the_default_settings() {
    for (period, depth, amplitude) in [
        (4.0, 0.0, 22.84),
        (4.0, 20.0, 5.93),
        (6.0, 0.0, 28.71),
        (4.0, 5.0, 18.0),
    ] {
        let s = roll(period, depth, amplitude, "");
        let at = format!("T {period} s, d {depth} m, A {amplitude}°");
        assert!(s.completed, "{at}: {:?}", s.failure);
        assert!(s.agreement.pass, "{at}: {:?}", s.agreement);
        assert!(not_converged(&s).is_empty(), "{at}: {:?}", s.sim.warnings);
        let ns = &s.agreement.modes[0];
        assert!(
            ns.mode == "tip_NS" && ns.onset_dt_s.is_some(),
            "{at}: {ns:?}"
        );
        for m in s
            .agreement
            .modes
            .iter()
            .filter(|m| m.mode.starts_with("tip_"))
        {
            assert_eq!(m.model, Fidelity::RigidBody.name());
            assert!(m.ros_max_abs_diff.is_some_and(|d| d <= 1e-3), "{at}: {m:?}");
            let chatter = m.ros_chatter.unwrap();
            assert!(chatter <= helistab::CHATTER_MAX, "{at}: {m:?}");
        }
    }
}

/// The kinematic deck where it is not converged, each said with the setting that would be: at 4 s, 10 m a step of
/// 1/960 s lags the model by a half-step change of ≈ 1e-3 (more than 3e-4); four substeps at 240 Hz make the wheels
/// micro-slip; at 6 s, 0 m the port wheel chatters at 960 Hz (12 N, ≈ 7e-4 in ROS, against 5e-5).
#[test]
fn the_kinematic_deck_says_where_it_is_not_converged() {
    let lag = roll(
        4.0,
        10.0,
        9.40,
        "deck_frame = false\nstep_hz = 960.0\niterations = 1",
    );
    let w = not_converged(&lag);
    assert!(
        w.iter()
            .any(|w| w.contains("half a step") && w.contains("step_hz ≥ ")),
        "{w:?}"
    );
    assert!(lag.sim.ros_half_step_change > helistab::HALF_STEP_CHANGE_MAX);
    let substeps = roll(
        4.0,
        10.0,
        9.40,
        "deck_frame = false\nstep_hz = 240.0\niterations = 4",
    );
    let w = not_converged(&substeps);
    assert!(w.iter().any(|w| w.contains("first substep")), "{w:?}");
    let chatter = roll(
        6.0,
        0.0,
        28.71,
        "deck_frame = false\nstep_hz = 960.0\niterations = 1",
    );
    let w = not_converged(&chatter);
    assert!(w.iter().any(|w| w.contains("alternate")), "{w:?}");
    // The same deck in the default deck frame: none of them.
    assert!(not_converged(&roll(6.0, 0.0, 28.71, "")).is_empty());
}
