//! Certified enclosures of the model's numbers (issue 11): rigorous intervals containing the
//! exact H, each |W_i|, each common region's area, |O| and the gradient of the exact model, for
//! φ ≡ 1. What "exact model" means, and why each enclosure is sound, is in
//! proofs/enclosures.md.
//!
//! Layering: this module reads the kernel, the arrangement and the partition; nothing there
//! reads it. The enclosure code is generic over the interval arithmetic [`Arith`]: binary64
//! with outward rounding ([`Iv`]) for speed, exact rationals rounded to a chosen number of bits
//! ([`Big`]) to refine undecided comparisons and as the tests' independent reference.

pub mod big;
pub mod elementary;
pub mod interval;

pub use big::Big;
pub use interval::{Arith, Iv};
