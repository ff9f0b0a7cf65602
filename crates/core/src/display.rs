//! Numbers in messages: a few significant digits whatever the magnitude.
//!
//! Error messages quote the offending value. `format!("{}", 1e308)` writes 309 digits and
//! `format!("{:.4}", 1e-308)` writes `0.0000`; [`Num`] writes `1e308` and `1e-308`. Every error
//! message of the engine formats its unbounded numbers with it, so a message stays short (about
//! 200 characters) for any input.

use std::fmt;

/// A number shown with at most four significant digits: plain notation for 0.001 ≤ |x| < 10⁶
/// (trailing zeros dropped: `0.1935`, `1`, `-25.5`), scientific notation outside (`9.223e18`,
/// `1e-308`), and `0`, `inf`, `-inf`, `NaN` as such (`-0` is shown as `0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_infinite() {
            return f.write_str(if x > 0.0 { "inf" } else { "-inf" });
        }
        if x == 0.0 {
            return f.write_str("0");
        }
        let magnitude = x.abs();
        if (1e-3..1e6).contains(&magnitude) {
            // Digits after the point for 4 significant digits: 3 − ⌊log₁₀|x|⌋, at least 0.
            let exponent = magnitude.log10().floor();
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let decimals = (3.0 - exponent).clamp(0.0, 6.0) as usize;
            let text = format!("{x:.decimals$}");
            let text = if text.contains('.') {
                text.trim_end_matches('0').trim_end_matches('.')
            } else {
                text.as_str()
            };
            f.write_str(if text == "-0" { "0" } else { text })
        } else {
            let text = format!("{x:.3e}");
            // "9.223e18", "1.000e-308" → "1e-308".
            let (mantissa, exponent) = text.split_once('e').unwrap_or((text.as_str(), "0"));
            let mantissa = if mantissa.contains('.') {
                mantissa.trim_end_matches('0').trim_end_matches('.')
            } else {
                mantissa
            };
            write!(f, "{mantissa}e{exponent}")
        }
    }
}

/// `text` cut to at most `max_chars` characters (an ellipsis marks the cut), for echoing user
/// input such as an unknown name in a message.
#[must_use]
pub fn clip(text: &str, max_chars: usize) -> String {
    if text.chars().count() <= max_chars {
        text.to_owned()
    } else {
        let mut out: String = text.chars().take(max_chars.saturating_sub(1)).collect();
        out.push('…');
        out
    }
}

/// `text` with every quoted part ("…" or `…`) longer than `max_chars` clipped ([`clip`]): for
/// messages of other libraries that echo a value (serde's "invalid type: string "xxxx…"").
#[must_use]
pub fn clip_quoted(text: &str, max_chars: usize) -> String {
    let mut out = String::with_capacity(text.len().min(4096));
    let mut rest = text;
    while let Some(start) = rest.find(['"', '`']) {
        let quote = &rest[start..=start];
        out.push_str(&rest[..=start]);
        rest = &rest[start + 1..];
        if let Some(end) = rest.find(quote) {
            out.push_str(&clip(&rest[..end], max_chars));
            out.push_str(quote);
            rest = &rest[end + 1..];
        } else {
            out.push_str(&clip(rest, max_chars));
            rest = "";
        }
    }
    out.push_str(rest);
    out
}

/// A message of serde (as serde_json words it) made short: without its position (which refers
/// to a document the user may not have written: a merged one), with "unknown field `x`,
/// expected one of `a`, `b`, … (27 names)" as "unknown field `x` (did you mean `a`? every field:
/// `where_listed`)", and with echoed values clipped ([`clip_quoted`]).
#[must_use]
pub fn short_serde_message(message: &str, where_listed: &str) -> String {
    let message = message.split(" at line ").next().unwrap_or(message);
    let shortened = message
        .strip_prefix("unknown field `")
        .and_then(|rest| rest.split_once('`'))
        .map(|(name, expected)| {
            let candidates: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
            let hint = closest(name, &candidates)
                .map_or(String::new(), |c| format!("did you mean `{c}`? "));
            format!(
                "unknown field `{}` ({hint}every field: {where_listed})",
                clip(name, 40)
            )
        });
    clip_quoted(shortened.as_deref().unwrap_or(message), 40)
}

/// The candidate closest to `name` by edit distance (case-insensitive), if it is close enough
/// to be a typo (at most a third of the name's length changed): for "did you mean …?" hints.
#[must_use]
pub fn closest<'a>(name: &str, candidates: &[&'a str]) -> Option<&'a str> {
    // Long names are no typos of short ones; and this keeps the distance cheap.
    if name.chars().count() > 64 {
        return None;
    }
    let a: Vec<char> = name.to_lowercase().chars().collect();
    let distance = |b: &str| {
        let b: Vec<char> = b.to_lowercase().chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.iter().enumerate() {
            let mut diagonal = row[0];
            row[0] = i + 1;
            for (j, cb) in b.iter().enumerate() {
                let above = row[j + 1];
                row[j + 1] = (diagonal + usize::from(ca != cb))
                    .min(row[j] + 1)
                    .min(above + 1);
                diagonal = above;
            }
        }
        row[b.len()]
    };
    candidates
        .iter()
        .map(|c| (distance(c), *c))
        .min()
        .filter(|(d, _)| *d <= a.len().div_ceil(3))
        .map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits_at_every_magnitude() {
        for (x, want) in [
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (0.1935, "0.1935"),
            (0.19351, "0.1935"),
            (-25.5, "-25.5"),
            (17_453.29, "17453"),
            (999_999.0, "999999"),
            (1e6, "1e6"),
            (9_223_372_036_854_775_808.0, "9.223e18"),
            (1e308, "1e308"),
            (1e-308, "1e-308"),
            (0.000_123_4, "1.234e-4"),
            (0.001, "0.001"),
            (-0.000_4, "-4e-4"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::NAN, "NaN"),
        ] {
            assert_eq!(Num(x).to_string(), want, "{x:e}");
        }
    }

    #[test]
    fn every_number_is_short() {
        for e in -320..=308 {
            for m in [1.0, -1.234_567, 9.999_99] {
                let x = m * 10f64.powi(e);
                assert!(Num(x).to_string().len() <= 11, "{x:e} → {}", Num(x));
            }
        }
    }

    #[test]
    fn quoted_parts_are_clipped() {
        let long = format!(
            "invalid type: string \"{}\", expected a boolean",
            "x".repeat(500)
        );
        let short = clip_quoted(&long, 10);
        assert_eq!(
            short,
            "invalid type: string \"xxxxxxxxx…\", expected a boolean"
        );
        assert_eq!(
            clip_quoted("unknown variant `ab`, expected `c`", 10),
            "unknown variant `ab`, expected `c`"
        );
        assert_eq!(clip_quoted("open \"abc", 2), "open \"a…");
    }

    #[test]
    fn serde_messages_are_short() {
        let m = "unknown field `dealy_cycles`, expected one of `delay_cycles`, `substeps` at line 1 column 20";
        assert_eq!(
            short_serde_message(m, "`kick defaults`"),
            "unknown field `dealy_cycles` (did you mean `delay_cycles`? every field: `kick defaults`)"
        );
        let m = format!("invalid type: string \"{}\", expected f64", "x".repeat(300));
        assert!(short_serde_message(&m, "").chars().count() < 80);
    }

    #[test]
    fn typos_find_their_name() {
        let names = ["delay_cycles", "time_constant", "substeps"];
        assert_eq!(closest("dealy_cycles", &names), Some("delay_cycles"));
        assert_eq!(closest("SUBSTEPS", &names), Some("substeps"));
        assert_eq!(closest("A", &names), None);
        assert_eq!(closest(&"x".repeat(1000), &names), None);
    }

    #[test]
    fn clipping_keeps_short_text_and_marks_the_cut() {
        assert_eq!(clip("LKneePitch", 40), "LKneePitch");
        let long = "x".repeat(10_000_000);
        let clipped = clip(&long, 40);
        assert_eq!(clipped.chars().count(), 40);
        assert!(clipped.ends_with('…'));
    }
}
