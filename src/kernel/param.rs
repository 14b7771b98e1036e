//! Points on a curve, named by their parameter.
//!
//! On an ellipse the exact parameter is t = tan(φ/2) ∈ ℝ ∪ {∞}; the *key* κ(t) orders it:
//! κ = t for |t| ≤ 1, 2 − 1/t for t > 1, −2 − 1/t for t < −1, and κ(∞) = 2. κ is increasing,
//! maps ℝ onto (−2, 2), and |dκ/dφ| ∈ [1/2, 1], so a key interval is as good as an angle interval.
//! On a segment the parameter and the key are both s ∈ [0, 1].
//!
//! A [`Param`] carries a certified key enclosure `[lo, hi]` for the floating-point filter and,
//! on demand, its exact value: the unique root of the square-free pair polynomial in the
//! enclosure (see proofs/intersection.md, "Parameters and their order").

use super::algebraic::RealAlg;
use super::curve::Curve;
use super::exact::{self, ZPoly};
use super::polys::pair_poly;
use rug::Rational;
use std::cmp::Ordering;
use std::sync::{Arc, OnceLock};

/// The exact value of a parameter.
#[derive(Debug, Clone)]
pub(crate) enum ExactParam {
    /// A real t (ellipse) or s (segment).
    Finite(RealAlg),
    /// t = ∞, the point c − M·e₁ of an ellipse (φ = π).
    Infinity,
}

impl ExactParam {
    pub(crate) fn cmp(&self, o: &ExactParam) -> Ordering {
        match (self, o) {
            (ExactParam::Infinity, ExactParam::Infinity) => Ordering::Equal,
            (ExactParam::Infinity, _) => Ordering::Greater,
            (_, ExactParam::Infinity) => Ordering::Less,
            (ExactParam::Finite(a), ExactParam::Finite(b)) => a.cmp(b),
        }
    }
}

/// Where the exact value of a filtered parameter comes from.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairSource {
    pub on: Curve,
    pub other: Curve,
}

/// A point on a curve, by its parameter: a certified key enclosure and a lazily computed exact
/// value. Parameters of the same curve are ordered exactly by [`Kernel::compare`].
///
/// [`Kernel::compare`]: super::ConicKernel::compare
#[derive(Debug, Clone)]
pub struct Param {
    lo: f64,
    hi: f64,
    key: f64,
    on_ellipse: bool,
    source: Option<PairSource>,
    exact: OnceLock<Arc<ExactParam>>,
}

/// The exact key → parameter map, inverse of κ on (−2, 2).
pub(crate) fn key_to_param(key: f64) -> Rational {
    let k = Rational::from_f64(key).expect("finite key");
    if key > 1.0 {
        Rational::from(1) / (Rational::from(2) - k)
    } else if key < -1.0 {
        Rational::from(-1) / (Rational::from(2) + k)
    } else {
        k
    }
}

/// κ(t) in floating point (error ≤ 3u).
pub(crate) fn key_of_t(t: f64) -> f64 {
    if t > 1.0 {
        2.0 - 1.0 / t
    } else if t < -1.0 {
        -2.0 - 1.0 / t
    } else {
        t
    }
}

/// The angle φ ∈ (−π, π] of an ellipse key.
pub fn key_to_angle(key: f64) -> f64 {
    if key > 1.0 {
        std::f64::consts::PI - 2.0 * (2.0 - key).atan()
    } else if key < -1.0 {
        -std::f64::consts::PI - 2.0 * (-2.0 - key).atan()
    } else {
        2.0 * key.atan()
    }
}

/// The key of an angle φ ∈ (−π, π].
pub fn angle_to_key(phi: f64) -> f64 {
    let half = 0.5 * phi;
    if half.abs() <= std::f64::consts::FRAC_PI_4 {
        half.tan()
    } else if half > 0.0 {
        2.0 - 1.0 / half.tan()
    } else {
        -2.0 - 1.0 / half.tan()
    }
}

/// The largest `f64` not above `x`.
pub(crate) fn rational_to_f64_down(x: &Rational) -> f64 {
    let f = x.to_f64();
    if Rational::from_f64(f).is_some_and(|r| r > *x) {
        f.next_down()
    } else {
        f
    }
}

/// The smallest `f64` not below `x`.
pub(crate) fn rational_to_f64_up(x: &Rational) -> f64 {
    let f = x.to_f64();
    if Rational::from_f64(f).is_some_and(|r| r < *x) {
        f.next_up()
    } else {
        f
    }
}

/// κ of an exact rational parameter, rounded down (`up = false`) or up.
fn key_of_rational(t: &Rational, up: bool) -> f64 {
    let one = Rational::from(1);
    let round = |x: &Rational| {
        if up {
            rational_to_f64_up(x)
        } else {
            rational_to_f64_down(x)
        }
    };
    if *t > one {
        // κ = 2 − 1/t: round 1/t the opposite way.
        let inv = Rational::from(1) / t;
        let r = if up {
            rational_to_f64_down(&inv)
        } else {
            rational_to_f64_up(&inv)
        };
        let k = 2.0 - r;
        if up { k.next_up() } else { k.next_down() }
    } else if *t < -one.clone() {
        let inv = Rational::from(1) / t;
        let r = if up {
            rational_to_f64_down(&inv)
        } else {
            rational_to_f64_up(&inv)
        };
        let k = -2.0 - r;
        if up { k.next_up() } else { k.next_down() }
    } else {
        round(t)
    }
}

impl Param {
    /// A filtered parameter with certified key enclosure `[lo, hi]`, which isolates one distinct
    /// root of the pair polynomial of `source` (the caller has certified this).
    pub(crate) fn filtered(lo: f64, hi: f64, key: f64, source: PairSource) -> Param {
        Param {
            lo,
            hi,
            key,
            on_ellipse: matches!(source.on, Curve::Ellipse(_)),
            source: Some(source),
            exact: OnceLock::new(),
        }
    }

    /// A parameter whose exact value is known; its key enclosure is derived from it.
    pub(crate) fn from_exact(value: ExactParam, on_ellipse: bool) -> Param {
        let (lo, hi) = match &value {
            ExactParam::Infinity => (2.0, 2.0),
            ExactParam::Finite(r) => {
                let mut r = r.clone();
                r.refine_bits(60);
                if on_ellipse {
                    (
                        key_of_rational(r.lo(), false),
                        key_of_rational(r.hi(), true),
                    )
                } else {
                    (rational_to_f64_down(r.lo()), rational_to_f64_up(r.hi()))
                }
            }
        };
        let key = if lo == hi { lo } else { 0.5 * (lo + hi) };
        let exact = OnceLock::new();
        let _ = exact.set(Arc::new(value));
        Param {
            lo,
            hi,
            key,
            on_ellipse,
            source: None,
            exact,
        }
    }

    /// A parameter known only by an `f64` key (the plain floating-point kernel's); read exactly,
    /// it is the point that key names. A non-finite key (from an overflowing point) is read as
    /// 0, an ellipse key beyond ±2 as t = ∞.
    pub(crate) fn approximate(key: f64, on_ellipse: bool) -> Param {
        let key = match (key.is_finite(), on_ellipse) {
            (false, _) => 0.0,
            (true, true) if key.abs() >= 2.0 => 2.0,
            _ => key,
        };
        Param {
            on_ellipse,
            ..Param::segment_point(key)
        }
    }

    /// The exact segment parameter `s` (an `f64`, so exactly dyadic), e.g. an end point; its
    /// exact value is built only if a comparison ever needs it.
    pub(crate) fn segment_point(s: f64) -> Param {
        Param {
            lo: s,
            hi: s,
            key: s,
            on_ellipse: false,
            source: None,
            exact: OnceLock::new(),
        }
    }

    /// The certified key enclosure `[lo, hi]`: the exact key lies in it.
    pub fn enclosure(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }

    /// An f64 approximation of the key, inside the enclosure.
    pub fn key(&self) -> f64 {
        self.key
    }

    /// Half the enclosure's width: a bound on |exact key − key()| up to one rounding.
    pub fn key_error(&self) -> f64 {
        (self.hi - self.key).max(self.key - self.lo)
    }

    /// The angle φ on an ellipse, or s on a segment (f64 approximation).
    pub fn angle(&self) -> f64 {
        if self.on_ellipse {
            key_to_angle(self.key)
        } else {
            self.key
        }
    }

    /// Whether the parameter lies on an ellipse (rather than a segment).
    pub fn on_ellipse(&self) -> bool {
        self.on_ellipse
    }

    /// The exact value, computing it on first use.
    pub(crate) fn exact_value(&self) -> Arc<ExactParam> {
        self.exact
            .get_or_init(|| {
                let Some(src) = self.source else {
                    // An exact key whose value was not built yet (κ = 2 is t = ∞).
                    let x = match self.on_ellipse {
                        true if self.lo >= 2.0 => return Arc::new(ExactParam::Infinity),
                        true => key_to_param(self.lo),
                        false => Rational::from_f64(self.lo).expect("finite"),
                    };
                    return Arc::new(ExactParam::Finite(RealAlg::rational(x)));
                };
                let poly = exact::trim(
                    pair_poly::<Rational>(&src.on, &src.other)
                        .as_slice()
                        .to_vec(),
                );
                let sqf = Arc::new(ZPoly::primitive(&exact::squarefree_part(&poly)));
                let (lo, hi) = if self.on_ellipse {
                    (key_to_param(self.lo), key_to_param(self.hi))
                } else {
                    (
                        Rational::from_f64(self.lo).expect("finite"),
                        Rational::from_f64(self.hi).expect("finite"),
                    )
                };
                Arc::new(ExactParam::Finite(RealAlg::from_isolating(sqf, lo, hi)))
            })
            .clone()
    }

    /// The floating-point filter's comparison: `Some` when the enclosures decide it.
    pub(crate) fn cmp_filter(&self, o: &Param) -> Option<Ordering> {
        if self.hi < o.lo {
            Some(Ordering::Less)
        } else if o.hi < self.lo {
            Some(Ordering::Greater)
        } else if self.lo == self.hi
            && o.lo == o.hi
            && self.lo == o.lo
            && self.is_dyadic_exact()
            && o.is_dyadic_exact()
        {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// A zero-width enclosure is exact only when it came from an exact value.
    fn is_dyadic_exact(&self) -> bool {
        self.source.is_none()
    }

    /// For certification (src/certify): the curves `(on, other)` whose pair polynomial has this
    /// parameter as its only distinct root in the key enclosure; `None` for a parameter built
    /// from an exact value (whose enclosure was rounded outward from it).
    pub(crate) fn source_curves(&self) -> Option<(Curve, Curve)> {
        self.source.map(|s| (s.on, s.other))
    }

    /// For certification: the exact parameter (t on an ellipse, s on a segment) in a rational
    /// interval of relative width 2^−`bits` (the exact root isolation, refined); `None` for
    /// t = ∞.
    pub(crate) fn exact_enclosure(&self, bits: u32) -> Option<(Rational, Rational)> {
        match &*self.exact_value() {
            ExactParam::Infinity => None,
            ExactParam::Finite(r) => {
                let mut r = r.clone();
                r.refine_bits(bits);
                Some((r.lo().clone(), r.hi().clone()))
            }
        }
    }

    /// For certification: a key enclosure rounded outward from [`Param::exact_enclosure`] at
    /// `bits` bits (the exact path, for what a sign test cannot decide, e.g. a tangency).
    pub(crate) fn exact_key_enclosure(&self, bits: u32) -> (f64, f64) {
        match self.exact_enclosure(bits) {
            None => (2.0, 2.0),
            Some((lo, hi)) if self.on_ellipse => {
                (key_of_rational(&lo, false), key_of_rational(&hi, true))
            }
            Some((lo, hi)) => (rational_to_f64_down(&lo), rational_to_f64_up(&hi)),
        }
    }
}
