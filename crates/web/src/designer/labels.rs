//! Labels that avoid each other: each label of a point is tried at eight places around it
//! (upper left first, then the other corners, the sides, above and below) and drawn at the
//! first where it overlaps no label placed before and no registered marker; if every place is
//! taken, at the one that overlaps least.

use egui::{Align2, Color32, FontId, Pos2, Rect, Vec2};

/// The labels and markers placed so far in one frame of a view.
#[derive(Default)]
pub struct Labels {
    taken: Vec<Rect>,
}

/// The places tried around a point: the offset of the label's anchor and its alignment.
const PLACES: [(Vec2, Align2); 8] = [
    (Vec2::new(-6.0, -4.0), Align2::RIGHT_BOTTOM),
    (Vec2::new(6.0, -4.0), Align2::LEFT_BOTTOM),
    (Vec2::new(6.0, 4.0), Align2::LEFT_TOP),
    (Vec2::new(-6.0, 4.0), Align2::RIGHT_TOP),
    (Vec2::new(-8.0, 0.0), Align2::RIGHT_CENTER),
    (Vec2::new(8.0, 0.0), Align2::LEFT_CENTER),
    (Vec2::new(0.0, -8.0), Align2::CENTER_BOTTOM),
    (Vec2::new(0.0, 8.0), Align2::CENTER_TOP),
];

impl Labels {
    /// Registers a marker (a point's disc or square) that labels keep clear of.
    pub fn marker(&mut self, at: Pos2, radius: f32) {
        self.taken
            .push(Rect::from_center_size(at, Vec2::splat(2.0 * radius)));
    }

    /// The overlap of `rect` with everything taken, square points.
    fn overlap(&self, rect: Rect) -> f32 {
        self.taken
            .iter()
            .map(|t| {
                let i = t.intersect(rect);
                if i.is_positive() { i.area() } else { 0.0 }
            })
            .sum()
    }

    /// Draws `text` next to `at` at the first free place (module documentation) and takes it.
    pub fn place(
        &mut self,
        painter: &egui::Painter,
        at: Pos2,
        text: &str,
        font: &FontId,
        colour: Color32,
    ) {
        let galley = painter.layout_no_wrap(text.to_owned(), font.clone(), colour);
        let size = galley.size();
        let mut best: Option<(f32, Rect)> = None;
        for (offset, align) in PLACES {
            let rect = align.anchor_size(at + offset, size);
            let overlap = self.overlap(rect);
            if best.is_none_or(|(o, _)| overlap < o) {
                best = Some((overlap, rect));
            }
            if overlap <= 0.0 {
                break;
            }
        }
        if let Some((_, rect)) = best {
            painter.galley(rect.min, galley, colour);
            self.taken.push(rect);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_label_at_the_same_point_goes_elsewhere() {
        let ctx = egui::Context::default();
        let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
            let painter = ui.painter().clone();
            let mut labels = Labels::default();
            let font = FontId::proportional(11.0);
            let at = Pos2::new(100.0, 100.0);
            labels.marker(at, 4.0);
            labels.place(&painter, at, "r3", &font, Color32::WHITE);
            labels.place(&painter, at, "r4", &font, Color32::WHITE);
            labels.place(&painter, at, "d5", &font, Color32::WHITE);
            let placed = &labels.taken[1..];
            assert_eq!(placed.len(), 3);
            for (i, a) in placed.iter().enumerate() {
                for b in &placed[i + 1..] {
                    assert!(
                        !a.intersects(*b) || a.intersect(*b).area() <= 0.0,
                        "{a:?} {b:?}"
                    );
                }
                assert!(!a.intersects(labels.taken[0]), "a label covers the marker");
            }
        });
        // The font atlas this frame built is not uploaded anywhere.
        output.textures_delta.clear();
    }
}
