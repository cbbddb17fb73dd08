//! Pulse-width modulation of on/off jets (the AUDASS paper's PWM).
//!
//! A control period of `n1` samples of `sample_s` each (the paper: 10 samples of 0.01 s, a
//! 0.1 s period) turns each thruster level `u` in `[-1, 1]` into an on-time that gives the same
//! impulse as the continuous level would over the period: `t = |u| n1 sample_s`, rounded to a
//! whole number of samples. A pulse shorter than the valves' minimum pulse width cannot be
//! made; what such a pulse (and the rounding) leaves out is either dropped
//! ([`Remainder::Discard`], the paper's modulator) or carried into the next period's level
//! ([`Remainder::Carry`], an error-feedback (sigma-delta) modulator: over many periods the
//! impulse delivered equals the impulse asked for, to within one sample, and small levels
//! come out as occasional minimum pulses instead of none).
//!
//! Each pair's signed level goes to one of its two jets: positive to jet `2p`, negative to jet
//! `2p + 1`; the other stays shut.

use crate::ControlError;

/// What happens to the part of a level a whole number of samples cannot give.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Remainder {
    /// Dropped (the paper's modulator): levels under the minimum pulse give nothing.
    Discard,
    /// Carried into the next period (error feedback), so the impulse is kept on average.
    Carry,
}

/// PWM settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PwmConfig {
    /// Sample time, seconds. The paper: 0.01.
    pub sample_s: f64,
    /// Samples per control period. The paper: 10.
    pub n1: u32,
    /// Shortest on-time a valve can make, seconds (rounded up to whole samples).
    pub min_pulse_s: f64,
    /// Rounding remainder policy.
    pub remainder: Remainder,
}

impl Default for PwmConfig {
    fn default() -> Self {
        Self {
            sample_s: 0.01,
            n1: 10,
            min_pulse_s: 0.01,
            remainder: Remainder::Discard,
        }
    }
}

impl PwmConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), ControlError> {
        if !(self.sample_s.is_finite() && self.sample_s > 0.0) {
            return Err(ControlError::InvalidConfig {
                field: "sample_s",
                value: self.sample_s,
                why: "must be finite and > 0",
            });
        }
        if self.n1 == 0 {
            return Err(ControlError::InvalidConfig {
                field: "n1",
                value: 0.0,
                why: "a period needs at least one sample",
            });
        }
        if !(self.min_pulse_s.is_finite()
            && self.min_pulse_s >= 0.0
            && self.min_pulse_s <= self.period_s())
        {
            return Err(ControlError::InvalidConfig {
                field: "min_pulse_s",
                value: self.min_pulse_s,
                why: "must be finite, >= 0 and at most one period",
            });
        }
        Ok(())
    }

    /// The control period `n1 sample_s`, seconds.
    pub fn period_s(&self) -> f64 {
        f64::from(self.n1) * self.sample_s
    }
}

/// The modulator of `pairs` signed levels (it keeps each pair's carried remainder).
#[derive(Debug, Clone)]
pub struct Pwm {
    config: PwmConfig,
    min_samples: u32,
    carried: Vec<f64>,
}

impl Pwm {
    /// A modulator for `pairs` opposed jet pairs.
    pub fn new(config: PwmConfig, pairs: usize) -> Result<Self, ControlError> {
        config.validate()?;
        let min_samples = (config.min_pulse_s / config.sample_s - 1e-9)
            .ceil()
            .max(0.0) as u32;
        Ok(Self {
            config,
            min_samples,
            carried: vec![0.0; pairs],
        })
    }

    /// The settings.
    pub fn config(&self) -> &PwmConfig {
        &self.config
    }

    /// Forgets carried remainders (after the jets were forced off).
    pub fn reset(&mut self) {
        self.carried.iter_mut().for_each(|c| *c = 0.0);
    }

    /// The samples each jet is open this period for the pairs' signed `levels` (each clamped
    /// to `[-1, 1]`), written into `samples` (two jets per pair: `2p` positive, `2p + 1`
    /// negative). Multiply by [`PwmConfig::sample_s`] for seconds.
    pub fn modulate(&mut self, levels: &[f64], samples: &mut [u32]) -> Result<(), ControlError> {
        if levels.len() != self.carried.len() {
            return Err(ControlError::SizeMismatch {
                what: "pair levels",
                expected: self.carried.len(),
                got: levels.len(),
            });
        }
        if samples.len() != 2 * levels.len() {
            return Err(ControlError::SizeMismatch {
                what: "jet on-times",
                expected: 2 * levels.len(),
                got: samples.len(),
            });
        }
        if levels.iter().any(|l| !l.is_finite()) {
            return Err(ControlError::Invalid {
                what: "pair level",
                why: "not finite",
            });
        }
        let n1 = f64::from(self.config.n1);
        for (p, &level) in levels.iter().enumerate() {
            // Samples asked for (signed), the remainder of earlier periods included.
            let carry = match self.config.remainder {
                Remainder::Carry => self.carried[p],
                Remainder::Discard => 0.0,
            };
            let wanted = (level.clamp(-1.0, 1.0) * n1 + carry).clamp(-n1, n1);
            let mut n = wanted.abs().round() as u32;
            if n < self.min_samples {
                n = match self.config.remainder {
                    // Error feedback: fire the minimum pulse once the debt reaches half of it.
                    Remainder::Carry if 2.0 * wanted.abs() >= f64::from(self.min_samples) => {
                        self.min_samples
                    }
                    _ => 0,
                };
            }
            let given = f64::from(n) * wanted.signum();
            self.carried[p] = match self.config.remainder {
                Remainder::Carry => (wanted - given).clamp(-n1, n1),
                Remainder::Discard => 0.0,
            };
            let (pos, neg) = if wanted > 0.0 { (n, 0) } else { (0, n) };
            samples[2 * p] = pos;
            samples[2 * p + 1] = neg;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn on_times_are_impulse_equivalent_and_split_by_sign() {
        let mut pwm = Pwm::new(PwmConfig::default(), 4).unwrap();
        let mut s = [0u32; 8];
        pwm.modulate(&[0.5, -0.3, 1.0, -2.0], &mut s).unwrap();
        assert_eq!(s, [5, 0, 0, 3, 10, 0, 0, 10]);
        // Impulse: on-time x thrust equals level x period x thrust, to half a sample.
        let period = PwmConfig::default().period_s();
        for (p, level) in [0.5f64, -0.3, 1.0, -1.0].iter().enumerate() {
            let on = f64::from(s[2 * p] + s[2 * p + 1]) * 0.01;
            assert!((on - level.abs() * period).abs() <= 0.005 + 1e-12);
        }
    }

    #[test]
    fn minimum_pulse_width_drops_or_carries_small_levels() {
        let cfg = PwmConfig {
            min_pulse_s: 0.03,
            ..PwmConfig::default()
        };
        let mut discard = Pwm::new(cfg, 1).unwrap();
        let mut carry = Pwm::new(
            PwmConfig {
                remainder: Remainder::Carry,
                ..cfg
            },
            1,
        )
        .unwrap();
        let mut s = [0u32; 2];
        let (mut total_d, mut total_c) = (0, 0);
        for _ in 0..100 {
            discard.modulate(&[0.12], &mut s).unwrap();
            total_d += s[0];
            assert!(s[0] == 0 || s[0] >= 3);
            carry.modulate(&[0.12], &mut s).unwrap();
            total_c += s[0];
            assert!(s[0] == 0 || s[0] >= 3);
        }
        // 0.12 x 10 samples = 1.2 samples a period, below the 3-sample minimum pulse.
        assert_eq!(total_d, 0);
        // Carried: 100 periods x 1.2 = 120 samples, to within one minimum pulse.
        assert!((i64::from(total_c) - 120).abs() <= 3, "{total_c}");
    }

    #[test]
    fn bad_inputs_are_errors() {
        let mut pwm = Pwm::new(PwmConfig::default(), 2).unwrap();
        let mut s = [0u32; 4];
        assert!(pwm.modulate(&[0.1], &mut s).is_err());
        assert!(pwm.modulate(&[0.1, f64::NAN], &mut s).is_err());
        assert!(pwm.modulate(&[0.1, 0.2], &mut [0u32; 3]).is_err());
        let bad = PwmConfig {
            n1: 0,
            ..PwmConfig::default()
        };
        assert!(Pwm::new(bad, 2).is_err());
    }
}
