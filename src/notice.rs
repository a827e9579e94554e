//! A value from outside that could not be used, and what was used instead: the one-line
//! message a page option, a goal or a saved setting gives, shown by the app over its views and
//! returned by the page's `notices()`.

use std::fmt;

/// A value that could not be used, and what was used instead.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Notice {
    /// What it is about: the option's key (`maneuver`, `t`), or `goals`, `controls`, ….
    pub key: String,
    /// What was wrong and what is used instead, one line.
    pub message: String,
}

impl Notice {
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Notice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}
