//! # ptzcov
//!
//! Exact geometry and certified arithmetic for the coverage control law of Bousias,
//! Papatheodorou, Tzes and Tzes, *Distributed surveillance by a swarm of UAVs operating under
//! positional uncertainty*.
//!
//! ## The pipeline
//!
//! Data flows one way: scenario → model → kernel → arrangement → partition → H and gradient →
//! simulator → outputs. The combinatorics (arrangement, partition) never compute geometry
//! themselves; they ask the kernel's small set of predicates and constructions, each decided
//! exactly (a floating-point filter with a proven error bound, exact rationals when it must).
//!
//! | module | what it computes | paper |
//! |---|---|---|
//! | [`scenario`], [`scenario::ranges`] | scenario files (JSON/TOML), the density as a tagged enum, validation with one message per problem, the supported ranges | — |
//! | [`coverage::camera`] | agent state and limits; the `Camera` trait (PTZ, downward); the footprint (eqs. 4–6, or the exact cone section) and guaranteed region (eq. 9, or the inscribed, truly guaranteed one) chosen by a `Model`; eq. (5)/(9)'s errors; boundary Jacobians | eqs. (2)–(6), (9), (23)–(27) |
//! | [`coverage::quality`], [`coverage::density`], [`coverage::region`], [`coverage::swarm`] | quality f and its derivatives, density φ, Ω, the swarm | eqs. (12)–(13), (14) |
//! | [`kernel`] | exact conic predicates: pair polynomials (the quartic resultant), certified roots, parameter order, sides, `orient2d`; the [`kernel::ConicKernel`] seam with the certified [`kernel::Kernel`] and the plain [`kernel::FloatKernel`] | — |
//! | [`arrangement`] | every guaranteed ellipse and edge of Ω split into sub-arcs, exactly ordered, with their containment and placement, in six named phases (curves, incidences, order, vertices, split, placement; one file each); the order around each vertex, and its invariants ([`arrangement::check`], with `Partition::check`) | — |
//! | [`coverage::frame`] | the local frame the model is evaluated in (origin: Ω's first vertex), densities and drawings in user coordinates | — |
//! | [`coverage::partition`] | cells W_i, common regions W_c^l, neutral region O, areas by Green's theorem about each region's own point, H | eqs. (14)–(18) |
//! | [`coverage::hidden`] (used by [`coverage::partition`]) | the regions hidden by strictly better ones, left out of the partition's arrangement on crowded swarms (`PartitionMethod::{Visible, Auto}`; proofs/partition.md §7a) | eqs. (14)–(16) |
//! | [`coverage::visible`] | the control step (H, cell areas and masses, gradient) read off the visible boundary that [`coverage::hidden`]'s stacking pass records, without an arrangement; `simulate`'s step on crowded swarms (proofs/partition.md §7b) | eqs. (17)–(22) |
//! | [`coverage::loops`] | the regions' boundary loops, their orientation from exact predicates, the pieces of each cell | — |
//! | [`coverage::integrals`] | closed-form arc integrals; density integrals along arcs and edges of Ω | — |
//! | [`coverage::quadrature`] | Gauss–Kronrod quadrature that resolves every Gaussian bump, tolerance relative to the density's scale (proofs/quadrature.md) | — |
//! | [`coverage::gradient`](mod@coverage::gradient) | ∂H/∂X_i, one-sided at ties of quality, at identical footprints and where r equals a minor semi-axis | eqs. (18)–(22), corrected in proofs/gradient.md |
//! | [`coverage::gradient_paper`] | the gradient as the paper prints it (`"law": "paper"`): arcs bordering others' common regions dropped, the strict cell's area term, ∂(a − r)/∂z = (a − r)/z | eqs. (18)–(27) as printed |
//! | [`coverage::check`] | finite differences of the exact H with Richardson extrapolation, aware of contact events within the stencil | — |
//! | [`coverage::local`] | each agent's own computation from its neighbours N_i, shared per connected component of the neighbour graph | eq. (17), remarks |
//! | [`coverage::baseline`] | the reference code's method: polygons and polygon clipping | — |
//! | [`sim`] | the simulator: the projected flow Ẋ = Π(K·∇H) integrated adaptively (Runge–Kutta–Chebyshev, events located, H safeguarded), or fixed or monotone explicit steps; `sim::certified` classifies every accepted step by certified enclosures (`--certify`) | eqs. (7)–(11), (18)–(22) |
//! | [`plot`], [`plot::partition`], [`plot::arcs`], [`plot::chart`] | deterministic SVG: the partition drawn exactly, ground tracks, H(t); the regions' boundaries as exact arc records for other back ends (the Python bindings in `python/`) | Figs. 2–5 |
//! | [`io`], [`io::output`] | scenario and ellipse-list files, a run's files, outputs written all or nothing | — |
//! | `cli` (feature `cli`, on by default; not public API) | the `ptzcov` command line: `eval`, `arrangement`, `check-gradient`, `simulate`, `reproduce`, `compare-models`, `bench` | — |
//! | [`certify`] | certified enclosures `[lo, hi]` of the exact H, areas and gradient (φ constant), in interval arithmetic generic over [`certify::Arith`] (binary64 balls and intervals, `rug` rationals); certified step comparisons and ascent directions (proofs/enclosures.md) | eqs. (12)–(22) |
//! | `benchmark` (feature `cli`), `workload` (not public API) | quick timings, the plain kernel against the certified one, the degenerate fixtures' reader; the seeded benchmark workloads | — |
//!
//! ## Using the library
//!
//! The types a user needs are re-exported here: load a [`Scenario`], build the [`Partition`] of
//! its [`Swarm`] with a [`Kernel`] (any [`ConicKernel`]; [`FloatKernel`] shows what exactness
//! buys), read H ([`Partition::objective`]) and [`gradient()`], or [`simulate`] a run. `examples/`
//! has one program per use (`cargo run --example NAME`); ARCHITECTURE.md explains the layers.
//!
//! ```
//! use ptzcov::{ConicKernel, Kernel, Partition};
//! let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_II.json");
//! let scenario = ptzcov::io::load_scenario(&path).unwrap();
//! let kernel = Kernel::new();
//! let p = Partition::new(&scenario.swarm, &kernel);
//! assert!(p.objective() > 0.0);
//! assert_eq!(p.check(&kernel), Ok(()));
//! let g = ptzcov::gradient(&p, &scenario.swarm);
//! assert_eq!(g.len(), scenario.swarm.agents.len());
//! assert!(kernel.counters().filter(ptzcov::kernel::Predicate::Pair) > 0);
//! ```
//!
//! ## Equation numbers
//!
//! Doc comments cite equations as the project's issues do: footprint (2)–(6), kinematics
//! (7)–(11), guaranteed region (9), quality (12)–(13), partition (14)–(16), objective (17),
//! neighbours (the remark after 17), control law (18)–(22). A straight count of the LaTeX source numbers them
//! differently (e.g. the guaranteed region is `eq:gsensing`, the 13th equation; the control law
//! `eq:control_q` … `eq:control_delta`, the 23rd to 27th); where it matters, the LaTeX label is
//! named.
//!
//! The mathematics the code relies on is in `proofs/` (one file per topic, each naming its
//! tests). Library code returns `Result` and never panics on user input.
#![deny(missing_docs)]

pub mod arrangement;
#[cfg(feature = "cli")]
#[doc(hidden)]
pub mod benchmark;
pub mod certify;
#[cfg(feature = "cli")]
#[doc(hidden)]
pub mod cli;
pub mod coverage;
pub mod io;
pub mod kernel;
pub mod plot;
pub mod scenario;
pub mod sim;
#[doc(hidden)]
pub mod workload;

pub use arrangement::Arrangement;
pub use coverage::{
    AgentGradient, AgentLimits, AgentState, CameraMode, Density, Partition, Region, Swarm, gradient,
};
pub use kernel::{ConicKernel, Ellipse, FloatKernel, Kernel};
pub use scenario::{Scenario, ScenarioError};
pub use sim::{Run, Settings, simulate};
