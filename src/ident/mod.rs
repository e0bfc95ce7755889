//! Identification from time histories: ERA, growth detection, time-domain validation of eigenvalues.

pub mod detect;
pub mod general;
pub mod sysid;
pub mod validate;
