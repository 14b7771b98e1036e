//! The paper's reference method, for comparison: every guaranteed ellipse as an inscribed polygon
//! of N vertices, cells by polygon clipping (geo's `BooleanOps`). Its error is O(N⁻²); ptzcov's
//! exact partition is what it approximates.

use super::swarm::Swarm;
use geo::{Area, BooleanOps, Coord, LineString, MultiPolygon, Polygon};

/// H and the cell areas of the polygon approximation.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonPartition {
    /// The objective H (φ = 1).
    pub h: f64,
    /// |W_i| per agent: where agent i's quality is strictly the highest.
    pub cell_area: Vec<f64>,
    /// |Ω ∩ ∪ C_i^gs|.
    pub covered_area: f64,
}

/// The inscribed polygon of an ellipse with `n` vertices at equally spaced parameters.
pub fn ellipse_polygon(e: &crate::kernel::Ellipse, n: usize) -> Polygon<f64> {
    let tau = 2.0 * std::f64::consts::PI;
    let ring: Vec<Coord<f64>> = (0..n)
        .map(|k| {
            let p = e.point(tau * k as f64 / n as f64);
            Coord { x: p[0], y: p[1] }
        })
        .collect();
    Polygon::new(LineString::new(ring), Vec::new())
}

/// The polygon approximation of the partition with `n` vertices per ellipse.
///
/// ```
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
/// use ptzcov::coverage::baseline::polygon_partition;
/// let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
/// let limits = AgentLimits { z_min: 0.5, z_max: 3.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.7, r: 0.1 };
/// let state = AgentState { x: 2.0, y: 2.0, z: 1.0, theta: 0.0, h: 0.0, delta: 0.5 };
/// let swarm = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
/// let p = polygon_partition(&swarm, 1000);
/// let r: f64 = 0.5f64.tan() - 0.1;
/// assert!((p.cell_area[0] - std::f64::consts::PI * r * r).abs() < 1e-5);
/// ```
pub fn polygon_partition(swarm: &Swarm, n: usize) -> PolygonPartition {
    let omega = Polygon::new(
        LineString::new(
            swarm
                .region
                .vertices()
                .iter()
                .map(|v| Coord { x: v[0], y: v[1] })
                .collect(),
        ),
        Vec::new(),
    );
    let omega = MultiPolygon::new(vec![omega]);
    let quality: Vec<f64> = (0..swarm.agents.len()).map(|i| swarm.quality(i)).collect();
    let polys: Vec<Option<MultiPolygon<f64>>> = swarm
        .guaranteed_ellipses()
        .iter()
        .map(|e| e.map(|e| MultiPolygon::new(vec![ellipse_polygon(&e, n)]).intersection(&omega)))
        .collect();
    // H = Σ over agents by decreasing quality of f_i·|C_i \ (regions of better-or-equal agents before i)|.
    let mut order: Vec<usize> = (0..polys.len()).filter(|&i| polys[i].is_some()).collect();
    order.sort_by(|&a, &b| quality[b].total_cmp(&quality[a]).then(a.cmp(&b)));
    let mut covered = MultiPolygon::new(Vec::new());
    let mut h = 0.0;
    for &i in &order {
        let p = polys[i].as_ref().expect("kept");
        h += quality[i] * p.difference(&covered).unsigned_area();
        covered = covered.union(p);
    }
    let cell_area = (0..polys.len())
        .map(|i| match &polys[i] {
            None => 0.0,
            Some(p) => {
                let better = (0..polys.len())
                    .filter(|&j| j != i && quality[j] >= quality[i])
                    .filter_map(|j| polys[j].as_ref())
                    .fold(MultiPolygon::new(Vec::new()), |acc, q| acc.union(q));
                p.difference(&better).unsigned_area()
            }
        })
        .collect();
    PolygonPartition {
        h,
        cell_area,
        covered_area: covered.unsigned_area(),
    }
}
