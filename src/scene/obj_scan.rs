//! The OBJ line validator. It checks every statement the scene uses (`v`, `f`, `o`,
//! `g`), reports the first offending line with its number, resolves relative indices,
//! and writes the text handed to the OBJ reader: only `v x y z [w]`, `f` with absolute
//! indices, `o` and `g`; every other statement (`vt`, `vn`, `l`, `p`, `s`, `usemtl`,
//! `mtllib`, …) becomes an empty line and is counted as ignored. Line numbers are
//! kept, so the reader's faces come out in the order of the `f` lines.

use super::error::{ObjErrorKind, SceneError};
use super::scene_core::MAX_ABS_COORDINATE;
use std::collections::BTreeMap;
use std::fmt::Write;

/// Statements that are valid OBJ but carry nothing the scene uses.
const IGNORED: &[&str] = &[
    "vt",
    "vn",
    "vp",
    "l",
    "p",
    "s",
    "usemtl",
    "mtllib",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "mg",
    "bevel",
    "c_interp",
    "d_interp",
    "lod",
    "usemap",
    "maplib",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "call",
    "csh",
];

/// What the validator learnt from a text.
#[derive(Debug, Default)]
pub(super) struct Scan {
    /// The text for the OBJ reader (same line numbering as the input).
    pub sanitized: String,
    /// The line of each `f` statement, in order.
    pub face_lines: Vec<usize>,
    /// The number of `v` statements.
    pub vertex_records: usize,
    /// The number of distinct `v` statements used by some face.
    pub referenced: usize,
    /// Ignored statements by keyword (`"other"` for unknown keywords).
    pub ignored: BTreeMap<String, usize>,
    used: Vec<bool>,
}

/// Validates an OBJ text; the first offending line gives a [`SceneError::Parse`].
pub(super) fn scan(text: &str, file: &str) -> Result<Scan, SceneError> {
    let mut s = Scan {
        sanitized: String::with_capacity(text.len()),
        ..Scan::default()
    };
    for (i, line) in text.lines().enumerate() {
        s.line(line, i + 1).map_err(|kind| SceneError::Parse {
            file: file.to_owned(),
            line: i + 1,
            kind,
        })?;
        s.sanitized.push('\n');
    }
    Ok(s)
}

impl Scan {
    fn line(&mut self, line: &str, number: usize) -> Result<(), ObjErrorKind> {
        let mut words = line.split_whitespace();
        let Some(keyword) = words.next() else {
            return Ok(());
        };
        match keyword {
            "v" => self.vertex(words.collect()),
            "f" => self.face(words.collect(), number),
            "o" | "g" => {
                self.sanitized.push_str(line.trim());
                Ok(())
            }
            k if k.starts_with('#') => Ok(()),
            k => {
                let key = if IGNORED.contains(&k) { k } else { "other" };
                *self.ignored.entry(key.to_owned()).or_insert(0) += 1;
                Ok(())
            }
        }
    }

    /// `v x y z`, `v x y z w` or `v x y z r g b`.
    fn vertex(&mut self, values: Vec<&str>) -> Result<(), ObjErrorKind> {
        match values.len() {
            n @ 0..=2 => {
                return Err(ObjErrorKind::MissingNumbers {
                    statement: "v",
                    expected: 3,
                    found: n,
                });
            }
            3 | 4 | 6 => {}
            found => return Err(ObjErrorKind::VertexArity { found }),
        }
        let kept = if values.len() == 4 { 4 } else { 3 };
        let numbers = values[..kept]
            .iter()
            .map(|t| number(t))
            .collect::<Result<Vec<f64>, _>>()?;
        let w = if kept == 4 { numbers[3] } else { 1.0 };
        if w == 0.0 {
            return Err(ObjErrorKind::ZeroWeight);
        }
        for &x in &numbers[..3] {
            check_coordinate(if kept == 4 { x / w } else { x })?;
        }
        self.sanitized.push('v');
        values[..kept].iter().for_each(|t| {
            self.sanitized.push(' ');
            self.sanitized.push_str(t);
        });
        self.vertex_records += 1;
        self.used.push(false);
        Ok(())
    }

    /// `f` with at least 3 corners `v`, `v/vt`, `v//vn` or `v/vt/vn`.
    fn face(&mut self, corners: Vec<&str>, number: usize) -> Result<(), ObjErrorKind> {
        if corners.len() < 3 {
            return Err(ObjErrorKind::TooFewFaceVertices { count: corners.len() });
        }
        let indices = corners
            .iter()
            .map(|t| self.corner(t))
            .collect::<Result<Vec<usize>, _>>()?;
        self.sanitized.push('f');
        for i in indices {
            if !self.used[i] {
                self.used[i] = true;
                self.referenced += 1;
            }
            let _ = write!(self.sanitized, " {}", i + 1);
        }
        self.face_lines.push(number);
        Ok(())
    }

    /// The 0-based vertex record of a face corner.
    fn corner(&self, token: &str) -> Result<usize, ObjErrorKind> {
        let bad = || ObjErrorKind::BadReference {
            token: token.to_owned(),
        };
        let parts: Vec<&str> = token.split('/').collect();
        if parts.len() > 3 || parts[0].is_empty() {
            return Err(bad());
        }
        let mut values = parts.iter().filter(|p| !p.is_empty()).map(|p| p.parse::<i64>());
        let index = values.next().ok_or_else(bad)?.map_err(|_| bad())?;
        if values.any(|r| r.is_err()) {
            return Err(bad());
        }
        let count = self.vertex_records;
        let resolved = match index {
            i if i > 0 => (i - 1) as u64,
            i if i < 0 => (count as u64).wrapping_sub(i.unsigned_abs()),
            _ => u64::MAX,
        };
        if resolved >= count as u64 {
            return Err(ObjErrorKind::IndexOutOfRange { index, count });
        }
        Ok(resolved as usize)
    }
}

/// A number as the OBJ reader parses it.
fn number(token: &str) -> Result<f64, ObjErrorKind> {
    token.parse::<f64>().map_err(|_| ObjErrorKind::BadNumber {
        token: token.to_owned(),
    })
}

/// A coordinate must be finite and within [`MAX_ABS_COORDINATE`].
fn check_coordinate(value: f64) -> Result<(), ObjErrorKind> {
    if !value.is_finite() {
        Err(ObjErrorKind::NonFiniteCoordinate { value })
    } else if value.abs() > MAX_ABS_COORDINATE {
        Err(ObjErrorKind::CoordinateOutOfRange { value })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kind(text: &str) -> (usize, ObjErrorKind) {
        match scan(text, "t") {
            Err(SceneError::Parse { line, kind, .. }) => (line, kind),
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    #[test]
    fn relative_indices_resolve_against_the_vertices_so_far() {
        let s = scan("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nvt 0 0\nl 1 2\n", "t").unwrap();
        assert_eq!(s.sanitized, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\n\n");
        assert_eq!((s.face_lines.clone(), s.referenced), (vec![4], 3));
        assert_eq!(s.ignored.get("vt"), Some(&1));
        assert_eq!(
            kind("v 0 0 0\nf -1 -2 -3").1,
            ObjErrorKind::IndexOutOfRange { index: -2, count: 1 }
        );
    }

    #[test]
    fn bad_lines_are_located() {
        assert_eq!(kind("v 1 2 3\nv 1 2 3 0").0, 2);
        assert_eq!(kind("v 1 2 3 0").1, ObjErrorKind::ZeroWeight);
        assert_eq!(
            kind("v 1e308 0 0 1e-300").1,
            ObjErrorKind::NonFiniteCoordinate { value: f64::INFINITY }
        );
        assert_eq!(kind("v 1 2 3 4 5").1, ObjErrorKind::VertexArity { found: 5 });
        assert!(matches!(
            kind("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1/2/3/4 2 3").1,
            ObjErrorKind::BadReference { .. }
        ));
        assert!(matches!(
            kind("v 0 0 0\nf 0 1 1").1,
            ObjErrorKind::IndexOutOfRange { index: 0, .. }
        ));
    }
}
