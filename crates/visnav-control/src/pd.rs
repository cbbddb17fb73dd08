//! A proportional-derivative loop on one axis of a double integrator (the AUDASS paper's
//! three decoupled loops: x, z and yaw of the chaser).
//!
//! # Gains from a damping ratio and a saturation error
//! The axis is `I e'' = u` (`I` a mass or a moment of inertia) with the command limited to
//! `|u| <= u_max`. The loop `u = -(kp e + kd e')` is sized so that the command just saturates
//! at the error `e_sat`, and the closed loop `I e'' + kd e' + kp e = 0` has damping ratio
//! `zeta`:
//!
//! ```text
//! kp = u_max / e_sat,    omega_n = sqrt(kp / I),    kd = 2 zeta omega_n I
//! ```
//!
//! (the paper: `zeta = 0.7`, `e_sat = 0.12 m`).
//!
//! # Filtered pseudo-derivative
//! The rate is not measured: it is the error through `s / (tau s + 1)`, discretised by
//! backward Euler on the actual interval between fixes, `r_k = (tau r_(k-1) + e_k - e_(k-1)) /
//! (tau + dt)`. `tau` trades noise for lag; `tau = 0` is the raw difference.
//!
//! # Rate limit
//! With [`PdConfig::max_rate`] the proportional term becomes a rate reference:
//! `u = -kd (e' - r)`, `r = -clamp((kp / kd) e, -r_max, r_max)`. Inside the linear region this
//! is the same loop (`-kd e' - kp e`); far from the set point the vehicle coasts at `r_max`
//! instead of accelerating until the error is small, which bounds the velocity it must brake
//! from, and so the propellant (the propellant of a rest-to-rest move is proportional to its
//! peak speed).
//!
//! # Dead band
//! An optional dead band `d` subtracts from the error's magnitude before the proportional
//! term (`e -> sign(e) max(|e| - d, 0)`): inside it only the damping acts, so a chaser at rest
//! within `d` of the set point fires nothing.

use crate::ControlError;

/// One axis' settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PdConfig {
    /// Mass (kg) or moment of inertia (kg m^2) of the axis.
    pub inertia: f64,
    /// Largest command, newtons or newton-metres.
    pub max_output: f64,
    /// Error at which the proportional command reaches `max_output` (metres or radians).
    pub saturation_error: f64,
    /// Closed-loop damping ratio. The paper: 0.7.
    pub damping_ratio: f64,
    /// Time constant of the pseudo-derivative filter, seconds (0: raw differences).
    pub derivative_time_constant_s: f64,
    /// Dead band on the error (metres or radians; 0 for none).
    pub dead_band: f64,
    /// Largest error rate the loop commands (m/s or rad/s), `None` for the plain PD.
    pub max_rate: Option<f64>,
}

/// The gains of [`PdConfig`] (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PdGains {
    /// Proportional gain, command per unit error.
    pub kp: f64,
    /// Derivative gain, command per unit error rate.
    pub kd: f64,
    /// Undamped natural frequency of the unsaturated loop, rad/s.
    pub natural_frequency_rad_s: f64,
}

impl PdConfig {
    /// Checks every field, naming the one out of range.
    pub fn validate(&self) -> Result<(), ControlError> {
        let positive = [
            ("inertia", self.inertia),
            ("max_output", self.max_output),
            ("saturation_error", self.saturation_error),
            ("damping_ratio", self.damping_ratio),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ControlError::InvalidConfig {
                    field,
                    value,
                    why: "must be finite and > 0",
                });
            }
        }
        let non_negative = [
            (
                "derivative_time_constant_s",
                self.derivative_time_constant_s,
            ),
            ("dead_band", self.dead_band),
        ];
        for (field, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ControlError::InvalidConfig {
                    field,
                    value,
                    why: "must be finite and >= 0",
                });
            }
        }
        if let Some(r) = self.max_rate
            && !(r.is_finite() && r > 0.0)
        {
            return Err(ControlError::InvalidConfig {
                field: "max_rate",
                value: r,
                why: "must be finite and > 0",
            });
        }
        Ok(())
    }

    /// The gains (module docs).
    pub fn gains(&self) -> PdGains {
        let kp = self.max_output / self.saturation_error;
        let wn = (kp / self.inertia).sqrt();
        PdGains {
            kp,
            kd: 2.0 * self.damping_ratio * wn * self.inertia,
            natural_frequency_rad_s: wn,
        }
    }
}

/// What one update gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PdOutput {
    /// The command, limited to `+-max_output`.
    pub command: f64,
    /// The filtered error rate the derivative term used.
    pub error_rate: f64,
}

/// One PD loop with its pseudo-derivative state.
#[derive(Debug, Clone)]
pub struct PdLoop {
    config: PdConfig,
    gains: PdGains,
    last_error: Option<f64>,
    rate: f64,
}

impl PdLoop {
    /// A loop with no history.
    pub fn new(config: PdConfig) -> Result<Self, ControlError> {
        config.validate()?;
        Ok(Self {
            gains: config.gains(),
            config,
            last_error: None,
            rate: 0.0,
        })
    }

    /// The gains.
    pub fn gains(&self) -> &PdGains {
        &self.gains
    }

    /// The filtered error rate so far.
    pub fn error_rate(&self) -> f64 {
        self.rate
    }

    /// Forgets the history (the next update starts the derivative afresh).
    pub fn reset(&mut self) {
        self.last_error = None;
        self.rate = 0.0;
    }

    /// The command for `error` with the rate estimated so far, without updating anything
    /// (for control ticks between fixes, on a predicted error).
    pub fn command_for(&self, error: f64) -> f64 {
        let d = self.config.dead_band;
        let e = error.signum() * (error.abs() - d).max(0.0);
        let (kp, kd) = (self.gains.kp, self.gains.kd);
        let u = match self.config.max_rate {
            None => -(kp * e + kd * self.rate),
            Some(r_max) => {
                let reference = (-(kp / kd) * e).clamp(-r_max, r_max);
                -kd * (self.rate - reference)
            }
        };
        let m = self.config.max_output;
        if u.is_finite() { u.clamp(-m, m) } else { 0.0 }
    }

    /// The command for `error` (measurement minus set point), `dt_s` after the previous
    /// update (ignored on the first).
    pub fn update(&mut self, error: f64, dt_s: f64) -> Result<PdOutput, ControlError> {
        if !error.is_finite() {
            return Err(ControlError::Invalid {
                what: "PD error",
                why: "not finite",
            });
        }
        if let Some(last) = self.last_error {
            if !(dt_s.is_finite() && dt_s > 0.0) {
                return Err(ControlError::Invalid {
                    what: "PD interval",
                    why: "must be finite and > 0",
                });
            }
            let tau = self.config.derivative_time_constant_s;
            self.rate = (tau * self.rate + error - last) / (tau + dt_s);
        }
        self.last_error = Some(error);
        Ok(PdOutput {
            command: self.command_for(error),
            error_rate: self.rate,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis() -> PdConfig {
        PdConfig {
            inertia: 54.0,
            max_output: 0.9,
            saturation_error: 0.12,
            damping_ratio: 0.7,
            derivative_time_constant_s: 0.0,
            dead_band: 0.0,
            max_rate: None,
        }
    }

    #[test]
    fn gains_saturate_at_the_saturation_error_with_the_damping_ratio() {
        let g = axis().gains();
        assert!((g.kp * 0.12 - 0.9).abs() < 1e-12);
        let zeta = g.kd / (2.0 * (g.kp * 54.0).sqrt());
        assert!((zeta - 0.7).abs() < 1e-12);
    }

    /// The unsaturated closed loop on a double integrator overshoots as a damping ratio of
    /// 0.7 does: `exp(-pi zeta / sqrt(1 - zeta^2))` = 4.6 %.
    #[test]
    fn closed_loop_overshoot_matches_the_damping_ratio() {
        let mut pd = PdLoop::new(axis()).unwrap();
        let (mut x, mut v, dt) = (0.05, 0.0, 0.001);
        let mut min_x = x;
        pd.update(x, dt).unwrap();
        for _ in 0..100_000 {
            let u = pd.update(x, dt).unwrap().command;
            v += u / 54.0 * dt;
            x += v * dt;
            min_x = min_x.min(x);
        }
        let overshoot = -min_x / 0.05;
        let want = (-std::f64::consts::PI * 0.7 / (1.0f64 - 0.49).sqrt()).exp();
        assert!((overshoot - want).abs() < 0.003, "{overshoot} vs {want}");
        assert!(x.abs() < 1e-6);
    }

    #[test]
    fn rate_limit_caps_the_approach_speed_and_keeps_the_linear_loop() {
        let run = |max_rate| {
            let mut pd = PdLoop::new(PdConfig { max_rate, ..axis() }).unwrap();
            let (mut x, mut v, dt) = (0.24, 0.0f64, 0.001);
            let mut peak = 0.0f64;
            let mut impulse = 0.0;
            pd.update(x, dt).unwrap();
            for _ in 0..40_000 {
                let u = pd.update(x, dt).unwrap().command;
                v += u / 54.0 * dt;
                x += v * dt;
                peak = peak.max(v.abs());
                impulse += u.abs() * dt;
            }
            (peak, impulse, x)
        };
        let (peak_pd, impulse_pd, _) = run(None);
        let (peak, impulse, x) = run(Some(0.03));
        assert!(peak <= 0.0301 && peak_pd > 0.04, "{peak} {peak_pd}");
        assert!(impulse < 0.8 * impulse_pd, "{impulse} {impulse_pd}");
        assert!(x.abs() < 1e-3, "{x}");
        // Small errors: the same command as the plain PD.
        let mut a = PdLoop::new(axis()).unwrap();
        let mut b = PdLoop::new(PdConfig {
            max_rate: Some(0.03),
            ..axis()
        })
        .unwrap();
        let (ua, ub) = (a.update(0.01, 0.1).unwrap(), b.update(0.01, 0.1).unwrap());
        assert!((ua.command - ub.command).abs() < 1e-12);
    }

    #[test]
    fn filtered_rate_follows_a_ramp_and_the_dead_band_silences_small_errors() {
        let mut pd = PdLoop::new(PdConfig {
            derivative_time_constant_s: 0.2,
            dead_band: 0.002,
            ..axis()
        })
        .unwrap();
        for k in 0..100 {
            pd.update(0.01 * f64::from(k) * 0.1, 0.1).unwrap();
        }
        assert!((pd.error_rate() - 0.01).abs() < 1e-9);
        pd.reset();
        let out = pd.update(0.0015, 0.1).unwrap();
        assert_eq!(out.command, 0.0);
        assert!(pd.update(f64::NAN, 0.1).is_err());
        assert!(pd.update(0.0, -1.0).is_err());
        assert!(
            PdLoop::new(PdConfig {
                damping_ratio: 0.0,
                ..axis()
            })
            .is_err()
        );
    }
}
