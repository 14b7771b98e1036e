//! The error-bound audit of proofs/intersection.md ("Error-bound audit"), checked: every formula
//! of `polys.rs` is evaluated in a ring that counts the roundings on the longest path from an
//! input to the result, and each count must equal its row of the table; the depth constants the
//! [`Ab`](super::fe::Ab) filter uses must be the ones the table names and at least the count.
//! Changing a formula without its row fails here.

use super::Sample;
use super::curve::{Curve, Ellipse, Segment};
use super::intersect::{QUARTIC_DEPTH, SAMPLE_DEPTH, SIDE_DEPTH, sample_in};
use super::polys;
use super::ring::Ring;

/// The largest number of rounded operations on a path from an exact input. Doubling is exact.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Depth(u32);

impl Ring for Depth {
    fn from_f64(_: f64) -> Self {
        Depth(0)
    }
    fn add(&self, o: &Self) -> Self {
        Depth(self.0.max(o.0) + 1)
    }
    fn sub(&self, o: &Self) -> Self {
        Depth(self.0.max(o.0) + 1)
    }
    fn mul(&self, o: &Self) -> Self {
        Depth(self.0.max(o.0) + 1)
    }
    fn double(&self) -> Self {
        *self
    }
}

fn max(v: &[Depth]) -> u32 {
    v.iter().map(|d| d.0).max().unwrap_or(0)
}

/// The depth of each audited expression, by the name its table row gives.
fn measured(name: &str) -> u32 {
    let e = Ellipse::new([0.5, 0.25], [[1.0, 0.5], [0.25, 2.0]]).expect("ellipse");
    let s = Segment::new([0.0, 0.0], [1.0, 1.0]).expect("segment");
    let (ce, cs) = (Curve::Ellipse(e), Curve::Segment(s));
    let p = [Depth(0), Depth(0)];
    // Sample points: chart t, chart s and t = ∞ on an ellipse, a key on a segment.
    let samples = [
        (ce, Sample::Key(0.5)),
        (ce, Sample::Key(1.5)),
        (ce, Sample::Infinity),
        (cs, Sample::Key(0.5)),
    ];
    let points: Vec<([Depth; 2], Depth)> = samples
        .iter()
        .map(|(on, at)| sample_in::<Depth>(on, at).expect("a sample point"))
        .collect();
    match name {
        "quartic" => max(&polys::quartic::<Depth>(&e, &e)),
        "line_on_ellipse" => max(&polys::line_on_ellipse::<Depth>(&e, &s)),
        "ellipse_on_line" => max(&polys::ellipse_on_line::<Depth>(&s, &e)),
        "line_on_line" => max(&polys::line_on_line::<Depth>(&s, &s)),
        "implicit" => polys::implicit::<Depth>(&e, &p).0,
        "line" => polys::line::<Depth>(&s, &p).0,
        "sample point" => points
            .iter()
            .map(|(x, w)| max(&[x[0], x[1], *w]))
            .max()
            .unwrap_or(0),
        "side form" => points
            .iter()
            .flat_map(|(x, w)| {
                [
                    polys::implicit_h::<Depth>(&e, x, w).0,
                    polys::line_h::<Depth>(&s, x, w).0,
                ]
            })
            .max()
            .unwrap_or(0),
        other => panic!("no expression named `{other}` in the audit"),
    }
}

/// The constant a row names as its bound, and its value in the code.
fn constant(name: &str) -> u32 {
    match name {
        "QUARTIC_DEPTH" => QUARTIC_DEPTH,
        "SIDE_DEPTH" => SIDE_DEPTH,
        "SAMPLE_DEPTH" => SAMPLE_DEPTH,
        other => panic!("no depth constant `{other}`"),
    }
}

#[test]
fn error_bound_table_matches_the_formulas() {
    let proof = include_str!("../../proofs/intersection.md");
    let table = proof
        .split("<!-- audit-table -->")
        .nth(1)
        .expect("the audit table between <!-- audit-table --> markers");
    let mut rows = 0;
    for line in table.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        // | `name` | formula | arithmetic | depth | bound used |
        let name = cells[1].trim_matches('`');
        let depth: u32 = cells[4].parse().expect("a depth");
        assert_eq!(
            measured(name),
            depth,
            "row `{name}`: the formula's depth changed"
        );
        if cells[3] == "Ab" {
            let bound = cells[5];
            let (konst, value) = bound
                .split_once(" = ")
                .map(|(k, v)| (k.trim_matches('`'), v))
                .expect("`NAME = value`");
            let digits: String = value.chars().take_while(char::is_ascii_digit).collect();
            let value: u32 = digits.parse().expect("a value");
            assert_eq!(constant(konst), value, "row `{name}`: {konst} in the code");
            assert!(
                value >= depth,
                "row `{name}`: {konst} = {value} below depth {depth}"
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 8, "one row per audited expression");
}
