//! Start values and their conversion to the variable's declared type, as the FMPy runner's
//! `Fmu.set` converts them (`float()`, `int()`, `bool()`), and the text it names them by.

use crate::error::Error;

/// A start value as the caller gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
}

/// One start value for a variable named in the FMU's modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    pub name: String,
    pub value: Value,
}

impl Start {
    pub fn new(name: impl Into<String>, value: Value) -> Self {
        Start {
            name: name.into(),
            value,
        }
    }
}

impl Value {
    /// As Python's `float(value)`.
    pub fn as_real(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }

    /// As Python's `int(value)` (truncation toward zero), then FMI's 32-bit Integer.
    pub fn as_integer(self, name: &str) -> Result<i32, Error> {
        let wide = match self {
            Value::Real(x) if !x.is_finite() => {
                return Err(Error::value(format!(
                    "{name}: cannot convert float {} to integer",
                    python_repr(x)
                )));
            }
            Value::Real(x) => x.trunc(),
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
        };
        if wide < f64::from(i32::MIN) || wide > f64::from(i32::MAX) {
            return Err(Error::value(format!(
                "{name}: {wide} does not fit an FMI Integer (32 bits)"
            )));
        }
        Ok(wide as i32)
    }

    /// As Python's `bool(value)` (NaN is true).
    pub fn as_boolean(self) -> bool {
        match self {
            Value::Real(x) => x != 0.0,
            Value::Integer(i) => i != 0,
            Value::Boolean(b) => b,
        }
    }
}

/// A float as Python's `repr` writes it (shortest round trip, `1e-05`, `inf`, `nan`), for
/// error messages that read like the FMPy runner's.
pub fn python_repr(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let debug = format!("{x:?}");
    match debug.split_once('e') {
        None => debug,
        Some((mantissa, exponent)) => {
            let (sign, digits) = match exponent.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', exponent),
            };
            format!("{mantissa}e{sign}{digits:0>2}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repr_is_pythons() {
        for (x, text) in [
            (0.5, "0.5"),
            (-1.0, "-1.0"),
            (1e-5, "1e-05"),
            (1.5e16, "1.5e+16"),
            (1e300, "1e+300"),
            (0.0001, "0.0001"),
            (f64::NAN, "nan"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(python_repr(x), text);
        }
    }

    #[test]
    fn conversions_are_pythons() {
        assert_eq!(Value::Real(-2.7).as_integer("n"), Ok(-2));
        assert!(Value::Real(f64::NAN).as_integer("n").is_err());
        assert!(Value::Integer(1 << 40).as_integer("n").is_err());
        assert_eq!(Value::Boolean(true).as_real(), 1.0);
        assert!(Value::Real(f64::NAN).as_boolean());
        assert!(!Value::Integer(0).as_boolean());
    }
}
