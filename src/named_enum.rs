//! The names of the program's choices (charts, schemes, figures, views, UI modes): each
//! fieldless enum a user picks from by name gets them here, in one way, so every interface —
//! the CLI, page options, scenario files, the JS API — spells them alike and refuses an unknown
//! one with the same kind of message, naming the bad value and the valid ones.

/// Gives a fieldless enum `ALL` (its variants, in the order users see them), `name()`,
/// `Display`, `serde::Serialize` (as the name) and a `FromStr` that says
/// "unknown WHAT 'x' (valid: a, b, …)".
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
            type Err = String;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                $ty::ALL.into_iter().find(|v| v.name() == s).ok_or_else(|| {
                    format!(
                        concat!("unknown ", $what, " '{}' (valid: {})"),
                        $crate::quoted::quoted(s),
                        $ty::ALL.map($ty::name).join(", ")
                    )
                })
            }
        }
    };
}

pub(crate) use named_enum;
