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
//! | [`plot`] | deterministic SVG drawings: Ω, guaranteed ellipses, ground positions | section V |
//! | [`plot::partition`] | the partition drawn exactly: cells and common regions as elliptic-arc paths | eqs. (14)–(16) |
//! | [`io`] | reading scenario files by extension and ellipse lists, atomic writes | — |
//! | [`cli`] | the `ptzcov` command line (`eval`, `arrangement`) | — |
//!
//! Library code returns `Result` and never panics on user input.
#![deny(missing_docs)]

pub mod arrangement;
pub mod cli;
pub mod coverage;
pub mod io;
pub mod kernel;
pub mod plot;
pub mod scenario;
pub mod sim;
pub mod workload;
