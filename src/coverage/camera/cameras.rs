//! The two cameras of the paper's case studies as [`Camera`] implementations.

use super::{AgentLimits, AgentState, Camera};

/// The paper's pan-tilt-zoom camera: all six states move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Ptz;

impl Camera for Ptz {
    fn name(&self) -> &'static str {
        "ptz"
    }

    fn active(&self) -> [bool; 6] {
        [true; 6]
    }
}

/// The paper's comparison baseline: a downward-facing camera (h = 0) with a fixed zoom; only
/// q and z move, and its footprint is a disc of radius z·tan δ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Downward;

impl Camera for Downward {
    fn name(&self) -> &'static str {
        "downward"
    }

    fn active(&self) -> [bool; 6] {
        [true, true, true, false, false, false]
    }

    fn state_problems(&self, s: &AgentState, _l: &AgentLimits) -> Vec<(&'static str, String)> {
        if s.h != 0.0 && s.h.is_finite() {
            vec![("h", format!("must be 0 for camera \"{}\"", self.name()))]
        } else {
            Vec::new()
        }
    }

    fn start_state(&self, s: AgentState) -> AgentState {
        AgentState { h: 0.0, ..s }
    }
}
