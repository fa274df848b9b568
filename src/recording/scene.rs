//! The run's 3D scene: the deck and the helicopter posed at every scene step, wheel reaction and friction arrows,
//! the aerodynamic forces at their points, and the critical instantaneous centre of sliding on the deck.

use super::steps::step_timelines;
use super::stream::{f32x3, quat, RecResult, Recording};
use crate::runner::Sample;
use crate::scenario::Scenario;
use helistab_analytic::Fidelity;
use helistab_models::{HelicopterModel, Helideck};
use nalgebra::{Isometry3, Point3, Vector3};
use rerun::archetypes::{
    Arrows3D, Boxes3D, Ellipsoids3D, LineStrips3D, Mesh3D, Points3D, TextDocument, Transform3D,
};
use rerun::components::FillMode;

/// Arrow length per newton of wheel reaction, m/N (10 kN ↔ 1 m).
const ARROW_M_PER_N: f64 = 1e-4;

/// The scene's static geometry, in the frames of their parents, and the styles of its markers.
pub(super) fn log_static(
    rec: &Recording,
    model: &HelicopterModel,
    helideck: &Helideck,
    aero: bool,
) -> RecResult {
    // The helideck as simulated: its shape as a fan of triangles on the deck surface, its edge, and the safety
    // net's outer edge.
    let outline = helideck.outline(0.0);
    let c = helideck.centre_deck;
    let positions: Vec<[f32; 3]> = std::iter::once([c.x as f32, c.y as f32, 0.0])
        .chain(outline.iter().map(|p| [p.x as f32, p.y as f32, 0.0]))
        .collect();
    let n = outline.len() as u32;
    rec.log_static(
        "world/deck/surface",
        &Mesh3D::new(positions)
            .with_triangle_indices((0..n).map(|k| [0, 1 + k, 1 + (k + 1) % n]))
            // Translucent: the helicopter stays in sight from under a steeply tilted deck.
            .with_albedo_factor(rerun::datatypes::Rgba32::from_unmultiplied_rgba(
                90, 90, 100, 110,
            )),
    )?;
    let closed = |pts: Vec<nalgebra::Vector2<f64>>| {
        let mut v: Vec<[f32; 3]> = pts.iter().map(|p| [p.x as f32, p.y as f32, 0.0]).collect();
        v.push(v[0]);
        v
    };
    let mut strips = vec![closed(outline)];
    if let Some(w) = helideck.net_width_m {
        strips.push(closed(helideck.outline(w)));
    }
    rec.log_static(
        "world/deck/edge",
        &LineStrips3D::new(strips).with_colors([rerun::Color::from_rgb(240, 240, 240)]),
    )?;
    if !model.visuals.is_empty() {
        rec.log_static(
            "world/helicopter/fuselage",
            &Boxes3D::from_centers_and_half_sizes(
                model.visuals.iter().map(|v| f32x3(&v.p_centre_body)),
                model.visuals.iter().map(|v| f32x3(&v.half_extents)),
            )
            .with_colors([rerun::Color::from_rgb(230, 160, 40)]),
        )?;
    }
    rec.log_static(
        "world/helicopter/wheels",
        &Ellipsoids3D::from_centers_and_radii(
            model.wheels.iter().map(|w| f32x3(&w.p_centre_body())),
            model.wheels.iter().map(|w| w.radius as f32),
        )
        .with_fill_mode(FillMode::Solid),
    )?;
    rec.log_static(
        "world/deck/critical_centre",
        &Points3D::update_fields().with_radii([0.15f32]),
    )?;
    rec.log_static(
        "world/deck/onsets",
        &Points3D::update_fields()
            .with_radii([0.25f32])
            .with_colors([rerun::Color::from_rgb(230, 40, 40)]),
    )?;
    if aero {
        rec.log_static(
            "world/aero",
            &TextDocument::new(
                "drag at the centre of pressure, lift at the hub, tail-rotor force, control force",
            ),
        )?;
    }
    Ok(())
}

/// The scene at the steps `scene` (≤ SCENE_HZ: a viewer shows no more, and at 960 Hz every step would make the
/// recording four times larger).
pub(super) fn log_steps(
    rec: &Recording,
    scenario: &Scenario,
    scene: &[&Sample],
    aero: bool,
) -> RecResult {
    let scene_rows = scene.len();
    let scene_times = || step_timelines(scene);
    let pose_columns = |isos: Vec<Isometry3<f64>>| {
        Transform3D::update_fields()
            .with_many_translation(
                isos.iter()
                    .map(|i| f32x3(&i.translation.vector))
                    .collect::<Vec<_>>(),
            )
            .with_many_quaternion(isos.iter().map(|i| quat(&i.rotation)).collect::<Vec<_>>())
            .columns_of_unit_batches()
    };
    rec.send_columns(
        "world/deck",
        scene_times(),
        pose_columns(scene.iter().map(|s| s.sim.iso_world_deck).collect())?,
    )?;
    rec.send_columns(
        "world/helicopter",
        scene_times(),
        pose_columns(scene.iter().map(|s| s.sim.iso_world_body).collect())?,
    )?;

    // Wheel reactions (normal + friction) as world-frame arrows from the contact points; friction alone (10 × the
    // scale: it is small beside the normal forces).
    let mut origins = Vec::with_capacity(3 * scene_rows);
    let mut reactions = Vec::with_capacity(3 * scene_rows);
    let mut frictions = Vec::with_capacity(3 * scene_rows);
    for s in scene {
        let q = s.sim.iso_world_deck.rotation;
        for w in &s.sim.wheels {
            let p_world = s.sim.iso_world_deck * Point3::from(w.p_contact_deck);
            let f_deck = Vector3::new(w.friction_deck.x, w.friction_deck.y, w.normal);
            origins.push(f32x3(&p_world.coords));
            reactions.push(f32x3(&(q * f_deck * ARROW_M_PER_N)));
            frictions.push(f32x3(&(q * w.friction_deck * (10.0 * ARROW_M_PER_N))));
        }
    }
    rec.send_columns(
        "world/reactions",
        scene_times(),
        Arrows3D::from_vectors(reactions)
            .with_origins(origins.iter().copied())
            .columns(std::iter::repeat_n(3usize, scene_rows))?,
    )?;
    rec.send_columns(
        "world/friction",
        scene_times(),
        Arrows3D::from_vectors(frictions)
            .with_origins(origins)
            .columns(std::iter::repeat_n(3usize, scene_rows))?,
    )?;
    // The aerodynamic forces at their points (drag, lift, tail rotor, control), world frame.
    if aero {
        let origins: Vec<[f32; 3]> = scene
            .iter()
            .flat_map(|s| s.aero_world.iter().map(|f| f32x3(&f.p_world)))
            .collect();
        let vectors: Vec<[f32; 3]> = scene
            .iter()
            .flat_map(|s| {
                s.aero_world
                    .iter()
                    .map(|f| f32x3(&(f.force_world * ARROW_M_PER_N)))
            })
            .collect();
        rec.send_columns(
            "world/aero/forces",
            scene_times(),
            Arrows3D::from_vectors(vectors)
                .with_origins(origins)
                .columns(std::iter::repeat_n(4usize, scene_rows))?,
        )?;
    }
    // The exact sliding analysis's critical instantaneous centre (rigid-body model), on the deck; none for a
    // translation.
    let iso_deck_body = scenario.placement.iso_deck_body();
    let centres: Vec<Option<[f32; 3]>> = scene
        .iter()
        .map(|s| {
            s.analytic.ros[Fidelity::RigidBody as usize]
                .slide_centre_body
                .map(|c| f32x3(&(iso_deck_body * Point3::new(c.x, c.y, 0.0)).coords))
        })
        .collect();
    rec.send_columns(
        "world/deck/critical_centre",
        scene_times(),
        Points3D::new(centres.iter().flatten().copied().collect::<Vec<_>>())
            .columns(centres.iter().map(|c| usize::from(c.is_some())))?,
    )?;
    Ok(())
}
