//! Batches of simulations on top of [`crate::simulate`]: gust loads and Monte Carlo.

pub mod gust_loads;
pub mod monte_carlo;
