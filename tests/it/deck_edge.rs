//! The helideck is a body with an edge: a helicopter sliding down a tilted deck goes into the safety net, or, with
//! none, off the deck, and the run says so.

use crate::util::repo;
use helistab::outcome::{Edge, OutcomeKind};

/// `tilt_ramp_slide` (it slides at tan φ = μ = 0.3) on a 9 m circular deck centred under the CoG (N stands 0.5 m
/// from its edge) with a net of `net_width_m`.
fn slide_on_small_deck(net_width_m: f64) -> helistab::outcome::Outcome {
    let file = repo("scenarios/reference/tilt_ramp_slide.toml");
    let mut doc: toml_edit::DocumentMut = std::fs::read_to_string(&file).unwrap().parse().unwrap();
    doc["helideck"]["d_value_m"] = toml_edit::value(9.0);
    doc["helideck"]["net_width_m"] = toml_edit::value(net_width_m);
    doc["outcome"]["after_onset_s"] = toml_edit::value(30.0);
    let scenario = helistab::scenario::parse(&file, doc.to_string()).unwrap();
    let model = scenario.helicopter().unwrap();
    let (run, _) = helistab::runner::run(&scenario, &model);
    assert!(run.failure.is_none(), "{:?}", run.failure);
    run.outcome
}

#[test]
fn a_slide_ends_in_the_net_or_off_the_deck() {
    let netted = slide_on_small_deck(1.5);
    assert_eq!(netted.kind, Some(OutcomeKind::Slid), "{netted:?}");
    assert_eq!(netted.edge, Some(Edge::IntoNet), "{netted:?}");
    let bare = slide_on_small_deck(0.0);
    assert_eq!(bare.kind, Some(OutcomeKind::Slid), "{bare:?}");
    assert_eq!(bare.edge, Some(Edge::OffDeck), "{bare:?}");
    // Decided when a wheel first leaves the deck: N, sliding to starboard, meets the 4.5 m edge after 2.06 m straight
    // down the slope (the helicopter yaws as it slides, so its path is longer), and the two runs slid alike until then.
    for o in [&netted, &bare] {
        assert!(o.slide_distance_m > 2.0, "{o:?}");
    }
    // 1e-6 m: measured 1.0e-10 m apart (2.42963 m), the runs being the same until a wheel leaves the deck.
    assert!((netted.slide_distance_m - bare.slide_distance_m).abs() < 1e-6);
}
