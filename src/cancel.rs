//! Stopping a long computation from outside it: a flag the caller raises (from another thread,
//! e.g. a front end's Ctrl-C watcher) and the computation polls between pieces of its work
//! (a simulation's output chunks, a Monte Carlo set's seeds, a sweep's points), ending with
//! [`Error::Cancelled`]. Polling is one relaxed atomic load.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::error::{Error, NumericError};
use crate::observe::Observer;

/// A cancellation flag, shared by reference (`&Cancel` is `Send`); [`Cancel::new`] is not
/// raised. A raised flag stays raised.
#[derive(Debug, Default)]
pub struct Cancel(AtomicBool);

impl Cancel {
    /// A flag not raised.
    pub const fn new() -> Self {
        Cancel(AtomicBool::new(false))
    }

    /// Asks the computations polling this flag to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// [`Error::Cancelled`] once the flag is raised.
    pub fn check(&self) -> Result<(), Error> {
        // NumericError::Cancelled converts to Error::Cancelled.
        Ok(self.check_numeric()?)
    }

    /// [`NumericError::Cancelled`] once the flag is raised: the check of an analysis whose
    /// errors are numeric.
    pub fn check_numeric(&self) -> Result<(), NumericError> {
        if self.is_cancelled() {
            Err(NumericError::Cancelled)
        } else {
            Ok(())
        }
    }
}

/// A run's observer that stops it at the next output chunk once the flag is raised.
impl Observer for &Cancel {
    fn chunk(&mut self, _t_s: &[f64], _values: &[f64], _channels: usize) -> Result<(), Error> {
        self.check()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_raised_flag_stops_an_observed_run_chunk() {
        let c = Cancel::new();
        let mut obs = &c;
        assert!(obs.chunk(&[0.0], &[1.0], 1).is_ok());
        c.cancel();
        assert!(matches!(
            obs.chunk(&[0.0], &[1.0], 1),
            Err(Error::Cancelled)
        ));
        assert!(c.is_cancelled() && c.check().is_err());
    }
}
