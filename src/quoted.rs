//! Text from outside (a file's header, a field, a file name, a URL's value) as a message quotes
//! it: control characters escaped, so a file's bytes can neither break a message into several
//! lines nor send a terminal an escape sequence, and long values cut, so a 100 MB field never
//! becomes a 100 MB message. Every message the program writes is one line.

/// The most characters of a value a message quotes; a 100 kB value once filled the window.
pub const QUOTED_CHARS: usize = 40;

/// `value` as a message quotes it: control characters escaped, and whole when short, else its
/// start, an ellipsis and its length.
///
/// ```
/// use stereoflight::quoted::quoted;
/// assert_eq!(quoted("Time"), "Time");
/// assert_eq!(quoted("a\nb\u{1b}[2J"), "a\\nb\\u{1b}[2J");
/// assert_eq!(quoted(&"x".repeat(100)), format!("{}… (100 characters)", "x".repeat(32)));
/// ```
pub fn quoted(value: &str) -> String {
    cut(value, QUOTED_CHARS)
}

/// `text` escaped and cut to at most about `max_chars` characters (its length said after an
/// ellipsis when cut).
pub fn cut(text: &str, max_chars: usize) -> String {
    let length = text.chars().count();
    if length <= max_chars {
        escaped(text)
    } else {
        let start: String = text.chars().take(max_chars.saturating_sub(8)).collect();
        format!("{}… ({length} characters)", escaped(&start))
    }
}

/// `text` on one line: each control character (line breaks, tabs, escape, the C1 controls)
/// written as Rust writes it in a string (`\n`, `\t`, `\u{1b}`), everything else as it is.
pub fn escaped(text: &str) -> String {
    if !text.chars().any(char::is_control) {
        return text.to_string();
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controls_are_escaped_and_the_rest_kept() {
        assert_eq!(escaped("ψ θ\tφ\r\n"), "ψ θ\\tφ\\r\\n");
        assert_eq!(escaped("\u{9b}31m"), "\\u{9b}31m");
        assert_eq!(escaped("plain"), "plain");
    }

    #[test]
    fn a_long_value_is_cut_with_its_length() {
        let long = "é".repeat(1000);
        let q = quoted(&long);
        assert!(q.ends_with("… (1000 characters)"), "{q}");
        assert!(q.chars().count() < 60);
        assert_eq!(cut("abc", 3), "abc");
    }
}
