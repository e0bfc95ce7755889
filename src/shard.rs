//! Slicing a batch (sweep points, Monte Carlo seeds, gust gradients) into the K-th of N
//! deterministic shards, the same way for every batch, so runs can spread over a scheduler.

use crate::error::Error;

/// The K-th (1-based) of N contiguous, deterministic slices of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Parses `K/N` with 1 <= K <= N.
    pub fn parse(text: &str) -> Result<Shard, Error> {
        let bad = || Error::InvalidParameter {
            parameter: "shard",
            expected: "K/N with 1 <= K <= N".into(),
            found: format!("`{text}`"),
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if k == 0 || n == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { index: k, count: n })
    }

    /// Point indices of this shard among `total`: [floor((K-1) T / N), floor(K T / N)).
    pub fn range(&self, total: usize) -> std::ops::Range<usize> {
        let at = |k: usize| ((k as u128 * total as u128) / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }
}
