//! The parameters of handing the weight over between the feet (unload, then lift; touch down,
//! then shift).

use serde::{Deserialize, Serialize};

/// Handing the weight over between the feet: the kick foot is unloaded before it lifts and set down
/// slowly before the weight shifts back (issue "Kicks a real NAO can execute", item 2).
///
/// Loads are read from the kick foot's force-sensitive resistors (FSRs) when the plant has them
/// (the physics plant); the servo plant has none, and there the kick foot counts as unloaded when the
/// shift phase's balance condition holds (the estimated ZMP — which assumes the support foot carries
/// everything — has settled on the target inside the support sole) and as touched down when its
/// commanded path reaches the ground.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HandoverParams {
    /// The kick foot may lift when its FSRs carry at most this fraction of the robot's weight.
    /// Default 0.05.
    pub unload_load: f64,
    /// The fastest the unloading lift moves, m/s; after the shift ramp, while the kick foot still
    /// carries more than [`Self::unload_load`], it rises at g·L clamped to [v/4, v] (L its load as
    /// a fraction of the weight, g [`Self::unload_gain`]), or at v when g = 0. Default 0.02
    /// (0.24 mm per 12 ms cycle).
    pub unload_speed: f64,
    /// Gain g of the load-following unload during the shift ramp, m/s per unit of load fraction:
    /// the kick foot's load L is made to follow L*(s) = L₀·(1 − smoothstep(s)) (L₀ its load when
    /// the shift started, s the ramp's progress, the smoothstep of the ZMP reference), each cycle
    /// h ← clamp(h + clamp(g·(L − L*)·ΔT, ±v·ΔT), 0, h_max) for the unloading lift h. So the
    /// support leg takes the weight as the ZMP moves over, the kick foot carries almost nothing
    /// when the ramp ends, and no step of the lift pulls the last newtons off at once (measured on
    /// the physics plant, default kick: the largest jump of the centre of pressure from one cycle
    /// to the next in the second half of the shift 24 mm with the lift after the ramp alone;
    /// with it 1.4 mm during the ramp and 6.5 mm after it, while the last newtons come off).
    /// 0: no lift during the ramp. Default 0.03: the support sole's contact and leg
    /// stiffness, about 0.76 of the weight per millimetre, make the loop unstable above
    /// g ≈ 1/(ΔT · 760 m⁻¹) = 0.11 at ΔT = 12 ms; 0.03–0.05 give the same kicks.
    pub unload_gain: f64,
    /// The highest it is raised for unloading, m; the shift phase's timeout ends the wait. Default
    /// 0.01.
    pub unload_max_height: f64,
    /// The lowering brings the kick sole to this height above the ground, m. Default 0.005.
    pub touchdown_height: f64,
    /// From there it comes down at this speed until touchdown is sensed, m/s. Default 0.02.
    pub touchdown_speed: f64,
    /// Touchdown: the kick foot's FSRs carry at least this fraction of the weight. Default 0.10.
    pub touchdown_load: f64,
    /// The commanded sole goes at most this far below the ground while waiting for the touchdown,
    /// m; there the lowering ends whatever the FSRs say. Default 0.003.
    pub touchdown_press: f64,
    /// Gain g of the load-following touchdown during the shift back, m/s per unit of load
    /// fraction: the kick sole's commanded height d (from where the touchdown was sensed) moves as
    /// d ← clamp(d − clamp(g·(L* − L)·ΔT, ±v·ΔT), ±h_max) ([`Self::unload_speed`],
    /// [`Self::unload_max_height`]), so that its load L follows L*, the share of the weight the
    /// ZMP reference gives it (the reference's position on the line between the centres of the
    /// two feet's FSRs). Without it the kick foot stays at the height where it was sensed on the
    /// ground, a millimetre or two above a flat contact, and the weight moves onto it only as the
    /// whole robot rolls towards it: on the physics plant (default and paper T 0.9 s kicks at 0°
    /// and ±25°) the shift back ended by its timeout, 1.0 s past its ramp, in every LQR kick and
    /// 0.43–0.55 s past its ramp with the preview balancer; with it, [`Self::flatten_gain`] and
    /// [`Self::level_gain`] 0.50–0.51 s (LQR) and 0.01–0.22 s (preview) past it. The same
    /// stability bound as
    /// [`Self::unload_gain`]. Nothing without FSRs (the servo plant). 0: off. Default 0.03.
    pub load_gain: f64,
    /// Gain k of the kick sole's flattening after the touchdown, rad/s per m: while the kick foot
    /// carries at least [`Self::touchdown_load`], its commanded roll φ and pitch θ follow
    /// φ̇ = k·e_y, θ̇ = −k·e_x (e = the kick foot's FSR centre of pressure minus the centre of its
    /// four FSRs, its sole frame), so a foot that is pressed on one edge is turned until it
    /// stands on its whole sole (Kajita et al. 2010, "foot damping control", driven by the
    /// centre of pressure instead of the ankle torque). Loaded by [`Self::load_gain`] alone,
    /// without the levelling ([`Self::level_gain`]), the compliant kick leg (the servos' position
    /// gain under the load it takes) holds the foot rolled by 0.5–1° on its outer edge, both feet's
    /// centres of pressure sit at their outer edges, and the LQR's shift back still ended by its
    /// timeout in the ±25° kicks; flattened, the foot stands on its whole sole (rolled < 0.1°) and
    /// the feet share the weight. With the levelling as well the shifts back end 0.01–0.22 s
    /// (preview) and 0.50–0.51 s (LQR) past their ramp, without the flattening 0.08–0.36 s and
    /// 0.46–0.54 s (physics plant, the kicks of [`Self::load_gain`]). Nothing without FSRs (the
    /// servo plant). 0: off. Default 1 (2–8 make the preview's shift back slower, 8 lets it rock).
    pub flatten_gain: f64,
    /// Gain k of the kick sole's levelling while it is lowered to the ground, 1/s: its commanded
    /// roll φ and pitch θ follow φ̇ = −k·φₘ, θ̇ = −k·θₘ with (φₘ, θₘ) its roll and pitch measured by
    /// the encoders (forward kinematics of the estimated joint angles), so that it meets the ground
    /// flat. Commanded flat, the NAO's loaded, compliant legs hold the airborne kick foot rolled by
    /// about 1° (outer edge down): it touched down on that edge, the contact rolled the robot
    /// towards the support foot and the kick foot bounced off for about 0.15 s before the weight
    /// could shift back (physics plant, default kick). Only on a plant with FSRs, like the other
    /// loops here: the servo plant has no load deflection (its joints reach their commands after
    /// the delay) and would only integrate the encoders' noise. 0: off. Default 10 (a time
    /// constant of 0.1 s, four times the servo delay).
    pub level_gain: f64,
    /// The largest roll or pitch the flattening may command, rad. Default 0.1 (5.7°).
    pub flatten_max_tilt: f64,
}

impl Default for HandoverParams {
    fn default() -> Self {
        Self {
            unload_load: 0.05,
            unload_speed: 0.02,
            unload_gain: 0.03,
            unload_max_height: 0.01,
            touchdown_height: 0.005,
            touchdown_speed: 0.02,
            touchdown_load: 0.10,
            touchdown_press: 0.003,
            load_gain: 0.03,
            flatten_gain: 1.0,
            level_gain: 10.0,
            flatten_max_tilt: 0.1,
        }
    }
}

impl HandoverParams {
    /// Checks every field.
    ///
    /// # Errors
    /// The first bad field: (name, value, what would be valid).
    pub fn validate(&self) -> Result<(), (&'static str, f64, &'static str)> {
        let checks: [(&'static str, f64, bool, &'static str); 12] = [
            (
                "handover.unload_load",
                self.unload_load,
                (0.0..=0.5).contains(&self.unload_load),
                "0 ≤ fraction ≤ 0.5 of the weight",
            ),
            (
                "handover.unload_speed",
                self.unload_speed,
                (0.0..=0.5).contains(&self.unload_speed),
                "0 ≤ v ≤ 0.5 m/s",
            ),
            (
                "handover.unload_gain",
                self.unload_gain,
                (0.0..=0.1).contains(&self.unload_gain),
                "0 ≤ g ≤ 0.1 m/s per unit of load fraction (the loop is unstable above about 0.11)",
            ),
            (
                "handover.unload_max_height",
                self.unload_max_height,
                (0.0..=0.03).contains(&self.unload_max_height),
                "0 ≤ h ≤ 0.03 m",
            ),
            (
                "handover.touchdown_height",
                self.touchdown_height,
                (0.0..=0.03).contains(&self.touchdown_height),
                "0 ≤ h ≤ 0.03 m",
            ),
            (
                "handover.touchdown_speed",
                self.touchdown_speed,
                self.touchdown_speed >= 0.001 && self.touchdown_speed <= 0.5,
                "0.001 ≤ v ≤ 0.5 m/s",
            ),
            (
                "handover.touchdown_load",
                self.touchdown_load,
                self.touchdown_load > 0.0 && self.touchdown_load <= 0.9,
                "0 < fraction ≤ 0.9 of the weight",
            ),
            (
                "handover.touchdown_press",
                self.touchdown_press,
                (0.0..=0.02).contains(&self.touchdown_press),
                "0 ≤ depth ≤ 0.02 m",
            ),
            (
                "handover.load_gain",
                self.load_gain,
                (0.0..=0.1).contains(&self.load_gain),
                "0 ≤ g ≤ 0.1 m/s per unit of load fraction (the loop is unstable above about 0.11)",
            ),
            (
                "handover.flatten_gain",
                self.flatten_gain,
                (0.0..=20.0).contains(&self.flatten_gain),
                "0 ≤ k ≤ 20 rad/s per m of centre-of-pressure offset",
            ),
            (
                "handover.level_gain",
                self.level_gain,
                (0.0..=40.0).contains(&self.level_gain),
                "0 ≤ k ≤ 40 1/s (the servo delay makes the loop oscillate above about 40)",
            ),
            (
                "handover.flatten_max_tilt",
                self.flatten_max_tilt,
                (0.0..=0.3).contains(&self.flatten_max_tilt),
                "0 ≤ tilt ≤ 0.3 rad",
            ),
        ];
        for (name, value, ok, expected) in checks {
            if !(value.is_finite() && ok) {
                return Err((name, value, expected));
            }
        }
        Ok(())
    }
}
