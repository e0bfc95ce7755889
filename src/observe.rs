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
/// Each channel draws from its own stream, keyed by the channel's name: its noise is the same
/// whichever other channels the model has.
pub struct Noisy<'a, 'b> {
    inner: Tee<'a, 'b>,
    sigma: Vec<f64>,
    rngs: Vec<rand_chacha::ChaCha8Rng>,
    buf: Vec<f64>,
}

/// A stable 64-bit key of a channel name (FNV-1a), the stream of its noise.
fn stream_key(name: &str) -> u64 {
    name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

impl<'a, 'b> Noisy<'a, 'b> {
    /// `sigma` per channel [channel unit] (usually [`Rms::scaled`] of a first, silent run) and
    /// the channels' `names` (one per sigma), `seed` the generator's seed.
    pub fn new(
        sigma: Vec<f64>,
        names: &[&str],
        seed: u64,
        inner: &'a mut [&'b mut dyn Observer],
    ) -> Self {
        use rand::SeedableRng;
        let rngs = names
            .iter()
            .map(|n| {
                let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
                r.set_stream(stream_key(n));
                r
            })
            .collect();
        Noisy {
            inner: Tee(inner),
            sigma,
            rngs,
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
            let c = i % channels.max(1);
            let sd = self.sigma.get(c).copied().unwrap_or(0.0);
            if sd > 0.0
                && let Some(rng) = self.rngs.get_mut(c)
            {
                let z: f64 = rand_distr::StandardNormal.sample(rng);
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

#[cfg(test)]
mod tests {
    use super::*;

    struct Keep(Vec<f64>);
    impl Observer for Keep {
        fn chunk(&mut self, _t: &[f64], values: &[f64], _channels: usize) -> Result<(), Error> {
            self.0.extend_from_slice(values);
            Ok(())
        }
    }

    /// A channel's noise was drawn from one stream shared by all channels, so adding an output
    /// to a model (the paper aircraft's angle of attack and root loads) changed the noise on
    /// pitch: now each channel has its own stream, keyed by its name.
    #[test]
    fn regress_noise_on_a_channel_does_not_depend_on_the_other_channels() {
        let t = [0.0, 0.1, 0.2];
        let noisy = |names: &[&str], sigma: Vec<f64>| {
            let mut keep = Keep(Vec::new());
            let mut inner: [&mut dyn Observer; 1] = [&mut keep];
            let mut n = Noisy::new(sigma, names, 7, &mut inner);
            let zeros = vec![0.0; t.len() * names.len()];
            n.chunk(&t, &zeros, names.len()).unwrap();
            drop(n);
            keep.0
        };
        let alone = noisy(&["pitch"], vec![1.0]);
        let among = noisy(&["plunge", "pitch", "gust"], vec![2.0, 1.0, 0.0]);
        let pitch: Vec<f64> = among.chunks(3).map(|r| r[1]).collect();
        assert_eq!(alone, pitch);
        assert!(among.chunks(3).all(|r| r[2] == 0.0 && r[0] != 0.0));
        assert!(alone.iter().all(|v| *v != 0.0));
    }
}
