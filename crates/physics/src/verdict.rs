//! The verdicts of the physics world, accumulated at every substep.

use kick_core::robot::joint::JointId;

/// A running minimum (or maximum) with the time it occurred.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Extreme {
    /// The value.
    pub value: f64,
    /// When, s.
    pub time: f64,
}

impl Extreme {
    /// A running minimum starting above everything.
    pub(crate) const fn min() -> Self {
        Self {
            value: f64::INFINITY,
            time: 0.0,
        }
    }

    /// A running maximum starting at zero.
    pub(crate) const fn max() -> Self {
        Self {
            value: 0.0,
            time: 0.0,
        }
    }

    /// Records `value` at `time` if it is lower.
    pub(crate) fn lower(&mut self, value: f64, time: f64) {
        if value < self.value {
            *self = Self { value, time };
        }
    }

    /// Records `value` at `time` if it is higher; returns whether it was.
    pub(crate) fn raise(&mut self, value: f64, time: f64) -> bool {
        if value > self.value {
            *self = Self { value, time };
            true
        } else {
            false
        }
    }
}

/// Everything judged at every substep of the kick (not during the settling before it).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Verdicts {
    /// When the robot fell, s.
    pub fall_time: Option<f64>,
    /// When the support sole first lifted, s.
    pub lift_time: Option<f64>,
    /// Largest support-sole tilt, rad.
    pub max_tilt: Extreme,
    /// Largest support-sole slip, m.
    pub max_slip: Extreme,
    /// Largest support-sole |yaw|, rad.
    pub max_yaw: Extreme,
    /// Smallest CoP margin, m.
    pub min_cop_margin: Extreme,
    /// When the ground first carried less than 1 % of the weight, s.
    pub vertical_force_vanished: Option<f64>,
    /// The kick foot's FSR sum at lift-off, N.
    pub kick_foot_load_at_lift_off: Option<f64>,
    /// Smallest clearance between the feet, m.
    pub min_foot_clearance: Extreme,
    /// When the engine began lifting the kick foot (the first cycle of the strike-out), s.
    pub kick_foot_lift_start: Option<f64>,
    /// The first substep of the swing in which none of the kick sole's points touched the
    /// ground, s.
    pub kick_foot_off_ground: Option<f64>,
    /// The first substep of the swing in which every vertex of the kick sole was higher than
    /// the lift height (2 mm) above the ground, s.
    pub kick_foot_cleared: Option<f64>,
    /// When the kick foot first touched the ground during the swing after it had risen clear of
    /// it, s.
    pub kick_foot_ground_contact: Option<f64>,
    /// Largest |τ| / effort limit.
    pub peak_torque: Extreme,
    /// Its joint.
    pub peak_torque_joint: JointId,
    /// Largest |θ̇| / no-load speed.
    pub peak_velocity: Extreme,
    /// Largest |u − θ| (servo target against joint angle), rad.
    pub max_tracking_error: Extreme,
    /// Its joint.
    pub max_tracking_error_joint: JointId,
}

impl Verdicts {
    /// Nothing judged yet.
    pub(crate) const fn new() -> Self {
        Self {
            fall_time: None,
            lift_time: None,
            max_tilt: Extreme::max(),
            max_slip: Extreme::max(),
            max_yaw: Extreme::max(),
            min_cop_margin: Extreme::min(),
            vertical_force_vanished: None,
            kick_foot_load_at_lift_off: None,
            min_foot_clearance: Extreme::min(),
            kick_foot_lift_start: None,
            kick_foot_off_ground: None,
            kick_foot_cleared: None,
            kick_foot_ground_contact: None,
            peak_torque: Extreme::max(),
            peak_torque_joint: JointId::LHipYawPitch,
            peak_velocity: Extreme::max(),
            max_tracking_error: Extreme::max(),
            max_tracking_error_joint: JointId::LHipYawPitch,
        }
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn extremes_keep_value_and_time() {
        let mut e = Extreme::min();
        e.lower(3.0, 1.0);
        e.lower(2.0, 2.0);
        e.lower(2.5, 3.0);
        assert_eq!((e.value, e.time), (2.0, 2.0));
        let mut m = Extreme::max();
        assert!(m.raise(1.0, 1.0));
        assert!(!m.raise(0.5, 2.0));
        assert_eq!((m.value, m.time), (1.0, 1.0));
    }
}
