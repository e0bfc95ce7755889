//! Identification from time histories: ERA, growth detection, time-domain validation of eigenvalues.

pub mod data;
pub mod detect;
pub mod flight_test;
pub mod general;
pub mod modal;
pub mod sysid;
pub mod validate;
