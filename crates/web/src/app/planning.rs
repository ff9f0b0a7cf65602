//! Planning a design: the plan the engine executes, or the planner's with the engine's refusal.

use crate::design::Design;
use crate::run::RobotSetup;
use kick_core::engine::collision::{self, FootClearance};
use kick_core::engine::{
    Adaptation, ControllerKind, EngineError, ExecutablePlan, FootRaise, PeakJointSpeed,
    PeakJointTorque, PlanProgress, PlanSearch,
};
use kick_core::{KickPlan, plan};

/// What planning a design gives ([`start`], [`planned`]).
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

/// Plans `design`: the paper's planner, the kick-leg and clearance checks and the request as
/// given at once; `Err` with the search for a nearby executable kick ([`PlanSearch`]) when the
/// engine refuses the request as given and an adaptation may cure it ([`planned`] makes the
/// [`Planned`] of its result). Without a robot (setup failed) only the paper's planner runs.
pub(super) fn start(
    setup: &Result<RobotSetup, String>,
    design: &Design,
) -> Result<Planned, PlanSearch> {
    let Ok(setup) = setup else {
        return Ok(nothing(
            plan(&design.request, &design.params).map_err(EngineError::from),
        ));
    };
    let params = design.kick_params(ControllerKind::Preview);
    match PlanSearch::start(&setup.model, &params, &design.request) {
        PlanProgress::Done(result) => Ok(planned(setup, design, result)),
        PlanProgress::Pending(search) => Err(search),
    }
}

/// Nothing but the plan (or why there is none).
fn nothing(plan: Result<KickPlan, EngineError>) -> Planned {
    Planned {
        plan,
        adaptations: Vec::new(),
        refusal: None,
        clearance: None,
        effort: None,
    }
}

/// What the engine's `result` for `design` ([`kick_core::engine::plan_kick`]'s) gives: the plan it executes, its
/// adaptations, the feet's clearance along it (the engine's raise of the kick foot and the
/// smallest clearance) and its joints' peak speed and torque. When the engine refuses what the
/// planner accepts, the planner's plan, the engine's refusal and the clearance of the planner's
/// plan (what the side view shows).
pub(super) fn planned(
    setup: &RobotSetup,
    design: &Design,
    result: Result<ExecutablePlan, EngineError>,
) -> Planned {
    match result {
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
                let params = design.kick_params(ControllerKind::Preview);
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
