//! Candidate pairs of curves whose bounding boxes overlap, from a uniform grid: near-linear in the
//! number of curves when each overlaps a few others, and no all-pairs kernel calls.

/// `[xmin, ymin, xmax, ymax]`.
pub type BBox = [f64; 4];

/// Whether two closed boxes meet.
pub fn overlap(a: &BBox, b: &BBox) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// The smallest box holding every box of `boxes` (`[∞, ∞, −∞, −∞]` for none).
///
/// ```
/// use ptzcov::arrangement::candidates::enclosing;
/// let b = enclosing([[0.0, 1.0, 2.0, 3.0], [-1.0, 2.0, 1.0, 4.0]]);
/// assert_eq!(b, [-1.0, 1.0, 2.0, 4.0]);
/// ```
pub fn enclosing(boxes: impl IntoIterator<Item = BBox>) -> BBox {
    let empty = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    boxes.into_iter().fold(empty, |s, b| {
        [
            s[0].min(b[0]),
            s[1].min(b[1]),
            s[2].max(b[2]),
            s[3].max(b[3]),
        ]
    })
}

/// All pairs `(i, j)`, `i < j`, of boxes that meet, sorted. Each box is entered in the cells of a
/// uniform grid it covers; a pair is reported only from the cell holding the lower-left corner of
/// the two boxes' intersection, so no pair is reported twice. The grid has at most
/// max(64, 4n) cells, whatever the boxes' extent: memory grows with the number of boxes and the
/// cells they cover, not with the distance between them.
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
    let grid = Grid::new(boxes);
    let cells = grid.dims[0] * grid.dims[1];
    // Cell membership as one list ordered by cell (counting sort), boxes in input order.
    let mut start = vec![0usize; cells + 1];
    for b in boxes {
        grid.for_each_cell(b, |c| start[c + 1] += 1);
    }
    for c in 0..cells {
        start[c + 1] += start[c];
    }
    let mut fill = start.clone();
    let mut members = vec![0u32; start[cells]];
    for (i, b) in boxes.iter().enumerate() {
        grid.for_each_cell(b, |c| {
            members[fill[c]] = i as u32;
            fill[c] += 1;
        });
    }
    let mut out = Vec::new();
    for c in 0..cells {
        let here = &members[start[c]..start[c + 1]];
        for (k, &i) in here.iter().enumerate() {
            for &j in &here[k + 1..] {
                let (a, b) = (&boxes[i as usize], &boxes[j as usize]);
                if overlap(a, b) && grid.cell([a[0].max(b[0]), a[1].max(b[1])]) == c {
                    out.push((i.min(j) as usize, i.max(j) as usize));
                }
            }
        }
    }
    out.sort_unstable();
    out
}

/// A uniform grid over the boxes' span: cells about the median box extent, coarsened until
/// there are at most max(64, 4n).
struct Grid {
    origin: [f64; 2],
    inv: f64,
    dims: [usize; 2],
}

impl Grid {
    fn new(boxes: &[BBox]) -> Grid {
        let span = enclosing(boxes.iter().copied());
        let mut sizes: Vec<f64> = boxes
            .iter()
            .map(|b| (b[2] - b[0]).max(b[3] - b[1]))
            .collect();
        sizes.sort_by(f64::total_cmp);
        let extent = [span[2] - span[0], span[3] - span[1]];
        let cap = (4 * boxes.len()).max(64);
        let mut cell = sizes[boxes.len() / 2].max(f64::MIN_POSITIVE);
        // `as usize` saturates (and maps NaN to 0), so a non-finite extent gives one cell.
        let dims_for = |cell: f64| extent.map(|e| ((e / cell) as usize).saturating_add(1).min(cap));
        while dims_for(cell)[0].saturating_mul(dims_for(cell)[1]) > cap {
            cell *= 2.0;
        }
        Grid {
            origin: [span[0], span[1]],
            inv: 1.0 / cell,
            dims: dims_for(cell),
        }
    }

    /// The index along axis `k` of coordinate `v`, monotone in `v`.
    fn index(&self, v: f64, k: usize) -> usize {
        (((v - self.origin[k]) * self.inv) as usize).min(self.dims[k] - 1)
    }

    /// The cell holding point `p`.
    fn cell(&self, p: [f64; 2]) -> usize {
        self.index(p[1], 1) * self.dims[0] + self.index(p[0], 0)
    }

    fn for_each_cell(&self, b: &BBox, mut f: impl FnMut(usize)) {
        for gy in self.index(b[1], 1)..=self.index(b[3], 1) {
            for gx in self.index(b[0], 0)..=self.index(b[2], 0) {
                f(gy * self.dims[0] + gx);
            }
        }
    }
}
