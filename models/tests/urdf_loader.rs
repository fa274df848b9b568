//! Loading the shipped URDFs, and every kind of bad URDF giving an error that names the file, the element and
//! the value.

use approx::assert_relative_eq;
use helistab_analytic::Wheel;
use helistab_models::{load_urdf, HelicopterModel, ModelError};
use nalgebra::{Matrix3, Vector3};
use std::path::{Path, PathBuf};

fn reference_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.urdf")
}

fn reference_text() -> String {
    std::fs::read_to_string(reference_path()).unwrap()
}

/// Writes `text` to a temporary URDF and loads it; returns the error message (the load must fail).
fn load_err(text: &str) -> (String, PathBuf, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.urdf");
    std::fs::write(&path, text).unwrap();
    let err = load_urdf(&path).expect_err("this URDF must be rejected");
    (err.to_string(), path, dir)
}

#[test]
fn reference_body_loads_as_specified() {
    let m = load_urdf(&reference_path()).unwrap();
    // Exact decimal inputs go through one Rz(π) rotation: round-off only.
    let eps = 1e-12;
    assert_relative_eq!(m.mass, 5000.0, epsilon = eps);
    assert_relative_eq!(m.p_cog_body, Vector3::new(4.0, 0.0, 1.6), epsilon = eps);
    assert_relative_eq!(
        m.inertia_cog_body,
        Matrix3::from_diagonal(&Vector3::new(8000.0, 35000.0, 32000.0)),
        epsilon = 1e-8
    );
    assert_relative_eq!(
        m.wheel(Wheel::N).p_contact_body,
        Vector3::zeros(),
        epsilon = eps
    );
    assert_relative_eq!(
        m.wheel(Wheel::P).p_contact_body,
        Vector3::new(5.0, -1.22, 0.0),
        epsilon = eps
    );
    assert_relative_eq!(
        m.wheel(Wheel::S).p_contact_body,
        Vector3::new(5.0, 1.22, 0.0),
        epsilon = eps
    );
    assert_eq!(m.wheel(Wheel::P).link, "port_wheel");
    assert_eq!(m.wheel(Wheel::S).link, "starboard_wheel");
    assert_relative_eq!(m.geometry().fr(), 5.0, epsilon = eps);
    assert_relative_eq!(m.geometry().ly(), 1.22, epsilon = eps);
}

#[test]
fn rotated_inertial_frame_gives_the_same_body_inertia() {
    // The same body with its inertial frame turned 90° about z: ixx and iyy swap in the link's <inertia>.
    let text = reference_text().replace(
        r#"<origin xyz="0 0 1.6" rpy="0 0 0"/>
      <mass value="5000"/>
      <inertia ixx="8000" ixy="0" ixz="0" iyy="35000" iyz="0" izz="32000"/>"#,
        r#"<origin xyz="0 0 1.6" rpy="0 0 1.5707963267948966"/>
      <mass value="5000"/>
      <inertia ixx="35000" ixy="0" ixz="0" iyy="8000" iyz="0" izz="32000"/>"#,
    );
    assert_ne!(text, reference_text(), "the replacement must apply");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rotated.urdf");
    std::fs::write(&path, text).unwrap();
    let m = load_urdf(&path).unwrap();
    // π/2 in f64 and one rotation of a 35000 kg·m² tensor: error ~1e-11 kg·m².
    assert_relative_eq!(
        m.inertia_cog_body,
        Matrix3::from_diagonal(&Vector3::new(8000.0, 35000.0, 32000.0)),
        epsilon = 1e-8
    );
}

#[test]
fn missing_file_names_the_file() {
    let err = load_urdf(Path::new("/nonexistent/heli.urdf")).unwrap_err();
    assert!(matches!(err, ModelError::Io { .. }));
    assert!(err.to_string().contains("/nonexistent/heli.urdf"), "{err}");
}

#[test]
fn malformed_xml_names_the_file() {
    let (msg, path, _d) = load_err("<robot name=\"x\"><link name=\"a\"></robot>");
    assert!(
        msg.contains(&path.display().to_string()) && msg.contains("malformed URDF"),
        "{msg}"
    );
}

#[test]
fn missing_inertial_is_a_zero_mass_fuselage() {
    let text = reference_text();
    let start = text.find("<inertial>").unwrap();
    let end = text.find("</inertial>").unwrap() + "</inertial>".len();
    let (msg, path, _d) = load_err(&format!("{}{}", &text[..start], &text[end..]));
    assert!(msg.contains(&path.display().to_string()), "{msg}");
    assert!(
        msg.contains("link \"fuselage\" <inertial><mass value>") && msg.contains("got 0"),
        "{msg}"
    );
}

#[test]
fn negative_mass_is_named() {
    let text = reference_text().replace(
        "<link name=\"nose_wheel\">",
        "<link name=\"nose_wheel\"><inertial><mass value=\"-3\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
    );
    let (msg, _, _d) = load_err(&text);
    assert!(
        msg.contains("link \"nose_wheel\" <inertial><mass value>") && msg.contains("-3"),
        "{msg}"
    );
}

#[test]
fn non_positive_definite_inertia_is_named() {
    let text = reference_text().replace("ixx=\"8000\"", "ixx=\"-8000\"");
    let (msg, _, _d) = load_err(&text);
    assert!(
        msg.contains("link \"fuselage\" <inertial><inertia>") && msg.contains("ixx=-8000"),
        "{msg}"
    );
}

#[test]
fn joint_to_missing_link_is_named() {
    let text = reference_text().replace(
        "<child link=\"port_wheel\"/>",
        "<child link=\"port_whel\"/>",
    );
    let (msg, _, _d) = load_err(&text);
    assert!(
        msg.contains("joint \"port_gear\" <child link>")
            && msg.contains("\"port_whel\" does not exist"),
        "{msg}"
    );
}

#[test]
fn two_wheels_are_rejected() {
    let text = reference_text().replace(
        "<link name=\"nose_wheel\">\n    <collision>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><sphere radius=\"0.05\"/></geometry>\n    </collision>\n  </link>",
        "<link name=\"nose_wheel\"/>",
    );
    let (msg, _, _d) = load_err(&text);
    assert!(msg.contains("expected exactly 3 wheels, found 2"), "{msg}");
}

#[test]
fn four_wheels_are_rejected() {
    let text = reference_text().replace(
        "</robot>",
        "<link name=\"tail_wheel\"><collision><geometry><sphere radius=\"0.05\"/></geometry></collision></link>\
         <joint name=\"tail_gear\" type=\"fixed\"><parent link=\"fuselage\"/><child link=\"tail_wheel\"/>\
         <origin xyz=\"-8 0 0.05\"/></joint></robot>",
    );
    let (msg, _, _d) = load_err(&text);
    assert!(
        msg.contains("expected exactly 3 wheels, found 4") && msg.contains("tail_wheel"),
        "{msg}"
    );
}

#[test]
fn wheels_not_in_one_plane_are_rejected() {
    let text = reference_text().replace(
        "<origin xyz=\"4.0 0 0.05\" rpy=\"0 0 0\"/>",
        "<origin xyz=\"4.0 0 0.15\" rpy=\"0 0 0\"/>",
    );
    let (msg, _, _d) = load_err(&text);
    assert!(msg.contains("one horizontal plane"), "{msg}");
    // The odd wheel is the one blamed, whichever comes first in the file (the nose wheel 1 cm high, here).
    let nose_link = reference_text()
        .lines()
        .skip_while(|l| !l.contains("joint name=\"nose_gear\""))
        .find_map(|l| {
            l.split("child link=\"")
                .nth(1)
                .map(|r| r.split('"').next().unwrap().to_string())
        })
        .unwrap();
    assert!(msg.contains(&format!("link \"{nose_link}\"")), "{msg}");
}

#[test]
fn a_non_finite_origin_is_named_at_its_element() {
    let text = reference_text().replace(
        "<origin xyz=\"-1.0 1.22 0.05\" rpy=\"0 0 0\"/>",
        "<origin xyz=\"-1.0 1.22 0.05\" rpy=\"0 NaN 0\"/>",
    );
    let (msg, _, _d) = load_err(&text);
    assert!(
        msg.contains("joint \"port_gear\"") && msg.contains("rpy"),
        "{msg}"
    );
    let text = reference_text().replacen(
        "<origin xyz=\"0 0 1.6\" rpy=\"0 0 0\"/>",
        "<origin xyz=\"0 NaN 1.6\" rpy=\"0 0 0\"/>",
        1,
    );
    let (msg, _, _d) = load_err(&text);
    assert!(msg.contains("<inertial>") && msg.contains("xyz"), "{msg}");
}

fn params_err(text: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.toml");
    std::fs::write(&path, text).unwrap();
    HelicopterModel::load(&reference_path(), Some(&path))
        .expect_err("must be rejected")
        .to_string()
}

fn reference_params() -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.toml"),
    )
    .unwrap()
}

#[test]
fn reference_force_frames_and_parameters_load() {
    let m = load_urdf(&reference_path()).unwrap();
    // Body frame: hub 3.5 m above the CoG, mast tilted 5° forward (towards −x); CoP (5, 0, 1.8); tail hub (13, 0, 2.5).
    assert_relative_eq!(
        m.frames.p_hub_body.unwrap(),
        Vector3::new(4.0, 0.0, 3.5),
        epsilon = 1e-12
    );
    let g = 5f64.to_radians();
    assert_relative_eq!(
        m.frames.n_mast_body.unwrap(),
        Vector3::new(-g.sin(), 0.0, g.cos()),
        epsilon = 1e-12
    );
    assert_relative_eq!(
        m.frames.p_cop_body.unwrap(),
        Vector3::new(5.0, 0.0, 1.8),
        epsilon = 1e-12
    );
    assert_relative_eq!(
        m.frames.p_tail_rotor_body.unwrap(),
        Vector3::new(13.0, 0.0, 2.5),
        epsilon = 1e-12
    );
    // The frames leave the mass properties alone.
    assert_relative_eq!(m.mass, 5000.0, epsilon = 1e-12);
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.toml");
    let m = HelicopterModel::load(&reference_path(), Some(&p)).unwrap();
    let a = m.aero.unwrap();
    assert_relative_eq!(a.lift.u_l(), 14.0, epsilon = 1e-6);
}

#[test]
fn bad_parameters_are_named() {
    let e = params_err(&reference_params().replace("a_side_m2 = 30.0", "a_side_m2 = -30.0"));
    assert!(e.contains("drag.a_side_m2") && e.contains("-30"), "{e}");
    // A relation between keys (U_L > 0, Eq. 15) is named at the key that breaks it, on its own line.
    let original = reference_params();
    let line = |key: &str| 1 + original.lines().position(|l| l.starts_with(key)).unwrap();
    let text = original.replace("r1_n = 11767.98", "r1_n = 1000.0");
    let e = params_err(&text);
    let at = format!("line {}: key `lift_mpog.r1_n`", line("r1_n"));
    assert!(e.contains(&at) && e.contains("U_L"), "{e}");
    let text = original.replace("l_u_n_per_m_s = ", "l_u_n_per_m_s = -");
    let e = params_err(&text);
    let at = format!(
        "line {}: key `lift_mpog.l_u_n_per_m_s`",
        line("l_u_n_per_m_s")
    );
    assert!(e.contains(&at), "{e}");
    let e = params_err(&reference_params().replace("rw_0 = 0.04", "rw_0 = 0.04\nrw_45 = 0.5"));
    assert!(e.contains("p.toml") && e.contains("rw_45"), "{e}");
}

#[test]
fn missing_force_frame_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("no_cop.urdf");
    std::fs::write(&urdf, reference_text().replace("<link name=\"centre_of_pressure\"/>", "").replace(
        "<joint name=\"cop\" type=\"fixed\">\n    <parent link=\"fuselage\"/>\n    <child link=\"centre_of_pressure\"/>\n    <origin xyz=\"-1.0 0 1.8\" rpy=\"0 0 0\"/>\n  </joint>",
        "",
    ))
    .unwrap();
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.toml");
    let e = HelicopterModel::load(&urdf, Some(&p))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no_cop.urdf") && e.contains("centre_of_pressure"),
        "{e}"
    );
}

fn shipped(name: &str) -> HelicopterModel {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters");
    let m = helistab_models::HelicopterModel::load(
        &dir.join(format!("{name}.urdf")),
        Some(&dir.join(format!("{name}.toml"))),
    )
    .unwrap();
    m
}

#[test]
fn shipped_types_load_with_the_figures_their_comments_state() {
    // (name, mass kg, wheelbase FR m, half track LY m, CGX m, CGZ m, mast tilt °, hub-to-tail-hub m)
    for (name, mass, fr, ly, cgx, cgz, tilt, tail) in [
        ("s76", 5307.0, 5.0, 1.22, 4.25, 1.5, 5.0, 8.08),
        ("as332l2", 9300.0, 5.3, 1.5, 4.5, 1.9, 5.0, 9.1),
    ] {
        let m = shipped(name);
        assert_relative_eq!(m.mass, mass, epsilon = 1e-9);
        let g = m.geometry();
        assert_relative_eq!(g.fr(), fr, epsilon = 1e-9);
        assert_relative_eq!(g.ly(), ly, epsilon = 1e-9);
        assert_relative_eq!(m.p_cog_body, Vector3::new(cgx, 0.0, cgz), epsilon = 1e-9);
        let n = m.frames.n_mast_body.unwrap();
        assert_relative_eq!((-n.x).atan2(n.z).to_degrees(), tilt, epsilon = 1e-9);
        let arm = m.frames.p_tail_rotor_body.unwrap().x - m.frames.p_hub_body.unwrap().x;
        assert_relative_eq!(arm, tail, epsilon = 1e-9);
        // Oleos: about 0.1 m static deflection under each wheel's static load (the files' stated design).
        let oleos = m.oleos.expect("oleo parameters");
        // Level statics by hand: N carries m·g·(FR − CGX)/FR, each main m·g·CGX/(2·FR).
        let w_total = m.mass * 9.80665;
        let loads = [
            w_total * (fr - cgx) / fr,
            w_total * cgx / (2.0 * fr),
            w_total * cgx / (2.0 * fr),
        ];
        for ((w, o), f) in [Wheel::N, Wheel::P, Wheel::S]
            .into_iter()
            .zip(oleos)
            .zip(loads)
        {
            let d = o.static_deflection(f);
            assert!((0.08..0.13).contains(&d), "{name} {w:?}: {d} m");
        }
    }
    // The rotors' senses: Sikorsky counter-clockwise, Aérospatiale clockwise (seen from above).
    use helistab_models::forces::rotor_controls::RotorRotation;
    assert_eq!(
        shipped("s76").aero.unwrap().rotor.rotation,
        RotorRotation::CounterClockwise
    );
    assert_eq!(
        shipped("as332l2").aero.unwrap().rotor.rotation,
        RotorRotation::Clockwise
    );
    // The reference type has no oleos (rigid wheels).
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.toml");
    let r = HelicopterModel::load(&reference_path(), Some(&p)).unwrap();
    assert!(r.oleos.is_none());
}

#[test]
fn bad_oleo_parameters_are_named() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/s76.toml"),
    )
    .unwrap();
    let e = params_err(&text.replacen(
        "stiffness_n_per_m = 221000.0",
        "stiffness_n_per_m = -5.0",
        1,
    ));
    assert!(
        e.contains("oleo.p.stiffness_n_per_m") && e.contains("-5"),
        "{e}"
    );
    let e = params_err(&text.replacen("travel_m = 0.25", "travel_m = 0.0", 1));
    assert!(e.contains("oleo.n.travel_m"), "{e}");
}

#[test]
fn fuselage_roll_turns_the_cog_and_the_mast_about_the_centreline() {
    let m = shipped("s76");
    let phi = 2.5f64.to_radians();
    let r = m.with_fuselage_roll(phi).unwrap();
    // Starboard down: the CoG moves to starboard by CGZ·sin φ and drops to CGZ·cos φ.
    assert_relative_eq!(
        r.p_cog_body,
        Vector3::new(4.25, 1.5 * phi.sin(), 1.5 * phi.cos()),
        epsilon = 1e-12
    );
    assert!(
        r.frames.n_mast_body.unwrap().y > 0.0,
        "the mast leans to starboard"
    );
    // The inertia turns with the body: same eigenvalues.
    let e0 = m.inertia_cog_body.symmetric_eigenvalues();
    let e1 = r.inertia_cog_body.symmetric_eigenvalues();
    let (mut a, mut b) = (e0.as_slice().to_vec(), e1.as_slice().to_vec());
    a.sort_by(f64::total_cmp);
    b.sort_by(f64::total_cmp);
    for (x, y) in a.iter().zip(&b) {
        assert_relative_eq!(x, y, max_relative = 1e-12);
    }
    assert_eq!(r.wheels, m.wheels, "the contact points stay");
    assert_relative_eq!(
        r.geometry().p_cog_body().y,
        1.5 * phi.sin(),
        epsilon = 1e-12
    );
}

/// The smallest tilt (rad) about the line through the sphere centres of the axis wheels `a`, `b` at which any of the
/// airframe's shapes meets the deck, lifting the third wheel: each support point (a box's corners, a cylinder's
/// sampled rims, a sphere's centre less its radius) turned about that line while the spheres roll, its height
/// r + z·cos θ + s·sin θ, s its in-plane distance from the line towards the lifting wheel. Written from the support
/// points alone.
fn first_body_touch(m: &HelicopterModel, a: Wheel, b: Wheel, lifting: Wheel) -> f64 {
    let r = m.wheel(a).radius;
    let (pa, pb) = (m.wheel(a).p_centre_body(), m.wheel(b).p_centre_body());
    let e = (pb - pa).normalize();
    let to_lift = m.wheel(lifting).p_centre_body() - pa;
    let mut n = to_lift - e * to_lift.dot(&e);
    n.z = 0.0;
    let n = n.normalize();
    let mut first = std::f64::consts::FRAC_PI_2;
    for c in &m.body_colliders {
        let (points, radius) = c.support_points_body();
        for p in points {
            let (s, z) = ((p - pa).dot(&n), p.z - pa.z);
            // The smallest θ in (0, π/2] with r + z·cos θ + s·sin θ − radius ≤ 0.
            let mut theta = 0.0;
            while theta < first {
                if r + z * theta.cos() + s * theta.sin() - radius <= 0.0 {
                    first = theta;
                    break;
                }
                theta += 1e-4;
            }
        }
    }
    first
}

/// The shipped types' airframe shapes come from their URDFs' `<collision>` elements (cabin, nose, tail boom, rotor
/// head) and clear the deck in a roll about N–P or N–S until past the static tip-over angle (the CoG over the sphere
/// centres' line, atan(d/(h − r))), so that a body contact never decides a tip-over; as the URDF headers say.
#[test]
fn the_shipped_airframes_clear_the_deck_beyond_their_tip_over_angles() {
    for (name, header_deg) in [("reference", 40.1), ("s76", 50.7), ("as332l2", 41.5)] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../scenarios/helicopters/{name}.urdf"));
        let m = load_urdf(&path).unwrap();
        assert_eq!(m.body_colliders.len(), 4, "{name}");
        for (a, b, lifting) in [
            (Wheel::N, Wheel::P, Wheel::S),
            (Wheel::N, Wheel::S, Wheel::P),
        ] {
            let touch = first_body_touch(&m, a, b, lifting).to_degrees();
            let ax = m.geometry().axis(if lifting == Wheel::S {
                helistab_analytic::TipAxis::NP
            } else {
                helistab_analytic::TipAxis::NS
            });
            let tip = (ax.d_cog / (m.geometry().cgz() - m.wheel(a).radius))
                .atan()
                .to_degrees();
            assert!(
                touch > tip + 3.0,
                "{name}: a shape touches at {touch:.1}°, tip-over {tip:.1}°"
            );
            // The header's figure, to its 0.1°.
            assert!(
                (touch - header_deg).abs() < 0.1,
                "{name}: {touch:.2}° against the header's {header_deg}°"
            );
        }
    }
}

/// A `<mesh>` collision is read from a closed STL (relative to the URDF) as the hull of its vertices, scaled; an STL
/// with a hole is refused at its element.
#[test]
fn a_closed_stl_mesh_becomes_a_hull_and_an_open_one_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
    let v = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let stl = |faces: &[[usize; 3]]| {
        let mut s = String::from("solid t\n");
        for f in faces {
            s += "facet normal 0 0 0\nouter loop\n";
            for &i in f {
                s += &format!("vertex {} {} {}\n", v[i][0], v[i][1], v[i][2]);
            }
            s += "endloop\nendfacet\n";
        }
        s + "endsolid t\n"
    };
    std::fs::write(dir.path().join("closed.stl"), stl(&faces)).unwrap();
    std::fs::write(dir.path().join("open.stl"), stl(&faces[..3])).unwrap();
    let with_mesh = |file: &str| {
        reference_text().replace(
            "</robot>",
            &format!(
                r#"<link name="fin"><collision><geometry><mesh filename="{file}" scale="2 2 2"/></geometry></collision></link>
<joint name="fin_joint" type="fixed"><parent link="fuselage"/><child link="fin"/><origin xyz="-9 0 2"/></joint></robot>"#
            ),
        )
    };
    let path = dir.path().join("fin.urdf");
    std::fs::write(&path, with_mesh("closed.stl")).unwrap();
    let m = load_urdf(&path).unwrap();
    let fin = m.body_colliders.iter().find(|c| c.link == "fin").unwrap();
    let helistab_models::ShapeDef::Hull { points } = &fin.shape else {
        panic!("{fin:?}")
    };
    assert_eq!(points.len(), 4);
    assert!(points
        .iter()
        .any(|p| (p.coords - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-12));
    std::fs::write(&path, with_mesh("open.stl")).unwrap();
    let err = load_urdf(&path).unwrap_err().to_string();
    assert!(
        err.contains("fin.urdf")
            && err.contains("link \"fin\" <collision> 1")
            && err.contains("not closed"),
        "{err}"
    );
}
