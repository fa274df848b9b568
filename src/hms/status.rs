//! The status lights of the HCA standard: the landing status from the motion limits and the MSI/WSI limit (with the
//! 30 s persistence of Rev 9c), the SHR limit with its 2-min and 10-min tests, and the on-deck status from the wind
//! relative to a landed helicopter's nose.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Light {
    Off,
    Blue,
    Amber,
    Red,
}

impl Light {
    /// The light's colour on a display (sRGB): grey, blue, amber, red.
    pub fn rgb(self) -> [u8; 3] {
        match self {
            Light::Off => [150, 150, 150],
            Light::Blue => [40, 90, 220],
            Light::Amber => [240, 160, 0],
            Light::Red => [210, 30, 30],
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Light::Off => "off",
            Light::Blue => "blue",
            Light::Amber => "amber",
            Light::Red => "red",
        }
    }
}

/// A condition that changes the status only once its new value has held for `hold_s` (the MSI/WSI exceedance's
/// 30 s): a flicker of shorter exceedances does not light the amber, nor a shorter clearance put it out.
#[derive(Debug, Clone, Copy)]
pub struct Persistent {
    hold_s: f64,
    state: bool,
    /// Since when the raw condition has differed from `state`.
    changing_since: Option<f64>,
}

impl Persistent {
    pub fn new(hold_s: f64) -> Self {
        Persistent {
            hold_s,
            state: false,
            changing_since: None,
        }
    }

    /// The raw condition at time `t`; returns the persistent one.
    pub fn update(&mut self, t: f64, raw: bool) -> bool {
        if raw == self.state {
            self.changing_since = None;
        } else {
            let since = *self.changing_since.get_or_insert(t);
            if t - since >= self.hold_s {
                self.state = raw;
                self.changing_since = None;
            }
        }
        self.state
    }
}

/// The SHR limit's hysteresis, on the SHR rounded to 0.1: over when SHR ≥ limit and its 2-min minimum ≥ limit; back
/// within when SHR < limit and its 10-min mean (itself rounded to 0.1) < limit.
#[derive(Debug, Clone, Copy, Default)]
pub struct ShrLimit {
    over: bool,
}

impl ShrLimit {
    pub fn update(&mut self, shr: f64, min_2min: f64, mean_10min: f64, limit: f64) -> bool {
        if !self.over && shr >= limit && min_2min >= limit {
            self.over = true;
        } else if self.over && shr < limit && mean_10min < limit {
            self.over = false;
        }
        self.over
    }
}

/// The on-deck status from the 2-min mean wind `v_kt` and the relative wind direction `r_deg` (|°| off the nose):
/// the first rule that applies.
pub fn on_deck(v_kt: f64, r_deg: f64) -> Light {
    let r = r_deg.abs();
    if v_kt < 15.0 || r < 25.0 {
        Light::Blue
    } else if r >= 45.0 {
        if v_kt < 20.0 {
            Light::Amber
        } else {
            Light::Red
        }
    } else if v_kt >= 35.0 {
        if r < 30.0 {
            Light::Amber
        } else {
            Light::Red
        }
    } else if v_kt >= 20.0 + (45.0 - r) {
        Light::Red
    } else if v_kt >= 15.0 + (45.0 - r) {
        Light::Amber
    } else {
        Light::Blue
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exceedance_lights_the_amber_only_after_30_s_and_a_clearance_puts_it_out_after_30_s() {
        let mut p = Persistent::new(30.0);
        assert!(!p.update(0.0, true));
        assert!(!p.update(29.9, true));
        assert!(p.update(30.0, true));
        // A 20 s clearance does not put it out; a new exceedance before 30 s restarts nothing.
        assert!(p.update(40.0, false));
        assert!(p.update(60.0, true));
        assert!(p.update(61.0, false));
        assert!(p.update(90.9, false));
        assert!(!p.update(91.0, false));
    }

    #[test]
    fn the_shr_limit_needs_its_2_min_minimum_to_go_over_and_its_10_min_mean_to_come_back() {
        let mut s = ShrLimit::default();
        assert!(
            !s.update(1.0, 0.9, 0.8, 1.0),
            "the 2-min minimum is under the limit"
        );
        assert!(
            s.update(1.0, 1.0, 0.8, 1.0),
            "SHR and its 2-min minimum at the limit"
        );
        assert!(
            s.update(0.9, 0.9, 1.0, 1.0),
            "the 10-min mean still at the limit"
        );
        assert!(!s.update(0.9, 0.9, 0.9, 1.0));
    }

    /// Each rule at its boundary.
    #[test]
    fn the_on_deck_rules_at_their_boundaries() {
        assert_eq!(on_deck(14.9, 90.0), Light::Blue);
        assert_eq!(on_deck(50.0, 24.9), Light::Blue);
        assert_eq!(on_deck(15.0, 45.0), Light::Amber);
        assert_eq!(on_deck(19.9, -45.0), Light::Amber);
        assert_eq!(on_deck(20.0, 45.0), Light::Red);
        assert_eq!(on_deck(35.0, 29.9), Light::Amber);
        assert_eq!(on_deck(35.0, 30.0), Light::Red);
        // 25° < r < 45° under 35 kt: red from 20 + (45 − r), amber from 15 + (45 − r).
        assert_eq!(on_deck(30.0, 35.0), Light::Red);
        assert_eq!(on_deck(29.9, 35.0), Light::Amber);
        assert_eq!(on_deck(25.0, 35.0), Light::Amber);
        assert_eq!(on_deck(24.9, 35.0), Light::Blue);
    }
}
