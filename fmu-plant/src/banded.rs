//! A square band matrix with LU factorisation by Gaussian elimination with partial (row)
//! pivoting, LAPACK `dgbtf2` style. The tangent of the column is banded (half-bandwidth 5 for
//! 3 dofs per node) but can be indefinite (the column is unstable open loop), so a Cholesky or
//! unpivoted LDLᵀ factorisation is not safe; pivoting keeps the factorisation backward stable at a
//! cost of O(n · kl · (kl + ku)). Storage is column-major with `kl` extra rows for the fill-in.

/// The half-bandwidth the factorisation and the solve are specialised for (that of every tangent
/// of the column: 3 dofs per node, 2-node elements).
const FIXED_HALF_BANDWIDTH: usize = 5;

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

    /// Adds `scale · k[i][j]` to entry (first + i - lo, first + j - lo) for i, j in `lo..6`:
    /// a 6×6 element block (two nodes of 3 dofs) with its first `lo` rows and columns dropped.
    /// Panics if the block does not fit the matrix (or, in debug builds, the band).
    #[inline]
    pub fn add_block6(&mut self, first: usize, lo: usize, k: &[[f64; 6]; 6], scale: f64) {
        let m = 6 - lo;
        assert!(first + m <= self.n, "block at {first} outside the matrix");
        if (self.kl, self.ku) != (FIXED_HALF_BANDWIDTH, FIXED_HALF_BANDWIDTH) {
            for i in lo..6 {
                for j in lo..6 {
                    self.add(first + i - lo, first + j - lo, scale * k[i][j]);
                }
            }
            return;
        }
        // Column c = first + j - lo holds rows first .. first + m at offsets kv + (i - j).
        let kv = FIXED_HALF_BANDWIDTH + FIXED_HALF_BANDWIDTH;
        let ld = self.ld;
        for j in lo..6 {
            let c = first + j - lo;
            let col = &mut self.data[c * ld + kv + lo - j..c * ld + kv + 6 - j];
            for (x, row) in col.iter_mut().zip(&k[lo..]) {
                *x += scale * row[j];
            }
        }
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
        axpy(&mut self.data, a, &other.data);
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
        // The plant's tangents all have the half-bandwidth 5: one copy of the elimination with
        // the bandwidths as constants (fixed-length inner loops), one for any other shape.
        let ok = if (self.kl, self.ku) == (FIXED_HALF_BANDWIDTH, FIXED_HALF_BANDWIDTH) {
            self.factor_with(FIXED_HALF_BANDWIDTH, FIXED_HALF_BANDWIDTH)
        } else {
            self.factor_with(self.kl, self.ku)
        };
        self.factored = ok;
        ok
    }

    /// The elimination of [`BandMatrix::factor`] for bandwidths `kl`, `ku` (those of `self`).
    /// Column j of the storage holds rows j - kl - ku ..= j + kl at offsets 0 ..= 2 kl + ku.
    #[inline(always)]
    fn factor_with(&mut self, kl: usize, ku: usize) -> bool {
        let n = self.n;
        let kv = ku + kl;
        let ld = kv + kl + 1;
        debug_assert_eq!(ld, self.ld);
        let data = &mut self.data[..n * ld];
        let pivots = &mut self.pivots[..n];
        // Zero the fill-in rows (above the ku super-diagonals).
        for col in data.chunks_exact_mut(ld) {
            col[..kl].fill(0.0);
        }
        let mut ju = 0usize;
        let mut ok = true;
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            // Column j and the columns to its right.
            let (left, right) = data.split_at_mut((j + 1) * ld);
            let colj = &mut left[j * ld..];
            // Pivot search in column j, rows j..=j+km (offsets kv..=kv+km).
            let mut p = 0;
            let mut best = colj[kv].abs();
            for (i, x) in colj[kv + 1..=kv + km].iter().enumerate() {
                let v = x.abs();
                if v > best {
                    best = v;
                    p = i + 1;
                }
            }
            pivots[j] = j + p;
            if best == 0.0 || !best.is_finite() {
                ok = false;
                continue;
            }
            ju = ju.max((j + ku + p).min(n - 1));
            // Row j is at offset kv + j - c of column c, row j + p at kv + j + p - c.
            if p != 0 {
                colj.swap(kv, kv + p);
                for (c, col) in right.chunks_exact_mut(ld).take(ju - j).enumerate() {
                    let o = kv - 1 - c;
                    col.swap(o, o + p);
                }
            }
            let inv = 1.0 / colj[kv];
            let l = &mut colj[kv + 1..=kv + km];
            for x in l.iter_mut() {
                *x *= inv;
            }
            let l = &*l;
            for (c, col) in right.chunks_exact_mut(ld).take(ju - j).enumerate() {
                // Column j + 1 + c: row j at offset o, rows j + 1 ..= j + km after it.
                let o = kv - 1 - c;
                let ujc = col[o];
                if ujc != 0.0 {
                    if km == kl {
                        let dst: &mut [f64] = &mut col[o + 1..o + 1 + kl];
                        for (x, li) in dst.iter_mut().zip(&l[..kl]) {
                            *x -= li * ujc;
                        }
                    } else {
                        for (x, li) in col[o + 1..=o + km].iter_mut().zip(l) {
                            *x -= li * ujc;
                        }
                    }
                }
            }
        }
        ok
    }

    /// Whether a successful factorisation is held.
    pub fn is_factored(&self) -> bool {
        self.factored
    }

    /// Solves A x = b in place (b becomes x) with the held factorisation.
    pub fn solve(&self, b: &mut [f64]) {
        debug_assert!(self.factored);
        if (self.kl, self.ku) == (FIXED_HALF_BANDWIDTH, FIXED_HALF_BANDWIDTH) {
            self.solve_with(b, FIXED_HALF_BANDWIDTH, FIXED_HALF_BANDWIDTH);
        } else {
            self.solve_with(b, self.kl, self.ku);
        }
    }

    /// The substitutions of [`BandMatrix::solve`] for bandwidths `kl`, `ku` (those of `self`).
    #[inline(always)]
    fn solve_with(&self, b: &mut [f64], kl: usize, ku: usize) {
        let n = self.n;
        let kv = ku + kl;
        let ld = kv + kl + 1;
        debug_assert_eq!(ld, self.ld);
        let data = &self.data[..n * ld];
        let pivots = &self.pivots[..n];
        let b = &mut b[..n];
        // L: the row interchanges and the multipliers below the diagonal (offsets kv + 1 ..).
        // Entry j (`cur`), the next multiplier of a column, is kept in a register rather than
        // stored and loaded back, as in the substitution with U below.
        if n == 0 {
            return;
        }
        let mut cur = b[0];
        for j in 0..n {
            let p = pivots[j];
            if p != j {
                std::mem::swap(&mut cur, &mut b[p]);
            }
            let bj = cur;
            b[j] = bj;
            if j + 1 == n {
                break;
            }
            cur = b[j + 1];
            let km = kl.min(n - 1 - j);
            if bj != 0.0 && km > 0 {
                let l = &data[j * ld + kv + 1..j * ld + kv + 1 + km];
                cur -= l[0] * bj;
                subtract_scaled_from(b, j + 2, &l[1..], bj);
            }
        }
        // U: the diagonal at offset kv, rows j - kv .. j above it. Entry j - 1, the next to be
        // divided, is updated in a register (`next`) rather than stored and loaded back: the
        // divisions form the chain that bounds the solve's speed.
        let mut next = b[n - 1];
        for j in (0..n).rev() {
            let col = &data[j * ld..j * ld + kv + 1];
            let bj = next / col[kv];
            b[j] = bj;
            if j == 0 {
                break;
            }
            next = b[j - 1];
            if bj != 0.0 && kv > 0 {
                next -= col[kv - 1] * bj;
                let i0 = j.saturating_sub(kv);
                subtract_scaled_from(b, i0, &col[kv + i0 - j..kv - 1], bj);
            }
        }
    }
}

/// x += a y over the common length (separate slices: no aliasing checks in the loop).
#[inline]
fn axpy(x: &mut [f64], a: f64, y: &[f64]) {
    for (x, y) in x.iter_mut().zip(y) {
        *x += a * y;
    }
}

/// b[start..start + y.len()] -= y · s, in pieces that begin at even indices of `b`: paired
/// (vector) loads and stores then fall on the same pairs of entries in every column, and a
/// load of a pair just stored (by the previous column, one entry up or down) is served from the
/// store instead of waiting for it, as a pair straddling two stores would.
#[inline(always)]
fn subtract_scaled_from(b: &mut [f64], start: usize, y: &[f64], s: f64) {
    let x = &mut b[start..start + y.len()];
    if start % 2 == 1 && !x.is_empty() {
        x[0] -= y[0] * s;
        subtract_scaled(&mut x[1..], &y[1..], s);
    } else {
        subtract_scaled(x, y, s);
    }
}

/// x -= y · s (same lengths): the update of one column of a substitution. Columns of the
/// half-bandwidth 5 are at most 10 long; those lengths run as fixed-length, unrolled loops.
#[inline(always)]
fn subtract_scaled(x: &mut [f64], y: &[f64], s: f64) {
    #[inline(always)]
    fn fixed<const L: usize>(x: &mut [f64], y: &[f64], s: f64) {
        let x: &mut [f64; L] = x.try_into().unwrap();
        let y: &[f64; L] = y.try_into().unwrap();
        for i in 0..L {
            x[i] -= y[i] * s;
        }
    }
    debug_assert_eq!(x.len(), y.len());
    match x.len() {
        0 => {}
        1 => fixed::<1>(x, y, s),
        2 => fixed::<2>(x, y, s),
        3 => fixed::<3>(x, y, s),
        4 => fixed::<4>(x, y, s),
        5 => fixed::<5>(x, y, s),
        6 => fixed::<6>(x, y, s),
        7 => fixed::<7>(x, y, s),
        8 => fixed::<8>(x, y, s),
        9 => fixed::<9>(x, y, s),
        10 => fixed::<10>(x, y, s),
        _ => {
            for (x, y) in x.iter_mut().zip(y) {
                *x -= y * s;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::BandMatrix;

    /// The factorisation and solve as first written (entry-by-entry, LAPACK dgbtf2/dgbtrs
    /// order): the reference the specialised loops must reproduce bit for bit.
    fn reference_factor(a: &mut BandMatrix) -> bool {
        let (n, kl, kv, ld) = (a.n, a.kl, a.ku + a.kl, a.ld);
        let idx = |i: usize, j: usize| j * ld + kv + i - j;
        for j in 0..n {
            for r in 0..kl {
                a.data[j * ld + r] = 0.0;
            }
        }
        let mut ju = 0usize;
        let mut ok = true;
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            let mut p = 0;
            let mut best = a.data[idx(j, j)].abs();
            for i in 1..=km {
                let v = a.data[idx(j + i, j)].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            a.pivots[j] = j + p;
            if best == 0.0 || !best.is_finite() {
                ok = false;
                continue;
            }
            ju = ju.max((j + kv - kl + p).min(n - 1));
            if p != 0 {
                for c in j..=ju {
                    a.data.swap(idx(j, c), idx(j + p, c));
                }
            }
            let inv = 1.0 / a.data[idx(j, j)];
            for i in 1..=km {
                a.data[idx(j + i, j)] *= inv;
            }
            for c in (j + 1)..=ju {
                let ujc = a.data[idx(j, c)];
                if ujc != 0.0 {
                    for i in 1..=km {
                        let l = a.data[idx(j + i, j)];
                        a.data[idx(j + i, c)] -= l * ujc;
                    }
                }
            }
        }
        a.factored = ok;
        ok
    }

    fn reference_solve(a: &BandMatrix, b: &mut [f64]) {
        let (n, kl, kv, ld) = (a.n, a.kl, a.ku + a.kl, a.ld);
        for j in 0..n {
            let p = a.pivots[j];
            if p != j {
                b.swap(j, p);
            }
            let km = kl.min(n - 1 - j);
            let bj = b[j];
            if bj != 0.0 {
                for i in 1..=km {
                    b[j + i] -= a.data[j * ld + kv + i] * bj;
                }
            }
        }
        for j in (0..n).rev() {
            b[j] /= a.data[j * ld + kv];
            let bj = b[j];
            if bj != 0.0 {
                for i in j.saturating_sub(kv)..j {
                    b[i] -= a.data[j * ld + kv + i - j] * bj;
                }
            }
        }
    }

    /// Deterministic pseudo-random numbers in [-1, 1) (64-bit LCG), with some exact zeros.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let x = (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            if (self.0 >> 7).is_multiple_of(9) {
                0.0
            } else {
                x
            }
        }
    }

    #[test]
    fn specialised_factor_and_solve_match_the_entrywise_algorithm_bit_for_bit() {
        let mut rng = Lcg(7);
        for (kl, ku) in [(5, 5), (0, 0), (0, 3), (3, 0), (1, 2), (2, 4), (5, 1)] {
            for n in [1, 2, 3, 6, 11, 15, 32] {
                for _ in 0..4 {
                    let mut a = BandMatrix::new(n, kl, ku);
                    for j in 0..n {
                        for i in j.saturating_sub(ku)..(j + kl + 1).min(n) {
                            // Small diagonals, so that rows are interchanged.
                            let scale = if i == j { 0.1 } else { 1.0 };
                            a.add(i, j, scale * rng.next());
                        }
                    }
                    let mut reference = a.clone();
                    let ok = a.factor();
                    assert_eq!(
                        ok,
                        reference_factor(&mut reference),
                        "kl {kl} ku {ku} n {n}"
                    );
                    let bits =
                        |m: &BandMatrix| m.data.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&a), bits(&reference), "factors, kl {kl} ku {ku} n {n}");
                    assert_eq!(a.pivots, reference.pivots);
                    if !ok {
                        continue;
                    }
                    let rhs: Vec<f64> = (0..n).map(|_| rng.next()).collect();
                    let (mut x, mut y) = (rhs.clone(), rhs);
                    a.solve(&mut x);
                    reference_solve(&reference, &mut y);
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&x), bits(&y), "solution, kl {kl} ku {ku} n {n}");
                }
            }
        }
    }

    #[test]
    fn element_blocks_add_what_entrywise_adds_add() {
        let mut k = [[0.0; 6]; 6];
        let mut rng = Lcg(11);
        for row in &mut k {
            for x in row.iter_mut() {
                *x = rng.next();
            }
        }
        for lo in [0, 3] {
            let mut a = BandMatrix::new(9, 5, 5);
            let mut b = a.clone();
            a.add_block6(2, lo, &k, 0.75);
            for i in lo..6 {
                for j in lo..6 {
                    b.add(2 + i - lo, 2 + j - lo, 0.75 * k[i][j]);
                }
            }
            assert_eq!(a, b);
        }
    }
}
