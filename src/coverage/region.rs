//! The region of interest Ω: a compact convex polygon (section II). Validation decides every
//! property exactly for all finite coordinates with the kernel's [`orient2d`], in O(n log n);
//! the area is an `f64` or the region is rejected.

use crate::kernel::{Segment, orient2d};
use rug::Rational;
use std::cmp::Ordering;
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
    /// The polygon turns the same way at every vertex but winds more than once around its
    /// interior (the count given).
    Winding(usize),
    /// The area is not a positive normal `f64`: about 10^`log10`.
    AreaOutOfRange {
        /// The decimal exponent of the exact area.
        log10: i64,
    },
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
            RegionError::Winding(k) => write!(
                f,
                "the polygon winds {k} times around its interior: it is self-intersecting"
            ),
            RegionError::AreaOutOfRange { log10 } => write!(
                f,
                "its area, about 1e{log10}, is outside the range of a double (1e-308 to 1e308)"
            ),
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
    area: f64,
}

/// The exact orientation of (a, b, c) (the coordinates are validated finite).
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Ordering {
    orient2d(a, b, c).expect("validated finite coordinates")
}

/// Lexicographic order of points (x, then y), with −0 equal to 0.
fn lex(p: [f64; 2], q: [f64; 2]) -> Ordering {
    (p[0] + 0.0, p[1] + 0.0)
        .partial_cmp(&(q[0] + 0.0, q[1] + 0.0))
        .expect("finite coordinates")
}

/// Whether closed segments ab and cd share a point (exact).
fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    // On the line through p and q, r lies between them.
    let within = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        let (lo, hi) = if lex(p, q).is_le() { (p, q) } else { (q, p) };
        lex(lo, r).is_le() && lex(r, hi).is_le()
    };
    if o1 != o2
        && o1 != Ordering::Equal
        && o2 != Ordering::Equal
        && o3 != o4
        && o3.is_ne()
        && o4.is_ne()
    {
        return true;
    }
    (o1.is_eq() && within(a, b, c))
        || (o2.is_eq() && within(a, b, d))
        || (o3.is_eq() && within(c, d, a))
        || (o4.is_eq() && within(c, d, b))
}

/// The first repeated vertex `(first, second)`: the smallest `second` equal to an earlier
/// vertex, with the earliest such `first`. O(n log n).
fn first_repeat(v: &[[f64; 2]]) -> Option<(usize, usize)> {
    let mut order: Vec<usize> = (0..v.len()).collect();
    order.sort_by(|&i, &j| lex(v[i], v[j]).then(i.cmp(&j)));
    order
        .windows(2)
        .filter(|w| lex(v[w[0]], v[w[1]]).is_eq())
        .map(|w| w[1])
        .min()
        .map(|second| {
            let first = (0..second)
                .find(|&i| lex(v[i], v[second]).is_eq())
                .expect("an earlier equal vertex");
            (first, second)
        })
}

/// How many times the edge directions wind around, for a polygon turning one way at every
/// vertex with no edge folding back: the number of edges whose direction passes from the lower
/// half-plane of directions [π, 2π) into the upper one [0, π) (each turn is less than π).
fn winding(v: &[[f64; 2]]) -> usize {
    let n = v.len();
    let upper = |k: usize| {
        let (p, q) = (v[k], v[(k + 1) % n]);
        q[1] > p[1] || (q[1] == p[1] && q[0] > p[0])
    };
    (0..n).filter(|&k| !upper(k) && upper((k + 1) % n)).count()
}

/// A pair of non-adjacent edges that share a point, found by a Shamos–Hoey sweep in
/// lexicographic order: O(n log n + n·s) for at most s edges over one point of the sweep. Every
/// reported pair is checked exactly.
fn crossing_edges(v: &[[f64; 2]]) -> Option<(usize, usize)> {
    let n = v.len();
    let ends = |k: usize| {
        let (p, q) = (v[k], v[(k + 1) % n]);
        if lex(p, q).is_le() { (p, q) } else { (q, p) }
    };
    let adjacent = |i: usize, j: usize| (i + 1) % n == j || (j + 1) % n == i;
    let meet = |i: usize, j: usize| {
        let ((a, b), (c, d)) = (ends(i), ends(j));
        !adjacent(i, j) && segments_meet(a, b, c, d)
    };
    let found = |i: usize, j: usize| Some((i.min(j), i.max(j)));
    // Insertions (false) before removals (true) at the same point.
    let mut events: Vec<(usize, bool)> = (0..n).flat_map(|k| [(k, false), (k, true)]).collect();
    let at = |&(k, remove): &(usize, bool)| if remove { ends(k).1 } else { ends(k).0 };
    events.sort_by(|x, y| lex(at(x), at(y)).then(x.1.cmp(&y.1)));
    // Whether edge t lies below the left end of edge k (or, through it, below k's right end).
    let below = |t: usize, k: usize| {
        let ((a, b), (l, r)) = (ends(t), ends(k));
        match orient(a, b, l) {
            Ordering::Equal => orient(a, b, r).is_gt(),
            o => o.is_gt(),
        }
    };
    let mut status: Vec<usize> = Vec::new();
    for (k, remove) in events {
        if remove {
            let pos = status.iter().position(|&t| t == k)?;
            status.remove(pos);
            if pos > 0 && pos < status.len() && meet(status[pos - 1], status[pos]) {
                return found(status[pos - 1], status[pos]);
            }
        } else {
            let pos = status.partition_point(|&t| below(t, k));
            for nb in [pos.checked_sub(1), Some(pos).filter(|&p| p < status.len())] {
                if let Some(t) = nb.map(|p| status[p]).filter(|&t| meet(t, k)) {
                    return found(t, k);
                }
            }
            status.insert(pos, k);
        }
    }
    None
}

/// The area of the convex counter-clockwise polygon `v`, as a triangle fan from its first
/// vertex (every term is non-negative, so nothing cancels, and the local frame keeps far-off
/// coordinates accurate); in exact rationals when floating point overflows or underflows.
fn area(v: &[[f64; 2]]) -> Result<f64, RegionError> {
    let o = v[0];
    let fan: f64 = v[1..]
        .windows(2)
        .map(|w| {
            let (p, q) = (
                [w[0][0] - o[0], w[0][1] - o[1]],
                [w[1][0] - o[0], w[1][1] - o[1]],
            );
            p[0] * q[1] - p[1] * q[0]
        })
        .sum::<f64>()
        * 0.5;
    // Far from overflow and underflow, every rounding is relative.
    if fan.is_finite() && fan > 1e-290 {
        return Ok(fan);
    }
    let q = |x: f64| Rational::from_f64(x).expect("validated finite");
    let (ox, oy) = (q(o[0]), q(o[1]));
    let exact: Rational = v[1..]
        .windows(2)
        .map(|w| {
            let (px, py) = (q(w[0][0]) - &ox, q(w[0][1]) - &oy);
            let (qx, qy) = (q(w[1][0]) - &ox, q(w[1][1]) - &oy);
            px * qy - py * qx
        })
        .sum::<Rational>()
        / 2u32;
    let value = exact.to_f64();
    if (f64::MIN_POSITIVE..=f64::MAX).contains(&value) {
        Ok(value)
    } else {
        let bits =
            exact.numer().significant_bits() as f64 - exact.denom().significant_bits() as f64;
        Err(RegionError::AreaOutOfRange {
            log10: (bits * std::f64::consts::LOG10_2).round() as i64,
        })
    }
}

impl Region {
    /// Validates a vertex list (either orientation) as a simple convex polygon with at least three
    /// non-collinear vertices. Repeated vertices, self-intersection and non-convexity are errors;
    /// a vertex lying on the segment between its neighbours is dropped (Ω is unchanged). The area
    /// must be a positive normal `f64`. Every decision is exact; O(n log n).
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
        if let Some((first, second)) = first_repeat(&vertices) {
            return Err(RegionError::Repeated { first, second });
        }
        let (prev, next) = (
            |i: usize| vertices[(i + n - 1) % n],
            |i: usize| vertices[(i + 1) % n],
        );
        let turns: Vec<Ordering> = (0..n)
            .map(|i| orient(prev(i), vertices[i], next(i)))
            .collect();
        let Some(&sign) = turns.iter().find(|t| t.is_ne()) else {
            return Err(RegionError::Collinear);
        };
        // Collinear neighbours on the same side of a vertex: the edges fold back onto each other.
        let fold = (0..n).find(|&i| {
            let (a, b, c) = (prev(i), vertices[i], next(i));
            turns[i].is_eq() && lex(a, b) == lex(c, b)
        });
        let bent = turns.iter().position(|&t| t.is_ne() && t != sign);
        let convex = fold.is_none() && bent.is_none() && winding(&vertices) == 1;
        if !convex {
            if let Some((first, second)) = crossing_edges(&vertices) {
                return Err(RegionError::SelfIntersecting { first, second });
            }
            if let Some(i) = fold {
                return Err(RegionError::SelfIntersecting {
                    first: (i + n - 1) % n,
                    second: i,
                });
            }
            return Err(match bent {
                Some(i) => RegionError::NotConvex(i),
                None => RegionError::Winding(winding(&vertices)),
            });
        }
        let mut kept: Vec<[f64; 2]> = (0..n)
            .filter(|&i| turns[i].is_ne())
            .map(|i| vertices[i])
            .collect();
        if sign.is_lt() {
            kept.reverse();
        }
        let area = area(&kept)?;
        Ok(Region {
            vertices: kept,
            area,
        })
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
    /// the caller has checked that every vertex minus `by` is exact (so the area is the same).
    pub(crate) fn translated_exactly(&self, by: [f64; 2]) -> Region {
        Region {
            vertices: self
                .vertices
                .iter()
                .map(|v| [v[0] - by[0], v[1] - by[1]])
                .collect(),
            area: self.area,
        }
    }

    /// The area |Ω| (a positive normal `f64`, checked by [`Region::new`]).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Whether `p` lies in the closed polygon, exactly; `false` for a non-finite point. O(n).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let n = self.vertices.len();
        (0..n).all(|i| {
            orient2d(self.vertices[i], self.vertices[(i + 1) % n], p).is_some_and(|o| o.is_ge())
        })
    }

    /// Axis-aligned bounding box `[xmin, ymin, xmax, ymax]`.
    pub fn bbox(&self) -> [f64; 4] {
        crate::arrangement::candidates::enclosing(
            self.vertices.iter().map(|v| [v[0], v[1], v[0], v[1]]),
        )
    }
}
