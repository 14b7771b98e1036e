//! # ptzcov
//!
//! Exact geometry and certified arithmetic for the coverage control law of Bousias,
//! Papatheodorou, Tzes and Tzes, *Distributed surveillance by a swarm of UAVs operating under
//! positional uncertainty*.
//!
//! ## The pipeline
//! scenario → model → kernel → arrangement → partition → H and gradient → simulator → outputs.
//!
//! | module | what it computes | paper |
//! |---|---|---|
//! | [`scenario`] | scenario files (JSON/TOML), validation with one message per problem | — |
//! | [`coverage`] | the model: camera footprint, guaranteed ellipse, quality, density, Ω | eqs. (2)–(9), (12)–(13) |
//! | [`kernel`] | exact conic predicates and constructions | — |
//! | [`arrangement`] | sub-arcs of all guaranteed ellipses and ∂Ω, exactly ordered and classified | — |
//! | [`coverage::partition`] | cells, common regions, neutral region, areas, H | eqs. (14)–(18) |
//! | [`coverage::gradient`](mod@coverage::gradient), [`coverage::check`], [`coverage::local`] | ∂H/∂X_i with one-sided derivatives at ties, its finite-difference check, each agent's own computation and neighbours | eqs. (18)–(22) |
//! | [`sim`] | the simulator: u = K·∇H with the constraints kept, fixed or monotone steps | eqs. (7)–(11), (18)–(22) |
//! | [`plot`] | deterministic SVG drawings: Ω, guaranteed ellipses, ground positions | section V |
//! | [`plot::partition`] | the partition drawn exactly: cells and common regions as elliptic-arc paths, ground tracks | eqs. (14)–(16), Figs. 2, 4 |
//! | [`plot::chart`] | line charts: H(t) of PTZ against downward-facing cameras | Figs. 3, 5 |
//! | [`io`] | reading scenario files by extension and ellipse lists, a run's trajectory and H(t) files, atomic writes | — |
//! | [`cli`] | the `ptzcov` command line (`eval`, `arrangement`, `check-gradient`, `simulate`, `reproduce`) | — |
//!
//! Library code returns `Result` and never panics on user input.
#![deny(missing_docs)]

pub mod arrangement;
pub mod benchmark;
pub mod cli;
pub mod coverage;
pub mod io;
pub mod kernel;
pub mod plot;
pub mod scenario;
pub mod sim;
pub mod workload;
