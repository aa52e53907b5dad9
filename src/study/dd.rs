//! Double-double arithmetic (about 106 bits), for reference values computed independently of
//! the methods under study: a value is an unevaluated sum hi + lo of two f64 with
//! |lo| ≤ ulp(hi)/2, and each operation is built from the error-free transformations TwoSum
//! (Knuth) and TwoProd (by a fused multiply-add). After Dekker (1971) and the QD library of
//! Hida, Li and Bailey.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// hi + lo.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dd {
    /// The leading part.
    pub hi: f64,
    /// The trailing part.
    pub lo: f64,
}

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

impl Dd {
    /// An exact f64.
    #[must_use]
    pub fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The nearest f64.
    #[must_use]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// The square root (one Newton step on the f64 root).
    ///
    /// ```
    /// use luz::study::dd::Dd;
    /// let r = Dd::from(2.0).sqrt();
    /// // √2 = 1.41421356237309504880168872420969807…
    /// assert_eq!(r.hi, 1.4142135623730951);
    /// assert!((r.lo - (-9.667293313452913e-17)).abs() < 1e-31);
    /// ```
    #[must_use]
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::from(0.0);
        }
        let x = self.hi.sqrt();
        let xx = Dd::from(x) * Dd::from(x);
        let correction = (self - xx).to_f64() / (2.0 * x);
        quick_two_sum(x, correction)
    }

    /// The sign of the value.
    #[must_use]
    pub fn is_negative(self) -> bool {
        self.hi < 0.0 || (self.hi == 0.0 && self.lo < 0.0)
    }
}

impl Add for Dd {
    type Output = Dd;
    fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let r = quick_two_sum(s, e + t);
        quick_two_sum(r.hi, r.lo + f)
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

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, o: Dd) -> Dd {
        self + (-o)
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, o: Dd) -> Dd {
        let p = self.hi * o.hi;
        let e = self.hi.mul_add(o.hi, -p);
        quick_two_sum(p, e + (self.hi * o.lo + self.lo * o.hi))
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self - o * Dd::from(q1);
        let q2 = r.hi / o.hi;
        let r = r - o * Dd::from(q2);
        let q3 = r.hi / o.hi;
        let q = quick_two_sum(q1, q2);
        q + Dd::from(q3)
    }
}

/// The dot product of two f64 vectors, in double-double.
#[must_use]
pub fn dot(a: [f64; 3], b: [f64; 3]) -> Dd {
    (0..3).fold(Dd::from(0.0), |s, k| s + Dd::from(a[k]) * Dd::from(b[k]))
}

/// The two roots of |o + t d − c|² = r² in double-double from f64 inputs (the stable pair
/// c/q, q/a), or `None` when the line misses the sphere: the reference for the sphere study.
///
/// ```
/// use luz::study::dd::sphere_roots;
/// let (t1, t2) = sphere_roots([0.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, 5.0], 1.0).unwrap();
/// assert_eq!((t1, t2), (4.0, 6.0));
/// assert!(sphere_roots([0.0; 3], [0.0, 0.0, 1.0], [0.0, 2.0, 5.0], 1.0).is_none());
/// ```
#[must_use]
pub fn sphere_roots(o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64) -> Option<(f64, f64)> {
    // f = o − c exactly, componentwise, as double-doubles.
    let f: Vec<Dd> = (0..3).map(|k| Dd::from(o[k]) - Dd::from(c[k])).collect();
    let dd = |v: &[Dd], w: &[Dd]| (0..3).fold(Dd::from(0.0), |s, k| s + v[k] * w[k]);
    let dv: Vec<Dd> = d.iter().map(|x| Dd::from(*x)).collect();
    let a = dd(&dv, &dv);
    let b = dd(&f, &dv); // half the linear coefficient
    let cc = dd(&f, &f) - Dd::from(r) * Dd::from(r);
    let disc = b * b - a * cc;
    if disc.is_negative() {
        return None;
    }
    let s = disc.sqrt();
    let q = if b.is_negative() { -(b - s) } else { -(b + s) };
    if q.hi == 0.0 {
        return Some((0.0, 0.0));
    }
    let (t1, t2) = ((cc / q).to_f64(), (q / a).to_f64());
    Some((t1.min(t2), t1.max(t2)))
}
