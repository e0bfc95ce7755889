//! Eigen analysis of any model: roots and mode shapes, tracking over speed by continuity,
//! flutter and divergence crossings ([`general`]).

pub mod charpoly;
pub mod compare;
pub mod general;
pub mod margins;
pub mod pk;
pub mod riccati;
pub mod turbulence;
