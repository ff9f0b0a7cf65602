//! Planning a design: the plan the engine executes, or the planner's with the engine's refusal.

use crate::design::Design;
use crate::run::RobotSetup;
use kick_core::engine::collision::{self, FootClearance};
use kick_core::engine::{
    Adaptation, ControllerKind, EngineError, FootRaise, PeakJointSpeed, PeakJointTorque, plan_kick,
};
use kick_core::{KickPlan, plan};

/// What planning a design gives ([`plan_design`]).
pub(super) struct Planned {
    /// The plan the engine executes (or the planner's, when the engine refuses it), or why there
    /// is none.
    pub(super) plan: Result<KickPlan, EngineError>,
    /// What the engine changed of the request.
    pub(super) adaptations: Vec<Adaptation>,
    /// Why the engine refuses a kick the planner accepts.
    pub(super) refusal: Option<EngineError>,
    /// The engine's raise of the kick foot and the smallest clearance of the feet along it.
    pub(super) clearance: Option<(FootRaise, FootClearance)>,
    /// The fastest kick-leg joint and the hardest-working motor along the executed plan.
    pub(super) effort: Option<(PeakJointSpeed, PeakJointTorque)>,
}

/// The plan the engine executes for `design`, its adaptations ([`plan_kick`]), the feet's
/// clearance along it (the engine's raise of the kick foot and the smallest clearance) and its
/// joints' peak speed and torque: the paper's planner, the kick-leg and clearance checks, and the
/// search for a nearby executable kick. When the engine refuses what the planner accepts, the
/// planner's plan, the engine's refusal and the clearance of the planner's plan (what the side
/// view shows). Without a robot (setup failed) only the paper's planner runs.
pub(super) fn plan_design(setup: &Result<RobotSetup, String>, design: &Design) -> Planned {
    let nothing = |plan| Planned {
        plan,
        adaptations: Vec::new(),
        refusal: None,
        clearance: None,
        effort: None,
    };
    let Ok(setup) = setup else {
        return nothing(plan(&design.request, &design.params).map_err(EngineError::from));
    };
    let params = design.kick_params(ControllerKind::Preview);
    match plan_kick(&setup.model, &params, &design.request) {
        Ok(x) => Planned {
            plan: Ok(x.plan),
            adaptations: x.adaptations,
            refusal: None,
            clearance: Some((x.raise, x.clearance)),
            effort: Some((x.peak_joint_speed, x.peak_joint_torque)),
        },
        // The planner's own refusal (reach, contour, timing): nothing to show.
        Err(e @ EngineError::Plan(_)) => nothing(Err(e)),
        // The engine refuses what the planner accepts (the kick leg cannot follow it, the
        // feet would collide): the designer shows the planner's curve with the violation,
        // the simulation the kinematic preview with the engine's reason.
        Err(e) => match plan(&design.request, &design.params) {
            Ok(p) => {
                let support = design.request.kick_foot.other();
                let raise = collision::raise_for_clearance(&setup.model, &params, &p, support);
                let lowest = collision::path_clearance(&setup.model, &params, &p, &raise, support);
                Planned {
                    plan: Ok(p),
                    adaptations: Vec::new(),
                    refusal: Some(e),
                    clearance: Some((raise, lowest)),
                    effort: None,
                }
            }
            Err(_) => nothing(Err(e)),
        },
    }
}
