//! Where the ball could be: for a design the engine refuses, the nearest ball position from
//! which it executes the same kick as designed ([`kick_core::engine::suggest`]), searched a few
//! grid points per frame so that the UI never waits for it; the refusal's message then offers
//! the move as a button ([`crate::messages::Fix::Ball`]).

use crate::design::Design;
use crate::run::RobotSetup;
use kick_core::engine::suggest::{ball_search_offsets, offset_ball};
use kick_core::engine::{ControllerKind, plan_as_requested};
use kick_core::trajectory::KickRequest;
use nalgebra::Vector2;
use web_time::{Duration, Instant};

/// Where a search stands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SearchState {
    /// Points remain to be tried.
    Searching,
    /// The nearest ball position from which the kick works, support-foot frame, m.
    Found(Vector2<f64>),
    /// No grid point works.
    NoneNearby,
}

impl SearchState {
    /// The ball found, if any.
    #[must_use]
    pub const fn ball(self) -> Option<Vector2<f64>> {
        match self {
            Self::Found(b) => Some(b),
            _ => None,
        }
    }
}

/// The search for one design.
#[derive(Clone, Debug)]
pub struct BallSearch {
    /// The design searched for.
    design: Design,
    /// The grid offsets in the order they are tried.
    offsets: Vec<(i32, i32)>,
    /// The next offset to try.
    next: usize,
    /// Where it stands.
    state: SearchState,
}

impl BallSearch {
    /// A search for `design`, nothing tried yet.
    #[must_use]
    pub fn new(design: &Design) -> Self {
        Self {
            design: *design,
            offsets: ball_search_offsets(),
            next: 0,
            state: SearchState::Searching,
        }
    }

    /// The design it searches for.
    #[must_use]
    pub const fn design(&self) -> &Design {
        &self.design
    }

    /// Where it stands.
    #[must_use]
    pub const fn state(&self) -> SearchState {
        self.state
    }

    /// Tries grid points until one works, all are tried, or `budget` is spent (`None`: to the
    /// end); returns whether the search is over. At least one point per call, so it always
    /// progresses (one point costs at most two plans of the request, 0.1–1 ms natively).
    pub fn advance(&mut self, setup: &RobotSetup, budget: Option<Duration>) -> bool {
        if self.state != SearchState::Searching {
            return true;
        }
        let start = Instant::now();
        let params = self.design.kick_params(ControllerKind::Preview);
        while let Some(&offset) = self.offsets.get(self.next) {
            self.next += 1;
            let request = KickRequest {
                ball: offset_ball(&self.design.request, offset),
                ..self.design.request
            };
            if plan_as_requested(&setup.model, &params, &request).is_ok() {
                self.state = SearchState::Found(request.ball);
                return true;
            }
            if budget.is_some_and(|b| start.elapsed() >= b) {
                return false;
            }
        }
        self.state = SearchState::NoneNearby;
        true
    }
}
