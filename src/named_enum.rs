//! The names of the program's choices (charts, schemes, figures, views, UI modes): each
//! fieldless enum a user picks from by name gets them here, in one way, so every interface —
//! the CLI, page options, scenario files, the JS API — spells them alike and refuses an unknown
//! one with the same kind of message, naming the bad value and the valid ones.

/// A name that is none of the valid ones. Every interface refuses an unknown name (a chart, a
/// figure, an aircraft, a lesson, an option) in these words: "unknown WHAT 'x' (valid: a, b, …)",
/// the value quoted as outside text is ([`crate::quoted::quoted`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {kind} '{}' (valid: {})", crate::quoted::quoted(.value), .valid.join(", "))]
pub struct UnknownName {
    /// What was named: "chart", "scheme", "aircraft", ….
    pub kind: &'static str,
    /// The name given.
    pub value: String,
    /// The names that are valid, in the order users see them.
    pub valid: Vec<String>,
}

impl UnknownName {
    pub fn new(
        kind: &'static str,
        value: &str,
        valid: impl IntoIterator<Item = impl Into<String>>,
    ) -> Self {
        Self {
            kind,
            value: value.to_string(),
            valid: valid.into_iter().map(Into::into).collect(),
        }
    }
}

/// Gives a fieldless enum `ALL` (its variants, in the order users see them), `name()`,
/// `Display`, `serde::Serialize` (as the name) and a `FromStr` refusing an unknown name with an
/// [`UnknownName`].
///
/// ```text
/// named_enum!(Scheme, "scheme", {
///     ThreeRegime => "three-regime",
///     TwoRegime => "two-regime",
/// });
/// ```
macro_rules! named_enum {
    ($ty:ident, $what:literal, { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every variant, in the order users see them.
            pub const ALL: [$ty; [$($name),+].len()] = [$($ty::$variant),+];

            /// The name users type and read.
            pub const fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                serializer.serialize_str(self.name())
            }
        }

        impl std::str::FromStr for $ty {
            type Err = $crate::named_enum::UnknownName;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                $ty::ALL.into_iter().find(|v| v.name() == s).ok_or_else(|| {
                    $crate::named_enum::UnknownName::new($what, s, $ty::ALL.map($ty::name))
                })
            }
        }
    };
}

pub(crate) use named_enum;
