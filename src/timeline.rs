//! The timeline (paper step 7): easing from wall time to morph time, and keyframe instants.
//!
//! The schedule along each path (when a vertex leaves and arrives) belongs to the path method
//! (see [`crate::paths`]); the timeline only maps the animation's clock onto it.

use std::str::FromStr;

/// How wall time maps onto morph time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Easing {
    /// Constant speed.
    Linear,
    /// Slow start.
    EaseIn,
    /// Slow end.
    EaseOut,
    /// Slow start and end (cubic smoothstep).
    #[default]
    EaseInOut,
}

impl Easing {
    /// Morph time t in [0, 1] at wall time `x` in [0, 1].
    pub fn apply(self, x: f64) -> f64 {
        let x = x.clamp(0.0, 1.0);
        match self {
            Easing::Linear => x,
            Easing::EaseIn => x * x * x,
            Easing::EaseOut => 1.0 - (1.0 - x).powi(3),
            Easing::EaseInOut => x * x * (3.0 - 2.0 * x),
        }
    }
}

impl FromStr for Easing {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "linear" => Ok(Easing::Linear),
            "ease-in" => Ok(Easing::EaseIn),
            "ease-out" => Ok(Easing::EaseOut),
            "ease-in-out" => Ok(Easing::EaseInOut),
            _ => Err(format!(
                "unknown easing '{s}' (linear, ease-in, ease-out, ease-in-out)"
            )),
        }
    }
}

/// `n` evenly spaced wall-clock instants from 0 to 1 (n ≥ 2).
pub fn key_times(n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n).map(|i| i as f64 / (n - 1) as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn easings_fix_the_ends_and_are_monotone() {
        for e in [
            Easing::Linear,
            Easing::EaseIn,
            Easing::EaseOut,
            Easing::EaseInOut,
        ] {
            assert_eq!(e.apply(0.0), 0.0);
            assert_eq!(e.apply(1.0), 1.0);
            let v: Vec<f64> = key_times(50).into_iter().map(|x| e.apply(x)).collect();
            assert!(v.windows(2).all(|w| w[1] >= w[0]), "{e:?}");
        }
        assert!(Easing::EaseInOut.apply(0.1) < 0.1);
    }
}
