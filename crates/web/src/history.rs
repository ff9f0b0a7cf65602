//! Undo and redo of design changes.
//!
//! The app shows the history the design after every frame ([`History::observe`]); a change
//! becomes one step once no pointer button is held, so that a whole drag — of the ball, a
//! handle or a number — is undone at once, and a typed value as soon as it is entered.

use crate::design::Design;

/// The most steps kept (the oldest are forgotten).
pub const MAX_STEPS: usize = 500;

/// The design's past and future.
#[derive(Clone, Debug)]
pub struct History {
    /// Earlier designs, oldest first.
    past: Vec<Design>,
    /// Undone designs, the next redo last.
    future: Vec<Design>,
    /// The design as of the last step.
    current: Design,
}

impl History {
    /// A history that starts at `design`.
    #[must_use]
    pub const fn new(design: Design) -> Self {
        Self {
            past: Vec::new(),
            future: Vec::new(),
            current: design,
        }
    }

    /// Records `design` as a step if it differs from the last one and the edit is finished
    /// (`editing`: a pointer button is still held). A new step forgets what was undone.
    pub fn observe(&mut self, design: &Design, editing: bool) {
        if editing || *design == self.current {
            return;
        }
        self.past.push(self.current);
        if self.past.len() > MAX_STEPS {
            self.past.remove(0);
        }
        self.future.clear();
        self.current = *design;
    }

    /// The design before `design` (which becomes the next redo), if there is one. An edit not
    /// yet recorded counts as a step and is what is undone.
    pub fn undo(&mut self, design: &Design) -> Option<Design> {
        self.observe(design, false);
        let previous = self.past.pop()?;
        self.future.push(self.current);
        self.current = previous;
        Some(previous)
    }

    /// The design undone last, if there is one (and no edit came after it).
    pub fn redo(&mut self, design: &Design) -> Option<Design> {
        self.observe(design, false);
        let next = self.future.pop()?;
        self.past.push(self.current);
        self.current = next;
        Some(next)
    }

    /// Whether there is something to undo for `design`.
    #[must_use]
    pub fn can_undo(&self, design: &Design) -> bool {
        !self.past.is_empty() || *design != self.current
    }

    /// Whether there is something to redo for `design`.
    #[must_use]
    pub fn can_redo(&self, design: &Design) -> bool {
        !self.future.is_empty() && *design == self.current
    }

    /// Steps that can be undone.
    #[must_use]
    pub fn undo_steps(&self) -> usize {
        self.past.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_x(x: f64) -> Design {
        let mut d = Design::default();
        d.request.ball.x = x;
        d
    }

    #[test]
    fn a_drag_is_one_step_and_undo_redo_walk_the_history() {
        let mut h = History::new(with_x(0.17));
        // A drag through three designs, released at the last.
        h.observe(&with_x(0.171), true);
        h.observe(&with_x(0.172), true);
        h.observe(&with_x(0.173), false);
        h.observe(&with_x(0.18), false);
        assert_eq!(h.undo_steps(), 2);
        assert_eq!(h.undo(&with_x(0.18)), Some(with_x(0.173)));
        assert_eq!(h.undo(&with_x(0.173)), Some(with_x(0.17)));
        assert_eq!(h.undo(&with_x(0.17)), None);
        assert!(h.can_redo(&with_x(0.17)));
        assert_eq!(h.redo(&with_x(0.17)), Some(with_x(0.173)));
        // A new edit forgets the undone future.
        h.observe(&with_x(0.19), false);
        assert!(!h.can_redo(&with_x(0.19)));
        assert_eq!(h.redo(&with_x(0.19)), None);
        assert_eq!(h.undo(&with_x(0.19)), Some(with_x(0.173)));
    }

    #[test]
    fn an_edit_in_progress_is_what_undo_takes_back() {
        let mut h = History::new(with_x(0.17));
        assert!(!h.can_undo(&with_x(0.17)));
        assert!(h.can_undo(&with_x(0.175)));
        assert_eq!(h.undo(&with_x(0.175)), Some(with_x(0.17)));
        assert_eq!(h.redo(&with_x(0.17)), Some(with_x(0.175)));
    }

    #[test]
    fn the_history_keeps_the_newest_steps() {
        let mut h = History::new(with_x(0.0));
        for k in 1..=(MAX_STEPS + 10) {
            #[allow(clippy::cast_precision_loss)]
            h.observe(&with_x(k as f64 * 1e-4), false);
        }
        assert_eq!(h.undo_steps(), MAX_STEPS);
    }
}
