//! The model's local frame: the partition is computed relative to Ω's first vertex, so that a
//! scenario and its translate by any offset that leaves the inputs exact see the same numbers,
//! footprint centres included (proofs/partition.md, "A local frame"). A density is the user's
//! function of user points, evaluated in local coordinates through its own translate where it has
//! one; every coordinate reported to a user is mapped back.

use super::density::{Density, GaussianBump};
use super::region::Region;
use std::borrow::Cow;

/// An origin o: local coordinates are user coordinates minus o.
///
/// ```
/// use ptzcov::coverage::{Frame, Region};
/// let omega = Region::new(vec![[5e5, 4.2e6], [5e5 + 3.0, 4.2e6], [5e5, 4.2e6 + 2.0]]).unwrap();
/// let (frame, local) = Frame::for_region(&omega);
/// assert_eq!(frame.origin(), [5e5, 4.2e6]);
/// assert_eq!(local.vertices(), &[[0.0, 0.0], [3.0, 0.0], [0.0, 2.0]]);
/// assert_eq!(frame.to_user([1.0, 1.0]), [5e5 + 1.0, 4.2e6 + 1.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Frame {
    origin: [f64; 2],
}

/// Whether `a − b` is exact in `f64` (the rounding error of the difference, by TwoSum, is 0).
fn difference_is_exact(a: f64, b: f64) -> bool {
    let s = a - b;
    let bb = s - a;
    s.is_finite() && (a - (s - bb)) + (-b - bb) == 0.0
}

impl Frame {
    /// The user's own frame (origin 0).
    pub fn identity() -> Frame {
        Frame::default()
    }

    /// The frame of Ω and Ω in it: in each coordinate the origin is the first vertex's, when
    /// every vertex minus it is exact (Sterbenz: always, for vertices within a factor 2 of each
    /// other), else 0. So the local Ω is exactly the translate of Ω, and a translate of Ω by an
    /// offset that keeps its vertices exact has the same local Ω. Ω itself is borrowed when the
    /// origin is 0.
    pub fn for_region(region: &Region) -> (Frame, Cow<'_, Region>) {
        let v = region.vertices();
        let origin: [f64; 2] = std::array::from_fn(|k| {
            let o = v[0][k];
            if o != 0.0 && v.iter().all(|p| difference_is_exact(p[k], o)) {
                o
            } else {
                0.0
            }
        });
        if origin == [0.0, 0.0] {
            (Frame::identity(), Cow::Borrowed(region))
        } else {
            (
                Frame { origin },
                Cow::Owned(region.translated_exactly(origin)),
            )
        }
    }

    /// The origin, in user coordinates.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// A user point in local coordinates (rounded where `p − o` is not exact).
    pub fn to_local(&self, p: [f64; 2]) -> [f64; 2] {
        [p[0] - self.origin[0], p[1] - self.origin[1]]
    }

    /// A local point in user coordinates.
    pub fn to_user(&self, p: [f64; 2]) -> [f64; 2] {
        [p[0] + self.origin[0], p[1] + self.origin[1]]
    }

    /// `density` as a function of local points: its own [`Density::translated`] when it has
    /// one, else evaluated at the user point.
    pub fn density<'a>(&self, density: &'a dyn Density) -> FrameDensity<'a> {
        if self.origin == [0.0, 0.0] {
            return FrameDensity::User(density);
        }
        match density.translated(self.origin) {
            Some(local) => FrameDensity::Local(local),
            None => FrameDensity::Shifted(Shifted::new(*self, density)),
        }
    }
}

/// A user density seen from a [`Frame`]: φ_local(p) = φ(p + o), with an x-antiderivative.
pub enum FrameDensity<'a> {
    /// The frame is the user's.
    User(&'a dyn Density),
    /// The density's own translate ([`Density::translated`]).
    Local(Box<dyn Density>),
    /// Evaluated at the user point p + o.
    Shifted(Shifted<'a>),
}

impl FrameDensity<'_> {
    fn get(&self) -> &dyn Density {
        match self {
            FrameDensity::User(d) => *d,
            FrameDensity::Local(d) => &**d,
            FrameDensity::Shifted(d) => d,
        }
    }
}

impl Density for FrameDensity<'_> {
    fn value(&self, q: [f64; 2]) -> f64 {
        self.get().value(q)
    }
    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.get().x_antiderivative(q)
    }
    fn constant(&self) -> Option<f64> {
        self.get().constant()
    }
    fn scale(&self) -> f64 {
        self.get().scale()
    }
    fn scaled_value(&self, q: [f64; 2]) -> f64 {
        self.get().scaled_value(q)
    }
    fn scaled_x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.get().scaled_x_antiderivative(q)
    }
    fn bumps(&self) -> &[GaussianBump] {
        self.get().bumps()
    }
}

/// A density without a translate, evaluated at the user point p + o: Φ(p + o) is rounded at
/// the size of o, which costs digits when o is large against the cells.
pub struct Shifted<'a> {
    frame: Frame,
    density: &'a dyn Density,
    /// The density's Gaussian features in local coordinates, where the quadrature places its
    /// cuts.
    bumps: Vec<GaussianBump>,
}

impl<'a> Shifted<'a> {
    fn new(frame: Frame, density: &'a dyn Density) -> Self {
        let bumps = density
            .bumps()
            .iter()
            .map(|g| GaussianBump {
                mean: frame.to_local(g.mean),
                ..*g
            })
            .collect();
        Shifted {
            frame,
            density,
            bumps,
        }
    }
}

impl Density for Shifted<'_> {
    fn value(&self, q: [f64; 2]) -> f64 {
        self.density.value(self.frame.to_user(q))
    }
    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.density.x_antiderivative(self.frame.to_user(q))
    }
    fn constant(&self) -> Option<f64> {
        self.density.constant()
    }
    fn scale(&self) -> f64 {
        self.density.scale()
    }
    fn scaled_value(&self, q: [f64; 2]) -> f64 {
        self.density.scaled_value(self.frame.to_user(q))
    }
    fn scaled_x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.density.scaled_x_antiderivative(self.frame.to_user(q))
    }
    fn bumps(&self) -> &[GaussianBump] {
        &self.bumps
    }
}
