//! The dock mission's keys on the bus (`visnav/{mission}/{vehicle}/{topic}`). A monitor sees
//! the whole mission on `visnav/dock/**`.

/// Every key of the mission.
pub const ALL: &str = "visnav/dock/**";
/// Vision sensor -> controller: the target's pose in the chaser's camera frame
/// (`PoseFix`, source `DockLeds`, reference `Camera`, body `Target`).
pub const FIX: &str = "visnav/dock/chaser/fix";
/// Controller -> chaser: the jets' PWM duty cycles for the next control period
/// (`ActuatorCommand` with `Actuation::Jets`, or `Actuation::Stop`), expiring at its end.
pub const JETS: &str = "visnav/dock/chaser/jets";
/// Vision sensor -> all: state.
pub const SENSOR_HEALTH: &str = "visnav/dock/sensor/health";
/// Controller -> all: state.
pub const CONTROL_HEALTH: &str = "visnav/dock/control/health";

/// Who may publish what on the secured bus (see `lander::topics::PUBLISHERS`): the sensor
/// process (with the simulated chaser) sends fixes, only the controller sends jet commands.
pub const PUBLISHERS: &[(&str, &[&str])] = &[
    ("dock-sensor", &[FIX, SENSOR_HEALTH]),
    ("dock-control", &[JETS, CONTROL_HEALTH]),
];
