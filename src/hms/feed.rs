//! The instruments' records carried to the helideck centre, sample by sample, for the monitor.
//!
//! - **Motion.** The specific force at the centre is the MRU's less the rigid-body transfer terms,
//!   f_C = f_MRU − (α × r + ω × (ω × r)), r from the MRU to the centre in deck axes, α the central difference of the
//!   rate samples (one-sided across a gap): a sample is ready once the next has been read. Heave at the centre is
//!   the MRU's plus the vertical of the lever arm turned by the attitude, (R r)_z − r_z, and its rate the MRU's plus
//!   (R (ω × r))_z.
//! - **Wind.** The anemometer's wind is made the true wind over ground (the ship's velocity added, or a true-wind
//!   sensor's turned into ship axes; a speed over ground under 2 kt is taken as 0), carried from the anemometer's
//!   height to the helideck's + 10 m by the power law (h₂/h₁)^0.13, made the wind over the deck again (the ship's
//!   velocity taken off) and at the centre (v_C = v_A − ω × r). Its horizontal speed and where it comes from off the
//!   bow are what the monitor is given.

use super::monitor::MotionSample;
use super::quality::{Quality, StuckWatch};
use super::quantities::KT_PER_M_S;
use crate::error::HarnessError;
use crate::instruments::wind_axes::{air_over_ground_ship, ne_to_ship};
use crate::instruments::{AnemometerStream, MruSample, MruStream, Streamed, WindSample};
use helistab_analytic::point_acceleration;
use helistab_models::DeckAttitude;
use nalgebra::Vector3;

/// The longest interval between samples that is not a gap, s (the windows' coverage counts the same).
pub const MAX_STEP_S: f64 = 1.0;

/// What the wind's conversion needs besides the record.
#[derive(Debug, Clone, Copy)]
pub struct WindFrame {
    pub true_wind: bool,
    /// The ship's velocity over ground (north, east), m/s; zero under 2 kt.
    pub ship_velocity_ne: [f64; 2],
    /// The bow's heading when the MRU has no heading channel, degrees from north.
    pub declared_heading_deg: Option<f64>,
    /// (h₂/h₁)^0.13.
    pub height_factor: f64,
    /// From the anemometer to the helideck centre, deck axes, m.
    pub r_anemometer_deck: Vector3<f64>,
}

/// A wind sample at the helideck centre at helideck height + 10 m.
#[derive(Debug, Clone, Copy)]
pub struct WindAt {
    pub t: f64,
    pub speed_kt: f64,
    pub from_bow_deg: f64,
}

/// The MRU's stream with its one-sample look-ahead and its checks.
pub struct MotionFeed {
    stream: MruStream,
    r_deck: Vector3<f64>,
    stuck: StuckWatch,
    /// The last two good samples: the one before the one waiting, and the one waiting for its successor.
    before: Option<MruSample>,
    waiting: Option<MruSample>,
    ended: bool,
    /// The latest sample's rate and heading, for the wind's conversion.
    pub latest_w_deck: Vector3<f64>,
    pub latest_heading_deg: Option<f64>,
    pub last_t: Option<f64>,
}

impl MotionFeed {
    pub fn new(stream: MruStream, r_deck: Vector3<f64>) -> Self {
        let channels: Vec<String> = stream.names().to_vec();
        MotionFeed {
            stuck: StuckWatch::new(&channels[1..]),
            stream,
            r_deck,
            before: None,
            waiting: None,
            ended: false,
            latest_w_deck: Vector3::zeros(),
            latest_heading_deg: None,
            last_t: None,
        }
    }

    pub fn has_heave(&self) -> bool {
        self.stream.has("heave") && self.stream.has("heave_rate")
    }

    /// The next motion sample at the centre: `Ok(Some(Ok(s)))`, `Ok(Some(Err(())))` when the record has nothing
    /// new yet (following), `Ok(None)` at its end.
    pub fn next(
        &mut self,
        quality: &mut Quality,
    ) -> Result<Option<Result<MotionSample, ()>>, HarnessError> {
        loop {
            if self.ended {
                return Ok(self.waiting.take().map(|w| Ok(self.at_centre(&w, None))));
            }
            match self.stream.next_sample()? {
                None => self.ended = true,
                Some(Streamed::Pending) => return Ok(Some(Err(()))),
                Some(Streamed::Fault(f)) => {
                    let t = self.last_t.unwrap_or(0.0);
                    quality.note("mru", "fault", &f.column, &f.message, t, f.line);
                }
                Some(Streamed::Sample(s)) => {
                    if let Some((channel, held)) =
                        self.stuck.push(s.t, &self.stream.last_values()[1..])
                    {
                        let why = format!("bit-identical for {held:.1} s");
                        quality.note("mru", "stuck", channel, &why, s.t, s.line);
                        continue;
                    }
                    if let Some(t0) = self.last_t {
                        if s.t - t0 > MAX_STEP_S {
                            quality.gap("mru", t0, s.t, s.line);
                        }
                    }
                    self.last_t = Some(s.t);
                    self.latest_w_deck = s.w_deck;
                    self.latest_heading_deg = s.heading_deg;
                    let ready = self.waiting.take().map(|w| self.at_centre(&w, Some(&s)));
                    self.waiting = Some(s);
                    if let Some(m) = ready {
                        return Ok(Some(Ok(m)));
                    }
                }
            }
        }
    }

    /// `m` at the centre; `next` the sample after it, for α's central difference.
    fn at_centre(&mut self, m: &MruSample, next: Option<&MruSample>) -> MotionSample {
        let near = |a: &MruSample, b: &MruSample| (b.t - a.t).abs() <= MAX_STEP_S;
        let before = self.before.filter(|b| near(b, m));
        let after = next.filter(|n| near(m, n));
        let alpha = match (before, after) {
            (Some(b), Some(a)) => (a.w_deck - b.w_deck) / (a.t - b.t),
            (Some(b), None) => (m.w_deck - b.w_deck) / (m.t - b.t),
            (None, Some(a)) => (a.w_deck - m.w_deck) / (a.t - m.t),
            (None, None) => Vector3::zeros(),
        };
        self.before = Some(*m);
        let r = self.r_deck;
        let f = m.f_deck - point_acceleration(&Vector3::zeros(), &m.w_deck, &alpha, &r);
        let q = m
            .q_level_deck
            .expect("the HMS needs the attitude channels (checked)");
        let att = DeckAttitude::from_rotation(&q);
        MotionSample {
            t: m.t,
            f_deck: [f.x, f.y, f.z],
            roll: att.roll,
            pitch: att.pitch,
            heave_m: m.heave_m.map(|h| h + (q * r).z - r.z),
            heave_rate_m_s: m.heave_rate_m_s.map(|v| v + (q * m.w_deck.cross(&r)).z),
        }
    }
}

/// The anemometer's stream with its checks.
pub struct WindFeed {
    stream: AnemometerStream,
    frame: WindFrame,
    stuck: StuckWatch,
    pub last_t: Option<f64>,
}

impl WindFeed {
    pub fn new(stream: AnemometerStream, frame: WindFrame) -> Self {
        WindFeed {
            stuck: StuckWatch::new(&["speed_m_s".into(), "from_deg".into()]),
            stream,
            frame,
            last_t: None,
        }
    }

    /// As [`MotionFeed::next`]; `motion` gives the deck's rate and the bow's heading at the latest MRU sample.
    pub fn next(
        &mut self,
        quality: &mut Quality,
        w_deck: &Vector3<f64>,
        heading_deg: Option<f64>,
    ) -> Result<Option<Result<WindAt, ()>>, HarnessError> {
        loop {
            match self.stream.next_sample()? {
                None => return Ok(None),
                Some(Streamed::Pending) => return Ok(Some(Err(()))),
                Some(Streamed::Fault(f)) => {
                    let t = self.last_t.unwrap_or(0.0);
                    quality.note("anemometer", "fault", &f.column, &f.message, t, f.line);
                }
                Some(Streamed::Sample(s)) => {
                    if let Some((channel, held)) = self.stuck.push(s.t, &[s.speed_m_s, s.from_deg])
                    {
                        let why = format!("bit-identical for {held:.1} s");
                        quality.note("anemometer", "stuck", channel, &why, s.t, s.line);
                        continue;
                    }
                    if let Some(t0) = self.last_t {
                        if s.t - t0 > MAX_STEP_S {
                            quality.gap("anemometer", t0, s.t, s.line);
                        }
                    }
                    self.last_t = Some(s.t);
                    let heading = heading_deg
                        .or(self.frame.declared_heading_deg)
                        .unwrap_or(0.0);
                    return Ok(Some(Ok(wind_at_centre(&s, &self.frame, w_deck, heading))));
                }
            }
        }
    }
}

/// One anemometer sample as the wind over the deck at the helideck centre, at helideck height + 10 m.
pub fn wind_at_centre(
    s: &WindSample,
    frame: &WindFrame,
    w_deck: &Vector3<f64>,
    heading_deg: f64,
) -> WindAt {
    let psi = heading_deg.to_radians();
    let [vn, ve] = frame.ship_velocity_ne;
    let ship = ne_to_ship(vn, ve, psi);
    let over_ground = air_over_ground_ship(
        s.speed_m_s,
        s.from_deg.to_radians(),
        frame.true_wind,
        psi,
        ship,
    );
    let k = frame.height_factor;
    let (fwd, stbd) = (k * over_ground.0 - ship.0, k * over_ground.1 - ship.1);
    // Deck axes (x aft, y starboard), then the deck's rotation between the anemometer and the centre.
    let v_deck = Vector3::new(-fwd, stbd, 0.0) - w_deck.cross(&frame.r_anemometer_deck);
    let (fwd, stbd) = (-v_deck.x, v_deck.y);
    WindAt {
        t: s.t,
        speed_kt: fwd.hypot(stbd) * KT_PER_M_S,
        from_bow_deg: (-stbd).atan2(-fwd).to_degrees(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(true_wind: bool, ship_ne: [f64; 2], k: f64) -> WindFrame {
        WindFrame {
            true_wind,
            ship_velocity_ne: ship_ne,
            declared_heading_deg: None,
            height_factor: k,
            r_anemometer_deck: Vector3::zeros(),
        }
    }

    fn sample(speed: f64, from: f64) -> WindSample {
        WindSample {
            line: 2,
            t: 0.0,
            speed_m_s: speed,
            from_deg: from,
            w_m_s: 0.0,
        }
    }

    /// Worked by hand: a relative wind on a still ship is only scaled by the height factor; a ship making 10 m/s
    /// north in a relative head wind of 10 m/s is in still air, and meets its own 10 m/s head wind whatever the height; a true wind of 10 m/s
    /// from the east on that ship is, over its deck, √200 m/s from 45° off the starboard bow, and with the height
    /// factor k the true part scales while the ship's does not.
    #[test]
    fn the_wind_over_the_deck_is_worked_by_hand() {
        let w0 = Vector3::zeros();
        let kt = KT_PER_M_S;
        let a = wind_at_centre(&sample(10.0, 30.0), &frame(false, [0.0; 2], 1.2), &w0, 0.0);
        assert!((a.speed_kt - 12.0 * kt).abs() < 1e-9 && (a.from_bow_deg - 30.0).abs() < 1e-9);
        let b = wind_at_centre(
            &sample(10.0, 0.0),
            &frame(false, [10.0, 0.0], 1.2),
            &w0,
            0.0,
        );
        assert!((b.speed_kt - 10.0 * kt).abs() < 1e-9 && b.from_bow_deg.abs() < 1e-9);
        let c = wind_at_centre(
            &sample(10.0, 90.0),
            &frame(true, [10.0, 0.0], 1.0),
            &w0,
            0.0,
        );
        assert!(
            (c.speed_kt - 200f64.sqrt() * kt).abs() < 1e-9 && (c.from_bow_deg - 45.0).abs() < 1e-9
        );
        let d = wind_at_centre(
            &sample(10.0, 90.0),
            &frame(true, [10.0, 0.0], 1.1),
            &w0,
            0.0,
        );
        assert!((d.speed_kt - 11f64.hypot(10.0) * kt).abs() < 1e-9);
        // The same true wind on a ship heading east with no way on comes from dead ahead.
        let e = wind_at_centre(&sample(10.0, 90.0), &frame(true, [0.0; 2], 1.0), &w0, 90.0);
        assert!(e.from_bow_deg.abs() < 1e-9);
    }

    /// A deck turning steadily about its x axis at ω, the MRU 10 m to port of the centre (r = (0, 10, 0) to it):
    /// the centre feels the MRU's specific force less the centripetal ω × (ω × r) = −ω² r, so f_C,y = +ω²·10, and
    /// it rises at (ω × r)_z = 10 ω; α is 0, so the central difference must not invent one.
    #[test]
    fn the_motion_is_carried_to_the_centre_by_hand() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("mru.csv");
        let w_deg = 2.0f64;
        let mut text = String::from(
            "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s,roll_deg,pitch_deg,heave_m,heave_rate_m_s\n",
        );
        for k in 0..6 {
            text += &format!("{},0,0,-9.81,{w_deg},0,0,0,0,0,0\n", k as f64 * 0.5);
        }
        std::fs::write(&path, &text).unwrap();
        let toml = "file = \"mru.csv\"\nlever_arm_deck_m = [0.0, 10.0, 0.0]\n";
        let file: crate::instruments::declaration::MruFile = toml::from_str(toml).unwrap();
        let check = crate::io::Check {
            file: &path,
            text: toml,
        };
        let stream = MruStream::open(&path, &file, 9.81, &check, false).unwrap();
        let mut feed = MotionFeed::new(stream, Vector3::new(0.0, 10.0, 0.0));
        let mut q = Quality::default();
        let w = w_deg.to_radians();
        let mut n = 0;
        while let Some(Ok(m)) = feed.next(&mut q).unwrap() {
            assert!((m.f_deck[0]).abs() < 1e-12, "{m:?}");
            assert!((m.f_deck[1] - w * w * 10.0).abs() < 1e-12, "{m:?}");
            assert!((m.f_deck[2] + 9.81).abs() < 1e-12, "{m:?}");
            assert!(
                (m.heave_rate_m_s.unwrap() - 10.0 * w).abs() < 1e-12,
                "{m:?}"
            );
            assert_eq!(m.heave_m, Some(0.0));
            n += 1;
        }
        assert_eq!(n, 6, "every sample comes out, the last without a successor");
        assert!(q.spans.is_empty());
    }
}
