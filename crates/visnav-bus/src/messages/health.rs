//! Health and telemetry: what a node reports about itself.

use crate::check;
use crate::codec::{DecodeError, InvalidValue, Reader, Wire, Writer};

/// The longest [`Health::detail`], bytes of UTF-8.
pub const MAX_DETAIL_BYTES: usize = 200;
/// The longest [`TelemetryValue::name`], bytes of UTF-8.
pub const MAX_TELEMETRY_NAME_BYTES: usize = 48;
/// The most values one [`Telemetry`] may carry.
pub const MAX_TELEMETRY_VALUES: usize = 128;

wire_enum! {
    /// A node's lifecycle state.
    pub enum NodeState as "state" {
        /// Set up, not yet processing.
        Starting = 1,
        /// Processing normally.
        Running = 2,
        /// Stopped its vehicle and waiting for the cause to clear (see [`HealthReason`]).
        SafeMode = 3,
        /// Shutting down.
        Stopping = 4,
        /// Failed; needs an operator.
        Faulted = 5,
    }
}

wire_enum! {
    /// Why a node is in the state it reports.
    pub enum HealthReason as "reason" {
        /// Nothing to report.
        Nominal = 1,
        /// The newest pose fix is older than the node's limit.
        StaleFix = 2,
        /// The vehicle left the path's off-track margin.
        OffTrack = 3,
        /// A hazard was seen ahead.
        Hazard = 4,
        /// An operator commanded it.
        Operator = 5,
        /// A sensor or actuator stopped answering.
        DeviceLost = 6,
        /// Too many packets were dropped or rejected.
        MessageLoss = 7,
    }
}

/// A node's state and counters, sent periodically.
///
/// Wire layout: `time_ns u64, state u8, reason u8, packets_sent u64, packets_received u64,
/// packets_dropped u64, packets_rejected u64, packets_unauthorized u64, detail (u8 length,
/// UTF-8)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Health {
    /// When it was reported, ns.
    pub time_ns: u64,
    /// The lifecycle state.
    pub state: NodeState,
    /// Why.
    pub reason: HealthReason,
    /// Frames the node sent since it started.
    pub packets_sent: u64,
    /// Frames it received and accepted.
    pub packets_received: u64,
    /// Frames it dropped (full queues).
    pub packets_dropped: u64,
    /// Frames it rejected on decoding ([`crate::DecodeStats::rejected`]).
    pub packets_rejected: u64,
    /// Packets its process's transport refused because the sender's role may not publish
    /// them (the bus's access control; 0 on an open bus). Filled in by the runtime when the
    /// report is published, so a recording holds the node's own report with 0 here.
    pub packets_unauthorized: u64,
    /// A human-readable line, at most [`MAX_DETAIL_BYTES`] bytes, no control characters.
    pub detail: String,
}

impl Health {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        check::text("detail", &self.detail, MAX_DETAIL_BYTES)
    }
}

impl Wire for Health {
    fn write(&self, w: &mut Writer<'_>) {
        w.u64(self.time_ns);
        self.state.write(w);
        self.reason.write(w);
        w.u64(self.packets_sent);
        w.u64(self.packets_received);
        w.u64(self.packets_dropped);
        w.u64(self.packets_rejected);
        w.u64(self.packets_unauthorized);
        w.text(&self.detail);
    }

    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        Ok(Health {
            time_ns: r.u64()?,
            state: NodeState::read(r)?,
            reason: HealthReason::read(r)?,
            packets_sent: r.u64()?,
            packets_received: r.u64()?,
            packets_dropped: r.u64()?,
            packets_rejected: r.u64()?,
            packets_unauthorized: r.u64()?,
            detail: r.text("detail")?,
        })
    }
}

/// One named measurement.
#[derive(Debug, Clone, PartialEq)]
pub struct TelemetryValue {
    /// The name with its unit (`"battery_v"`, `"fix_rate_hz"`), 1 ..=
    /// [`MAX_TELEMETRY_NAME_BYTES`] bytes, no control characters.
    pub name: String,
    /// The value (finite).
    pub value: f64,
}

/// Named measurements for display and logs.
///
/// Wire layout: `time_ns u64, count u16, count x (name (u8 length, UTF-8), value f64)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Telemetry {
    /// When they were measured, ns.
    pub time_ns: u64,
    /// The values, at most [`MAX_TELEMETRY_VALUES`].
    pub values: Vec<TelemetryValue>,
}

impl Telemetry {
    /// Telemetry of named values at `time_ns`.
    pub fn from_values(time_ns: u64, values: &[(&str, f64)]) -> Self {
        Self {
            time_ns,
            values: values
                .iter()
                .map(|(name, value)| TelemetryValue {
                    name: (*name).to_owned(),
                    value: *value,
                })
                .collect(),
        }
    }

    /// The first value named `name`.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|v| v.name == name).map(|v| v.value)
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        if self.values.len() > MAX_TELEMETRY_VALUES {
            return Err(InvalidValue { field: "values" });
        }
        for v in &self.values {
            if v.name.is_empty() {
                return Err(InvalidValue {
                    field: "values.name",
                });
            }
            check::text("values.name", &v.name, MAX_TELEMETRY_NAME_BYTES)?;
            check::finite("values.value", v.value)?;
        }
        Ok(())
    }
}

impl Wire for Telemetry {
    fn write(&self, w: &mut Writer<'_>) {
        w.u64(self.time_ns);
        w.count(self.values.len());
        for v in &self.values {
            w.text(&v.name);
            w.f64(v.value);
        }
    }

    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        let time_ns = r.u64()?;
        // Each value takes at least 1 (length) + 1 (a name byte) + 8 bytes.
        let n = r.count("values", MAX_TELEMETRY_VALUES, 10)?;
        let mut values = Vec::with_capacity(n);
        for _ in 0..n {
            values.push(TelemetryValue {
                name: r.text("values.name")?,
                value: r.f64()?,
            });
        }
        Ok(Telemetry { time_ns, values })
    }
}
