//! The region of interest Ω: a compact convex polygon (section II). Validation decides every
//! property exactly with `robust`'s orientation predicate.

use crate::kernel::Segment;
use robust::{Coord, orient2d};
use std::fmt;

/// Why a vertex list is not a valid Ω.
#[derive(Debug, Clone, PartialEq)]
pub enum RegionError {
    /// Fewer than three vertices.
    TooFewVertices(usize),
    /// Vertex `index` has a coordinate that is NaN or infinite.
    NonFinite(usize),
    /// Vertex `second` repeats vertex `first`.
    Repeated {
        /// Earlier index.
        first: usize,
        /// Later index.
        second: usize,
    },
    /// All vertices lie on one line.
    Collinear,
    /// Edges `first` and `second` (edge k runs from vertex k to vertex k + 1) cross or touch.
    SelfIntersecting {
        /// Earlier edge.
        first: usize,
        /// Later edge.
        second: usize,
    },
    /// The polygon turns the other way at vertex `index`.
    NotConvex(usize),
}

impl fmt::Display for RegionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RegionError::TooFewVertices(n) => {
                write!(f, "needs at least 3 vertices, has {n}")
            }
            RegionError::NonFinite(i) => write!(f, "vertex {i} is not a finite point"),
            RegionError::Repeated { first, second } => {
                write!(f, "vertex {second} repeats vertex {first}")
            }
            RegionError::Collinear => write!(f, "all vertices are collinear"),
            RegionError::SelfIntersecting { first, second } => write!(
                f,
                "edges {first} and {second} intersect: the polygon is self-intersecting"
            ),
            RegionError::NotConvex(i) => write!(f, "the polygon is not convex at vertex {i}"),
        }
    }
}

impl std::error::Error for RegionError {}

/// A convex polygon Ω, stored counter-clockwise without repeated or collinear-middle vertices.
///
/// ```
/// use ptzcov::coverage::Region;
/// let omega = Region::new(vec![[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]).unwrap();
/// assert_eq!(omega.area(), 1.0);
/// assert!(omega.contains([0.5, 1.0]) && !omega.contains([1.5, 0.5]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    vertices: Vec<[f64; 2]>,
}

fn coord(p: [f64; 2]) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// Exact sign of the orientation of (a, b, c): > 0 counter-clockwise.
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    orient2d(coord(a), coord(b), coord(c))
}

/// Whether closed segments ab and cd share a point (exact).
fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    let within = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    (o1 == 0.0 && within(a, b, c))
        || (o2 == 0.0 && within(a, b, d))
        || (o3 == 0.0 && within(c, d, a))
        || (o4 == 0.0 && within(c, d, b))
}

impl Region {
    /// Validates a vertex list (either orientation) as a simple convex polygon with at least three
    /// non-collinear vertices. Repeated vertices, self-intersection and non-convexity are errors;
    /// a vertex lying on the segment between its neighbours is dropped (Ω is unchanged).
    pub fn new(vertices: Vec<[f64; 2]>) -> Result<Self, RegionError> {
        let n = vertices.len();
        if n < 3 {
            return Err(RegionError::TooFewVertices(n));
        }
        if let Some(i) = vertices
            .iter()
            .position(|v| !v[0].is_finite() || !v[1].is_finite())
        {
            return Err(RegionError::NonFinite(i));
        }
        for j in 0..n {
            if let Some(i) = (0..j).find(|&i| vertices[i] == vertices[j]) {
                return Err(RegionError::Repeated {
                    first: i,
                    second: j,
                });
            }
        }
        let turn = |i: usize| {
            orient(
                vertices[(i + n - 1) % n],
                vertices[i],
                vertices[(i + 1) % n],
            )
        };
        let turns: Vec<f64> = (0..n).map(turn).collect();
        if turns.iter().all(|&t| t == 0.0) {
            return Err(RegionError::Collinear);
        }
        for i in 0..n {
            for j in i + 1..n {
                let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                if adjacent {
                    continue;
                }
                let (a, b) = (vertices[i], vertices[(i + 1) % n]);
                let (c, d) = (vertices[j], vertices[(j + 1) % n]);
                if segments_meet(a, b, c, d) {
                    return Err(RegionError::SelfIntersecting {
                        first: i,
                        second: j,
                    });
                }
            }
        }
        // Adjacent edges folding back onto each other also self-intersect.
        for i in 0..n {
            let (a, b, c) = (
                vertices[(i + n - 1) % n],
                vertices[i],
                vertices[(i + 1) % n],
            );
            let back = (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]) > 0.0;
            if turns[i] == 0.0 && back {
                return Err(RegionError::SelfIntersecting {
                    first: (i + n - 1) % n,
                    second: i,
                });
            }
        }
        let sign = turns
            .iter()
            .copied()
            .find(|&t| t != 0.0)
            .unwrap_or(0.0)
            .signum();
        if let Some(i) = turns.iter().position(|&t| t * sign < 0.0) {
            return Err(RegionError::NotConvex(i));
        }
        let mut kept: Vec<[f64; 2]> = (0..n)
            .filter(|&i| turns[i] != 0.0)
            .map(|i| vertices[i])
            .collect();
        if sign < 0.0 {
            kept.reverse();
        }
        Ok(Region { vertices: kept })
    }

    /// Vertices, counter-clockwise.
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// Edges, counter-clockwise, so Ω lies to the left of each.
    pub fn edges(&self) -> Vec<Segment> {
        let n = self.vertices.len();
        (0..n)
            .map(|i| {
                Segment::new(self.vertices[i], self.vertices[(i + 1) % n])
                    .expect("validated vertices are distinct and finite")
            })
            .collect()
    }

    /// Ω translated by −`by`, the same polygon in a frame with origin `by` ([`super::Frame`]);
    /// the caller has checked that every vertex minus `by` is exact.
    pub(crate) fn translated_exactly(&self, by: [f64; 2]) -> Region {
        Region {
            vertices: self
                .vertices
                .iter()
                .map(|v| [v[0] - by[0], v[1] - by[1]])
                .collect(),
        }
    }

    /// Area by the shoelace formula.
    pub fn area(&self) -> f64 {
        let n = self.vertices.len();
        0.5 * (0..n)
            .map(|i| {
                let (p, q) = (self.vertices[i], self.vertices[(i + 1) % n]);
                p[0] * q[1] - p[1] * q[0]
            })
            .sum::<f64>()
    }

    /// Whether `p` lies in the closed polygon (exact).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let n = self.vertices.len();
        (0..n).all(|i| orient(self.vertices[i], self.vertices[(i + 1) % n], p) >= 0.0)
    }

    /// Axis-aligned bounding box `[xmin, ymin, xmax, ymax]`.
    pub fn bbox(&self) -> [f64; 4] {
        self.vertices.iter().fold(
            [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
            |b, v| {
                [
                    b[0].min(v[0]),
                    b[1].min(v[1]),
                    b[2].max(v[0]),
                    b[3].max(v[1]),
                ]
            },
        )
    }
}
