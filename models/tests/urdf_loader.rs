//! Loading the shipped URDFs, and every kind of bad URDF giving an error that names the file, the element and
//! the value.

use approx::assert_relative_eq;
use helistab_analytic::Wheel;
use helistab_models::{load_urdf, ModelError};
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
}

fn params_err(text: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.toml");
    std::fs::write(&path, text).unwrap();
    let mut m = load_urdf(&reference_path()).unwrap();
    helistab_models::aero::load_aero(&path, &mut m)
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
    let mut m = load_urdf(&reference_path()).unwrap();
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
    helistab_models::aero::load_aero(&p, &mut m).unwrap();
    let a = m.aero.unwrap();
    assert_relative_eq!(a.lift.u_l(), 14.0, epsilon = 1e-6);
}

#[test]
fn bad_parameters_are_named() {
    let e = params_err(&reference_params().replace("a_side_m2 = 30.0", "a_side_m2 = -30.0"));
    assert!(e.contains("drag.a_side_m2") && e.contains("-30"), "{e}");
    let e = params_err(&reference_params().replace("r1_n = 11767.98", "r1_n = 1000.0"));
    assert!(e.contains("lift_mpog") && e.contains("U_L"), "{e}");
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
    let mut m = load_urdf(&urdf).unwrap();
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.toml");
    let e = helistab_models::aero::load_aero(&p, &mut m)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no_cop.urdf") && e.contains("centre_of_pressure"),
        "{e}"
    );
}
