//! The one observer trait of a time-domain run (any model), its tee, the CSV sink and sensor
//! noise: what every run feeds and every streaming output implements.

use std::path::Path;

use nalgebra::DVector;

use crate::error::Error;

/// Receives a run's output rows chunk by chunk, its events and (when asked) its state.
///
/// A chunk is `t_s.len()` rows of `channels` values each, row-major in `values`: row k is
/// `values[k * channels..(k + 1) * channels]`, in the run's channel order. Calls come only at
/// accepted integration steps, in time order; every [`state`](Self::state) of a row comes
/// before the [`chunk`](Self::chunk) that carries the row, and the events of a chunk after it.
pub trait Observer {
    fn chunk(&mut self, t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error>;
    /// A text event at time t [s] (growth confirmed, amplitude limit, ...).
    fn event(&mut self, _t_s: f64, _warn: bool, _message: &str) -> Result<(), Error> {
        Ok(())
    }
    /// The full state at each output sample, in the model's own coordinates (the paper
    /// aircraft: nondimensional [w/l, h/l, theta, w'/l, h'/l, theta']); ignored by default.
    fn state(&mut self, _t_s: f64, _x: &DVector<f64>) -> Result<(), Error> {
        Ok(())
    }
    /// Whether [`Self::state`] is wanted: the state is formed (x = T z in modal coordinates)
    /// only then.
    fn wants_state(&self) -> bool {
        false
    }
}

/// Several observers as one: every call goes to each in turn; the first error stops it.
pub struct Tee<'a, 'b>(pub &'a mut [&'b mut dyn Observer]);

impl Observer for Tee<'_, '_> {
    fn chunk(&mut self, t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
        self.0
            .iter_mut()
            .try_for_each(|o| o.chunk(t_s, values, channels))
    }
    fn event(&mut self, t_s: f64, warn: bool, message: &str) -> Result<(), Error> {
        self.0
            .iter_mut()
            .try_for_each(|o| o.event(t_s, warn, message))
    }
    fn state(&mut self, t_s: f64, x: &DVector<f64>) -> Result<(), Error> {
        self.0.iter_mut().try_for_each(|o| o.state(t_s, x))
    }
    fn wants_state(&self) -> bool {
        self.0.iter().any(|o| o.wants_state())
    }
}

/// CSV of `t_s` and chosen channels, written beside the target and moved into place by
/// [`finish`](Self::finish), so an existing file is never left half-written. Numbers use the
/// shortest round-trip form ([`crate::io::fmt_f64`]: parsing one back gives the same f64).
pub struct CsvWriter {
    out: crate::io::AtomicCsv,
    /// Channel indices of the columns after t_s.
    columns: Vec<usize>,
}

impl CsvWriter {
    /// A CSV at `path` (`-`: stdout) whose columns are `t_s` and, for each `(index, name)` of
    /// `columns`, the channel at that index under that column name.
    pub fn create(path: &Path, columns: &[(usize, String)]) -> Result<Self, Error> {
        let header: Vec<String> = std::iter::once("t_s".to_string())
            .chain(columns.iter().map(|(_, name)| name.clone()))
            .collect();
        Ok(CsvWriter {
            out: crate::io::AtomicCsv::create(path, &header)?,
            columns: columns.iter().map(|(i, _)| *i).collect(),
        })
    }

    /// Flushes and moves the file into place.
    pub fn finish(self) -> Result<(), Error> {
        self.out.finish()
    }
}

impl Observer for CsvWriter {
    fn chunk(&mut self, t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
        let mut fmt = zmij::Buffer::new();
        let mut line = Vec::with_capacity(32 * (self.columns.len() + 1));
        for (t, row) in t_s.iter().zip(values.chunks_exact(channels.max(1))) {
            line.clear();
            line.extend_from_slice(crate::io::fmt_f64(&mut fmt, *t).as_bytes());
            for &i in &self.columns {
                line.push(b',');
                line.extend_from_slice(crate::io::fmt_f64(&mut fmt, row[i]).as_bytes());
            }
            line.push(b'\n');
            self.out.write_line(&line)?;
        }
        Ok(())
    }
}

/// Sums of squares per channel over a run: the RMS that sets the sensor noise of [`Noisy`].
#[derive(Debug, Clone, Default)]
pub struct Rms {
    sums: Vec<f64>,
    rows: usize,
}

impl Rms {
    /// `noise` times each channel's RMS [channel unit]; zeros before any row.
    pub fn scaled(&self, noise: f64) -> Vec<f64> {
        let n = self.rows.max(1) as f64;
        self.sums.iter().map(|a| noise * (a / n).sqrt()).collect()
    }
}

impl Observer for Rms {
    fn chunk(&mut self, _t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
        if self.sums.len() != channels {
            self.sums = vec![0.0; channels];
        }
        for row in values.chunks_exact(channels.max(1)) {
            for (a, v) in self.sums.iter_mut().zip(row) {
                *a += v * v;
            }
            self.rows += 1;
        }
        Ok(())
    }
}

/// Sensor noise on what the inner observers see (`[measurement] noise`): Gaussian with the
/// standard deviation `sigma[i]` on channel i (0: clean), seeded, the same noisy rows for every
/// observer. Events and the state pass clean; the dynamics and the detection never see noise.
/// Draws go row by row, channel by channel, one per noisy value.
pub struct Noisy<'a, 'b> {
    inner: Tee<'a, 'b>,
    sigma: Vec<f64>,
    rng: rand_chacha::ChaCha8Rng,
    buf: Vec<f64>,
}

impl<'a, 'b> Noisy<'a, 'b> {
    /// `sigma` per channel [channel unit] (usually [`Rms::scaled`] of a first, silent run),
    /// `seed` the generator's seed.
    pub fn new(sigma: Vec<f64>, seed: u64, inner: &'a mut [&'b mut dyn Observer]) -> Self {
        use rand::SeedableRng;
        Noisy {
            inner: Tee(inner),
            sigma,
            rng: rand_chacha::ChaCha8Rng::seed_from_u64(seed),
            buf: Vec::new(),
        }
    }
}

impl Observer for Noisy<'_, '_> {
    fn chunk(&mut self, t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
        use rand_distr::Distribution;
        self.buf.clear();
        self.buf.extend_from_slice(values);
        for (i, v) in self.buf.iter_mut().enumerate() {
            let sd = self.sigma.get(i % channels.max(1)).copied().unwrap_or(0.0);
            if sd > 0.0 {
                let z: f64 = rand_distr::StandardNormal.sample(&mut self.rng);
                *v += sd * z;
            }
        }
        self.inner.chunk(t_s, &self.buf, channels)
    }
    fn event(&mut self, t_s: f64, warn: bool, message: &str) -> Result<(), Error> {
        self.inner.event(t_s, warn, message)
    }
    fn state(&mut self, t_s: f64, x: &DVector<f64>) -> Result<(), Error> {
        self.inner.state(t_s, x)
    }
    fn wants_state(&self) -> bool {
        self.inner.wants_state()
    }
}
