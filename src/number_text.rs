//! How a number reads in a message: as typed for ordinary magnitudes (`20`, `0.004166`), in
//! exponent form for huge and tiny ones (`1e300`, `1e-7`), never as Rust's `{}` prints 1e300
//! (301 digits) nor as `{:?}` prints 20 (`20.0`). Every digit is kept: the text reads back as
//! the same f64.

use std::fmt;

/// A number shown in a message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// `x` as a readout with `decimals` decimals shows it: a value that rounds to zero is +0, so a
/// readout never shows "−0.000°" for an attitude a hair's breadth below level.
pub fn zero_signless(x: f64, decimals: i32) -> f64 {
    if (x * 10f64.powi(decimals)).round() == 0.0 {
        0.0
    } else {
        x
    }
}

/// A number's text with the minus of a shown zero dropped ("-0", "-0.000" become "0",
/// "0.000"), for text formatted elsewhere (a slider's own digits).
pub fn signless_zero_text(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.parse::<f64>() == Ok(0.0) => rest.to_string(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::{Shown, signless_zero_text, zero_signless};

    #[test]
    fn a_shown_zero_loses_its_minus() {
        for (text, shown) in [
            ("-0", "0"),
            ("-0.000", "0.000"),
            ("-0.001", "-0.001"),
            ("-1", "-1"),
            ("0", "0"),
            ("-", "-"),
            ("-inf", "-inf"),
        ] {
            assert_eq!(signless_zero_text(text.to_string()), shown);
        }
    }

    #[test]
    fn a_value_that_rounds_to_zero_shows_no_sign() {
        assert_eq!(format!("{:+.3}", zero_signless(-0.0001, 3)), "+0.000");
        assert_eq!(format!("{:+.3}", zero_signless(-0.0, 3)), "+0.000");
        assert_eq!(format!("{:+.3}", zero_signless(-0.0006, 3)), "-0.001");
        assert_eq!(format!("{:+.1}", zero_signless(-0.04, 1)), "+0.0");
    }

    #[test]
    fn reads_as_typed_and_round_trips() {
        for (x, text) in [
            (20.0, "20"),
            (0.5, "0.5"),
            (1e300, "1e300"),
            (-1e-7, "-1e-7"),
            (1.5e-300, "1.5e-300"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
            (0.0, "0"),
        ] {
            assert_eq!(Shown(x).to_string(), text);
        }
        for x in [
            0.1 + 0.2,
            123_456.789,
            1e15,
            9.999e14,
            2e-4,
            f64::MIN_POSITIVE,
        ] {
            assert_eq!(Shown(x).to_string().parse::<f64>().unwrap(), x);
        }
    }
}
