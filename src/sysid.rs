//! Modal identification from sampled free responses: the Eigensystem Realization Algorithm.
//!
//! For a free response y_k = C A_d^k x0 of several outputs, the block Hankel matrices
//! H0[i,j] = y_{i+j} and H1[i,j] = y_{i+j+1} give, from the rank-n SVD H0 = U S V^T,
//! A_d = S^-1/2 U^T H1 V S^-1/2; its eigenvalues z map to s = ln(z) / dt.

use nalgebra::{Complex, DMatrix, DVector};

use crate::eigen::C64;
use crate::error::NumericError;

/// Identified continuous-time poles with their singular values (for diagnostics).
#[derive(Debug, Clone)]
pub struct Identified {
    pub poles: Vec<C64>,
    /// Peak contribution of each pole to the (scaled) outputs over the window, from a least-
    /// squares fit y_k = sum_i c_i z_i^k: spurious poles fitted to round-off come out tiny.
    pub amplitudes: Vec<f64>,
    pub singular_values: Vec<f64>,
    /// Sample interval used [s].
    pub dt: f64,
}

/// ERA on `outputs[k][channel]`, sampled every `dt` [s], for a model of order `order`.
/// Channels are scaled to unit RMS first, so no output dominates by its units.
pub fn era(outputs: &[Vec<f64>], dt: f64, order: usize) -> Result<Identified, NumericError> {
    era_shaped(outputs, dt, order, None)
}

/// ERA with `block_rows` block rows in the Hankel matrix (None: square-ish, the most robust to
/// noise). A short, wide Hankel (a few block rows, r p >= 3 order) costs O(r^2 p^2 n) instead
/// of O(n^3) and is exact for noise-free data; the growth monitor uses it on every window.
pub fn era_shaped(
    outputs: &[Vec<f64>],
    dt: f64,
    order: usize,
    block_rows: Option<usize>,
) -> Result<Identified, NumericError> {
    let n = outputs.len();
    let p = outputs.first().map_or(0, |v| v.len());
    if p == 0 || n < 2 * order + 4 {
        return Err(NumericError::Other(format!(
            "ERA needs at least {} samples, got {n}",
            2 * order + 4
        )));
    }
    let scale = channel_scales(outputs);
    // Rows r (block), columns c with r + c = n - 1 (H1 needs one more sample); square-ish in
    // the number of scalar rows and columns.
    let c = match block_rows {
        Some(r) => n - 1 - r.clamp(1, n - 2),
        None => ((n - 1) * p / (p + 1)).max(order + 1).min(n - 2),
    };
    let r = (n - 1 - c).max(1);
    if r * p < order || c < order {
        return Err(NumericError::Other(format!(
            "ERA: window too short for order {order}"
        )));
    }
    let h = |shift: usize| {
        DMatrix::from_fn(r * p, c, |i, j| {
            let (blk, ch) = (i / p, i % p);
            outputs[blk + j + shift][ch] * scale[ch]
        })
    };
    let (ad, sv, _) = balanced(h(0), &h(1), order, 0)?;
    let z = ad.complex_eigenvalues();
    let amplitudes = modal_amplitudes(outputs, &scale, &z.iter().copied().collect::<Vec<_>>());
    let poles = z.iter().map(|z| continuous(*z, dt)).collect();
    Ok(Identified {
        poles,
        amplitudes,
        singular_values: sv,
        dt,
    })
}

/// The balanced realization A_d = S^-1/2 U^T H1 V S^-1/2 from the SVD of H0, of order at most
/// `order` and the numerical rank of H0 (singular values above 1e-13 of the largest), with the
/// singular values in decreasing order.
/// Also the first `c_rows` rows of the observability matrix U S^1/2: the output matrix C.
/// The balanced realization's pieces: observability factor U S^1/2, singular values, and the
/// output matrix C.
type Balanced = (DMatrix<f64>, Vec<f64>, DMatrix<f64>);

fn balanced(
    h0: DMatrix<f64>,
    h1: &DMatrix<f64>,
    order: usize,
    c_rows: usize,
) -> Result<Balanced, NumericError> {
    let (rows, cols) = h0.shape();
    let failed = || NumericError::Other("ERA: the SVD of the Hankel matrix failed".into());
    let svd = crate::linalg::svd(h0).ok_or_else(failed)?;
    let (u, vt) = (svd.u.ok_or_else(failed)?, svd.v_t.ok_or_else(failed)?);
    // Sort singular values descending (nalgebra does not guarantee order).
    let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    idx.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let sv: Vec<f64> = idx.iter().map(|&i| svd.singular_values[i]).collect();
    let order = order.min(sv.iter().filter(|&&s| s > sv[0] * 1e-13).count());
    if order == 0 {
        return Err(NumericError::Other("ERA: zero response".into()));
    }
    let un = DMatrix::from_fn(rows, order, |i, j| u[(i, idx[j])]);
    let vn = DMatrix::from_fn(cols, order, |i, j| vt[(idx[j], i)]);
    let s_inv_sqrt = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        order,
        sv[..order].iter().map(|s| 1.0 / s.sqrt()),
    ));
    let c = DMatrix::from_fn(c_rows.min(rows), order, |i, j| un[(i, j)] * sv[j].sqrt());
    Ok((&s_inv_sqrt * un.transpose() * h1 * &vn * &s_inv_sqrt, sv, c))
}

/// s = ln(z) / dt, a real pole kept exactly real.
fn continuous(z: Complex<f64>, dt: f64) -> C64 {
    let s = z.ln() / dt;
    if s.im.abs() < 1e-9 {
        C64::new(s.re, 0.0)
    } else {
        s
    }
}

/// Poles of a multi-reference realization from matrix Markov parameters `blocks[k]` (p x m,
/// the k-th sample of m free responses of p channels, e.g. NExT's correlation functions
/// R(tau_k) with m reference channels): H0 = [blocks[a + b]], H1 = [blocks[a + b + 1]] with
/// `block_rows` block rows, rows and columns scaled by each channel's RMS. Unlike stacking
/// the m responses as p m channels of one, every reference is a column block of one Hankel
/// matrix of rank n, which is what ERA assumes.
///
/// One SVD serves every order in `orders` (a realization of order n truncates it to its n
/// largest singular values): the poles per order, in the order given, and on demand a pole's
/// mode shape ([`BlockRealization::shape`]).
pub fn era_blocks(
    blocks: &[DMatrix<f64>],
    dt: f64,
    orders: &[usize],
    block_rows: usize,
) -> Result<BlockRealization, NumericError> {
    let order = orders.iter().copied().max().unwrap_or(0);
    let n = blocks.len();
    let (p, m) = blocks.first().map_or((0, 0), |b| b.shape());
    if p == 0 || m == 0 || n < 4 {
        return Err(NumericError::Other(format!(
            "ERA: {n} correlation lags are too few"
        )));
    }
    let br = block_rows.clamp(1, n - 2);
    let bc = n - 1 - br;
    if br * p < order || bc * m < order {
        return Err(NumericError::Other(format!(
            "ERA: window too short for order {order}"
        )));
    }
    let rms = |k: usize, rows: bool| {
        let len = if rows { p } else { m };
        (0..len)
            .map(|i| {
                let s: f64 = blocks
                    .iter()
                    .map(|b| {
                        (0..if rows { m } else { p })
                            .map(|j| if rows { b[(i, j)] } else { b[(j, i)] })
                            .map(|v| v * v)
                            .sum::<f64>()
                    })
                    .sum();
                let r = (s / (n * k) as f64).sqrt();
                if r > 0.0 { 1.0 / r } else { 0.0 }
            })
            .collect::<Vec<f64>>()
    };
    let (sr, sc) = (rms(m, true), rms(p, false));
    let h = |shift: usize| {
        DMatrix::from_fn(br * p, bc * m, |i, j| {
            blocks[i / p + j / m + shift][(i % p, j % m)] * sr[i % p] * sc[j % m]
        })
    };
    let (full, _, c) = balanced(h(0), &h(1), order, p)?;
    let top = full.nrows();
    let sizes: Vec<usize> = orders.iter().map(|&o| o.min(top)).collect();
    let poles = sizes
        .iter()
        .map(|&o| {
            full.view((0, 0), (o, o))
                .clone_owned()
                .complex_eigenvalues()
                .iter()
                .map(|z| continuous(*z, dt))
                .collect()
        })
        .collect();
    Ok(BlockRealization {
        poles,
        sizes,
        a: full,
        c,
        row_scale: sr,
        dt,
    })
}

/// [`era_blocks`]' realization: every order's poles, and the balanced A and C they truncate.
pub struct BlockRealization {
    /// s per order [1/s], in the order given.
    pub poles: Vec<Vec<C64>>,
    /// Each order's state dimension (the order, at most the rank).
    sizes: Vec<usize>,
    a: DMatrix<f64>,
    c: DMatrix<f64>,
    /// 1 / RMS of each response channel (the Hankel rows' scaling, undone in shapes).
    row_scale: Vec<f64>,
    dt: f64,
}

impl BlockRealization {
    /// The mode shape of pole `s` of the `order_index`-th order over the p response channels,
    /// C psi (psi the eigenvector of that order's A for e^{s dt}), in the channels' own units;
    /// zeros if the eigenvector does not converge.
    pub fn shape(&self, order_index: usize, s: C64) -> Vec<C64> {
        let o = self.sizes[order_index];
        let p = self.c.nrows();
        let a = self.a.view((0, 0), (o, o)).clone_owned();
        eigenvector(&a, (s * self.dt).exp()).map_or_else(
            || vec![C64::new(0.0, 0.0); p],
            |psi| {
                (0..p)
                    .map(|i| {
                        (0..o).map(|j| psi[j] * self.c[(i, j)]).sum::<C64>()
                            / if self.row_scale[i] > 0.0 {
                                self.row_scale[i]
                            } else {
                                1.0
                            }
                    })
                    .collect()
            },
        )
    }
}

/// Relative modal amplitudes of the poles `z` (discrete, e^{s dt}) in a free response.
pub fn amplitudes(outputs: &[Vec<f64>], z: &[C64]) -> Vec<f64> {
    modal_amplitudes(outputs, &channel_scales(outputs), z)
}

/// 1 / RMS of each channel (0 for a channel that is all zero).
fn channel_scales(outputs: &[Vec<f64>]) -> Vec<f64> {
    let n = outputs.len().max(1);
    let p = outputs.first().map_or(0, |v| v.len());
    let mut scale = vec![0.0; p];
    for y in outputs {
        for (s, v) in scale.iter_mut().zip(y) {
            *s += v * v;
        }
    }
    scale
        .iter()
        .map(|s| {
            let r = (s / n as f64).sqrt();
            if r > 0.0 { 1.0 / r } else { 0.0 }
        })
        .collect()
}

/// Least-squares amplitudes of discrete poles z_i in the scaled outputs.
fn modal_amplitudes(outputs: &[Vec<f64>], scale: &[f64], z: &[C64]) -> Vec<f64> {
    let (n, p, m) = (outputs.len(), scale.len(), z.len());
    if n == 0 || p == 0 || m == 0 {
        return vec![f64::NAN; m];
    }
    let v = DMatrix::from_fn(n, m, |k, i| z[i].powu(k as u32));
    let y = DMatrix::from_fn(n, p, |k, c| C64::new(outputs[k][c] * scale[c], 0.0));
    let Some(c) = crate::linalg::least_squares(v, y) else {
        return vec![f64::NAN; m];
    };
    (0..m)
        .map(|i| {
            let coef = c.row(i).iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
            coef * z[i].norm().powi(n as i32 - 1).max(1.0)
        })
        .collect()
}

/// The right eigenvector of the motion block of `a` for the root `lambda`, by two steps of
/// inverse iteration with a shift of 1e-10 |lambda| (unit 2-norm).
pub fn eigenvector(a: &DMatrix<f64>, lambda: C64) -> Option<DVector<C64>> {
    let n = a.nrows();
    let shift = lambda + C64::new(1e-10, 1e-10) * (1.0 + lambda.norm());
    let m = DMatrix::from_fn(n, n, |i, j| {
        C64::new(a[(i, j)], 0.0) - if i == j { shift } else { C64::new(0.0, 0.0) }
    });
    let lu = m.lu();
    let mut v = DVector::from_fn(n, |i, _| {
        C64::new(1.0 + 0.37 * (i as f64).sin(), 0.21 * (i as f64).cos())
    });
    for _ in 0..2 {
        let w = lu.solve(&v)?;
        let nrm = w.norm();
        if !(nrm.is_finite() && nrm > 0.0) {
            return None;
        }
        v = w / C64::new(nrm, 0.0);
    }
    Some(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Multi-reference Markov parameters R_k = C A^k X of a two-mode system (2 channels, 2
    /// references): every order's realization from the one SVD; order 4 recovers the poles.
    #[test]
    fn val_era_blocks_recovers_two_damped_modes_exactly() {
        let (s1, s2) = (C64::new(-0.9, 12.4), C64::new(-10.0, 48.0));
        let dt = 0.01;
        let c = [
            [C64::new(1.0, 0.2), C64::new(0.3, -0.1)],
            [C64::new(-0.4, 0.1), C64::new(1.0, 0.4)],
        ];
        let x = [
            [C64::new(0.7, 0.0), C64::new(0.2, 0.5)],
            [C64::new(-0.3, 0.2), C64::new(0.9, -0.1)],
        ];
        let blocks: Vec<DMatrix<f64>> = (1..120)
            .map(|k| {
                let t = k as f64 * dt;
                let (a, b) = ((s1 * t).exp(), (s2 * t).exp());
                DMatrix::from_fn(2, 2, |i, j| {
                    2.0 * (c[i][0] * a * x[0][j] + c[i][1] * b * x[1][j]).re
                })
            })
            .collect();
        let real = era_blocks(&blocks, dt, &[2, 4], 30).unwrap();
        let all = &real.poles;
        assert_eq!(all[0].len(), 2);
        for (k, s) in [s1, s2, s1.conj(), s2.conj()].into_iter().enumerate() {
            let (best, p) = all[1]
                .iter()
                .map(|p| ((p - s).norm() / s.norm(), *p))
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .unwrap();
            assert!(best < 1e-8, "{s}: {best:e} in {:?}", all[1]);
            let shape = real.shape(1, p);
            // The shape is column k % 2 of c (its conjugate for s*), up to a complex factor.
            let want: Vec<C64> = (0..2)
                .map(|i| {
                    if k < 2 {
                        c[i][k % 2]
                    } else {
                        c[i][k % 2].conj()
                    }
                })
                .collect();
            let ratio = shape[0] / want[0];
            assert!(
                (shape[1] / ratio - want[1]).norm() < 1e-6,
                "{s}: shape {shape:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn val_era_recovers_two_damped_modes_exactly() {
        let (s1, s2) = (C64::new(-0.7, 23.3), C64::new(-15.4, 29.7));
        let dt = 0.004;
        let out: Vec<Vec<f64>> = (0..250)
            .map(|k| {
                let t = k as f64 * dt;
                let a = (s1 * t).exp();
                let b = (s2 * t).exp();
                vec![
                    (a * C64::new(1.0, 0.3)).re + (b * C64::new(0.2, -0.1)).re,
                    (a * C64::new(0.1, 0.0)).re + (b * C64::new(1.0, 0.5)).re,
                ]
            })
            .collect();
        let id = era(&out, dt, 4).unwrap();
        for s in [s1, s2, s1.conj(), s2.conj()] {
            let best = id
                .poles
                .iter()
                .map(|p| (p - s).norm() / s.norm())
                .fold(f64::INFINITY, f64::min);
            assert!(best < 1e-8, "{s}: {best:e} in {:?}", id.poles);
        }
    }
}
