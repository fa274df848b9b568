//! The default layouts (Rerun blueprints) the recordings carry, so that a recording opens readable: a run's large
//! 3D scene with its event log under it and the ROS plots stacked beside it; a trial's ROS_exp/ROS_mod plots, lift
//! and lateral force. The time panel shows the `time` timeline (seconds). Built with the Rust SDK's blueprint API
//! (`rerun::blueprint`, in 0.36.3: containers, views and their contents, panels; no 3D camera setting, which only
//! the Python API has, so the 3D view frames its contents itself: the helideck and the helicopter on it); the
//! recording holds it as its default blueprint, which a user's own layout overrides.

use crate::modes::Mode;
use rerun::blueprint::components::{PanelState, PlayState};
use rerun::blueprint::{
    Blueprint, BlueprintPanel, ContainerLike, Horizontal, SelectionPanel, Spatial2DView,
    Spatial3DView, Tabs, TextDocumentView, TextLogView, TimePanel, TimeSeriesView, Vertical,
};

fn plot(name: &str, entities: &[String]) -> ContainerLike {
    TimeSeriesView::new(name)
        .with_origin("/")
        .with_contents(entities.iter().map(|e| format!("+ /{e}/**")))
        .into()
}

/// The `time` timeline, following the data: a finished recording opens at its end, with the whole event log and
/// every plot drawn (play replays it). The panel collapsed to its playback bar, and the blueprint tree and the
/// selection panel closed, leave the views the room.
fn panels(blueprint: Blueprint) -> Blueprint {
    blueprint
        .with_auto_views(false)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_timeline("time")
                .with_play_state(PlayState::Following)
                .with_state(PanelState::Collapsed),
        )
}

/// A run's layout: `aero` adds the plots of the air at the helicopter.
pub(super) fn run(aero: bool) -> Blueprint {
    let ros = |m: Mode| format!("plots/ros_{}", m.name());
    let scene = Vertical::new([
        Spatial3DView::new("scene")
            .with_origin("/world")
            .with_contents(["+ /world/**"])
            .into(),
        TextLogView::new("events")
            .with_origin("/")
            .with_contents(["+ /events"])
            .into(),
    ])
    .with_row_shares([3.0, 1.0]);
    let mut more = vec![
        plot("wheel loads, N", &["plots/wheel_load".into()]),
        plot("MMS", &["plots/mms".into()]),
        plot("HMS: MSI and WSI, %", &["plots/hms".into()]),
    ];
    if aero {
        more.push(plot(
            "the air at the helicopter",
            &["plots/wind_speed".into(), "plots/wind_beta".into()],
        ));
        more.push(plot("main-rotor lift, N", &["plots/lift".into()]));
    }
    more.push(
        TextDocumentView::new("scenario")
            .with_origin("/")
            .with_contents(["+ /scenario"])
            .into(),
    );
    let plots = Vertical::new([
        plot("ROS tip N–S", &[ros(Mode::ALL[0])]),
        plot("ROS tip N–P", &[ros(Mode::ALL[1])]),
        plot("ROS tip P–S", &[ros(Mode::ALL[2])]),
        plot("ROS sliding", &[ros(Mode::ALL[3]), ros(Mode::ALL[4])]),
        Tabs::new(more).into(),
    ]);
    panels(Blueprint::new(
        Horizontal::new([scene.into(), plots.into()]).with_column_shares([3.0, 2.0]),
    ))
}

/// A trial's layout.
pub(super) fn trial() -> Blueprint {
    let ros = Vertical::new(["NS", "NP", "PS"].map(|a| {
        plot(
            &format!("ROS_exp and ROS_mod, {a}"),
            &[format!("plots/ros_{a}")],
        )
    }));
    let forces = Vertical::new([
        plot("lift, N", &["plots/lift".into(), "plots/vertical".into()]),
        plot(
            "lateral force, N",
            &["plots/lateral".into(), "plots/lateral_residual".into()],
        ),
        Tabs::new([
            plot("wheel loads, N", &["plots/wheel_load".into()]),
            plot("MPOG", &["plots/mpog".into()]),
            TextDocumentView::new("trial")
                .with_origin("/")
                .with_contents(["+ /trial"])
                .into(),
        ])
        .into(),
    ]);
    panels(Blueprint::new(Horizontal::new([ros.into(), forces.into()])))
}

/// An HMS record's layout, like an HMS display: the MSI/WSI chart and the two lights on the left, the quantities
/// over time on the right.
pub(super) fn hms() -> Blueprint {
    let display = Vertical::new([
        Spatial2DView::new("MSI/WSI chart (WSI % right, MSI up)")
            .with_origin("/chart")
            .with_contents(["+ /chart/**"])
            .into(),
        Spatial2DView::new("status: landing, on deck")
            .with_origin("/lights")
            .with_contents(["+ /lights/**"])
            .into(),
    ])
    .with_row_shares([3.0, 1.0]);
    let plots = Vertical::new([
        plot("MSI and WSI, %", &["plots/msi_wsi".into()]),
        plot("SHR, m/s", &["plots/shr".into()]),
        plot(
            "inclination, 20-min maximum, °",
            &["plots/inclination".into()],
        ),
        plot(
            "wind over the deck at helideck + 10 m, kt",
            &["plots/wind".into()],
        ),
        TextDocumentView::new("HMS file")
            .with_origin("/")
            .with_contents(["+ /hms_file"])
            .into(),
    ]);
    panels(Blueprint::new(
        Horizontal::new([display.into(), plots.into()]).with_column_shares([1.0, 1.0]),
    ))
}
