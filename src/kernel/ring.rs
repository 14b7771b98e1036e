//! One set of polynomial formulas, two arithmetics: the filter evaluates them in [`Fe`]
//! (floating point with a certified error bound), the exact layer in `rug::Rational`. Sharing the
//! formulas is what makes the two layers describe the same polynomials.
//!
//! [`Fe`]: super::fe::Fe

use rug::Rational;

/// A commutative ring with the operations the kernel's formulas use.
pub(crate) trait Ring: Clone {
    /// The exact value of an `f64`.
    fn from_f64(v: f64) -> Self;
    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self − o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self · o`.
    fn mul(&self, o: &Self) -> Self;
    /// `2 · self`.
    fn double(&self) -> Self;
    /// `self²`.
    fn square(&self) -> Self {
        self.mul(self)
    }
}

impl Ring for Rational {
    fn from_f64(v: f64) -> Self {
        Rational::from_f64(v).expect("kernel inputs are finite")
    }
    fn add(&self, o: &Self) -> Self {
        Rational::from(self + o)
    }
    fn sub(&self, o: &Self) -> Self {
        Rational::from(self - o)
    }
    fn mul(&self, o: &Self) -> Self {
        Rational::from(self * o)
    }
    fn double(&self) -> Self {
        Rational::from(self * 2u32)
    }
}

/// Plain floating point, for the [`FloatKernel`](super::FloatKernel): no error bound.
impl Ring for f64 {
    fn from_f64(v: f64) -> Self {
        v
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn double(&self) -> Self {
        2.0 * self
    }
}
