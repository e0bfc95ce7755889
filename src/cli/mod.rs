//! The commands: one module each, every one flags (`Args`) -> a checked request -> library
//! calls -> output; [`common`] holds what they share.

pub mod common;

pub mod compare;
pub mod flight_test;
pub mod gust_loads;
pub mod identify;
pub mod locus;
pub mod modes;
pub mod stability;
pub mod validate;
