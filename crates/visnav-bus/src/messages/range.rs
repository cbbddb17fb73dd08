//! Range readings: what a vehicle's local hazard sensor (a forward rangefinder) sees ahead.

use super::Frame;
use crate::check;
use crate::codec::{DecodeError, InvalidValue, Reader, Wire, Writer};

/// The range to the nearest obstacle in a rangefinder's cone, or nothing within its reach.
///
/// The cone points along the body's x axis (forward), from a point `offset_m` ahead of the
/// body's origin, with half-angle `half_angle_rad`.
///
/// Wire layout: `time_of_validity_ns u64, body u8, range present u8 (0/1), range_m f64 (0 when
/// absent), max_range_m f64, half_angle_rad f64, offset_m f64`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeReading {
    /// When the reading was taken, ns.
    pub time_of_validity_ns: u64,
    /// Whose sensor (usually [`Frame::Rover`]).
    pub body: Frame,
    /// The range to the nearest obstacle's edge, metres (`0 <= range_m <= max_range_m`), or
    /// `None` when nothing is within reach.
    pub range_m: Option<f64>,
    /// The sensor's reach, metres (> 0).
    pub max_range_m: f64,
    /// The cone's half-angle, radians (0..pi/2].
    pub half_angle_rad: f64,
    /// Where the sensor sits ahead of the body's origin, metres.
    pub offset_m: f64,
}

impl RangeReading {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        check::positive("max_range_m", self.max_range_m)?;
        if let Some(r) = self.range_m {
            check::within("range_m", r, 0.0, self.max_range_m)?;
        }
        check::within(
            "half_angle_rad",
            self.half_angle_rad,
            0.0,
            std::f64::consts::FRAC_PI_2,
        )?;
        check::finite("offset_m", self.offset_m)
    }
}

/// Writes an optional value as a presence flag and the value (0 when absent).
pub(crate) fn write_optional_f64(w: &mut Writer<'_>, x: Option<f64>) {
    w.flag(x.is_some());
    w.f64(x.unwrap_or(0.0));
}

/// Reads what [`write_optional_f64`] wrote. An absent value must be written as 0.0 (all bits
/// zero), so each message has one encoding.
pub(crate) fn read_optional_f64(
    r: &mut Reader<'_>,
    field: &'static str,
) -> Result<Option<f64>, DecodeError> {
    let present = r.flag(field)?;
    let x = r.f64()?;
    if !present && x.to_bits() != 0 {
        return Err(DecodeError::InvalidValue { field });
    }
    Ok(present.then_some(x))
}

impl Wire for RangeReading {
    fn write(&self, w: &mut Writer<'_>) {
        w.u64(self.time_of_validity_ns);
        self.body.write(w);
        write_optional_f64(w, self.range_m);
        w.f64(self.max_range_m);
        w.f64(self.half_angle_rad);
        w.f64(self.offset_m);
    }

    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        Ok(RangeReading {
            time_of_validity_ns: r.u64()?,
            body: Frame::read(r)?,
            range_m: read_optional_f64(r, "range_m")?,
            max_range_m: r.f64()?,
            half_angle_rad: r.f64()?,
            offset_m: r.f64()?,
        })
    }
}
