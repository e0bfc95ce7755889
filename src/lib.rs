//! flexfly: time-domain flight simulation of flexible aircraft (the paper aircraft of Weisshaar
//! & Zeiler 1983 and models from files).
//!
//! Data flows one way, each layer using only the ones below it (no module imports upward):
//! - foundations: [`units`], [`error`], [`io`] (atomic output files, number format),
//!   [`linalg`] (faer eigendecompositions), [`aero`], [`atmosphere`], [`shard`] (batch slicing),
//!   [`observe`] (the observer trait every run feeds, its CSV sink and sensor noise),
//!   [`cancel`] (the flag a caller raises to stop a long run);
//! - models: [`model`] (the [`model::Aeroelastic`] trait, the paper aircraft, model files, their
//!   first-order assembly [`model::assembly`]) and the paper's fixed-size [`statespace`];
//!   [`inputs`] (gusts and turbulence);
//! - numerics: [`eigen`] (paper roots), [`stability`] (the verdict, the quartic oracle),
//!   [`analysis`] (every model), [`integrate`] (the only user of `ode_solvers`), [`sysid`]
//!   (ERA) under [`detect`] (growth);
//! - [`scenario`]: a checked scenario file, which builds its model;
//! - runs: [`simulate`] and [`sim`] (time histories, gust loads, Monte Carlo), [`sweep`] (the
//!   one stability analysis of a scenario, and over parameters), [`ident`] (identification,
//!   flight tests, validation), [`design`] (LQR laws for a scenario's surfaces);
//! - outputs: [`report`] (tables, JSON, CSV), [`plot`] (PNG/SVG, the only user of `plotters`),
//!   [`viz`] (the only user of `rerun`).
//!
//! `docs/ARCHITECTURE.md` draws the same flow and says where new code goes.

pub mod aero;
pub mod analysis;
pub mod atmosphere;
pub mod cancel;
pub mod design;
pub mod detect;
pub mod eigen;
pub mod error;
pub mod ident;
pub mod inputs;
pub mod integrate;
pub mod io;
pub mod linalg;
pub mod model;
pub mod observe;
pub mod plot;
pub mod report;
pub mod scenario;
pub mod shard;
pub mod sim;
pub mod simulate;
pub mod stability;
pub mod statespace;
pub mod sweep;
pub mod sysid;
pub mod units;
pub mod viz;

pub use error::{Error, NumericError, ScenarioError};
