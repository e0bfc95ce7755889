//! Identification from time histories (ERA in [`crate::sysid`]), flight tests, and time-domain
//! validation of eigenvalues.

pub mod data;
pub mod flight_test;
pub mod modal;
pub mod validate;
