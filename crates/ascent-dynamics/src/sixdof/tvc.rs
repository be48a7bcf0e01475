//! Thrust-vector control: the gimbal actuator and the attitude controller.
//!
//! **Actuator** (one per axis, pitch and yaw): a second-order servo with rate and angle
//! limits, `d2(delta)/dt2 = w_a^2 (sat(delta_c) - delta) - 2 z_a w_a d(delta)/dt`, the
//! deflection rate limited to `+-rate_max` and the deflection to `+-delta_max` (the
//! standard linear model of a TVC servo with its hard limits: A. L. Greensite, *Analysis
//! and Design of Space Vehicle Flight Control Systems*, Spartan 1970, the actuator model of
//! its rigid-body control loop; P. H. Zipfel, *Modeling and Simulation of Aerospace Vehicle
//! Dynamics*, 2nd ed., AIAA 2007, the second-order actuator with position and rate limiters
//! of its simulations).
//!
//! **Controller**: a PD law on the pointing error of the body axis with a model-based
//! schedule. The error `e` is the rotation that takes the body axis onto the commanded
//! thrust direction (pitch about body z, yaw about body y); the commanded angular
//! acceleration of a second-order closed loop of bandwidth `w_c` and damping `z_c` is
//! `a_c = w_c^2 e - 2 z_c w_c w`; the deflection that produces it is
//!
//! ```text
//! delta_c = (I_t(t) a_c - M_aero(qbar, Mach, alpha)) / (T(t) l_g(t))
//! ```
//!
//! scheduled on the instantaneous transverse inertia `I_t`, thrust `T` and gimbal arm
//! `l_g = x_g - x_cg`, and cancelling the modelled static aerodynamic moment (scheduled on
//! dynamic pressure through `qbar S C_N_alpha (x_cp - x_cg)`): the closed loop keeps the
//! same bandwidth and damping from lift-off to burn-out, the gain-scheduling approach of
//! launch-vehicle attitude control (Greensite 1970, ibid., the rigid-body attitude loop
//! with its gains scheduled along the trajectory).
//! The bandwidth sits well below the actuator's (here 2 vs. 30 rad/s) so that the actuator
//! lag is small in the loop.

use crate::range::OutOfRange;
use crate::vehicle::check;

/// Gimbal, actuator and attitude-loop settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TvcSettings {
    /// Deflection limit per axis (rad).
    pub max_deflection_rad: f64,
    /// Deflection-rate limit per axis (rad/s).
    pub max_rate_rad_s: f64,
    /// Actuator natural frequency `w_a` (rad/s).
    pub actuator_frequency_rad_s: f64,
    /// Actuator damping ratio `z_a` (-).
    pub actuator_damping: f64,
    /// Attitude-loop bandwidth `w_c` (rad/s).
    pub bandwidth_rad_s: f64,
    /// Attitude-loop damping ratio `z_c` (-).
    pub damping: f64,
    /// Largest commanded body rate of a manoeuvre (rad/s).
    pub max_slew_rate_rad_s: f64,
    /// Share of the gimbal's largest moment the static aerodynamic moment may take before
    /// the incidence limiter bounds the command, in (0, 1]; `f64::INFINITY` disables the
    /// limiter (the reference's incidence is commanded whatever it costs) (-).
    pub authority_margin: f64,
}

impl Default for TvcSettings {
    /// A +-6 deg gimbal (the F-1 engine's +-6 deg; the SSME's +-8.5 / +-10.5 deg are larger)
    /// at 20 deg/s, a 30 rad/s (4.8 Hz), 0.7-damped servo, and a 2 rad/s, 0.7-damped attitude
    /// loop slewing at most 5 deg/s, the incidence limited to 70 % of the gimbal's moment
    /// (docs/models/sixdof.md gives the reasons).
    fn default() -> Self {
        Self {
            max_deflection_rad: 6f64.to_radians(),
            max_rate_rad_s: 20f64.to_radians(),
            actuator_frequency_rad_s: 30.0,
            actuator_damping: 0.7,
            bandwidth_rad_s: 2.0,
            damping: 0.7,
            max_slew_rate_rad_s: 5f64.to_radians(),
            authority_margin: 0.7,
        }
    }
}

impl TvcSettings {
    /// Checks every value finite and > 0 (deflection limit below 30 deg).
    pub fn validate(&self) -> Result<(), OutOfRange> {
        check(
            "max_deflection_rad",
            self.max_deflection_rad,
            self.max_deflection_rad > 0.0 && self.max_deflection_rad < 30f64.to_radians(),
            "in (0, 30 deg)",
        )?;
        for (name, v) in [
            ("max_rate_rad_s", self.max_rate_rad_s),
            ("actuator_frequency_rad_s", self.actuator_frequency_rad_s),
            ("actuator_damping", self.actuator_damping),
            ("bandwidth_rad_s", self.bandwidth_rad_s),
            ("damping", self.damping),
            ("max_slew_rate_rad_s", self.max_slew_rate_rad_s),
        ] {
            check(name, v, v > 0.0, "finite and > 0")?;
        }
        let k = self.authority_margin;
        if !(k == f64::INFINITY || (k > 0.0 && k <= 1.0)) {
            return Err(OutOfRange {
                name: "authority_margin",
                value: k,
                expected: "in (0, 1] or infinite",
            });
        }
        Ok(())
    }

    /// `(d delta/dt, d2 delta/dt2)` of one actuator axis at deflection `delta`, rate
    /// `rate` and command `command` (the command limited to the deflection range first).
    pub fn actuator_derivatives(&self, delta: f64, rate: f64, command: f64) -> (f64, f64) {
        let lim = self.max_deflection_rad;
        let rmax = self.max_rate_rad_s;
        let wa = self.actuator_frequency_rad_s;
        let mut accel =
            wa * wa * (command.clamp(-lim, lim) - delta) - 2.0 * self.actuator_damping * wa * rate;
        if rate.abs() >= rmax && accel * rate > 0.0 {
            accel = 0.0;
        }
        let mut d_delta = rate.clamp(-rmax, rmax);
        if delta.abs() >= lim && d_delta * delta > 0.0 {
            d_delta = 0.0;
            if accel * delta > 0.0 {
                accel = -2.0 * self.actuator_damping * wa * rate;
            }
        }
        (d_delta, accel)
    }

    /// The commanded angular accelerations `(about y, about z)` of the attitude loop for the
    /// pointing errors `error_rad`, body rates `rate_rad_s` and the rotation rate of the
    /// command itself `command_rate_rad_s` (rad/s^2): the PD law `w_c^2 e - 2 z_c w_c w`
    /// written as a rate loop `2 z_c w_c (w_d - w)` around the commanded rate
    /// `w_d = w_c / (2 z_c) e + w_cmd`, whose magnitude is limited to `max_slew_rate_rad_s`
    /// (the same law for small errors; a large manoeuvre is flown at a bounded rate the
    /// gimbal can stop). The feed-forward `w_cmd` removes the lag `2 z_c w_cmd / w_c` of
    /// the type-1 loop behind a turning command (0.35 deg for the 0.5 deg/s of a gravity turn).
    pub fn commanded_accelerations(
        &self,
        error_rad: [f64; 2],
        rate_rad_s: [f64; 2],
        command_rate_rad_s: [f64; 2],
    ) -> [f64; 2] {
        let w = self.bandwidth_rad_s;
        let kw = 2.0 * self.damping * w;
        let kt = w / (2.0 * self.damping);
        let mut wd = [
            kt * error_rad[0] + command_rate_rad_s[0],
            kt * error_rad[1] + command_rate_rad_s[1],
        ];
        let n = wd[0].hypot(wd[1]);
        if n > self.max_slew_rate_rad_s {
            let f = self.max_slew_rate_rad_s / n;
            wd = [wd[0] * f, wd[1] * f];
        }
        [kw * (wd[0] - rate_rad_s[0]), kw * (wd[1] - rate_rad_s[1])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actuator_limits_hold() {
        let t = TvcSettings::default();
        t.validate().unwrap();
        // At the rate limit the servo stops accelerating outward.
        let (d, a) = t.actuator_derivatives(0.0, t.max_rate_rad_s, 1.0);
        assert_eq!(d, t.max_rate_rad_s);
        assert_eq!(a, 0.0);
        // At the stop the deflection does not grow.
        let (d, _) = t.actuator_derivatives(t.max_deflection_rad, 0.01, 1.0);
        assert_eq!(d, 0.0);
        // Small signals: the linear servo, acceleration w_a^2 (command - deflection).
        let (d, a) = t.actuator_derivatives(0.0, 0.0, 0.001);
        assert_eq!(d, 0.0);
        assert!((a - t.actuator_frequency_rad_s.powi(2) * 0.001).abs() < 1e-12);
        assert!(
            TvcSettings {
                damping: f64::NAN,
                ..t
            }
            .validate()
            .is_err()
        );
    }
}
