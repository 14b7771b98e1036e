//! Candidate pairs of curves whose bounding boxes overlap, from a uniform grid: near-linear in the
//! number of curves when each overlaps a few others, and no all-pairs kernel calls.

/// `[xmin, ymin, xmax, ymax]`.
pub type BBox = [f64; 4];

/// Whether two closed boxes meet.
pub fn overlap(a: &BBox, b: &BBox) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// All pairs `(i, j)`, `i < j`, of boxes that meet, in a deterministic order. Each box is entered in the grid cells
/// it covers; a pair is reported only from the cell holding the lower-left corner of the two
/// boxes' intersection, so no pair is reported twice.
///
/// ```
/// use ptzcov::arrangement::candidates::overlapping_pairs;
/// let boxes = [[0.0, 0.0, 1.0, 1.0], [0.5, 0.5, 2.0, 2.0], [3.0, 3.0, 4.0, 4.0]];
/// assert_eq!(overlapping_pairs(&boxes), vec![(0, 1)]);
/// ```
pub fn overlapping_pairs(boxes: &[BBox]) -> Vec<(usize, usize)> {
    let n = boxes.len();
    if n < 2 {
        return Vec::new();
    }
    let span = boxes.iter().fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |s, b| {
            [
                s[0].min(b[0]),
                s[1].min(b[1]),
                s[2].max(b[2]),
                s[3].max(b[3]),
            ]
        },
    );
    // Cell size: the median box extent, so a typical box covers a few cells.
    let mut sizes: Vec<f64> = boxes
        .iter()
        .map(|b| (b[2] - b[0]).max(b[3] - b[1]))
        .collect();
    sizes.sort_by(f64::total_cmp);
    let width = (span[2] - span[0])
        .max(span[3] - span[1])
        .max(f64::MIN_POSITIVE);
    let cell = sizes[n / 2].max(width / 4096.0).max(f64::MIN_POSITIVE);
    let dims = [
        (((span[2] - span[0]) / cell) as usize + 1).min(4096),
        (((span[3] - span[1]) / cell) as usize + 1).min(4096),
    ];
    let inv = 1.0 / cell;
    let index = |v: f64, k: usize| (((v - span[k]) * inv) as usize).min(dims[k] - 1);
    // Cell membership as one list ordered by cell (counting sort), boxes in input order.
    let span_of = |b: &BBox| {
        (
            index(b[0], 0)..=index(b[2], 0),
            index(b[1], 1)..=index(b[3], 1),
        )
    };
    let mut start = vec![0usize; dims[0] * dims[1] + 1];
    for b in boxes {
        let (xs, ys) = span_of(b);
        for gy in ys {
            for gx in xs.clone() {
                start[gy * dims[0] + gx + 1] += 1;
            }
        }
    }
    for c in 0..dims[0] * dims[1] {
        start[c + 1] += start[c];
    }
    let mut fill = start.clone();
    let mut members = vec![0u32; start[dims[0] * dims[1]]];
    for (i, b) in boxes.iter().enumerate() {
        let (xs, ys) = span_of(b);
        for gy in ys {
            for gx in xs.clone() {
                let c = gy * dims[0] + gx;
                members[fill[c]] = i as u32;
                fill[c] += 1;
            }
        }
    }
    let mut out = Vec::new();
    for c in 0..dims[0] * dims[1] {
        let (gx, gy) = (c % dims[0], c / dims[0]);
        let cell = &members[start[c]..start[c + 1]];
        for (k, &i) in cell.iter().enumerate() {
            for &j in &cell[k + 1..] {
                let (a, b) = (&boxes[i as usize], &boxes[j as usize]);
                if overlap(a, b) && index(a[0].max(b[0]), 0) == gx && index(a[1].max(b[1]), 1) == gy
                {
                    out.push((i.min(j) as usize, i.max(j) as usize));
                }
            }
        }
    }
    out
}
