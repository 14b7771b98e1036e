//! The data files of a simulation run: the trajectory as CSV and JSON, and H(t) with the covered
//! area as CSV. Numbers are written in Rust's shortest round-trip form (`{}` in CSV, serde_json's
//! in JSON), so a run gives the same bytes every time and every number reads back exactly.

use crate::coverage::STATE_NAMES;
use crate::sim::Step;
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
    let agents = steps.first().map_or(0, |s| s.states.len());
    let mut out = String::from("time");
    for i in 0..agents {
        for name in STATE_NAMES {
            let _ = write!(out, ",{name}{i}");
        }
    }
    out.push('\n');
    for step in steps {
        let _ = write!(out, "{}", step.time);
        for s in &step.states {
            for v in s.to_array() {
                let _ = write!(out, ",{v}");
            }
        }
        out.push('\n');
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
