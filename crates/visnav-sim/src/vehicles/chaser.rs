//! The AUDASS chaser: a 3-degree-of-freedom spacecraft simulator on an air-bearing table.
//!
//! 54 kg, 0.4 x 0.4 m, eight 0.45 N cold-gas jets in four opposed pairs. The table plane is the
//! chaser's x-z plane (x lateral, z toward the target, y down), so yaw is rotation about y, as
//! the camera on the chaser sees it. Solenoid valves cannot open for less than a minimum pulse.
//!
//! # Jet geometry
//! Each jet `k` sits at `r_k = (x, z)` in the body frame and pushes the body along the unit
//! vector `d_k` (the force on the body, opposite to its exhaust). Its wrench per unit thrust
//! is `[d_x, d_z, r_z d_x - r_x d_z]` (`Fx`, `Fz`, and the torque about y, `(r x d)_y`). With
//! the lever arm `h` ([`ChaserParams::arm_m`]) the jets sit at the corners of the body:
//!
//! | pair | jets | position `(x, z)` | force directions | wrench of the pair's positive jet |
//! |---|---|---|---|---|
//! | 0 | 0, 1 | `(-h, +h)` | `+x`, `-x` | `(1, 0, +h)` |
//! | 1 | 2, 3 | `(+h, -h)` | `+x`, `-x` | `(1, 0, -h)` |
//! | 2 | 4, 5 | `(+h, +h)` | `+z`, `-z` | `(0, 1, -h)` |
//! | 3 | 6, 7 | `(-h, -h)` | `+z`, `-z` | `(0, 1, +h)` |
//!
//! so with `j` each pair's signed level in `[-1, 1]` (positive fires the pair's first jet,
//! negative its second) the body wrench is `F diag(1, 1, h) G j` with
//! `G = [[1, 1, 0, 0], [0, 0, 1, 1], [1, -1, -1, 1]]`, which has rank 3: pairs 0 and 1 together
//! push along x, against each other turn the body, and likewise pairs 2 and 3 along z.
//!
//! The paper's printed mapping, `G = [[0,1,0,1],[1,0,1,0],[-1,1,-1,1]]`, has rank 2 (its third
//! row is the first minus the second, so its torque is tied to its forces,
//! `Ty = h (Fx - Fz)`); no arrangement of eight jets gives it and it cannot command `Fx`, `Fz`
//! and `Ty` independently. The simulator uses the geometry above; the dock mission's thruster
//! mapping derives its `G` from [`ChaserParams::jets`] and keeps the printed one as a test case
//! that it reports as rank-deficient.
//!
//! # Integration
//! [`Chaser::step`] advances one small step with each valve commanded open or closed
//! (semi-implicit Euler, exact enough for piecewise-constant thrust at millisecond steps);
//! [`Chaser::valve_open_total_s`] accumulates each valve's open time (the propellant used).

use crate::SimError;
use serde::{Deserialize, Serialize};

/// Number of jets (valves) on the chaser.
pub const JET_COUNT: usize = 8;

/// One jet in the body frame, in the table plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Jet {
    /// Where the jet sits, `(x, z)` in the body frame, metres.
    pub position_m: [f64; 2],
    /// Unit direction of the force the jet puts on the body, `(x, z)` in the body frame.
    pub force_direction: [f64; 2],
}

impl Jet {
    /// The wrench `[Fx, Fz, Ty]` of the jet firing at unit thrust (newtons per newton; the
    /// torque in metres), `Ty = (r x d)_y = r_z d_x - r_x d_z`.
    pub fn unit_wrench(&self) -> [f64; 3] {
        let [rx, rz] = self.position_m;
        let [dx, dz] = self.force_direction;
        [dx, dz, rz * dx - rx * dz]
    }
}

/// Chaser parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ChaserParams {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Side of the square body, metres.
    pub side_m: f64,
    /// Thrust of one jet, newtons.
    pub jet_thrust_n: f64,
    /// Lever arm of every jet's line of action about the centre, metres: the jets sit at
    /// `(+-arm, +-arm)` (see the module docs).
    pub arm_m: f64,
    /// Shortest time a valve can be open, seconds.
    pub min_pulse_s: f64,
}

impl Default for ChaserParams {
    fn default() -> Self {
        Self {
            mass_kg: 54.0,
            side_m: 0.4,
            jet_thrust_n: 0.45,
            arm_m: 0.2,
            min_pulse_s: 0.010,
        }
    }
}

impl ChaserParams {
    /// Moment of inertia about the vertical axis of a uniform square plate, kg m^2.
    pub fn inertia_kg_m2(&self) -> f64 {
        self.mass_kg * (2.0 * self.side_m * self.side_m) / 12.0
    }

    /// The eight jets (the table of the module docs): jet `2p` and `2p + 1` are pair `p`'s
    /// positive and negative jets.
    pub fn jets(&self) -> [Jet; JET_COUNT] {
        let h = self.arm_m;
        let pair = |position_m: [f64; 2], d: [f64; 2]| {
            [
                Jet {
                    position_m,
                    force_direction: d,
                },
                Jet {
                    position_m,
                    force_direction: [-d[0], -d[1]],
                },
            ]
        };
        let [a, b] = pair([-h, h], [1.0, 0.0]);
        let [c, d] = pair([h, -h], [1.0, 0.0]);
        let [e, f] = pair([h, h], [0.0, 1.0]);
        let [g, i] = pair([-h, -h], [0.0, 1.0]);
        [a, b, c, d, e, f, g, i]
    }
}

/// Planar state on the table.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ChaserState {
    /// Lateral position, metres.
    pub x_m: f64,
    /// Position along the approach axis, metres.
    pub z_m: f64,
    /// Yaw about the vertical, radians.
    pub yaw: f64,
    /// Velocity, m/s.
    pub vx_m_s: f64,
    /// Velocity, m/s.
    pub vz_m_s: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
}

/// The chaser with its eight valves.
#[derive(Debug, Clone)]
pub struct Chaser {
    params: ChaserParams,
    /// Per-jet wrench at full thrust, `[Fx N, Fz N, Ty N m]` in the body frame.
    wrenches: [[f64; 3]; JET_COUNT],
    state: ChaserState,
    /// Time each valve has been open (0 when closed).
    open_s: [f64; JET_COUNT],
    /// Total open time of each valve (fuel accounting).
    pub valve_open_total_s: [f64; JET_COUNT],
}

impl Chaser {
    /// A chaser in `state`.
    pub fn new(params: ChaserParams, state: ChaserState) -> Result<Self, SimError> {
        let checks: [(&'static str, f64, bool); 5] = [
            ("mass_kg", params.mass_kg, params.mass_kg > 0.0),
            ("side_m", params.side_m, params.side_m > 0.0),
            (
                "jet_thrust_n",
                params.jet_thrust_n,
                params.jet_thrust_n >= 0.0,
            ),
            ("arm_m", params.arm_m, params.arm_m > 0.0),
            ("min_pulse_s", params.min_pulse_s, params.min_pulse_s >= 0.0),
        ];
        for (field, value, ok) in checks {
            if !(ok && value.is_finite()) {
                return Err(SimError::InvalidParameter {
                    field,
                    value,
                    why: "mass, side and arm must be > 0; thrust and minimum pulse >= 0",
                });
            }
        }
        let mut wrenches = [[0.0; 3]; JET_COUNT];
        for (w, jet) in wrenches.iter_mut().zip(params.jets()) {
            *w = jet.unit_wrench().map(|v| v * params.jet_thrust_n);
        }
        Ok(Self {
            params,
            wrenches,
            state,
            open_s: [0.0; JET_COUNT],
            valve_open_total_s: [0.0; JET_COUNT],
        })
    }

    /// The state.
    pub fn state(&self) -> ChaserState {
        self.state
    }

    /// Parameters.
    pub fn params(&self) -> &ChaserParams {
        &self.params
    }

    /// Total open time of all valves, seconds (the propellant used, in valve-seconds).
    pub fn total_valve_open_s(&self) -> f64 {
        self.valve_open_total_s.iter().sum()
    }

    /// Advances `dt_s` with the valves commanded open or closed (jet `k` of
    /// [`ChaserParams::jets`]). A valve that was opened stays open until its minimum pulse has
    /// elapsed. Returns the valves' actual states.
    pub fn step(&mut self, command: [bool; JET_COUNT], dt_s: f64) -> [bool; JET_COUNT] {
        let mut actual = [false; JET_COUNT];
        let mut wrench = [0.0; 3];
        for (k, open) in actual.iter_mut().enumerate() {
            let held = self.open_s[k] > 0.0 && self.open_s[k] < self.params.min_pulse_s;
            *open = command[k] || held;
            if *open {
                self.open_s[k] += dt_s;
                self.valve_open_total_s[k] += dt_s;
                for (w, jw) in wrench.iter_mut().zip(self.wrenches[k]) {
                    *w += jw;
                }
            } else {
                self.open_s[k] = 0.0;
            }
        }
        // Body forces to the table frame (rotation by yaw about the vertical).
        let (s, c) = self.state.yaw.sin_cos();
        let fx = c * wrench[0] + s * wrench[1];
        let fz = -s * wrench[0] + c * wrench[1];
        let (ax, az) = (fx / self.params.mass_kg, fz / self.params.mass_kg);
        let alpha = wrench[2] / self.params.inertia_kg_m2();
        let st = &mut self.state;
        // Semi-implicit Euler: stable and exact for piecewise-constant thrust over small steps.
        st.vx_m_s += ax * dt_s;
        st.vz_m_s += az * dt_s;
        st.yaw_rate += alpha * dt_s;
        st.x_m += st.vx_m_s * dt_s;
        st.z_m += st.vz_m_s * dt_s;
        st.yaw += st.yaw_rate * dt_s;
        actual
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_jet_gives_f_over_m_and_its_lever_arm_torque() {
        let p = ChaserParams::default();
        let mut c = Chaser::new(p, ChaserState::default()).unwrap();
        // Pair 1's positive jet at (+h, -h) pushing +x: (Fx 1, Fz 0, Ty -h).
        let mut cmd = [false; 8];
        cmd[2] = true;
        let dt = 0.001;
        c.step(cmd, dt);
        assert!((c.state().vx_m_s - 0.45 / 54.0 * dt).abs() < 1e-15);
        assert_eq!(c.state().vz_m_s, 0.0);
        assert!((c.state().yaw_rate + 0.45 * 0.2 / p.inertia_kg_m2() * dt).abs() < 1e-15);
    }

    #[test]
    fn opposite_pairs_give_pure_force_or_pure_torque() {
        let p = ChaserParams::default();
        let mut force = Chaser::new(p, ChaserState::default()).unwrap();
        let mut cmd = [false; 8];
        cmd[4] = true; // pair 2 +z
        cmd[6] = true; // pair 3 +z
        force.step(cmd, 0.01);
        let s = force.state();
        assert!((s.vz_m_s - 0.9 / 54.0 * 0.01).abs() < 1e-15);
        assert_eq!((s.vx_m_s, s.yaw_rate), (0.0, 0.0));
        let mut torque = Chaser::new(p, ChaserState::default()).unwrap();
        let mut cmd = [false; 8];
        cmd[0] = true; // pair 0 +x at z = +h: +h
        cmd[3] = true; // pair 1 -x at z = -h: +h
        torque.step(cmd, 0.01);
        let s = torque.state();
        assert_eq!((s.vx_m_s, s.vz_m_s), (0.0, 0.0));
        assert!((s.yaw_rate - 2.0 * 0.45 * 0.2 / p.inertia_kg_m2() * 0.01).abs() < 1e-15);
        assert!((torque.total_valve_open_s() - 0.02).abs() < 1e-15);
    }

    #[test]
    fn minimum_pulse_holds_a_valve_open() {
        let mut c = Chaser::new(ChaserParams::default(), ChaserState::default()).unwrap();
        let mut cmd = [false; 8];
        cmd[2] = true;
        let mut open_steps = 0;
        for k in 0..20 {
            let actual = c.step(if k == 0 { cmd } else { [false; 8] }, 0.001);
            open_steps += usize::from(actual[2]);
        }
        assert_eq!(open_steps, 10); // 10 ms minimum pulse at 1 ms steps
    }

    #[test]
    fn bad_parameters_are_errors() {
        let p = ChaserParams {
            arm_m: f64::NAN,
            ..ChaserParams::default()
        };
        assert!(Chaser::new(p, ChaserState::default()).is_err());
    }
}
