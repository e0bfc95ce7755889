//! Real block-diagonal (modal) form of x' = A x + g w: x = T z, T^-1 A T = diag(B_1 .. B_m).
//!
//! Real roots give 1x1 blocks, conjugate pairs s = sigma + i omega the 2x2 blocks of
//! [Re v, Im v]; roots within a tolerance of each other (or with an ill-conditioned eigenvector,
//! as the defective double zero of a free-free aircraft's rigid DOFs) are kept together as one
//! dense cluster block spanned by the complement of the other roots' left eigenvectors.

use nalgebra::{DMatrix, DVector};

use crate::linalg::{self, C64};

/// Roots closer than this, relative to the largest |s|, share a block: a perturbed Jordan block
/// of size 2 splits by ~sqrt(eps) ~ 1.5e-8, of size 3 by eps^(1/3) ~ 6e-6.
const CLUSTER_TOL: f64 = 1e-5;
/// An eigenvalue whose condition |u| |v| / |u^H v| exceeds this joins its nearest neighbour's
/// block (a nearly defective pair further apart than `CLUSTER_TOL`).
const ROOT_CONDITION_MAX: f64 = 1e6;
/// Above this condition of T, modal coordinates amplify rounding past ~1e-8 relative: dense.
pub const CONDITION_MAX: f64 = 1e8;
/// Largest cluster block [roots]: past it a step costs O(m^2) in that block and dense
/// stepping of the whole state is as cheap and better understood.
pub const BLOCK_MAX: usize = 32;
/// Largest off-block part of T^-1 A T, relative to its norm, that may be dropped: the modal
/// step then differs from e^{A dt} by about this times cond(T).
const OFF_BLOCK_MAX: f64 = 1e-11;

/// The decomposition: x = T z, z' = B z + g_z w with B block-diagonal.
#[derive(Debug, Clone)]
pub struct Modal {
    pub t: DMatrix<f64>,
    pub lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    /// (first row, size, block B_i column-major) in z order.
    pub blocks: Vec<(usize, usize, DMatrix<f64>)>,
    pub g_z: DVector<f64>,
    /// cond(T), columns scaled to unit norm ([`linalg::vector_condition`]).
    pub condition: f64,
}

/// Why modal coordinates were not used, with cond(T) where it was measured.
#[derive(Debug, Clone, PartialEq)]
pub struct Refused {
    pub condition: f64,
    pub reason: String,
}

/// Why modal coordinates were not used: the [`Refused`] every check of [`decompose`] returns.
fn refuse(condition: f64, reason: String) -> Refused {
    Refused { condition, reason }
}

/// Block-diagonalizes A; refuses where T is ill-conditioned or the blocks do not decouple.
pub fn decompose(a: &DMatrix<f64>, g: &DVector<f64>) -> Result<Modal, Refused> {
    let n = a.nrows();
    let e = linalg::eigen(a, true)
        .map_err(|f| refuse(f64::INFINITY, format!("eigendecomposition: {f}")))?;
    let left = e
        .left
        .as_ref()
        .ok_or_else(|| refuse(f64::INFINITY, "no left eigenvectors".into()))?;
    let units = units_of(&e.values, n);
    let clusters = clusters_of(&units, &e.values, left, &e.right);
    let (t, sizes) = basis(&units, &clusters, left, &e.right, n)?;
    let condition = linalg::real_vector_condition(&t);
    if !(condition <= CONDITION_MAX) {
        return Err(refuse(
            condition,
            format!(
                "cond(T) = {condition:.2e} exceeds {CONDITION_MAX:.0e} (a defective or nearly defective state matrix)"
            ),
        ));
    }
    let lu = t.clone().lu();
    let b = lu
        .solve(&(a * &t))
        .ok_or_else(|| refuse(condition, "T is singular".into()))?;
    let g_z = lu
        .solve(g)
        .ok_or_else(|| refuse(condition, "T is singular".into()))?;
    let (blocks, rel) = diagonal_blocks(&b, &sizes);
    if !(rel <= OFF_BLOCK_MAX) || !g_z.iter().all(|x| x.is_finite()) {
        return Err(refuse(
            condition,
            format!("the blocks do not decouple (off-block part {rel:.1e} of T^-1 A T)"),
        ));
    }
    Ok(Modal {
        t,
        lu,
        blocks,
        g_z,
        condition,
    })
}

/// The roots grouped into units, the indices a block is built from.
fn units_of(values: &[C64], n: usize) -> Vec<Vec<usize>> {
    // Units: a real root or a conjugate pair (upper half-plane first, as linalg returns them).
    let mut units: Vec<Vec<usize>> = Vec::new();
    let mut j = 0;
    while j < n {
        if values[j].im != 0.0 && j + 1 < n {
            units.push(vec![j, j + 1]);
            j += 2;
        } else {
            units.push(vec![j]);
            j += 1;
        }
    }
    units
}

/// The units grouped into clusters (near-equal roots, ill-conditioned roots with their nearest
/// neighbour), each a list of unit indices in order of first appearance.
fn clusters_of(
    units: &[Vec<usize>],
    values: &[C64],
    left: &DMatrix<C64>,
    right: &DMatrix<C64>,
) -> Vec<Vec<usize>> {
    let scale = values
        .iter()
        .map(|s| s.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let dist = |p: usize, q: usize| -> f64 {
        let mut d = f64::INFINITY;
        for &i in &units[p] {
            for &k in &units[q] {
                d = d.min((values[i] - values[k]).norm());
            }
        }
        d
    };
    // Union-find over units.
    let mut parent: Vec<usize> = (0..units.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for p in 0..units.len() {
        for q in 0..p {
            if dist(p, q) <= CLUSTER_TOL * scale {
                let (rp, rq) = (root(&mut parent, p), root(&mut parent, q));
                parent[rp] = rq;
            }
        }
    }
    for p in 0..units.len() {
        let i = units[p][0];
        let (u, v) = (left.column(i), right.column(i));
        let kappa = u.norm() * v.norm() / u.dotc(&v).norm().max(f64::MIN_POSITIVE);
        if kappa > ROOT_CONDITION_MAX && units.len() > 1 {
            let q = (0..units.len())
                .filter(|&q| q != p)
                .min_by(|&x, &y| dist(p, x).total_cmp(&dist(p, y)))
                .unwrap_or(p);
            let (rp, rq) = (root(&mut parent, p), root(&mut parent, q));
            parent[rp] = rq;
        }
    }
    let mut clusters: Vec<Vec<usize>> = Vec::new();
    let mut index_of: Vec<Option<usize>> = vec![None; units.len()];
    for p in 0..units.len() {
        let r = root(&mut parent, p);
        let c = *index_of[r].get_or_insert_with(|| {
            clusters.push(Vec::new());
            clusters.len() - 1
        });
        clusters[c].push(p);
    }
    clusters
}

/// Unit `p`'s real basis vectors from `vecs` (Re v, and Im v for a pair), each of unit norm.
fn unit_columns(units: &[Vec<usize>], vecs: &DMatrix<C64>, p: usize) -> Vec<DVector<f64>> {
    let v = vecs.column(units[p][0]);
    let mut cols = vec![v.map(|c| c.re)];
    if units[p].len() == 2 {
        cols.push(v.map(|c| c.im));
    }
    cols.into_iter().map(|c| c.normalize()).collect()
}

/// T, cluster by cluster in z order, and each cluster's block size.
fn basis(
    units: &[Vec<usize>],
    clusters: &[Vec<usize>],
    left: &DMatrix<C64>,
    right: &DMatrix<C64>,
    n: usize,
) -> Result<(DMatrix<f64>, Vec<usize>), Refused> {
    let mut t = DMatrix::<f64>::zeros(n, n);
    let mut sizes = Vec::new();
    let mut col = 0;
    for c in clusters {
        let cols: Vec<DVector<f64>> = if c.len() == 1 {
            unit_columns(units, right, c[0])
        } else {
            cluster_columns(units, c, left, n)?
        };
        for v in &cols {
            t.column_mut(col).copy_from(v);
            col += 1;
        }
        sizes.push(cols.len());
    }
    Ok((t, sizes))
}

/// The basis of a cluster of several units, refused where it is too large or not separable.
fn cluster_columns(
    units: &[Vec<usize>],
    c: &[usize],
    left: &DMatrix<C64>,
    n: usize,
) -> Result<Vec<DVector<f64>>, Refused> {
    // The cluster's invariant subspace: orthogonal to every other root's left vectors.
    let m: usize = c.iter().map(|&p| units[p].len()).sum();
    if m > BLOCK_MAX {
        return Err(refuse(
            f64::INFINITY,
            format!("a cluster of {m} near-equal roots exceeds the {BLOCK_MAX}-root block limit"),
        ));
    }
    let others: Vec<DVector<f64>> = (0..units.len())
        .filter(|p| !c.contains(p))
        .flat_map(|p| unit_columns(units, left, p))
        .collect();
    let mut w = DMatrix::<f64>::zeros(n, n);
    for (r, o) in others.iter().enumerate() {
        w.row_mut(r).copy_from(&o.transpose());
    }
    let svd = w.svd(false, true);
    let vt = svd
        .v_t
        .ok_or_else(|| refuse(f64::INFINITY, "cluster subspace SVD".into()))?;
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_by(|&x, &y| svd.singular_values[x].total_cmp(&svd.singular_values[y]));
    let gap =
        svd.singular_values[idx[m.min(n - 1)]] / svd.singular_values.max().max(f64::MIN_POSITIVE);
    if m < n && gap < 1e-8 {
        return Err(refuse(
            f64::INFINITY,
            format!("a cluster of {m} roots is not separable from the rest (gap {gap:.1e})"),
        ));
    }
    Ok(idx[..m].iter().map(|&k| vt.row(k).transpose()).collect())
}

/// B's diagonal blocks (first row, size, block) and its off-block part's norm relative to B's.
fn diagonal_blocks(b: &DMatrix<f64>, sizes: &[usize]) -> (Vec<(usize, usize, DMatrix<f64>)>, f64) {
    let mut blocks = Vec::with_capacity(sizes.len());
    let mut off = b.clone();
    let mut at = 0;
    for &m in sizes {
        blocks.push((at, m, b.view((at, at), (m, m)).into_owned()));
        off.view_mut((at, at), (m, m)).fill(0.0);
        at += m;
    }
    let rel = off.norm() / b.norm().max(f64::MIN_POSITIVE);
    (blocks, rel)
}

/// e^{B h} of a real 2x2 block b = [b00, b10, b01, b11] (column-major): with mu = tr/2 and
/// N = B - mu I, N^2 = delta I, so e^{B h} = e^{mu h} (c I + s N), c = cosh(sqrt(delta) h),
/// s = sinh(sqrt(delta) h) / sqrt(delta) (cos/sin for delta < 0; series near delta h^2 = 0).
pub fn exp2(b: [f64; 4], h: f64) -> [f64; 4] {
    let mu = 0.5 * (b[0] + b[3]);
    let (n00, n10, n01, n11) = (b[0] - mu, b[1], b[2], b[3] - mu);
    let delta = n00 * n00 + n01 * n10;
    let x = delta * h * h;
    let (c, s) = if x.abs() < 1e-6 {
        (
            1.0 + x / 2.0 + x * x / 24.0 + x * x * x / 720.0,
            h * (1.0 + x / 6.0 + x * x / 120.0 + x * x * x / 5040.0),
        )
    } else if delta > 0.0 {
        let r = delta.sqrt();
        ((r * h).cosh(), (r * h).sinh() / r)
    } else {
        let r = (-delta).sqrt();
        ((r * h).cos(), (r * h).sin() / r)
    };
    let e = (mu * h).exp();
    [
        e * (c + s * n00),
        e * s * n10,
        e * s * n01,
        e * (c + s * n11),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_exp2_matches_the_series_exponential() {
        for b in [
            [-0.1, -2.0, 2.0, -0.1],
            [-1.0, 0.0, 1.0, -1.0],
            [0.5, 0.3, 0.2, -0.7],
            [0.0, 0.0, 1.0, 0.0],
        ] {
            for h in [1e-3, 0.1, 1.3] {
                let m = DMatrix::from_column_slice(2, 2, &b) * h;
                let e = m.exp();
                let got = exp2(b, h);
                for k in 0..4 {
                    assert!(
                        (got[k] - e[k]).abs() < 1e-13 * (1.0 + e.norm()),
                        "{b:?} {h}: {got:?} vs {e}"
                    );
                }
            }
        }
    }

    #[test]
    fn val_jordan_zero_is_one_cluster_block() {
        // A double zero (x'' = 0) beside a damped oscillator.
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -4.0, -0.2,
            ],
        );
        let g = DVector::from_vec(vec![0.0, 1.0, 0.0, 1.0]);
        let m = decompose(&a, &g).expect("block form");
        let mut sizes: Vec<usize> = m.blocks.iter().map(|b| b.1).collect();
        sizes.sort();
        assert_eq!(sizes, vec![2, 2]);
        assert!(m.condition < 1e3, "cond {}", m.condition);
        let back =
            &m.t * DMatrix::from_fn(4, 4, |i, j| {
                m.blocks
                    .iter()
                    .find(|b| i >= b.0 && i < b.0 + b.1 && j >= b.0 && j < b.0 + b.1)
                    .map_or(0.0, |b| b.2[(i - b.0, j - b.0)])
            }) * m.lu.try_inverse().unwrap();
        assert!((back - &a).norm() < 1e-12);
    }
}
