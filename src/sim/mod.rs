//! Batches of simulations on top of [`crate::simulate`]: gust loads, Monte Carlo and the
//! turbulence loads of a scenario.

pub mod gust_loads;
pub mod monte_carlo;
pub mod turbulence;

/// The scenario flown without its control loop (as `--open-loop` flies it), for a comparison of
/// loads with the loop closed and open; an error naming `scenario` when it has no closed loop.
pub(crate) fn open_loop_of(
    sc: &crate::scenario::Scenario,
) -> Result<crate::scenario::Scenario, crate::error::Error> {
    if sc.plant.control.is_none() {
        return Err(crate::error::Error::NotFound {
            parameter: "scenario",
            what: format!(
                "{}: no closed control loop to alleviate the loads ([[control.surface]] and [control.law], the loop closed)",
                sc.source.display()
            ),
        });
    }
    let mut open = sc.clone();
    open.plant.open_loop();
    Ok(open)
}
