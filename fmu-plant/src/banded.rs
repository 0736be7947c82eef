//! A square band matrix with LU factorisation by Gaussian elimination with partial (row)
//! pivoting, LAPACK `dgbtf2` style. The tangent of the column is banded (half-bandwidth 5 for
//! 3 dofs per node) but can be indefinite (the column is unstable open loop), so a Cholesky or
//! unpivoted LDLᵀ factorisation is not safe; pivoting keeps the factorisation backward stable at a
//! cost of O(n · kl · (kl + ku)). Storage is column-major with `kl` extra rows for the fill-in.

/// Band matrix with `kl` sub- and `ku` super-diagonals, factorisable in place.
#[derive(Debug, Clone, PartialEq)]
pub struct BandMatrix {
    n: usize,
    kl: usize,
    ku: usize,
    ld: usize,
    data: Vec<f64>,
    pivots: Vec<usize>,
    factored: bool,
}

impl BandMatrix {
    /// A zero n×n band matrix with `kl` sub-diagonals and `ku` super-diagonals.
    pub fn new(n: usize, kl: usize, ku: usize) -> Self {
        let ld = 2 * kl + ku + 1;
        BandMatrix {
            n,
            kl,
            ku,
            ld,
            data: vec![0.0; ld * n],
            pivots: vec![0; n],
            factored: false,
        }
    }

    /// Dimension n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Sets every entry to zero (and forgets any factorisation).
    pub fn clear(&mut self) {
        self.data.iter_mut().for_each(|x| *x = 0.0);
        self.factored = false;
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        j * self.ld + (self.kl + self.ku + i - j)
    }

    /// Whether (i, j) lies inside the band (|i - j| within kl below, ku above).
    #[inline]
    pub fn in_band(&self, i: usize, j: usize) -> bool {
        i < self.n && j < self.n && i <= j + self.kl && j <= i + self.ku
    }

    /// Adds `v` to entry (i, j). Panics in debug builds if (i, j) is outside the band.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(self.in_band(i, j), "({i}, {j}) outside the band");
        let k = self.idx(i, j);
        self.data[k] += v;
    }

    /// Entry (i, j) (0 outside the band); meaningful before factorisation.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if self.in_band(i, j) {
            self.data[self.idx(i, j)]
        } else {
            0.0
        }
    }

    /// Copies the entries of `other` (same shape) into `self`.
    pub fn copy_from(&mut self, other: &BandMatrix) {
        debug_assert_eq!((self.n, self.kl, self.ku), (other.n, other.kl, other.ku));
        self.data.copy_from_slice(&other.data);
        self.factored = false;
    }

    /// Adds `a · other` (same shape, not factored) to `self`.
    pub fn add_scaled(&mut self, a: f64, other: &BandMatrix) {
        for (x, y) in self.data.iter_mut().zip(&other.data) {
            *x += a * y;
        }
    }

    /// y = A x (before factorisation).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let n = self.n;
        let kv = self.kl + self.ku;
        y[..n].iter_mut().for_each(|v| *v = 0.0);
        // Column by column: column j holds rows j-ku ..= j+kl at offsets kv + i - j.
        for j in 0..n {
            let xj = x[j];
            if xj == 0.0 {
                continue;
            }
            let i0 = j.saturating_sub(self.ku);
            let i1 = (j + self.kl).min(n - 1);
            let col = &self.data[j * self.ld + kv + i0 - j..j * self.ld + kv + i1 - j + 1];
            for (yi, a) in y[i0..=i1].iter_mut().zip(col) {
                *yi += a * xj;
            }
        }
    }

    /// LU factorisation with partial pivoting, in place. Returns false if a zero pivot was met
    /// (the matrix is singular to working precision); the factors are then unusable.
    pub fn factor(&mut self) -> bool {
        let n = self.n;
        let kl = self.kl;
        let kv = self.ku + self.kl;
        // Zero the fill-in rows (above the ku super-diagonals).
        for j in 0..n {
            for r in 0..kl {
                self.data[j * self.ld + r] = 0.0;
            }
        }
        let mut ju = 0usize;
        let mut ok = true;
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            // Pivot search in column j, rows j..=j+km.
            let mut p = 0;
            let mut best = self.data[self.idx(j, j)].abs();
            for i in 1..=km {
                let v = self.data[self.idx(j + i, j)].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            self.pivots[j] = j + p;
            if best == 0.0 || !best.is_finite() {
                ok = false;
                continue;
            }
            ju = ju.max((j + kv - kl + p).min(n - 1));
            if p != 0 {
                for c in j..=ju {
                    let a = self.idx(j, c);
                    let b = self.idx(j + p, c);
                    self.data.swap(a, b);
                }
            }
            let piv = self.data[self.idx(j, j)];
            let inv = 1.0 / piv;
            for i in 1..=km {
                let k = self.idx(j + i, j);
                self.data[k] *= inv;
            }
            for c in (j + 1)..=ju {
                let ujc = self.data[self.idx(j, c)];
                if ujc != 0.0 {
                    for i in 1..=km {
                        let l = self.data[self.idx(j + i, j)];
                        let k = self.idx(j + i, c);
                        self.data[k] -= l * ujc;
                    }
                }
            }
        }
        self.factored = ok;
        ok
    }

    /// Whether a successful factorisation is held.
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// Solves A x = b in place (b becomes x) with the held factorisation.
    pub fn solve(&self, b: &mut [f64]) {
        debug_assert!(self.factored);
        let n = self.n;
        let kl = self.kl;
        let kv = self.ku + self.kl;
        let ld = self.ld;
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                b.swap(j, p);
            }
            let km = kl.min(n - 1 - j);
            let bj = b[j];
            if bj != 0.0 && km > 0 {
                let col = &self.data[j * ld + kv + 1..j * ld + kv + 1 + km];
                for (bi, l) in b[j + 1..=j + km].iter_mut().zip(col) {
                    *bi -= l * bj;
                }
            }
        }
        for j in (0..n).rev() {
            let col = &self.data[j * ld..j * ld + kv + 1];
            b[j] /= col[kv];
            let bj = b[j];
            let i0 = j.saturating_sub(kv);
            if bj != 0.0 {
                let uc = &col[kv + i0 - j..kv];
                for (bi, u) in b[i0..j].iter_mut().zip(uc) {
                    *bi -= u * bj;
                }
            }
        }
    }
}
