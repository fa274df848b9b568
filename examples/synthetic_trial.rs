//! Generates the synthetic trial `scenarios/trials/s76_synthetic/` with our own simulation (known truth), written
//! as real instruments write their records, for `helistab trial` and its tests:
//!
//!     cargo run --release --example synthetic_trial
//!
//! Two runs of the s76 Foinaven-like aligned scenarios (rigid wheels), on one clock:
//! - 0–10 s the helicopter is off the deck (the wheels read their cells' zero-load readings), excluded;
//! - 10–130 s rotors stationary;
//! - 130–150 s the rotors' run-up to MPOG speed, excluded;
//! - 150–270 s at MPOG (lift fluctuation ±20 %, 10 m/s with Frøya gusts and a 4° updraft, and the lateral cyclic
//!   off centre by [`LATERAL_CYCLIC`], which the trial analysis is not told: the paper's first explanation of the
//!   rotors-turning side force, section 7.1.5).
//!
//! The channels:
//! - wheel loads at 48 Hz (every 5th step): the simulated normal forces + N(0, 50 N), +50 N on P that the declared
//!   tare does not take off; written through each cell's tare and scale ([`TARE`], [`SCALE`]);
//! - MRU at 20 Hz, 2 m forward of and 1 m below the CoG, in marine axes (x forward, y starboard, z down), mounted
//!   turned by [`MISALIGNMENT_DEG`]: accelerometer (a − g) + N(0, 0.01 m/s²), rates + N(0, 0.01 °/s), and its
//!   attitude (roll, pitch, heading from north, the ship's bow at [`HEADING_DEG`]) + N(0, 0.01°); its clock 0.35 s
//!   behind the loads';
//! - anemometer at 10 Hz, 3 m forward of, 10 m to port of and 5 m above the CoG: the air's velocity relative to the
//!   deck there (a ship's anemometer), in knots, its direction 0–360° (the bow wind crosses north), + N(0, 0.2 m/s);
//!   its clock 0.8 s ahead.
//!
//! `truth.json` holds what a correct analysis returns and the noise that bounds how closely; `truth_ros.csv` the
//! simulation's ROS at the load samples.

use helistab::trial::analysis::updraft_for_lift;
use helistab::{runner, scenario};
use helistab_analytic::point_acceleration;
use helistab_models::forces::control_schedule::{ControlInputs, ControlSchedule};
use helistab_models::{DeckAttitude, GaussianNoise};
use nalgebra::{Point3, Vector3};
use std::fmt::Write as _;
use std::path::Path;

const MRU_OFFSET_S: f64 = 0.35;
const WIND_OFFSET_S: f64 = -0.8;
/// The lateral cyclic input at MPOG (–): F_CY = control_y_n · this at the hub.
const LATERAL_CYCLIC: f64 = 0.15;
/// Each cell's reading at zero load and its newtons per unit of reading (N, P, S).
const TARE: [f64; 3] = [312.0, -145.0, 488.0];
const SCALE: [f64; 3] = [1.0, 0.98, 1.02];
/// A load on P that the tare does not take off, N: what the zero-load reading shows.
const UNDECLARED_BIAS_N: [f64; 3] = [0.0, 50.0, 0.0];
/// The MRU's roll, pitch and yaw on the deck, degrees (marine senses).
const MISALIGNMENT_DEG: [f64; 3] = [0.4, -0.6, 1.5];
/// The bow's mean true heading, degrees from north.
const HEADING_DEG: f64 = 250.0;
const AIRBORNE_S: f64 = 10.0;
const RUN_UP_S: f64 = 20.0;
const STATE_S: f64 = 120.0;
/// Noise: loads N, MRU linear m/s², rates °/s, attitude °, wind m/s.
const NOISE: [f64; 5] = [50.0, 0.01, 0.01, 0.01, 0.2];

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = root.join("scenarios/trials/s76_synthetic");
    std::fs::create_dir_all(&out).unwrap();
    let mut noise = GaussianNoise::new(7, 3);
    let (mut loads, mut mru, mut wind, mut truth_ros) = (
        // Each logger's own headers, which the trial file maps to helistab's channels.
        String::from("Time,NoseCell,PortCell,StbdCell\n"),
        String::from("Time,AccX,AccY,AccZ,RateX,RateY,RateZ,Roll,Pitch,Heading\n"),
        String::from("Time,WindSpeed_kn,WindDir,WindVert_kn\n"),
        String::from("time_s,ros_NS,ros_NP,ros_PS\n"),
    );
    // From the MRU to the CoG, deck frame: the MRU sits 2 m forward of (x aft) and 1 m below the CoG.
    let lever = Vector3::new(2.0, 0.0, 1.0);
    // From the anemometer to the CoG, deck frame.
    let lever_wind = Vector3::new(3.0, 10.0, -5.0);
    let [roll, pitch, yaw] = MISALIGNMENT_DEG.map(f64::to_radians);
    let q_deck_unit = DeckAttitude { roll, pitch, yaw }.to_rotation();
    // Marine axes from x aft, y starboard, z up: a half turn about y.
    let marine = |v: Vector3<f64>| Vector3::new(-v.x, v.y, -v.z);
    let (mut lift_sum, mut lift_n, mut mass) = (0.0, 0usize, 0.0);
    // Least-squares sums over the noise-free records: Σa_z², Σ(ΣF + b)·a_z stationary; Σa_z, Σ(ΣF + b) at MPOG.
    let (mut saa, mut sfa, mut sa_mpog, mut sf_mpog) = (0.0, 0.0, 0.0, 0.0);
    let mut v_air_mpog = Vector3::zeros();
    let mut side_force_equivalent = 0.0;
    let mut aero = None;
    for (k, name) in [
        "foinaven_like_aligned_stationary",
        "foinaven_like_aligned_mpog",
    ]
    .iter()
    .enumerate()
    {
        let mut sc = scenario::load(&root.join(format!("scenarios/s76/{name}.toml"))).unwrap();
        // The first run: off the deck, then stationary; the second: the run-up, then MPOG.
        let (t0, lead) = if k == 0 {
            (0.0, AIRBORNE_S)
        } else {
            (AIRBORNE_S + STATE_S, RUN_UP_S)
        };
        sc.duration_s = lead + STATE_S;
        if k == 1 {
            sc.environment.rotors.controls = ControlSchedule::constant(ControlInputs {
                cyclic_lon: 0.0,
                cyclic_lat: LATERAL_CYCLIC,
                pedal: 0.0,
            });
            sc.environment.rotors.spin_up_s = RUN_UP_S;
        }
        let model = sc.helicopter().unwrap();
        mass = model.mass;
        let a = model.aero.unwrap();
        side_force_equivalent =
            a.rotor.k_y * LATERAL_CYCLIC * a.p_hub_body.z / model.geometry().cgz();
        let mast_z = a.n_mast_body.z;
        aero = Some(a);
        let (_, samples) = runner::run(&sc, &model);
        for s in &samples {
            let step = s.sim.step;
            let t = t0 + s.sim.t_mid;
            let in_state = s.sim.t_mid >= lead;
            let deck = sc.deck_motion.state(s.sim.t_mid);
            let q = deck.iso_world_deck.rotation;
            let iso_world_body = deck.iso_world_deck * sc.placement.iso_deck_body();
            let p_cog_world = iso_world_body * Point3::from(model.p_cog_body);
            // The deck point at `lever` from the CoG: its specific force and its velocity, deck axes.
            let point = |lever: &Vector3<f64>| {
                let r = (p_cog_world - q * lever).coords - deck.iso_world_deck.translation.vector;
                let a = point_acceleration(
                    &deck.a_o_world,
                    &deck.w_deck_world,
                    &deck.alpha_deck_world,
                    &r,
                );
                let v = deck.v_o_world + deck.w_deck_world.cross(&r);
                (q.inverse() * (sc.g_world - a), v)
            };
            let air = |lever: &Vector3<f64>| {
                let v_air = sc
                    .environment
                    .wind
                    .as_ref()
                    .unwrap()
                    .v_air_world(s.sim.t_mid);
                q.inverse() * (v_air - point(lever).1)
            };
            if step % 5 == 0 {
                let airborne = k == 0 && !in_state;
                let w = s.sim.wheels;
                let cells: Vec<String> = (0..3)
                    .map(|c| {
                        let load = if airborne { 0.0 } else { w[c].normal };
                        let read = load + UNDECLARED_BIAS_N[c] + NOISE[0] * noise.normal();
                        format!("{:.2}", read / SCALE[c] + TARE[c])
                    })
                    .collect();
                let _ = writeln!(loads, "{t:.6},{}", cells.join(","));
                let r = s.ros_sim.values;
                let _ = writeln!(
                    truth_ros,
                    "{t:.6},{:.6},{:.6},{:.6}",
                    r[0].unwrap_or(f64::NAN),
                    r[1].unwrap_or(f64::NAN),
                    r[2].unwrap_or(f64::NAN)
                );
                if in_state {
                    let a_z = -point(&Vector3::zeros()).0.z;
                    let loads: f64 = (0..3).map(|c| w[c].normal + UNDECLARED_BIAS_N[c]).sum();
                    if k == 0 {
                        saa += a_z * a_z;
                        sfa += loads * a_z;
                    } else {
                        sa_mpog += a_z;
                        sf_mpog += loads;
                        // The truth at the load samples, the ones the analysis averages over.
                        v_air_mpog += air(&Vector3::zeros());
                        lift_sum += s.air.expect("force models at MPOG").lift * mast_z;
                        lift_n += 1;
                    }
                }
            }
            if step % 12 == 0 {
                let (f, _) = point(&lever);
                // The unit reads in its own axes: an accelerometer's a − g, and the rates.
                let f_unit = marine(q_deck_unit.inverse() * -f);
                let w_unit = marine(q_deck_unit.inverse() * (q.inverse() * deck.w_deck_world));
                let att = DeckAttitude::from_rotation(&(q * q_deck_unit));
                let mut cells: Vec<f64> = Vec::new();
                cells.extend(f_unit.iter().map(|x| x + NOISE[1] * noise.normal()));
                cells.extend(
                    w_unit
                        .iter()
                        .map(|x| x.to_degrees() + NOISE[2] * noise.normal()),
                );
                cells.push(att.roll.to_degrees() + NOISE[3] * noise.normal());
                cells.push(att.pitch.to_degrees() + NOISE[3] * noise.normal());
                cells.push(
                    (HEADING_DEG + att.yaw.to_degrees() + NOISE[3] * noise.normal())
                        .rem_euclid(360.0),
                );
                let cells: Vec<String> = cells.iter().map(|x| format!("{x:.6}")).collect();
                let _ = writeln!(mru, "{:.6},{}", t - MRU_OFFSET_S, cells.join(","));
            }
            if step % 24 == 0 {
                let v = air(&lever_wind);
                let knots = 3600.0 / 1852.0;
                let speed = (v.x.hypot(v.y) + NOISE[4] * noise.normal()) * knots;
                let from = (-v.y).atan2(v.x).to_degrees().rem_euclid(360.0);
                let _ = writeln!(
                    wind,
                    "{:.6},{speed:.3},{from:.3},{:.3}",
                    t - WIND_OFFSET_S,
                    (v.z + NOISE[4] * noise.normal()) * knots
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
    // What the analysis must return from noise-free records: the least-squares mass of the simulated loads with
    // the undeclared bias (it sees the bias, and the fuselage's vertical drag in the gusting wind, as weight);
    // the inferred lift m̂·a_z − ΣF over MPOG (the rotor's lift, and that drag again); the updraft the paper's
    // method (Eq. 14 at the mean wind) gives from the true mean wind and that lift.
    let mass_fit = sfa / saa;
    let lift_inferred = (mass_fit * sa_mpog - sf_mpog) / lift_n as f64;
    let lift = lift_sum / lift_n as f64;
    let v = v_air_mpog / lift_n as f64;
    let (u, beta) = (v.x.hypot(v.y), (-v.y).atan2(v.x));
    let updraft = updraft_for_lift(aero.as_ref().unwrap(), u, beta, lift_inferred)
        .unwrap()
        .to_degrees();
    let truth = serde_json::json!({
        "mass_kg": mass,
        "mass_fit_expected_kg": mass_fit,
        "mean_lift_normal_n": lift,
        "lift_expected_n": lift_inferred,
        "updraft_deg": 4.0,
        "updraft_expected_deg": updraft,
        "mpog_wind_m_s": u,
        "mpog_side_force_equivalent_n": side_force_equivalent,
        "undeclared_bias_n": UNDECLARED_BIAS_N,
        "airborne_s": [0.0, AIRBORNE_S],
        "run_up_s": [AIRBORNE_S + STATE_S, AIRBORNE_S + STATE_S + RUN_UP_S],
        "noise": {
            "load_n": NOISE[0],
            "mru_linear_m_s2": NOISE[1],
            "mru_rate_deg_s": NOISE[2],
            "mru_attitude_deg": NOISE[3],
            "wind_m_s": NOISE[4],
        },
    });
    std::fs::write(
        out.join("truth.json"),
        serde_json::to_string_pretty(&truth).unwrap() + "\n",
    )
    .unwrap();
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let interval = |start: f64, end: f64, state: &str| {
        format!("[[interval]]\nstart_s = {start:.1}\nend_s = {end:.1}\nstate = \"{state}\"\n")
    };
    let (a, b, c) = (
        AIRBORNE_S,
        AIRBORNE_S + STATE_S,
        AIRBORNE_S + STATE_S + RUN_UP_S,
    );
    let trial = format!(
        "# Synthetic trial made by `cargo run --release --example synthetic_trial` (see that file for the truth, the\n\
         # noise, the biases and the clock offsets). `helistab trial` on it must recover truth.json.\n\
         helicopter = \"../../helicopters/s76.urdf\"\n\
         helicopter_params = \"../../helicopters/s76.toml\"\n\n\
         [loads]\nfile = \"loads.csv\"\n\
         columns = {{ time = \"Time\", load_N = \"NoseCell\", load_P = \"PortCell\", load_S = \"StbdCell\" }}\n\
         tare = [{}]\nscale = [{}]\n\n\
         [mru]\nfile = \"mru.csv\"\n\
         columns = {{ time = \"Time\", f_x = \"AccX\", f_y = \"AccY\", f_z = \"AccZ\", p = \"RateX\", q = \"RateY\", \
         r = \"RateZ\", roll = \"Roll\", pitch = \"Pitch\", heading = \"Heading\" }}\n\
         time_offset_s = {MRU_OFFSET_S}\nlever_arm_m = [{}]\n\
         axes = \"x_fwd_y_stbd_z_down\"\nlinear = \"accelerometer\"\nmisalignment_deg = [{}]\n\n\
         [anemometer]\nfile = \"wind.csv\"\n\
         columns = {{ time = \"Time\", speed = \"WindSpeed_kn\", from = \"WindDir\", w = \"WindVert_kn\" }}\n\
         time_offset_s = {WIND_OFFSET_S}\nlever_arm_deck_m = [{}]\n\
         speed_unit = \"knots\"\ndirection_format = \"0_360\"\nreference = \"relative\"\nprofile = \"uniform\"\n\n\
         {}\n{}\n{}\n{}",
        list(&TARE),
        list(&SCALE),
        // In the MRU's own (marine) axes, as its installation report gives it.
        list(&[-lever.x, lever.y, -lever.z]),
        list(&MISALIGNMENT_DEG),
        list(lever_wind.as_slice()),
        interval(0.0, a, "exclude"),
        interval(a, b, "stationary"),
        interval(b, c, "exclude"),
        interval(c, c + STATE_S, "mpog"),
    );
    std::fs::write(out.join("trial.toml"), trial).unwrap();
    println!("wrote {}", out.display());
}
