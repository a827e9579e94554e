//! Which columns of a CSV hold the time, the attitude and the rest, for a CSV that is not of a
//! format we know (or to override the one detected). The CLI's flags, in the same words:
//! `--time COL --time-unit s|ms|us`, one of `--euler-deg PSI,THETA,PHI`, `--euler-rad …`,
//! `--quaternion W,X,Y,Z` or `--matrix R11,R12,…,R33` (earth_from_body, row by row), and
//! optionally `--rates-deg P,Q,R` / `--rates-rad …`, `--altitude COL` (m), `--airspeed COL`
//! (m/s). A column is named by its header text or by its number counted from 1.

use crate::named_enum::named_enum;

/// A column by header name, or by its 1-based number when no header has that name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColumnRef(pub String);

impl ColumnRef {
    /// Its index among `header`: the column of that name, else the column of that number.
    pub fn resolve(&self, header: &[String]) -> Option<usize> {
        let wanted = self.0.trim();
        header.iter().position(|h| h.trim() == wanted).or_else(|| {
            wanted
                .parse::<usize>()
                .ok()
                .filter(|&n| (1..=header.len()).contains(&n))
                .map(|n| n - 1)
        })
    }
}

impl std::fmt::Display for ColumnRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The unit of the time column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TimeUnit {
    /// Seconds.
    #[default]
    Seconds,
    /// Milliseconds.
    Milliseconds,
    /// Microseconds.
    Microseconds,
}

named_enum!(TimeUnit, "time unit", {
    Seconds => "s",
    Milliseconds => "ms",
    Microseconds => "us",
});

impl TimeUnit {
    /// Units per second.
    pub fn per_second(self) -> f64 {
        match self {
            TimeUnit::Seconds => 1.0,
            TimeUnit::Milliseconds => 1e3,
            TimeUnit::Microseconds => 1e6,
        }
    }
}

/// Degrees or radians.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AngleUnit {
    /// Degrees.
    Degrees,
    /// Radians.
    Radians,
}

named_enum!(AngleUnit, "angle unit", {
    Degrees => "deg",
    Radians => "rad",
});

/// Where the attitude is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AttitudeColumns {
    /// ψ, θ, φ (yaw, pitch, roll; `R = Rz(ψ)·Ry(θ)·Rx(φ)`).
    Euler([ColumnRef; 3], AngleUnit),
    /// w, x, y, z of the earth_from_body quaternion (Hamilton, scalar first).
    Quaternion([ColumnRef; 4]),
    /// The nine entries of earth_from_body, row by row.
    Matrix(Box<[ColumnRef; 9]>),
}

/// A CSV's columns.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColumnMapping {
    /// The time column; `None` to look for one named t, time or timestamp.
    pub time: Option<ColumnRef>,
    /// Its unit.
    pub time_unit: TimeUnit,
    /// The attitude.
    pub attitude: AttitudeColumns,
    /// Body rates p, q, r.
    pub rates: Option<([ColumnRef; 3], AngleUnit)>,
    /// Altitude, m.
    pub altitude: Option<ColumnRef>,
    /// Airspeed, m/s.
    pub airspeed: Option<ColumnRef>,
}

/// The mapping flags as given, each a comma-separated list of columns.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MappingFlags {
    /// `--time`.
    pub time: Option<String>,
    /// `--time-unit`.
    pub time_unit: Option<String>,
    /// `--euler-deg`.
    pub euler_deg: Option<String>,
    /// `--euler-rad`.
    pub euler_rad: Option<String>,
    /// `--quaternion`.
    pub quaternion: Option<String>,
    /// `--matrix`.
    pub matrix: Option<String>,
    /// `--rates-deg`.
    pub rates_deg: Option<String>,
    /// `--rates-rad`.
    pub rates_rad: Option<String>,
    /// `--altitude`.
    pub altitude: Option<String>,
    /// `--airspeed`.
    pub airspeed: Option<String>,
}

/// A column flag that cannot be used, named with what it got.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FlagError {
    /// A list with an empty column ("w,,y,z").
    #[error(
        "--{flag} '{}': column {index} of the list is empty (give {wanted} columns separated by commas)",
        crate::quoted::quoted(.list)
    )]
    EmptyColumn {
        /// The flag, without its dashes.
        flag: &'static str,
        /// What it got.
        list: String,
        /// The empty column's place, from 1.
        index: usize,
        /// How many columns the flag takes.
        wanted: usize,
    },
    /// A list of the wrong length.
    #[error(
        "--{flag} '{}' names {found} column(s); it takes {wanted}, separated by commas",
        crate::quoted::quoted(.list)
    )]
    ColumnCount {
        /// The flag, without its dashes.
        flag: &'static str,
        /// What it got.
        list: String,
        /// How many columns it names.
        found: usize,
        /// How many the flag takes.
        wanted: usize,
    },
    /// `--time-unit` names no unit.
    #[error("--time-unit: {0}")]
    TimeUnit(crate::named_enum::UnknownName),
    /// Columns given, but not the attitude's.
    #[error(
        "the column flags need the attitude's columns: one of --euler-deg PSI,THETA,PHI, --euler-rad PSI,THETA,PHI, --quaternion W,X,Y,Z or --matrix R11,…,R33"
    )]
    NoAttitude,
    /// More than one flag gives the attitude (their names, without dashes).
    #[error("{} all give the attitude; give one of them", .0.iter().map(|f| format!("--{f}")).collect::<Vec<_>>().join(" and "))]
    SeveralAttitudes(Vec<&'static str>),
    /// Both `--rates-deg` and `--rates-rad`.
    #[error("--rates-deg and --rates-rad both give the body rates; give one")]
    BothRates,
}

/// `n` columns from "A,B,C", or the error naming the flag and what it got.
fn columns<const N: usize>(flag: &'static str, list: &str) -> Result<[ColumnRef; N], FlagError> {
    let parts: Vec<ColumnRef> = list
        .split(',')
        .map(|c| ColumnRef(c.trim().to_string()))
        .collect();
    if let Some(empty) = parts.iter().position(|c| c.0.is_empty()) {
        return Err(FlagError::EmptyColumn {
            flag,
            list: list.to_string(),
            index: empty + 1,
            wanted: N,
        });
    }
    let found = parts.len();
    parts.try_into().map_err(|_| FlagError::ColumnCount {
        flag,
        list: list.to_string(),
        found,
        wanted: N,
    })
}

fn single(flag: &'static str, value: &Option<String>) -> Result<Option<ColumnRef>, FlagError> {
    value
        .as_ref()
        .map(|v| columns::<1>(flag, v).map(|[c]| c))
        .transpose()
}

impl MappingFlags {
    /// True if no flag was given.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// The mapping these flags describe: `None` if none was given; an error naming the flag
    /// if one is malformed, or if columns were given without the attitude.
    pub fn mapping(&self) -> Result<Option<ColumnMapping>, FlagError> {
        if self.is_empty() {
            return Ok(None);
        }
        let time_unit = match &self.time_unit {
            Some(u) => u.parse::<TimeUnit>().map_err(FlagError::TimeUnit)?,
            None => TimeUnit::Seconds,
        };
        let given: Vec<(&'static str, &String)> = [
            ("euler-deg", &self.euler_deg),
            ("euler-rad", &self.euler_rad),
            ("quaternion", &self.quaternion),
            ("matrix", &self.matrix),
        ]
        .into_iter()
        .filter_map(|(flag, v)| v.as_ref().map(|v| (flag, v)))
        .collect();
        let attitude = match given.as_slice() {
            [("euler-deg", v)] => {
                AttitudeColumns::Euler(columns("euler-deg", v)?, AngleUnit::Degrees)
            }
            [("euler-rad", v)] => {
                AttitudeColumns::Euler(columns("euler-rad", v)?, AngleUnit::Radians)
            }
            [("quaternion", v)] => AttitudeColumns::Quaternion(columns("quaternion", v)?),
            [(_, v)] => AttitudeColumns::Matrix(Box::new(columns("matrix", v)?)),
            [] => return Err(FlagError::NoAttitude),
            several => {
                return Err(FlagError::SeveralAttitudes(
                    several.iter().map(|(f, _)| *f).collect(),
                ));
            }
        };
        let rates = match (&self.rates_deg, &self.rates_rad) {
            (Some(_), Some(_)) => return Err(FlagError::BothRates),
            (Some(v), None) => Some((columns("rates-deg", v)?, AngleUnit::Degrees)),
            (None, Some(v)) => Some((columns("rates-rad", v)?, AngleUnit::Radians)),
            (None, None) => None,
        };
        Ok(Some(ColumnMapping {
            time: single("time", &self.time)?,
            time_unit,
            attitude,
            rates,
            altitude: single("altitude", &self.altitude)?,
            airspeed: single("airspeed", &self.airspeed)?,
        }))
    }
}

impl ColumnMapping {
    /// The flags that give this mapping back (for messages, and the round-trip tests).
    pub fn to_flags(&self) -> MappingFlags {
        let join = |cols: &[ColumnRef]| {
            cols.iter()
                .map(|c| c.0.clone())
                .collect::<Vec<_>>()
                .join(",")
        };
        let mut flags = MappingFlags {
            time: self.time.as_ref().map(|c| c.0.clone()),
            time_unit: Some(self.time_unit.name().to_string()),
            altitude: self.altitude.as_ref().map(|c| c.0.clone()),
            airspeed: self.airspeed.as_ref().map(|c| c.0.clone()),
            ..MappingFlags::default()
        };
        match &self.attitude {
            AttitudeColumns::Euler(c, AngleUnit::Degrees) => flags.euler_deg = Some(join(c)),
            AttitudeColumns::Euler(c, AngleUnit::Radians) => flags.euler_rad = Some(join(c)),
            AttitudeColumns::Quaternion(c) => flags.quaternion = Some(join(c)),
            AttitudeColumns::Matrix(c) => flags.matrix = Some(join(&c[..])),
        }
        match &self.rates {
            Some((c, AngleUnit::Degrees)) => flags.rates_deg = Some(join(c)),
            Some((c, AngleUnit::Radians)) => flags.rates_rad = Some(join(c)),
            None => {}
        }
        flags
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn column_name() -> impl Strategy<Value = String> {
        // Header texts as real files have them: letters, digits, spaces, brackets, units.
        "[A-Za-z_][A-Za-z0-9_ ()/{}\\[\\].-]{0,12}[A-Za-z0-9_)}\\]]"
    }

    fn cols3() -> impl Strategy<Value = [ColumnRef; 3]> {
        proptest::array::uniform3(column_name().prop_map(ColumnRef))
    }

    fn mapping() -> impl Strategy<Value = ColumnMapping> {
        let attitude = prop_oneof![
            (
                cols3(),
                prop_oneof![Just(AngleUnit::Degrees), Just(AngleUnit::Radians)]
            )
                .prop_map(|(c, u)| AttitudeColumns::Euler(c, u)),
            proptest::array::uniform4(column_name().prop_map(ColumnRef))
                .prop_map(AttitudeColumns::Quaternion),
            proptest::array::uniform9(column_name().prop_map(ColumnRef))
                .prop_map(|c| AttitudeColumns::Matrix(Box::new(c))),
        ];
        let rates = proptest::option::of((
            cols3(),
            prop_oneof![Just(AngleUnit::Degrees), Just(AngleUnit::Radians)],
        ));
        (
            proptest::option::of(column_name().prop_map(ColumnRef)),
            prop_oneof![
                Just(TimeUnit::Seconds),
                Just(TimeUnit::Milliseconds),
                Just(TimeUnit::Microseconds)
            ],
            attitude,
            rates,
            proptest::option::of(column_name().prop_map(ColumnRef)),
            proptest::option::of(column_name().prop_map(ColumnRef)),
        )
            .prop_map(|(time, time_unit, attitude, rates, altitude, airspeed)| {
                ColumnMapping {
                    time,
                    time_unit,
                    attitude,
                    rates,
                    altitude,
                    airspeed,
                }
            })
    }

    proptest! {
        #[test]
        fn every_mapping_goes_through_its_flags_unchanged(m in mapping()) {
            prop_assert_eq!(m.to_flags().mapping().unwrap(), Some(m));
        }

        #[test]
        fn a_list_of_the_wrong_length_is_refused_with_its_count(n in 0usize..12, flag in 0usize..4) {
            let list = (1..=n).map(|i| format!("c{i}")).collect::<Vec<_>>().join(",");
            let (mut flags, wanted) = (MappingFlags::default(), [3, 3, 4, 9][flag]);
            match flag {
                0 => flags.euler_deg = Some(list.clone()),
                1 => flags.euler_rad = Some(list.clone()),
                2 => flags.quaternion = Some(list.clone()),
                _ => flags.matrix = Some(list.clone()),
            }
            let result = flags.mapping();
            if n == wanted {
                prop_assert!(result.is_ok());
            } else {
                let e = result.unwrap_err();
                let e = e.to_string();
                prop_assert!(e.contains(&format!("'{list}'")) && e.contains(&format!("takes {wanted}")) || n == 0, "{}", e);
            }
        }
    }

    #[test]
    fn flags_that_contradict_or_lack_the_attitude_are_refused_by_name() {
        let flags = MappingFlags {
            euler_deg: Some("a,b,c".into()),
            quaternion: Some("w,x,y,z".into()),
            ..Default::default()
        };
        assert_eq!(
            flags.mapping().unwrap_err().to_string(),
            "--euler-deg and --quaternion all give the attitude; give one of them"
        );
        let time_only = MappingFlags {
            time: Some("t".into()),
            ..Default::default()
        };
        assert!(
            time_only
                .mapping()
                .unwrap_err()
                .to_string()
                .contains("--quaternion W,X,Y,Z")
        );
        let bad_unit = MappingFlags {
            time_unit: Some("min".into()),
            quaternion: Some("1,2,3,4".into()),
            ..Default::default()
        };
        assert_eq!(
            bad_unit.mapping().unwrap_err().to_string(),
            "--time-unit: unknown time unit 'min' (valid: s, ms, us)"
        );
        let empty = MappingFlags {
            quaternion: Some("w,,y,z".into()),
            ..Default::default()
        };
        assert!(
            empty
                .mapping()
                .unwrap_err()
                .to_string()
                .contains("column 2 of the list is empty")
        );
    }

    #[test]
    fn columns_resolve_by_name_first_then_by_number() {
        let header: Vec<String> = ["time", "2", "q1"].map(String::from).to_vec();
        assert_eq!(ColumnRef("q1".into()).resolve(&header), Some(2));
        assert_eq!(
            ColumnRef("2".into()).resolve(&header),
            Some(1),
            "the header named 2"
        );
        assert_eq!(ColumnRef("3".into()).resolve(&header), Some(2));
        assert_eq!(ColumnRef("4".into()).resolve(&header), None);
        assert_eq!(ColumnRef("0".into()).resolve(&header), None);
    }
}
