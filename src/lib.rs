//! flexfly: time-domain flight simulation of a flexible forward-swept-wing aircraft.
//!
//! Data flows one way: [`scenario`] -> [`model`] (M, B, K) -> [`statespace`] ->
//! {[`eigen`], [`stability`] ([`sweep`] over parameters) | [`integrate`] with [`inputs`] -> [`detect`]}
//! -> outputs: [`report`] (tables, JSON, CSV), [`viz`] (Rerun), [`plot`] (PNG/SVG figures).

pub mod aero;
pub mod analysis;
pub mod atmosphere;
pub mod detect;
pub mod eigen;
pub mod error;
pub mod ident;
pub mod inputs;
pub mod integrate;
pub mod io;
pub mod linalg;
pub mod model;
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
