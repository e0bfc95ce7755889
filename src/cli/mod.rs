//! The commands: one module each, every one flags (`Args`) -> a checked request -> library
//! calls -> output; [`common`] holds what they share.

pub mod common;

pub mod compare;
pub mod completions;
pub mod design;
pub mod exit;
pub mod export_model;
pub mod flight_test;
pub mod gust_loads;
pub mod identify;
pub mod locus;
pub mod man;
pub mod margins;
pub mod merge;
pub mod modes;
pub mod simulate;
pub mod stability;
pub mod sweep;
pub mod turbulence;
pub mod validate;
