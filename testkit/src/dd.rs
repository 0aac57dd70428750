//! Double-double arithmetic: a value is `hi + lo` with `|lo| ≤ ulp(hi)/2`, about 106 bits.
//!
//! Enough to measure the f64 evaluator's error to a fraction of its ε (2⁻⁵²): every routine
//! here is accurate to about 2⁻¹⁰⁰ relative (checked against closed forms in `reference.rs`'s
//! tests). Algorithms: Dekker/Knuth two-sum and an FMA two-product; Karp's square root;
//! `exp` by `k·ln 2` reduction, scaling by 2⁻⁴, Taylor series and four squarings; `ln` by one
//! Newton step on `exp` from f64's `ln`.

use core::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// ln 2 to double-double precision.
pub const LN2: Dd = Dd {
    hi: core::f64::consts::LN_2,
    lo: 2.319_046_813_846_299_6e-17,
};
/// e to double-double precision.
pub const E: Dd = Dd {
    hi: core::f64::consts::E,
    lo: 1.445_646_891_729_250_2e-16,
};
/// √2 to double-double precision.
pub const SQRT2: Dd = Dd {
    hi: core::f64::consts::SQRT_2,
    lo: -9.667_293_313_452_913e-17,
};

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

/// Exact product `a·b = p + e`: Dekker's split (no FMA needed, fast everywhere), or the FMA
/// where the split constant would overflow (|a| or |b| above 2⁹⁹⁵).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    if a.abs() > 1e299 || b.abs() > 1e299 || !p.is_finite() {
        return (p, a.mul_add(b, -p));
    }
    let split = |x: f64| {
        let t = 134_217_729.0 * x; // 2²⁷ + 1
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    pub const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };

    pub const fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    pub fn abs(self) -> Dd {
        if self.hi < 0.0 { -self } else { self }
    }

    pub fn max(self, o: Dd) -> Dd {
        if self > o { self } else { o }
    }

    pub fn min(self, o: Dd) -> Dd {
        if self < o { self } else { o }
    }

    pub fn clamp01(self) -> Dd {
        self.max(Dd::ZERO).min(Dd::ONE)
    }

    /// Multiplication by 2^k (exact unless the result leaves f64's range); split in two
    /// factors so that |k| up to 2046 works (2^k alone overflows for |k| > 1023).
    pub fn scale2(self, k: i32) -> Dd {
        let (s1, s2) = (2f64.powi(k / 2), 2f64.powi(k - k / 2));
        Dd {
            hi: self.hi * s1 * s2,
            lo: self.lo * s1 * s2,
        }
    }

    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::ZERO;
        }
        let x = 1.0 / self.hi.sqrt();
        let y = Dd::from(self.hi * x);
        y + (self - y * y) * Dd::from(x * 0.5)
    }

    pub fn exp(self) -> Dd {
        if self.hi < -745.0 {
            return Dd::ZERO;
        }
        if self.hi == 0.0 {
            return Dd::ONE;
        }
        let k = (self.hi / LN2.hi).round();
        // Few squarings keep the error small (each doubles it): reduce by 2⁻⁴ only and pay
        // with more Taylor terms: |r| ≤ ln2/2·2⁻⁴ ≈ 0.0217, and 0.0217¹⁸/18! < 1e-42.
        let r = (self - LN2 * Dd::from(k)).scale2(-4);
        let mut term = Dd::ONE;
        let mut sum = Dd::ONE;
        for i in 1..=18 {
            term = term * r / Dd::from(f64::from(i));
            sum = sum + term;
        }
        for _ in 0..4 {
            sum = sum * sum;
        }
        sum.scale2(k as i32)
    }

    pub fn ln(self) -> Dd {
        assert!(self.hi > 0.0, "ln of {self:?}");
        let y = Dd::from(self.hi.ln());
        y + self * (-y).exp() - Dd::ONE
    }

    /// `self^nu` for `self ∈ [0, 1]`, `nu ≥ 0`, with `x⁰ = 1`.
    pub fn powf(self, nu: Dd) -> Dd {
        if nu.hi == 0.0 {
            Dd::ONE
        } else if self.hi <= 0.0 {
            Dd::ZERO
        } else {
            (nu * self.ln()).exp()
        }
    }
}

impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let r = quick_two_sum(s, e + t);
        quick_two_sum(r.hi, r.lo + f)
    }
}

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        quick_two_sum(p, e + (self.hi * b.lo + self.lo * b.hi))
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, b: Dd) -> Dd {
        let q1 = self.hi / b.hi;
        let r = self - b * Dd::from(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * Dd::from(q2);
        let q3 = r.hi / b.hi;
        quick_two_sum(q1, q2) + Dd::from(q3)
    }
}

/// A 3-vector of double-doubles.
pub type V = [Dd; 3];

pub fn vdd(a: [f64; 3]) -> V {
    a.map(Dd::from)
}

pub fn dot(a: V, b: V) -> Dd {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn vsub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn vadd(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn vscale(a: V, s: Dd) -> V {
    a.map(|c| c * s)
}

/// The unit vector and the length, or None for the zero vector. Inputs are exact binary
/// values of f32/f64, so squares of components down to 1e-320 are formed exactly enough
/// once scaled by the largest component.
pub fn normalize(a: V) -> Option<(V, Dd)> {
    let m = a.iter().map(|c| c.hi.abs()).fold(0.0, f64::max);
    if m == 0.0 || !m.is_finite() {
        return None;
    }
    // Scale by a power of two near 1/m so that squares neither overflow nor underflow.
    let k = -(m.log2().floor() as i32);
    let u = a.map(|c| c.scale2(k));
    let l = dot(u, u).sqrt();
    Some((u.map(|c| c / l), l.scale2(-k)))
}
