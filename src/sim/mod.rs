//! Simulation of any model: the general time integration loop ([`general`]), gust loads and
//! Monte Carlo batches.

pub mod general;
pub mod gust_loads;
pub mod monte_carlo;
