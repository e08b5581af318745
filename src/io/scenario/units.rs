//! Numbers with optional unit suffixes: `"1e8"`, `"1e8 N/m"`, `"3600 rpm"`, `"0 0 -9.81"`,
//! `"20 deg"`. A value is one or more numbers separated by white space, optionally followed
//! by one unit that applies to all of them. Every value is converted to SI on reading; the
//! writer writes plain SI numbers. Standard URDF attributes take plain numbers only.

pub use crate::spec::Dim;

/// Why a value cannot be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum UnitError {
    /// A number token that is NaN or infinite.
    #[error("'{token}' is not a finite number")]
    NotFinite {
        /// The token.
        token: String,
    },
    /// A number glued to its unit (`1e8N/m`).
    #[error("'{token}' is not a number (put a space before the unit: '{number} {unit}')")]
    Glued {
        /// The token.
        token: String,
        /// Its number part.
        number: String,
        /// Its unit part.
        unit: String,
    },
    /// Not a number.
    #[error("'{token}' is not a number")]
    NotANumber {
        /// The token (or the whole value).
        token: String,
    },
    /// No number at all.
    #[error("empty value (expected a number)")]
    Empty,
    /// Not the expected count of numbers.
    #[error("expected {expected} number{}, got {got} in '{text}'", if *.expected == 1 { "" } else { "s" })]
    Count {
        /// How many the attribute takes.
        expected: usize,
        /// How many it has.
        got: usize,
        /// The value.
        text: String,
    },
    /// The SI value overflows.
    #[error("'{text}' overflows in SI units")]
    Overflow {
        /// The value.
        text: String,
    },
    /// A unit on a standard URDF value.
    #[error("unexpected '{unit}': standard URDF values are plain SI numbers without units")]
    UnitInStandard {
        /// The unit.
        unit: String,
    },
    /// A unit on a dimensionless value.
    #[error("unexpected unit '{unit}': this value is dimensionless")]
    UnitOnRatio {
        /// The unit.
        unit: String,
    },
    /// A unit of another dimension.
    #[error(
        "wrong unit '{unit}': a unit of {}, but this value is a {} (accepted: {accepted})",
        .found.name(),
        .expected.name()
    )]
    WrongDimension {
        /// The unit.
        unit: String,
        /// Its dimension.
        found: Dim,
        /// The value's.
        expected: Dim,
        /// The units accepted, comma-separated.
        accepted: String,
    },
    /// A unit of no dimension.
    #[error("unknown unit '{unit}' (accepted for {}: {accepted})", .expected.name())]
    UnknownUnit {
        /// The unit.
        unit: String,
        /// The value's dimension.
        expected: Dim,
        /// The units accepted, comma-separated.
        accepted: String,
    },
}

/// Parse one number token strictly: finite, no trailing characters.
fn number(tok: &str) -> Result<f64, UnitError> {
    match tok.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(UnitError::NotFinite { token: tok.into() }),
        Err(_) => {
            // "1e8N/m": a number glued to its unit
            let split = tok
                .char_indices()
                .find(|(_, c)| c.is_ascii_alphabetic() && *c != 'e' && *c != 'E')
                .map(|(i, _)| i);
            match split {
                Some(i) if i > 0 && tok[..i].parse::<f64>().is_ok() => Err(UnitError::Glued {
                    token: tok.into(),
                    number: tok[..i].into(),
                    unit: tok[i..].into(),
                }),
                _ => Err(UnitError::NotANumber { token: tok.into() }),
            }
        }
    }
}

fn looks_numeric(tok: &str) -> bool {
    tok.parse::<f64>().is_ok()
        || tok
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit() || c == '-' || c == '+' || c == '.')
}

/// Parse `n` numbers (any count if `n` is `None`) with an optional unit of dimension `dim`,
/// converted to SI.
pub fn parse(text: &str, n: Option<usize>, dim: Dim) -> Result<Vec<f64>, UnitError> {
    let toks: Vec<&str> = text.split_whitespace().collect();
    let k = toks.iter().take_while(|t| looks_numeric(t)).count();
    let values = toks[..k]
        .iter()
        .map(|t| number(t))
        .collect::<Result<Vec<f64>, UnitError>>()?;
    let unit = toks[k..].join(" ");
    if values.is_empty() {
        return Err(if text.trim().is_empty() {
            UnitError::Empty
        } else {
            UnitError::NotANumber {
                token: text.trim().into(),
            }
        });
    }
    if let Some(n) = n
        && values.len() != n
    {
        return Err(UnitError::Count {
            expected: n,
            got: values.len(),
            text: text.trim().into(),
        });
    }
    if unit.is_empty() {
        return Ok(values);
    }
    let factor = unit_factor(&unit, dim)?;
    let si: Vec<f64> = values.into_iter().map(|v| v * factor).collect();
    if si.iter().any(|v| !v.is_finite()) {
        return Err(UnitError::Overflow {
            text: text.trim().into(),
        });
    }
    Ok(si)
}

fn unit_factor(unit: &str, dim: Dim) -> Result<f64, UnitError> {
    if let Some((_, f)) = dim.units().iter().find(|(u, _)| *u == unit) {
        return Ok(*f);
    }
    if matches!(dim, Dim::Plain) {
        return Err(UnitError::UnitInStandard { unit: unit.into() });
    }
    if matches!(dim, Dim::Ratio) {
        return Err(UnitError::UnitOnRatio { unit: unit.into() });
    }
    let accepted = dim
        .units()
        .iter()
        .map(|(u, _)| *u)
        .collect::<Vec<_>>()
        .join(", ");
    match Dim::all()
        .iter()
        .find(|d| d.units().iter().any(|(u, _)| *u == unit))
    {
        Some(other) => Err(UnitError::WrongDimension {
            unit: unit.into(),
            found: *other,
            expected: dim,
            accepted,
        }),
        None => Err(UnitError::UnknownUnit {
            unit: unit.into(),
            expected: dim,
            accepted,
        }),
    }
}

/// Format a number so that it reads back to the same bits (shortest round-trip form).
pub fn fmt(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Format several numbers separated by spaces.
pub fn fmt_all(v: &[f64]) -> String {
    v.iter().map(|x| fmt(*x)).collect::<Vec<_>>().join(" ")
}
