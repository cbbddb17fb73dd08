//! The chaser's controller: three decoupled PD loops, the thruster mapping, PWM.
//!
//! Each fix gives the chaser's `(x, z, yaw)` on the table ([`super::ChaserPose`]); the loops
//! (`visnav_control::pd`) turn the errors from the set point into a force in the table frame
//! and a torque, the force is turned into the body frame by the estimated yaw, the mapping
//! (`visnav_control::thrusters`, with `G` derived from the jets' positions and directions)
//! gives each opposed pair's signed level, and the PWM (`visnav_control::pwm`) the on-time of
//! each jet over the next control period.
//!
//! # Designs
//! - [`Design::Paper`]: the AUDASS paper's controller: gains from damping ratio 0.7 and
//!   saturation error 0.12 m, fixes at 5 Hz held between them (zero-order hold), PWM with 10
//!   samples of 0.01 s that drops levels below the minimum pulse. (Its printed mapping matrix
//!   has rank 2 and cannot be used on any real jet layout; both designs use the `G` derived
//!   from the jets.)
//! - [`Design::Ours`]: the same loops and gains, plus a rate limit on x and z (the loop coasts
//!   at 0.045 m/s instead of accelerating until the error is small: less speed to brake from,
//!   so less propellant), fixes at 10 Hz predicted forward at the filtered rate between fixes,
//!   and a PWM that carries what the minimum pulse and the rounding leave out into the next
//!   period, so small corrections are made instead of dropped.
//!
//! # Missing fixes
//! Between fixes, and when a fix is dropped or late, the controller goes on from the last
//! estimate (predicted forward at its rate in [`Design::Ours`], held in [`Design::Paper`]),
//! and the estimate's variance grows as `sigma_a^2 age^4 / 4` on top of the fix's (a random
//! acceleration of [`ControllerConfig::accel_noise_m_s2`]). When no fix has come for
//! [`ControllerConfig::fix_timeout_s`], every jet is commanded off ([`Mode::NoFix`]) and the
//! loops forget their rates, until fixes return.

use anyhow::{Context, Result, anyhow};
use serde::Serialize;
use visnav_control::pd::{PdConfig, PdLoop};
use visnav_control::pwm::{Pwm, PwmConfig, Remainder};
use visnav_control::thrusters::{Column, MappingConfig, ThrusterMapping};
use visnav_sim::vehicles::chaser::{ChaserParams, JET_COUNT, Jet};

use super::sensor::ChaserPose;

/// Which controller (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Design {
    /// The paper's.
    Paper,
    /// Ours.
    Ours,
}

/// How the estimate goes forward between fixes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Prediction {
    /// The last fix as it was.
    Hold,
    /// The last fix moved on at the loops' filtered rates.
    ConstantRate,
}

/// Everything the controller needs.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerConfig {
    /// Which design this is (reports).
    pub design: Design,
    /// Where the chaser should be.
    pub setpoint: ChaserPose,
    /// The x loop (force along the table's x).
    pub x: PdConfig,
    /// The z loop.
    pub z: PdConfig,
    /// The yaw loop (torque).
    pub yaw: PdConfig,
    /// The jets, body frame: jet `2p` and `2p + 1` are pair `p`'s opposed jets.
    pub jets: [Jet; JET_COUNT],
    /// Thrust of one jet, newtons.
    pub jet_thrust_n: f64,
    /// The PWM.
    pub pwm: PwmConfig,
    /// Fix period the sensor runs at, seconds (the paper: 0.2).
    pub fix_period_s: f64,
    /// Estimate between fixes.
    pub prediction: Prediction,
    /// No fix for this long: every jet off, seconds.
    pub fix_timeout_s: f64,
    /// Random acceleration that grows the estimate's variance between fixes, m/s^2.
    pub accel_noise_m_s2: f64,
}

impl ControllerConfig {
    /// The [`Design`] for the chaser `params`, regulating to `setpoint`.
    pub fn new(design: Design, params: &ChaserParams, setpoint: ChaserPose) -> Self {
        let f = params.jet_thrust_n;
        let axis = |inertia: f64, max_output: f64, saturation_error: f64| PdConfig {
            inertia,
            max_output,
            saturation_error,
            damping_ratio: 0.7,
            derivative_time_constant_s: 0.3,
            dead_band: 0.0,
            max_rate: None,
        };
        // Two jets push along each axis, two turn the body (see visnav-sim's jet table).
        let mut x = axis(params.mass_kg, 2.0 * f, 0.12);
        let mut z = x;
        let yaw = axis(params.inertia_kg_m2(), 2.0 * f * params.arm_m, 0.05);
        let (pwm, fix_period_s, prediction) = match design {
            Design::Paper => (PwmConfig::default(), 0.2, Prediction::Hold),
            Design::Ours => {
                x.max_rate = Some(0.045);
                z.max_rate = Some(0.045);
                (
                    PwmConfig {
                        remainder: Remainder::Carry,
                        ..PwmConfig::default()
                    },
                    0.1,
                    Prediction::ConstantRate,
                )
            }
        };
        Self {
            design,
            setpoint,
            x,
            z,
            yaw,
            jets: params.jets(),
            jet_thrust_n: f,
            pwm: PwmConfig {
                min_pulse_s: params.min_pulse_s.max(pwm.sample_s),
                ..pwm
            },
            fix_period_s,
            prediction,
            fix_timeout_s: 0.5,
            accel_noise_m_s2: 0.02,
        }
    }
}

/// What the controller is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Mode {
    /// Commanding the jets from a fresh estimate.
    Active,
    /// No fix for longer than the timeout (or none yet): all jets off.
    NoFix,
}

/// One control period's command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JetCommand {
    /// Each jet's on-time from now, seconds (0 when off).
    pub on_s: [f64; JET_COUNT],
    /// Each pair's signed level from the mapping.
    pub levels: [f64; JET_COUNT / 2],
    /// The estimate used.
    pub estimate: ChaserPose,
    /// Its standard deviations `(x m, z m, yaw rad)`.
    pub sigma: [f64; 3],
    /// Time since the last fix, seconds.
    pub fix_age_s: f64,
    /// Active or off.
    pub mode: Mode,
}

#[derive(Debug, Clone, Copy)]
struct LastFix {
    time_ns: u64,
    pose: ChaserPose,
    variance: [f64; 3],
}

/// The controller (module docs).
#[derive(Debug)]
pub struct DockController {
    config: ControllerConfig,
    loops: [PdLoop; 3],
    mapping: ThrusterMapping,
    pwm: Pwm,
    last: Option<LastFix>,
}

impl DockController {
    /// A controller with no fix yet.
    pub fn new(config: ControllerConfig) -> Result<Self> {
        let loops = [
            PdLoop::new(config.x).context("x loop")?,
            PdLoop::new(config.z).context("z loop")?,
            PdLoop::new(config.yaw).context("yaw loop")?,
        ];
        let mut columns = Vec::with_capacity(JET_COUNT / 2);
        for p in 0..JET_COUNT / 2 {
            let (a, b) = (config.jets[2 * p], config.jets[2 * p + 1]);
            let opposed = a.position_m == b.position_m
                && a.force_direction[0] == -b.force_direction[0]
                && a.force_direction[1] == -b.force_direction[1];
            if !opposed {
                return Err(anyhow!(
                    "jets {} and {} are not an opposed pair at one place",
                    2 * p,
                    2 * p + 1
                ));
            }
            let w = a.unit_wrench().map(|v| v * config.jet_thrust_n);
            columns.push(Column::pair(w.to_vec()));
        }
        let mapping = ThrusterMapping::new(
            &columns,
            MappingConfig {
                max_wrench: vec![
                    config.x.max_output,
                    config.z.max_output,
                    config.yaw.max_output,
                ],
                max_active: 4.0,
                regularisation: 1e-9,
            },
        )
        .context("thruster mapping of the chaser's jets")?;
        let pwm = Pwm::new(config.pwm, JET_COUNT / 2).context("PWM")?;
        if !(config.fix_timeout_s.is_finite() && config.fix_timeout_s > 0.0) {
            return Err(anyhow!(
                "fix_timeout_s must be > 0, not {}",
                config.fix_timeout_s
            ));
        }
        Ok(Self {
            config,
            loops,
            mapping,
            pwm,
            last: None,
        })
    }

    /// The settings.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The control period, seconds.
    pub fn period_s(&self) -> f64 {
        self.pwm.config().period_s()
    }

    /// A fix of the chaser's pose valid at `time_ns`, with the variances of `(x, z, yaw)`.
    /// A fix older than the last one is refused.
    pub fn on_fix(&mut self, time_ns: u64, pose: ChaserPose, variance: [f64; 3]) -> Result<()> {
        if ![pose.x_m, pose.z_m, pose.yaw].iter().all(|v| v.is_finite())
            || !variance.iter().all(|v| v.is_finite() && *v >= 0.0)
        {
            return Err(anyhow!("a fix with non-finite values"));
        }
        let dt = match self.last {
            Some(l) if time_ns <= l.time_ns => {
                return Err(anyhow!("a fix older than the last one"));
            }
            Some(l) => (time_ns - l.time_ns) as f64 * 1e-9,
            None => 0.0,
        };
        let errors = self.errors(&pose);
        for (lp, e) in self.loops.iter_mut().zip(errors) {
            lp.update(e, dt.max(1e-9))?;
        }
        self.last = Some(LastFix {
            time_ns,
            pose,
            variance,
        });
        Ok(())
    }

    fn errors(&self, pose: &ChaserPose) -> [f64; 3] {
        let s = &self.config.setpoint;
        let yaw = (pose.yaw - s.yaw + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        [pose.x_m - s.x_m, pose.z_m - s.z_m, yaw]
    }

    /// The command for the control period starting at `now_ns`.
    pub fn command(&mut self, now_ns: u64) -> Result<JetCommand> {
        let Some(last) = self.last else {
            return Ok(self.off(ChaserPose::default(), [f64::INFINITY; 3], f64::INFINITY));
        };
        let age_s = now_ns.saturating_sub(last.time_ns) as f64 * 1e-9;
        let grow = 0.25 * self.config.accel_noise_m_s2.powi(2) * age_s.powi(4);
        let sigma = [
            (last.variance[0] + grow).sqrt(),
            (last.variance[1] + grow).sqrt(),
            (last.variance[2] + grow / 0.04).sqrt(),
        ];
        let mut estimate = last.pose;
        if self.config.prediction == Prediction::ConstantRate {
            estimate.x_m += self.loops[0].error_rate() * age_s;
            estimate.z_m += self.loops[1].error_rate() * age_s;
            estimate.yaw += self.loops[2].error_rate() * age_s;
        }
        // A fix further ahead of the clock than the timeout: the clock jumped back. Its age
        // would read 0 until the clock caught up, jets firing on it; it times out instead,
        // and the next fix (on the new time line) starts the loops afresh.
        let ahead_s = last.time_ns.saturating_sub(now_ns) as f64 * 1e-9;
        if age_s > self.config.fix_timeout_s || ahead_s > self.config.fix_timeout_s {
            for l in &mut self.loops {
                l.reset();
            }
            self.pwm.reset();
            self.last = None;
            return Ok(self.off(estimate, sigma, age_s));
        }
        let errors = self.errors(&estimate);
        let [fx, fz, ty] = [0, 1, 2].map(|k| self.loops[k].command_for(errors[k]));
        // Table-frame force to the body frame: the inverse of the chaser's yaw rotation.
        let (s, c) = estimate.yaw.sin_cos();
        let body = [c * fx - s * fz, s * fx + c * fz, ty];
        let allocation = self.mapping.allocate(&body)?;
        let mut levels = [0.0; JET_COUNT / 2];
        for (l, a) in levels.iter_mut().zip(&allocation.levels) {
            *l = *a;
        }
        let mut samples = [0u32; JET_COUNT];
        self.pwm.modulate(&levels, &mut samples)?;
        let sample_s = self.pwm.config().sample_s;
        Ok(JetCommand {
            on_s: samples.map(|n| f64::from(n) * sample_s),
            levels,
            estimate,
            sigma,
            fix_age_s: age_s,
            mode: Mode::Active,
        })
    }

    fn off(&self, estimate: ChaserPose, sigma: [f64; 3], age_s: f64) -> JetCommand {
        JetCommand {
            on_s: [0.0; JET_COUNT],
            levels: [0.0; JET_COUNT / 2],
            estimate,
            sigma,
            fix_age_s: age_s,
            mode: Mode::NoFix,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn controller(design: Design) -> DockController {
        let setpoint = ChaserPose {
            x_m: 0.0,
            z_m: -0.855,
            yaw: 0.0,
        };
        DockController::new(ControllerConfig::new(
            design,
            &ChaserParams::default(),
            setpoint,
        ))
        .unwrap()
    }

    /// Issue 16: a clock that jumps back 5 s while the fixes stop. Before, the last fix read
    /// 0 s old until the clock caught up (jets firing on it for 5 s), and every fix stamped on
    /// the new time line was refused as older than it.
    #[test]
    fn a_clock_jump_back_closes_the_jets_and_the_next_fix_starts_afresh() {
        let ms = 1_000_000u64;
        let mut c = controller(Design::Ours);
        let pose = ChaserPose {
            x_m: 0.2,
            z_m: -0.855,
            yaw: 0.0,
        };
        c.on_fix(10_000 * ms, pose, [1e-8; 3]).unwrap();
        assert_eq!(c.command(10_050 * ms).unwrap().mode, Mode::Active);
        assert_eq!(c.command(5_000 * ms).unwrap().mode, Mode::NoFix);
        assert_eq!(c.command(5_100 * ms).unwrap().mode, Mode::NoFix);
        c.on_fix(5_150 * ms, pose, [1e-8; 3]).unwrap();
        assert_eq!(c.command(5_200 * ms).unwrap().mode, Mode::Active);
    }

    #[test]
    fn a_lateral_error_fires_the_x_jets_toward_the_set_point() {
        let mut c = controller(Design::Ours);
        let pose = ChaserPose {
            x_m: 0.24,
            z_m: -0.855,
            yaw: 0.0,
        };
        c.on_fix(0, pose, [1e-8; 3]).unwrap();
        let cmd = c.command(0).unwrap();
        assert_eq!(cmd.mode, Mode::Active);
        // x too large: push -x with pairs 0 and 1 (their negative jets 1 and 3), nothing else.
        assert!(cmd.on_s[1] > 0.05 && cmd.on_s[3] > 0.05, "{:?}", cmd.on_s);
        assert_eq!(
            cmd.on_s[0] + cmd.on_s[2] + cmd.on_s[4..].iter().sum::<f64>(),
            0.0
        );
    }

    #[test]
    fn dropped_fixes_hold_the_estimate_with_growing_uncertainty_then_all_jets_off() {
        let mut c = controller(Design::Ours);
        let ms = 1_000_000u64;
        for k in 0..5u64 {
            let pose = ChaserPose {
                x_m: 0.05 - 0.001 * k as f64,
                z_m: -0.855,
                yaw: 0.0,
            };
            c.on_fix(k * 100 * ms, pose, [1e-8; 3]).unwrap();
        }
        // Fixes stop at 0.4 s; the controller goes on, predicting at -0.01 m/s.
        let a = c.command(500 * ms).unwrap();
        let b = c.command(800 * ms).unwrap();
        assert_eq!((a.mode, b.mode), (Mode::Active, Mode::Active));
        assert!(
            b.sigma[0] > a.sigma[0] && a.sigma[0] > 1e-4,
            "{:?} {:?}",
            a.sigma,
            b.sigma
        );
        assert!(b.estimate.x_m < a.estimate.x_m && a.estimate.x_m < 0.046);
        // Past the 0.5 s timeout: all jets off, and they stay off.
        let off = c.command(1000 * ms).unwrap();
        assert_eq!(off.mode, Mode::NoFix);
        assert_eq!(off.on_s, [0.0; JET_COUNT]);
        assert_eq!(c.command(1100 * ms).unwrap().mode, Mode::NoFix);
        // A late fix (older than the last) is refused; a fresh one re-activates.
        assert!(c.on_fix(1000 * ms, ChaserPose::default(), [0.0; 3]).is_ok());
        assert!(c.on_fix(900 * ms, ChaserPose::default(), [0.0; 3]).is_err());
        assert_eq!(c.command(1000 * ms).unwrap().mode, Mode::Active);
    }

    #[test]
    fn no_fix_yet_means_no_jets_and_bad_fixes_are_refused() {
        let mut c = controller(Design::Paper);
        assert_eq!(c.command(0).unwrap().mode, Mode::NoFix);
        let nan = ChaserPose {
            x_m: f64::NAN,
            ..ChaserPose::default()
        };
        assert!(c.on_fix(0, nan, [0.0; 3]).is_err());
    }
}
