//! An open range of ray parameters, t_min < t < t_max: where a hit counts.

/// The open interval (min, max) of ray parameters in which a hit counts: a ray starting on a
/// surface passes `min = 0` with its origin moved off the surface (see [`super::spawn_ray`]),
/// a shadow ray stops at the light with `max`, and the nearest-hit search lowers `max` to the
/// best t so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower bound, excluded.
    pub min: f64,
    /// Upper bound, excluded (may be +∞).
    pub max: f64,
}

impl Interval {
    /// Everything ahead of the origin: (0, +∞).
    pub const AHEAD: Interval = Interval {
        min: 0.0,
        max: f64::INFINITY,
    };

    /// The interval (min, max); empty when min ≥ max.
    ///
    /// ```
    /// use luz::intersect::Interval;
    /// let i = Interval::new(1.0, 2.0);
    /// assert!(i.contains(1.5) && !i.contains(1.0) && !i.contains(2.0));
    /// ```
    #[must_use]
    pub const fn new(min: f64, max: f64) -> Self {
        Self { min, max }
    }

    /// (0, max): ahead of the origin and nearer than `max`.
    ///
    /// ```
    /// use luz::intersect::Interval;
    /// assert_eq!(Interval::up_to(3.0), Interval::new(0.0, 3.0));
    /// ```
    #[must_use]
    pub const fn up_to(max: f64) -> Self {
        Self { min: 0.0, max }
    }

    /// Whether min < t < max (never for a NaN t).
    ///
    /// ```
    /// use luz::intersect::Interval;
    /// assert!(Interval::AHEAD.contains(1e300));
    /// assert!(!Interval::AHEAD.contains(0.0) && !Interval::AHEAD.contains(f64::NAN));
    /// ```
    #[must_use]
    pub fn contains(&self, t: f64) -> bool {
        t > self.min && t < self.max
    }
}
