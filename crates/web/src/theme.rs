//! Text colours that read: the app's message colours (error, warning, success) and egui's weak
//! text, chosen per theme so that every text colour keeps a contrast of at least 4.5:1 (WCAG 2.1
//! AA, success criterion 1.4.3) against every background text is drawn on — panels, windows,
//! text fields and the stripes of striped grids. `tests` checks it by reading the installed
//! visuals.

use egui::{Color32, Theme, Visuals};

/// WCAG 2.1 AA: the least contrast ratio of normal-size text.
pub const MIN_TEXT_CONTRAST: f64 = 4.5;

/// The colours of message text in one theme.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Palette {
    /// A refusal or failure.
    pub error: Color32,
    /// Something the user should look at (an adaptation, a clamp, an early contact).
    pub warning: Color32,
    /// A success ("Imported …", "Saved …").
    pub ok: Color32,
    /// A simulation in progress.
    pub progress: Color32,
}

impl Palette {
    /// The palette of `theme`.
    #[must_use]
    pub const fn of(theme: Theme) -> Self {
        match theme {
            // Against gray 27 (egui's dark panels) and the lighter stripes.
            Theme::Dark => Self {
                error: Color32::from_rgb(255, 120, 110),
                warning: Color32::from_rgb(240, 160, 60),
                ok: Color32::from_rgb(110, 200, 130),
                progress: Color32::from_rgb(240, 160, 60),
            },
            // Against gray 248 (egui's light panels) and the darker stripes.
            Theme::Light => Self {
                error: Color32::from_rgb(180, 20, 20),
                warning: Color32::from_rgb(150, 75, 0),
                ok: Color32::from_rgb(20, 110, 50),
                progress: Color32::from_rgb(150, 75, 0),
            },
        }
    }

    /// The palette of the theme `visuals` belong to.
    #[must_use]
    pub const fn for_visuals(visuals: &Visuals) -> Self {
        Self::of(if visuals.dark_mode {
            Theme::Dark
        } else {
            Theme::Light
        })
    }

    /// Every colour with its name (for the contrast test).
    #[must_use]
    pub const fn named(&self) -> [(&'static str, Color32); 4] {
        [
            ("error", self.error),
            ("warning", self.warning),
            ("ok", self.ok),
            ("progress", self.progress),
        ]
    }
}

/// egui's visuals of `theme` with weak text that keeps [`MIN_TEXT_CONTRAST`] (egui's own weak
/// text, the text colour at 50 % alpha, reads at about 2.9:1 in the light theme).
#[must_use]
pub fn visuals(theme: Theme) -> Visuals {
    let mut v = match theme {
        Theme::Dark => Visuals::dark(),
        Theme::Light => Visuals::light(),
    };
    v.weak_text_color = Some(match theme {
        Theme::Dark => Color32::from_gray(165),
        Theme::Light => Color32::from_gray(95),
    });
    v
}

/// Installs [`visuals`] for both themes (egui then follows the system's).
pub fn install(ctx: &egui::Context) {
    for theme in [Theme::Dark, Theme::Light] {
        ctx.set_visuals_of(theme, visuals(theme));
    }
}

/// The backgrounds text is drawn on in `visuals`: panels, windows, text fields, the stripes of
/// striped grids.
#[must_use]
pub fn text_backgrounds(visuals: &Visuals) -> [(&'static str, Color32); 4] {
    [
        ("panel", visuals.panel_fill),
        ("window", visuals.window_fill),
        ("text field", visuals.extreme_bg_color),
        ("stripe", blend(visuals.panel_fill, visuals.faint_bg_color)),
    ]
}

/// `over` drawn on `under` (premultiplied alpha, as egui paints).
#[must_use]
pub fn blend(under: Color32, over: Color32) -> Color32 {
    let a = f32::from(over.a()) / 255.0;
    let mix = |u: u8, o: u8| {
        let value = f32::from(o) + f32::from(u) * (1.0 - a);
        // Within 0…255 by construction (premultiplied colours).
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let byte = value.round().clamp(0.0, 255.0) as u8;
        byte
    };
    Color32::from_rgb(
        mix(under.r(), over.r()),
        mix(under.g(), over.g()),
        mix(under.b(), over.b()),
    )
}

/// Relative luminance of an sRGB colour (WCAG 2.1): L = 0.2126 R + 0.7152 G + 0.0722 B of the
/// linearised channels, c ≤ 0.04045 ? c/12.92 : ((c + 0.055)/1.055)^2.4.
#[must_use]
pub fn luminance(c: Color32) -> f64 {
    let lin = |u: u8| {
        let c = f64::from(u) / 255.0;
        if c <= 0.040_45 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    0.0722_f64.mul_add(
        lin(c.b()),
        0.2126_f64.mul_add(lin(c.r()), 0.7152 * lin(c.g())),
    )
}

/// Contrast ratio (L₁ + 0.05)/(L₂ + 0.05) of two opaque colours, L₁ the lighter: 1…21.
#[must_use]
pub fn contrast(a: Color32, b: Color32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contrast_matches_the_wcag_examples() {
        assert!((contrast(Color32::BLACK, Color32::WHITE) - 21.0).abs() < 1e-9);
        assert!((contrast(Color32::WHITE, Color32::WHITE) - 1.0).abs() < 1e-12);
        // The measurements: orange #DC8214 on #F8F8F8 ≈ 2.7:1, grey #939393 ≈ 2.9:1.
        let panel = Color32::from_gray(248);
        let orange = contrast(Color32::from_rgb(0xdc, 0x82, 0x14), panel);
        assert!((orange - 2.7).abs() < 0.1, "{orange}");
        let grey = contrast(Color32::from_gray(0x93), panel);
        assert!((grey - 2.9).abs() < 0.1, "{grey}");
    }

    #[test]
    fn every_text_colour_keeps_aa_contrast_in_both_themes() {
        for theme in [Theme::Dark, Theme::Light] {
            let v = visuals(theme);
            let palette = Palette::for_visuals(&v);
            let mut texts = vec![
                ("text", v.text_color()),
                ("weak text", v.weak_text_color()),
                ("strong text", v.strong_text_color()),
            ];
            texts.extend(palette.named());
            for (bg_name, bg) in text_backgrounds(&v) {
                for (name, fg) in &texts {
                    let c = contrast(*fg, bg);
                    assert!(
                        c >= MIN_TEXT_CONTRAST,
                        "{theme:?}: {name} {fg:?} on {bg_name} {bg:?} is {c:.2}:1"
                    );
                }
            }
        }
    }
}
