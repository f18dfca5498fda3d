//! Query lines and directions, and their exact forms.

use crate::error::OracleError;
use crate::exact_number::{P3, V3, is_zero, point, sub};

/// A query line ℓ through two distinct points (definitions.md, "Inputs").
///
/// The direction is `r = through − origin`, taken exactly. The predicates
/// treat ℓ as the whole line (§4.2). `origin == through` is rejected with
/// [`OracleError::DegenerateLine`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// The point `o`.
    pub origin: P3,
    /// The point `t`.
    pub through: P3,
}

impl Line {
    /// The line through `origin` and `through`.
    pub const fn new(origin: P3, through: P3) -> Self {
        Self { origin, through }
    }
}

/// A viewing direction (definitions.md, "Inputs").
///
/// Either form must give a non-zero vector, else [`OracleError::ZeroDirection`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dir {
    /// `Points(o, t)`: the direction `r = t − o`, taken exactly.
    Points(P3, P3),
    /// A vector given directly (a directional light).
    Vector(P3),
}

/// A query line in exact form: `o`, `t` and `r = t − o ≠ 0`.
#[derive(Clone, Debug)]
pub(crate) struct ExactLine {
    pub(crate) o: V3,
    pub(crate) t: V3,
    pub(crate) r: V3,
}

impl ExactLine {
    /// The exact line, or an error for a non-finite or degenerate input.
    pub(crate) fn new(l: Line) -> Result<Self, OracleError> {
        let o = point(l.origin)?;
        let t = point(l.through)?;
        let r = sub(&t, &o);
        if is_zero(&r) {
            return Err(OracleError::DegenerateLine);
        }
        Ok(Self { o, t, r })
    }
}

/// The exact, non-zero vector of a direction.
pub(crate) fn exact_dir(d: Dir) -> Result<V3, OracleError> {
    let r = match d {
        Dir::Points(o, t) => sub(&point(t)?, &point(o)?),
        Dir::Vector(v) => point(v)?,
    };
    if is_zero(&r) {
        return Err(OracleError::ZeroDirection);
    }
    Ok(r)
}
