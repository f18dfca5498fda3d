//! The exact kernel: the oracle's own elementary predicates behind the engine's
//! vocabulary, so that any algorithm written over [`Kernel`] also runs exactly.
//!
//! The oracle is an independent implementation in rational arithmetic (GMP through
//! rug); this adapter only converts types. Contracts are judged by the oracle's own
//! composite predicates, never by engine code run on this kernel.

use epsvis_oracle as oracle;
use glam::DVec3;

use super::{Direction, Kernel, Sign};
use crate::lines::Line;

/// The oracle's exact predicates as a [`Kernel`]. Inputs the oracle rejects
/// (non-finite coordinates, a line whose points coincide) read as `Zero` / `false`;
/// the scene and the line constructors exclude them.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExactKernel;

fn p3(p: DVec3) -> oracle::P3 {
    [p.x, p.y, p.z]
}

fn line(l: Line) -> oracle::Line {
    oracle::Line {
        origin: p3(l.origin),
        through: p3(l.through),
    }
}

fn dir(r: Direction) -> oracle::Dir {
    match r {
        Direction::Points(o, t) => oracle::Dir::Points(p3(o), p3(t)),
        Direction::Vector(v) => oracle::Dir::Vector(p3(v)),
    }
}

fn sign(s: Result<oracle::Sign, oracle::OracleError>) -> Sign {
    match s {
        Ok(oracle::Sign::Negative) => Sign::Negative,
        Ok(oracle::Sign::Positive) => Sign::Positive,
        Ok(oracle::Sign::Zero) | Err(_) => Sign::Zero,
    }
}

impl Kernel for ExactKernel {
    fn name(&self) -> &'static str {
        "exact"
    }
    fn orient3d(&self, a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
        sign(oracle::orient3d(p3(a), p3(b), p3(c), p3(d)))
    }
    fn orient_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign {
        sign(oracle::orient_dirs(dir(x), dir(y), dir(r)))
    }
    fn proj_dot_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign {
        sign(oracle::proj_dot_dirs(dir(x), dir(y), dir(r)))
    }
    fn orient_dir(&self, a: DVec3, b: DVec3, c: DVec3, r: Direction) -> Sign {
        sign(oracle::orient_dir(p3(a), p3(b), p3(c), dir(r)))
    }
    fn proj_dot(&self, a: DVec3, b: DVec3, c: DVec3, r: Direction) -> Sign {
        sign(oracle::proj_dot(p3(a), p3(b), p3(c), dir(r)))
    }
    fn collinear(&self, a: DVec3, b: DVec3, c: DVec3) -> bool {
        // Component i of (b − a) × (c − a) is det[b − a; c − a; e_i].
        [DVec3::X, DVec3::Y, DVec3::Z]
            .into_iter()
            .all(|e| self.orient_dir(a, b, c, Direction::Vector(e)) == Sign::Zero)
    }
    fn vertex_hit(&self, p: DVec3, l: Line, eps: f64) -> bool {
        oracle::vertex_hit(p3(p), line(l), eps).unwrap_or(false)
    }
    fn edge_hit(&self, a: DVec3, b: DVec3, l: Line, eps: f64) -> bool {
        oracle::edge_hit(p3(a), p3(b), line(l), eps).unwrap_or(false)
    }
    fn side(&self, l1: Line, l2: Line) -> Sign {
        sign(oracle::side(line(l1), line(l2)))
    }
    fn crosses_triangle(&self, l: Line, a: DVec3, b: DVec3, c: DVec3) -> bool {
        oracle::crosses_triangle(line(l), p3(a), p3(b), p3(c)).unwrap_or(false)
    }
    fn crosses_polygon(&self, l: Line, poly: &[DVec3]) -> bool {
        let pts: Vec<oracle::P3> = poly.iter().map(|&p| p3(p)).collect();
        oracle::crosses_polygon(line(l), &pts).unwrap_or(false)
    }
}
