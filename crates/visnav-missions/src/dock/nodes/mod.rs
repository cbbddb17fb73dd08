//! The dock mission as runtime nodes: the vision sensor, the controller, and the simulated
//! chaser (the vehicle). On hardware the vehicle is the chaser's valve driver and the sensor's
//! camera a real one; the sensor and controller nodes do not know the difference.

pub mod control;
pub mod sensor;
pub mod vehicle;

pub use control::{CONTROL_ID, DockControlNode};
pub use sensor::{DockCamera, DockSensorNode, SENSOR_ID, SimulatedCamera};
pub use vehicle::{ChaserVehicleNode, VEHICLE_ID};
