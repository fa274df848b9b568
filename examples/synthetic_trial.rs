//! Generates the synthetic trial `scenarios/trials/s76_synthetic/` with our own simulation (known truth), for
//! `helistab trial` and its test:
//!
//!     cargo run --release --example synthetic_trial
//!
//! Two runs of the s76 Foinaven-like aligned scenarios (rigid wheels): 120 s with the rotors stationary, then 120 s
//! at MPOG (lift fluctuation ±20 %, 10 m/s with Frøya gusts and a 4° updraft, and the lateral cyclic off centre by
//! [`LATERAL_CYCLIC`], which the trial analysis is not told: the paper's first explanation of the rotors-turning side
//! force, section 7.1.5). Channels as a trial records them:
//! - wheel loads at 48 Hz (every 5th step): the simulated normal forces + N(0, 50 N) noise, +50 N bias on P;
//! - MRU at 20 Hz, 2 m forward of and 1 m below the CoG: specific force (deck axes) + N(0, 0.01 m/s²), angular
//!   rates + N(0, 0.01 °/s), its clock 0.35 s behind the loads' (the trial file corrects it);
//! - anemometer at 10 Hz, 3 m forward of, 10 m to port of and 5 m above the CoG: the air's velocity relative to the
//!   deck there (what a ship's anemometer measures) + N(0, 0.2 m/s), its clock 0.8 s ahead.
//!
//! The truth (mass, mean deck-normal lift over MPOG, updraft, the unmodelled side force's equivalent at the CoG,
//! F_CY·z_hub/CGZ, and the sim's ROS at the load samples) goes to `truth.json` and `truth_ros.csv`.

use helistab::{runner, scenario};
use helistab_analytic::point_acceleration;
use helistab_models::forces::control_schedule::{ControlInputs, ControlSchedule};
use helistab_models::GaussianNoise;
use nalgebra::{Point3, Vector3};
use std::fmt::Write as _;
use std::path::Path;

const MRU_OFFSET_S: f64 = 0.35;
const WIND_OFFSET_S: f64 = -0.8;
/// The lateral cyclic input at MPOG (–): F_CY = control_y_n · this at the hub.
const LATERAL_CYCLIC: f64 = 0.15;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = root.join("scenarios/trials/s76_synthetic");
    std::fs::create_dir_all(&out).unwrap();
    let mut noise = GaussianNoise::new(7, 3);
    let (mut loads, mut mru, mut wind, mut truth_ros) = (
        String::from("time_s,load_N_n,load_P_n,load_S_n\n"),
        String::from("time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s\n"),
        String::from("time_s,speed_m_s,from_deg,w_m_s\n"),
        String::from("time_s,ros_NS,ros_NP,ros_PS\n"),
    );
    // From the MRU to the CoG, deck frame: the MRU sits 2 m forward of (x aft) and 1 m below the CoG.
    let lever = Vector3::new(2.0, 0.0, 1.0);
    // From the anemometer to the CoG, deck frame.
    let lever_wind = Vector3::new(3.0, 10.0, -5.0);
    let (mut lift_sum, mut lift_n, mut mass) = (0.0, 0usize, 0.0);
    let mut side_force_equivalent = 0.0;
    for (k, name) in [
        "foinaven_like_aligned_stationary",
        "foinaven_like_aligned_mpog",
    ]
    .iter()
    .enumerate()
    {
        let mut sc = scenario::load(&root.join(format!("scenarios/s76/{name}.toml"))).unwrap();
        sc.duration_s = 120.0;
        if k == 1 {
            sc.environment.rotors.controls = ControlSchedule::constant(ControlInputs {
                cyclic_lon: 0.0,
                cyclic_lat: LATERAL_CYCLIC,
                pedal: 0.0,
            });
        }
        let model = sc.helicopter().unwrap();
        mass = model.mass;
        let aero = model.aero.as_ref().unwrap();
        side_force_equivalent =
            aero.rotor.k_y * LATERAL_CYCLIC * aero.p_hub_body.z / model.geometry().cgz();
        let mast_z = model.aero.as_ref().unwrap().n_mast_body.z;
        let (_, samples) = runner::run(&sc, &model);
        let t0 = 120.0 * k as f64;
        for s in &samples {
            let step = s.sim.step;
            let t = t0 + s.sim.t_mid;
            if k == 1 {
                if let Some(a) = s.air {
                    lift_sum += a.lift * mast_z;
                    lift_n += 1;
                }
            }
            if step % 5 == 0 {
                let w = s.sim.wheels;
                let _ = writeln!(
                    loads,
                    "{t:.6},{:.2},{:.2},{:.2}",
                    w[0].normal + 50.0 * noise.normal(),
                    w[1].normal + 50.0 + 50.0 * noise.normal(),
                    w[2].normal + 50.0 * noise.normal()
                );
                let r = s.ros_sim.values;
                let _ = writeln!(
                    truth_ros,
                    "{t:.6},{:.6},{:.6},{:.6}",
                    r[0].unwrap_or(f64::NAN),
                    r[1].unwrap_or(f64::NAN),
                    r[2].unwrap_or(f64::NAN)
                );
            }
            if step % 12 == 0 {
                // Specific force at the MRU point of the deck, deck axes: f = g − a_point.
                let deck = sc.deck_motion.state(s.sim.t_mid);
                let q = deck.iso_world_deck.rotation;
                let iso_world_body = deck.iso_world_deck * sc.placement.iso_deck_body();
                let p_cog_world = iso_world_body * Point3::from(model.p_cog_body);
                let p_mru_world = p_cog_world - q * lever;
                let r = p_mru_world.coords - deck.iso_world_deck.translation.vector;
                let a = point_acceleration(
                    &deck.a_o_world,
                    &deck.w_deck_world,
                    &deck.alpha_deck_world,
                    &r,
                );
                let f = q.inverse() * (sc.g_world - a);
                let w = q.inverse() * deck.w_deck_world;
                let _ = writeln!(
                    mru,
                    "{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
                    t - MRU_OFFSET_S,
                    f.x + 0.01 * noise.normal(),
                    f.y + 0.01 * noise.normal(),
                    f.z + 0.01 * noise.normal(),
                    w.x.to_degrees() + 0.01 * noise.normal(),
                    w.y.to_degrees() + 0.01 * noise.normal(),
                    w.z.to_degrees() + 0.01 * noise.normal()
                );
            }
            if step % 24 == 0 {
                // The air relative to the deck point at the anemometer, deck axes.
                let deck = sc.deck_motion.state(s.sim.t_mid);
                let q = deck.iso_world_deck.rotation;
                let iso_world_body = deck.iso_world_deck * sc.placement.iso_deck_body();
                let p_cog_world = iso_world_body * Point3::from(model.p_cog_body);
                let r =
                    (p_cog_world - q * lever_wind).coords - deck.iso_world_deck.translation.vector;
                let v_point_world = deck.v_o_world + deck.w_deck_world.cross(&r);
                let v = q.inverse()
                    * (sc
                        .environment
                        .wind
                        .as_ref()
                        .unwrap()
                        .v_air_world(s.sim.t_mid)
                        - v_point_world);
                let speed = v.x.hypot(v.y) + 0.2 * noise.normal();
                let from = (-v.y).atan2(v.x).to_degrees();
                let _ = writeln!(
                    wind,
                    "{:.6},{speed:.3},{from:.3},{:.3}",
                    t - WIND_OFFSET_S,
                    v.z + 0.2 * noise.normal()
                );
            }
        }
    }
    for (file, text) in [
        ("loads.csv", &loads),
        ("mru.csv", &mru),
        ("wind.csv", &wind),
        ("truth_ros.csv", &truth_ros),
    ] {
        std::fs::write(out.join(file), text).unwrap();
    }
    let truth = format!(
        "{{\n  \"mass_kg\": {mass},\n  \"mean_lift_normal_n\": {},\n  \"updraft_deg\": 4.0,\n  \"mpog_side_force_equivalent_n\": {side_force_equivalent}\n}}\n",
        lift_sum / lift_n as f64
    );
    std::fs::write(out.join("truth.json"), truth).unwrap();
    let trial = format!(
        "# Synthetic trial made by `cargo run --release --example synthetic_trial` (see that file for the truth, the\n\
         # noise, the biases and the clock offsets). `helistab trial` on it must recover the truth in truth.json.\n\
         helicopter = \"../../helicopters/s76.urdf\"\n\
         helicopter_params = \"../../helicopters/s76.toml\"\n\n\
         [loads]\nfile = \"loads.csv\"\n\n\
         [mru]\nfile = \"mru.csv\"\ntime_offset_s = {MRU_OFFSET_S}\nlever_arm_deck_m = [{}, {}, {}]\n\n\
         [anemometer]\nfile = \"wind.csv\"\ntime_offset_s = {WIND_OFFSET_S}\nlever_arm_deck_m = [{}, {}, {}]\n\n\
         [[mpog]]\nstart_s = 120.0\nend_s = 240.0\n",
        lever.x, lever.y, lever.z, lever_wind.x, lever_wind.y, lever_wind.z
    );
    std::fs::write(out.join("trial.toml"), trial).unwrap();
    println!("wrote {}", out.display());
}
