//! The density quadrature (proofs/quadrature.md): exactness of the Kronrod rule, narrow bumps at
//! the centre of a disc, across a disc's boundary and near the corner of Ω against closed forms
//! and independent references, weights from 10⁻³⁰⁸ to 10³⁰⁸ at one cost, and a bounded cost for
//! bumps far narrower than anything the quadrature can resolve.

mod common;

use common::{adaptive_simpson, reference_ellipse_mass};
use ptzcov::coverage::quadrature::{self, Factor, MAX_PANELS, SegmentPath};
use ptzcov::coverage::{Density, GaussianBump, GaussianMixture, Partition, Region};
use ptzcov::kernel::{Ellipse, Kernel};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};

fn square(side: f64) -> Region {
    Region::new(vec![[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]]).unwrap()
}

fn circle(c: [f64; 2], r: f64) -> Option<Ellipse> {
    Some(Ellipse::from_axes(c, r, r, 0.0).unwrap())
}

fn bump(weight: f64, mean: [f64; 2], sigma: [f64; 2]) -> GaussianBump {
    GaussianBump {
        weight,
        mean,
        sigma,
    }
}

/// ∫_{Ω ∩ ellipse} φ for one agent whose region is `e`, computed by the partition.
fn cell_mass(region: &Region, e: Option<Ellipse>, d: &dyn Density) -> f64 {
    Partition::build(region, &[e], vec![1.0], d, &Kernel::new()).cell_mass()[0]
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn kronrod_rule_is_exact_for_polynomials() {
    let path = SegmentPath {
        start: [0.0, 0.0],
        direction: [1.0, 0.0],
    };
    for n in 0..30 {
        let f = |t: f64| [t.powi(n)];
        let [v] = quadrature::integrate(&path, 0.0, 1.0, &[], Factor::Value, &f);
        assert!((v - 1.0 / (n + 1) as f64).abs() < 1e-15, "t^{n}: {v}");
    }
}

/// An isotropic bump at the centre of a disc: base·πR² + w·2πσ²(1 − e^{−R²/2σ²}), for σ
/// from 10⁻¹ down to 10⁻⁶ of the disc's radius. The old fixed-depth rule lost the bump for
/// small σ: its nodes never came near the ridge where Φ's y-factor is not negligible.
#[test]
fn narrow_bump_at_a_disc_centre_matches_the_closed_form() {
    let (c, r) = ([1.3, 1.1], 0.7);
    for sigma in [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6] {
        let d = GaussianMixture {
            base: 0.25,
            bumps: vec![bump(3.0, c, [sigma, sigma])],
        };
        let got = cell_mass(&square(3.0), circle(c, r), &d);
        let expect = 0.25 * PI * r * r
            + 3.0 * 2.0 * PI * sigma * sigma * (1.0 - (-r * r / (2.0 * sigma * sigma)).exp());
        assert!(close(got, expect, 1e-12), "σ = {sigma}: {got} vs {expect}");
    }
}

/// Narrow ridges (σ = 10⁻³ across, 5 along, as in `grad_narrow_gaussian`, and a narrow
/// isotropic bump) whose peaks lie near or on the boundary of a tilted ellipse: against the
/// slice-by-slice reference.
#[test]
fn narrow_bumps_across_an_ellipse_match_a_reference() {
    let e = Ellipse::from_axes([1.4, 1.2], 0.6, 0.35, 0.5).unwrap();
    let on_boundary = e.point(0.8);
    for bumps in [
        vec![bump(2.0, [1.5, 1.25], [5.0, 1e-3])],
        vec![bump(2.0, on_boundary, [5.0, 1e-3])],
        vec![bump(1.0, on_boundary, [1e-3, 1e-3])],
        vec![
            bump(1.0, on_boundary, [2e-3, 4e-4]),
            bump(0.5, e.point(2.5), [0.05, 0.3]),
        ],
    ] {
        let d = GaussianMixture { base: 0.1, bumps };
        let got = cell_mass(&square(3.0), Some(e), &d);
        let expect = reference_ellipse_mass(&e, &d);
        assert!(
            close(got, expect, 1e-11),
            "{:?}: {got} vs {expect}",
            d.bumps
        );
    }
}

/// ∫_a^b e^{−(x−μ)²/2σ²} dx by adaptive Simpson over ±12σ about μ (zero beyond to 10⁻³¹).
fn gauss_integral(mu: f64, sigma: f64, a: f64, b: f64) -> f64 {
    let (lo, hi) = (a.max(mu - 12.0 * sigma), b.min(mu + 12.0 * sigma));
    if lo >= hi {
        return 0.0;
    }
    let f = |x: f64| (-0.5 * ((x - mu) / sigma).powi(2)).exp();
    adaptive_simpson(&f, lo, hi, 1e-15 * sigma)
}

/// Narrow bumps on a corner, on an edge and just outside Ω = [0, 2]², Ω covered by one region
/// (so the integrals run along Ω's edges): products of one-dimensional integrals.
#[test]
fn narrow_bumps_at_the_edges_of_omega_match_products() {
    let bumps = vec![
        bump(1.0, [0.0, 0.0], [1e-3, 2e-3]),
        bump(2.0, [1.1, 2.0005], [3e-2, 1e-3]),
        bump(0.7, [2.0 + 5e-4, 0.8], [1e-3, 1e-1]),
        bump(0.3, [0.6, 1.3], [1e-4, 1e-4]),
    ];
    let d = GaussianMixture {
        base: 0.05,
        bumps: bumps.clone(),
    };
    let got = cell_mass(&square(2.0), circle([1.0, 1.0], 5.0), &d);
    let expect = 0.05 * 4.0
        + bumps
            .iter()
            .map(|g| {
                g.weight
                    * gauss_integral(g.mean[0], g.sigma[0], 0.0, 2.0)
                    * gauss_integral(g.mean[1], g.sigma[1], 0.0, 2.0)
            })
            .sum::<f64>();
    assert!(close(got, expect, 1e-11), "{got} vs {expect}");
}

/// A density that counts its evaluations.
struct Counting {
    inner: GaussianMixture,
    calls: AtomicUsize,
}

impl Density for Counting {
    fn value(&self, q: [f64; 2]) -> f64 {
        self.inner.value(q)
    }
    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.inner.x_antiderivative(q)
    }
    fn scale(&self) -> f64 {
        self.inner.scale()
    }
    fn scaled_value(&self, q: [f64; 2]) -> f64 {
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.inner.scaled_value(q)
    }
    fn scaled_x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.inner.scaled_x_antiderivative(q)
    }
    fn bumps(&self) -> &[GaussianBump] {
        self.inner.bumps()
    }
}

fn counting(bumps: Vec<GaussianBump>) -> Counting {
    Counting {
        inner: GaussianMixture { base: 0.0, bumps },
        calls: AtomicUsize::new(0),
    }
}

/// Weights from 10⁻³⁰⁸ to 10³⁰⁸ (the reproducers' 10¹⁰ and 10³⁰⁸ hung): the mass scales with
/// the weight to a few ulps, and the quadrature evaluates the density exactly as often.
#[test]
fn weights_scale_linearly_at_a_cost_independent_of_them() {
    let region = square(3.0);
    let e = Ellipse::from_axes([1.4, 1.2], 0.6, 0.35, 0.5).unwrap();
    let mass = |w: f64| {
        let d = counting(vec![bump(w, [1.2, 1.0], [0.3, 0.2])]);
        let m = cell_mass(&region, Some(e), &d);
        (m, d.calls.load(Ordering::Relaxed))
    };
    let (unit, calls) = mass(1.0);
    assert!(close(
        unit,
        reference_ellipse_mass(&e, &counting(vec![bump(1.0, [1.2, 1.0], [0.3, 0.2])]).inner),
        1e-12
    ));
    for w in [
        1e-308, 1e-300, 1e-200, 1e-100, 1e-20, 1e10, 1e100, 1e200, 1e300, 1e308,
    ] {
        let (m, n) = mass(w);
        // Subnormal results keep fewer bits.
        let rel = if w < 1e-300 { 1e-9 } else { 4.0 * f64::EPSILON };
        assert!(close(m, w * unit, rel), "w = {w}: {m} vs {}", w * unit);
        assert_eq!(n, calls, "w = {w}");
    }
}

/// Bumps far narrower than a panel can resolve (σ down to 10⁻¹⁵⁰) on the region's boundary:
/// the cost stays within the panel budget, the mass stays finite and, since such a bump weighs
/// w·2πσ², equals the base's to the tolerance.
#[test]
fn cost_is_bounded_for_vanishing_sigma() {
    let e = Ellipse::from_axes([1.4, 1.2], 0.6, 0.35, 0.5).unwrap();
    let region = square(3.0);
    let p = Partition::build(
        &region,
        &[Some(e)],
        vec![1.0],
        &ptzcov::coverage::Uniform,
        &Kernel::new(),
    );
    let arcs = p.arrangement().edges().len();
    for sigma in [1e-12, 1e-20, 1e-50, 1e-100, 1e-150] {
        let d = counting(vec![bump(1.0, e.point(1.0), [sigma, sigma])]);
        let m = cell_mass(&region, Some(e), &d);
        let n = d.calls.load(Ordering::Relaxed);
        assert!(n <= arcs * MAX_PANELS * 30, "σ = {sigma}: {n} evaluations");
        assert!(m.is_finite() && m.abs() <= 1e-12, "σ = {sigma}: {m}");
    }
}
