//! The data files of a simulation run: the trajectory as CSV and JSON, H(t) with the covered area
//! as CSV, the integrator's accepted steps as CSV, and the ground motion's chatter and path
//! lengths. Numbers are written in Rust's shortest round-trip form (`{}` in CSV, serde_json's
//! in JSON), so a run gives the same bytes every time and every number reads back exactly.

use crate::coverage::STATE_NAMES;
use crate::sim::Step;
use crate::sim::certified::StepCertificate;
use serde::Serialize;
use std::fmt::Write;

/// `time,x0,y0,z0,theta0,h0,delta0,x1,…`: one row per recorded step, every agent's state.
///
/// ```
/// use ptzcov::coverage::AgentState;
/// use ptzcov::sim::Step;
/// let s = AgentState { x: 1.0, y: 0.5, z: 1.2, theta: 0.0, h: -0.1, delta: 0.3 };
/// let step = Step { time: 0.0, states: vec![s], objective: 0.2, covered_area: 0.4, step_length: 0.0 };
/// let csv = ptzcov::io::run::trajectory_csv(&[step]);
/// assert_eq!(csv, "time,x0,y0,z0,theta0,h0,delta0\n0,1,0.5,1.2,0,-0.1,0.3\n");
/// ```
pub fn trajectory_csv(steps: &[Step]) -> String {
    with_states(steps, "time", |s| vec![s.time])
}

/// A CSV file of `steps`: the columns `head`, then every agent's state; each row the values
/// `lead` gives for its step, then the states.
fn with_states(steps: &[Step], head: &str, lead: impl Fn(&Step) -> Vec<f64>) -> String {
    let agents = steps.first().map_or(0, |s| s.states.len());
    let mut out = String::from(head);
    for i in 0..agents {
        for name in STATE_NAMES {
            let _ = write!(out, ",{name}{i}");
        }
    }
    out.push('\n');
    for step in steps {
        let values = lead(step);
        let states = step.states.iter().flat_map(|s| s.to_array());
        for (k, v) in values.into_iter().chain(states).enumerate() {
            let _ = write!(out, "{}{v}", if k == 0 { "" } else { "," });
        }
        out.push('\n');
    }
    out
}

/// `time,step_length,H,covered_area,x0,y0,z0,theta0,h0,delta0,x1,…`: one row per accepted step
/// of the integrator (`--record steps`).
///
/// ```
/// use ptzcov::coverage::AgentState;
/// use ptzcov::sim::Step;
/// let s = AgentState { x: 1.0, y: 0.5, z: 1.2, theta: 0.0, h: -0.1, delta: 0.3 };
/// let step = Step { time: 0.25, states: vec![s], objective: 0.2, covered_area: 0.4, step_length: 0.25 };
/// let csv = ptzcov::io::run::steps_csv(&[step]);
/// assert_eq!(csv.lines().nth(1), Some("0.25,0.25,0.2,0.4,1,0.5,1.2,0,-0.1,0.3"));
/// ```
pub fn steps_csv(steps: &[Step]) -> String {
    with_states(steps, "time,step_length,H,covered_area", |s| {
        vec![s.time, s.step_length, s.objective, s.covered_area]
    })
}

/// `time,step_length,class,bits,H_old_lo,H_old_hi,H_new_lo,H_new_hi,ascent`: one row per
/// accepted step after the initial instant (`--certify`), the row of steps.csv after it:
/// `accepted[k + 1]`'s time and step length with `certificates[k]`, the step from
/// `accepted[k]` to it ([`crate::certify::compare::StepClass`], the precision that decided it,
/// H's binary64 enclosures at both ends, [`crate::certify::compare::Ascent`]).
pub fn certificates_csv(accepted: &[Step], certificates: &[StepCertificate]) -> String {
    let mut out =
        String::from("time,step_length,class,bits,H_old_lo,H_old_hi,H_new_lo,H_new_hi,ascent\n");
    for (s, c) in accepted.iter().skip(1).zip(certificates) {
        let k = &c.comparison;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            s.time,
            s.step_length,
            k.class.name(),
            k.bits,
            k.h_old[0],
            k.h_old[1],
            k.h_new[0],
            k.h_new[1],
            c.ascent.name()
        );
    }
    out
}

/// `time,H,covered_area,step_length`: one row per recorded step.
pub fn objective_csv(steps: &[Step]) -> String {
    let mut out = String::from("time,H,covered_area,step_length\n");
    for s in steps {
        let _ = writeln!(
            out,
            "{},{},{},{}",
            s.time, s.objective, s.covered_area, s.step_length
        );
    }
    out
}

/// One agent's states over time, in the JSON trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AgentSeries {
    /// x over time.
    pub x: Vec<f64>,
    /// y over time.
    pub y: Vec<f64>,
    /// z over time.
    pub z: Vec<f64>,
    /// θ over time.
    pub theta: Vec<f64>,
    /// h over time.
    pub h: Vec<f64>,
    /// δ over time.
    pub delta: Vec<f64>,
}

/// The trajectory as `{"time": [...], "agents": [{"x": [...], "y": [...], …}, …]}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trajectory {
    /// The recorded times.
    pub time: Vec<f64>,
    /// Each agent's states at those times, in scenario order.
    pub agents: Vec<AgentSeries>,
}

impl Trajectory {
    /// The trajectory of `steps`.
    ///
    /// ```
    /// use ptzcov::coverage::AgentState;
    /// use ptzcov::io::run::Trajectory;
    /// use ptzcov::sim::Step;
    /// let at = |t: f64, x: f64| Step {
    ///     time: t,
    ///     states: vec![AgentState { x, y: 1.0, z: 1.0, theta: 0.0, h: 0.0, delta: 0.3 }],
    ///     objective: 0.0,
    ///     covered_area: 0.0,
    ///     step_length: t,
    /// };
    /// let tr = Trajectory::of(&[at(0.0, 0.5), at(0.1, 0.6)]);
    /// assert_eq!(tr.agents[0].x, [0.5, 0.6]);
    /// assert_eq!(tr.ground_tracks(), [vec![[0.5, 1.0], [0.6, 1.0]]]);
    /// ```
    pub fn of(steps: &[Step]) -> Self {
        let agents = steps.first().map_or(0, |s| s.states.len());
        let series = |i: usize, k: usize| -> Vec<f64> {
            steps.iter().map(|s| s.states[i].to_array()[k]).collect()
        };
        Trajectory {
            time: steps.iter().map(|s| s.time).collect(),
            agents: (0..agents)
                .map(|i| AgentSeries {
                    x: series(i, 0),
                    y: series(i, 1),
                    z: series(i, 2),
                    theta: series(i, 3),
                    h: series(i, 4),
                    delta: series(i, 5),
                })
                .collect(),
        }
    }

    /// Each agent's ground track (x, y) over time.
    pub fn ground_tracks(&self) -> Vec<Vec<[f64; 2]>> {
        self.agents
            .iter()
            .map(|a| a.x.iter().zip(&a.y).map(|(&x, &y)| [x, y]).collect())
            .collect()
    }
}

/// How the agents' ground positions moved along a trajectory: how often the ground velocity
/// reversed between consecutive samples (d_k · d_{k+1} < 0 for the displacements d_k between
/// samples k and k + 1), and each agent's path length Σ|d_k| and start-to-end distance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroundMotion {
    /// Consecutive displacement pairs that point in opposite directions, over all agents.
    pub reversals: usize,
    /// Consecutive displacement pairs, both non-zero, over all agents.
    pub pairs: usize,
    /// reversals / pairs (0 when there are no pairs).
    pub reversal_fraction: f64,
    /// Each agent's ground path length.
    pub path_length: Vec<f64>,
    /// Each agent's distance from its first to its last ground position.
    pub displacement: Vec<f64>,
}

impl GroundMotion {
    /// The ground motion of `tracks` (one list of positions per agent, as
    /// [`Trajectory::ground_tracks`]).
    ///
    /// ```
    /// use ptzcov::io::run::GroundMotion;
    /// // Forward, back, forward: two reversals in two pairs; path 3, displacement 1.
    /// let m = GroundMotion::of(&[vec![[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [1.0, 0.0]]]);
    /// assert_eq!((m.reversals, m.pairs, m.reversal_fraction), (2, 2, 1.0));
    /// assert_eq!((m.path_length[0], m.displacement[0]), (3.0, 1.0));
    /// ```
    pub fn of(tracks: &[Vec<[f64; 2]>]) -> Self {
        let (mut reversals, mut pairs) = (0, 0);
        let mut path_length = Vec::with_capacity(tracks.len());
        let mut displacement = Vec::with_capacity(tracks.len());
        for track in tracks {
            let d: Vec<[f64; 2]> = track
                .windows(2)
                .map(|w| [w[1][0] - w[0][0], w[1][1] - w[0][1]])
                .collect();
            for w in d.windows(2) {
                let dot = w[0][0] * w[1][0] + w[0][1] * w[1][1];
                let moving = |v: [f64; 2]| v != [0.0, 0.0];
                if moving(w[0]) && moving(w[1]) {
                    pairs += 1;
                    if dot < 0.0 {
                        reversals += 1;
                    }
                }
            }
            path_length.push(0.0 + d.iter().map(|v| v[0].hypot(v[1])).sum::<f64>());
            displacement.push(match (track.first(), track.last()) {
                (Some(a), Some(b)) => (b[0] - a[0]).hypot(b[1] - a[1]),
                _ => 0.0,
            });
        }
        let reversal_fraction = if pairs == 0 {
            0.0
        } else {
            reversals as f64 / pairs as f64
        };
        GroundMotion {
            reversals,
            pairs,
            reversal_fraction,
            path_length,
            displacement,
        }
    }
}
