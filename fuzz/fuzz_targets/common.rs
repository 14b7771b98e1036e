//! Shared by the fuzz targets: doubles from fuzz bytes, biased toward the hard cases.
#![allow(dead_code)] // each target uses part of it

use arbitrary::{Arbitrary, Result, Unstructured};

/// A finite double from the input: mostly small dyadic numbers (which make tangencies,
/// identical curves and shared points likely), sometimes any finite double at all.
pub fn double(u: &mut Unstructured) -> Result<f64> {
    Ok(match u.int_in_range(0u8..=7)? {
        // k/4 with |k| ≤ 16: exact coincidences.
        0..=3 => f64::from(u.int_in_range(-16i8..=16)?) / 4.0,
        // A moderate value with a full mantissa.
        4 | 5 => {
            let m = f64::from(u.int_in_range(-1_000_000i32..=1_000_000)?) / 1e5;
            m * 2f64.powi(i32::from(u.int_in_range(-4i8..=4)?))
        }
        // Any mantissa with an exponent within ±16 (any finite double at all with
        // PTZCOV_FUZZ_FULL_RANGE set: single exact decisions then take seconds to minutes).
        _ => {
            let bits = u64::arbitrary(u)?;
            let v = if full_range() {
                f64::from_bits(bits)
            } else {
                let exponent = ((bits >> 52) & 0x7ff) as i32 % 33 - 16;
                f64::from_bits(bits & !(0x7ff << 52) | (1023 << 52)) * 2f64.powi(exponent)
            };
            if v.is_finite() { v } else { 0.5 }
        }
    })
}

/// Whether PTZCOV_FUZZ_FULL_RANGE is set.
fn full_range() -> bool {
    static FULL: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *FULL.get_or_init(|| std::env::var_os("PTZCOV_FUZZ_FULL_RANGE").is_some())
}

/// `N` doubles.
pub fn doubles<const N: usize>(u: &mut Unstructured) -> Result<[f64; N]> {
    let mut out = [0.0; N];
    for v in &mut out {
        *v = double(u)?;
    }
    Ok(out)
}
