//! Batches of simulations on top of [`crate::simulate`]: gust loads, Monte Carlo and the
//! turbulence loads of a scenario.

pub mod gust_loads;
pub mod monte_carlo;
pub mod turbulence;
