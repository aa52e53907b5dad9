//! Light sources (§6.2): distant, point, spot and extended (area) sources, and the attenuation
//! of light with distance.
//!
//! Every source answers one question through [`Incidence`]: seen from a surface point, in
//! which direction is the light (the unit vector L of the local models), how far, and with what
//! intensity after attenuation and the spot's fall-off. An extended source is sampled into
//! point sources ([`AreaLight::point_lights`]) so that shadows get a penumbra.
//!
//! Intensities are in the chapter's "units" (candelas, or any consistent unit); distances in
//! metres (or any consistent unit); angles in radians.

use crate::error::{Error, Result, in_range, non_negative, positive, unit};
use crate::rng::SplitMix64;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// How a point or spot source's light weakens with the distance d to the lit point:
/// the factor f_at that multiplies the intensity (§6.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Attenuation {
    /// f_at = 1: no attenuation (distant sources, or a deliberate choice).
    #[default]
    None,
    /// f_at = 1/d², the inverse-square law of a point source (§6.2, first formula).
    InverseSquare,
    /// f_at = min(1/(c₁ + c₂d + c₃d²), 1), Foley et al. (Eq. 16.8 of *Computer Graphics:
    /// Principles and Practice*, 2nd ed.). The chapter's second formula is a garbled print of
    /// this one (see the errata). The `min(…, 1)` keeps a near light from brightening a point.
    Quadratic {
        /// Constant term c₁ ≥ 0.
        c1: f64,
        /// Linear term c₂ ≥ 0.
        c2: f64,
        /// Quadratic term c₃ ≥ 0.
        c3: f64,
    },
}

impl Attenuation {
    /// Foley's quadratic attenuation with its coefficients checked: each c ≥ 0 and finite, not
    /// all zero (or 1/(c₁ + c₂d + c₃d²) would be infinite).
    ///
    /// ```
    /// use luz::light::Attenuation;
    /// let f = Attenuation::quadratic(1.0, 0.0, 0.25)?;
    /// assert_eq!(f.factor(2.0)?, 0.5); // 1/(1 + 0.25·4)
    /// assert!(Attenuation::quadratic(0.0, 0.0, 0.0).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn quadratic(c1: f64, c2: f64, c3: f64) -> Result<Self> {
        let a = Attenuation::Quadratic {
            c1: non_negative("c1", c1)?,
            c2: non_negative("c2", c2)?,
            c3: non_negative("c3", c3)?,
        };
        a.validate()?;
        Ok(a)
    }

    /// Checks the coefficients of a [`Attenuation::Quadratic`] built directly (as by serde).
    ///
    /// ```
    /// use luz::light::Attenuation;
    /// let bad = Attenuation::Quadratic { c1: -1.0, c2: 0.0, c3: 1.0 };
    /// assert!(bad.validate().is_err());
    /// assert!(Attenuation::InverseSquare.validate().is_ok());
    /// ```
    pub fn validate(&self) -> Result<()> {
        if let Attenuation::Quadratic { c1, c2, c3 } = *self {
            non_negative("c1", c1)?;
            non_negative("c2", c2)?;
            non_negative("c3", c3)?;
            if c1 + c2 + c3 == 0.0 {
                return Err(Error::Degenerate {
                    what: "attenuation c1 = c2 = c3 = 0 divides by zero",
                });
            }
        }
        Ok(())
    }

    /// The factor f_at at distance d > 0 from the source (dimensionless for `None` and
    /// `Quadratic`; 1/m² for `InverseSquare`).
    ///
    /// ```
    /// use luz::light::Attenuation;
    /// assert_eq!(Attenuation::InverseSquare.factor(2.0)?, 0.25);
    /// assert_eq!(Attenuation::None.factor(2.0)?, 1.0);
    /// assert!(Attenuation::InverseSquare.factor(0.0).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn factor(&self, distance: f64) -> Result<f64> {
        let d = positive("d", distance)?;
        self.validate()?;
        Ok(self.factor_of_valid(d))
    }

    /// [`Attenuation::factor`] for coefficients validated when the light was made, at d > 0:
    /// what a light's `incidence` uses, without validating again on every call.
    #[inline]
    fn factor_of_valid(&self, d: f64) -> f64 {
        match *self {
            Attenuation::None => 1.0,
            Attenuation::InverseSquare => 1.0 / (d * d),
            Attenuation::Quadratic { c1, c2, c3 } => (1.0 / (c1 + c2 * d + c3 * d * d)).min(1.0),
        }
    }
}

/// What a light source delivers to one surface point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Incidence {
    /// Unit vector from the point towards the light: the L of the local models (§6.3).
    pub to_light: DVec3,
    /// Distance to the light, `None` for a distant source.
    pub distance: Option<f64>,
    /// The source's own intensity I.
    pub source_intensity: f64,
    /// The attenuation factor f_at (1 for a distant source).
    pub attenuation: f64,
    /// The spot factor cos^c θ (1 for non-spot sources, 0 outside a spot's cone).
    pub spot_factor: f64,
    /// What reaches the point: I · f_at · spot factor.
    pub intensity: f64,
}

/// A distant source (§6.2): parallel light flowing in one direction with constant intensity,
/// the same at every point; N·L is constant over a flat face (Observation 6.7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DistantLight {
    direction: DVec3,
    intensity: f64,
}

impl DistantLight {
    /// A distant source whose light travels along `direction` (normalised here) with intensity
    /// I ≥ 0. Errors: a zero direction, a negative intensity.
    ///
    /// ```
    /// use luz::light::DistantLight;
    /// use glam::DVec3;
    /// let sun = DistantLight::new(DVec3::new(0.0, -2.0, 0.0), 1.0)?;
    /// let inc = sun.incidence(DVec3::ZERO);
    /// assert_eq!(inc.to_light, DVec3::Y);
    /// assert_eq!(inc.distance, None);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(direction: DVec3, intensity: f64) -> Result<Self> {
        Ok(Self {
            direction: unit("direction", direction)?,
            intensity: non_negative("I", intensity)?,
        })
    }

    /// The unit direction in which the light travels.
    ///
    /// ```
    /// use luz::light::DistantLight;
    /// use glam::DVec3;
    /// let sun = DistantLight::new(DVec3::new(0.0, -2.0, 0.0), 0.8)?;
    /// assert_eq!(sun.direction(), -DVec3::Y);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn direction(&self) -> DVec3 {
        self.direction
    }

    /// The intensity I.
    ///
    /// ```
    /// use luz::light::DistantLight;
    /// use glam::DVec3;
    /// let sun = DistantLight::new(DVec3::new(0.0, -2.0, 0.0), 0.8)?;
    /// assert_eq!(sun.intensity(), 0.8);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn intensity(&self) -> f64 {
        self.intensity
    }

    /// The light at any point: L = −direction, no attenuation.
    ///
    /// ```
    /// use luz::light::DistantLight;
    /// use glam::DVec3;
    /// let sun = DistantLight::new(DVec3::new(0.0, -2.0, 0.0), 0.8)?;
    /// let inc = sun.incidence(DVec3::new(7.0, 0.0, 1.0));
    /// assert_eq!((inc.to_light, inc.intensity, inc.attenuation), (DVec3::Y, 0.8, 1.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[inline]
    pub fn incidence(&self, _point: DVec3) -> Incidence {
        Incidence {
            to_light: -self.direction,
            distance: None,
            source_intensity: self.intensity,
            attenuation: 1.0,
            spot_factor: 1.0,
            intensity: self.intensity,
        }
    }
}

/// A point (punctual) source (§6.2): light spreading radially from a position, weakened by an
/// [`Attenuation`] factor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointLight {
    position: DVec3,
    intensity: f64,
    attenuation: Attenuation,
}

impl PointLight {
    /// A point source at `position` with intensity I ≥ 0 in every direction.
    /// Errors: a non-finite position, a negative intensity, bad attenuation coefficients.
    ///
    /// ```
    /// use luz::light::{Attenuation, PointLight};
    /// use glam::DVec3;
    /// let lamp = PointLight::new(DVec3::new(0.0, 3.0, 0.0), 90.0, Attenuation::InverseSquare)?;
    /// let inc = lamp.incidence(DVec3::ZERO)?;
    /// assert_eq!(inc.distance, Some(3.0));
    /// assert!((inc.intensity - 10.0).abs() < 1e-12); // 90/3²
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(position: DVec3, intensity: f64, attenuation: Attenuation) -> Result<Self> {
        finite_point("position", position)?;
        attenuation.validate()?;
        Ok(Self {
            position,
            intensity: non_negative("I", intensity)?,
            attenuation,
        })
    }

    /// The source's position.
    ///
    /// ```
    /// use luz::light::{Attenuation, PointLight};
    /// use glam::DVec3;
    /// let lamp = PointLight::new(DVec3::new(1.0, 2.0, 3.0), 5.0, Attenuation::InverseSquare)?;
    /// assert_eq!(lamp.position(), DVec3::new(1.0, 2.0, 3.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn position(&self) -> DVec3 {
        self.position
    }

    /// The intensity I.
    ///
    /// ```
    /// use luz::light::{Attenuation, PointLight};
    /// use glam::DVec3;
    /// let lamp = PointLight::new(DVec3::new(1.0, 2.0, 3.0), 5.0, Attenuation::InverseSquare)?;
    /// assert_eq!(lamp.intensity(), 5.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn intensity(&self) -> f64 {
        self.intensity
    }

    /// The attenuation model.
    ///
    /// ```
    /// use luz::light::{Attenuation, PointLight};
    /// use glam::DVec3;
    /// let lamp = PointLight::new(DVec3::new(1.0, 2.0, 3.0), 5.0, Attenuation::InverseSquare)?;
    /// assert_eq!(lamp.attenuation(), Attenuation::InverseSquare);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn attenuation(&self) -> Attenuation {
        self.attenuation
    }

    /// The light reaching `point`: L = (S − P)/|S − P|, intensity I · f_at(|S − P|).
    ///
    /// ```
    /// use luz::light::{Attenuation, PointLight};
    /// use glam::DVec3;
    /// let lamp = PointLight::new(DVec3::new(1.0, 2.0, 3.0), 5.0, Attenuation::InverseSquare)?;
    /// let inc = lamp.incidence(DVec3::new(1.0, 2.0, 1.0))?; // 2 below in z
    /// assert_eq!((inc.to_light, inc.intensity), (DVec3::Z, 1.25));
    /// # Ok::<(), luz::Error>(())
    /// ```
    /// Errors: the point at the source itself (no direction).
    #[inline]
    pub fn incidence(&self, point: DVec3) -> Result<Incidence> {
        let (to_light, d) = direction_and_distance(self.position, point)?;
        // Validated by `new`; d > 0 and finite by `direction_and_distance`.
        let f = self.attenuation.factor_of_valid(d);
        Ok(Incidence {
            to_light,
            distance: Some(d),
            source_intensity: self.intensity,
            attenuation: f,
            spot_factor: 1.0,
            intensity: self.intensity * f,
        })
    }
}

/// A spot source (§6.2; Warn's model in Foley §16.1.6): a cone of light from `position` around
/// the unit `axis` with half-aperture γ, intensity I cos^c θ for θ ∈ [0, γ] and 0 outside, where θ
/// is the angle between the axis and the direction from the source to the lit point and c is the
/// spot exponent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpotLight {
    position: DVec3,
    axis: DVec3,
    aperture: f64,
    exponent: f64,
    intensity: f64,
    attenuation: Attenuation,
}

impl SpotLight {
    /// A spot at `position` pointing along `axis` (normalised here), half-aperture
    /// γ ∈ (0, π/2] rad, exponent c ≥ 0, intensity I ≥ 0.
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::new(0.0, 2.0, 0.0), -DVec3::Y, 0.5, 2.0, 10.0,
    ///                           Attenuation::None)?;
    /// assert_eq!(spot.incidence(DVec3::ZERO)?.intensity, 10.0); // on the axis, cos θ = 1
    /// assert_eq!(spot.incidence(DVec3::new(5.0, 0.0, 0.0))?.intensity, 0.0); // outside
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(
        position: DVec3,
        axis: DVec3,
        aperture: f64,
        exponent: f64,
        intensity: f64,
        attenuation: Attenuation,
    ) -> Result<Self> {
        finite_point("position", position)?;
        attenuation.validate()?;
        let aperture = in_range(
            "gamma",
            aperture,
            f64::MIN_POSITIVE,
            FRAC_PI_2,
            "a half-aperture in (0, π/2] rad",
        )?;
        Ok(Self {
            position,
            axis: unit("axis", axis)?,
            aperture,
            exponent: non_negative("c", exponent)?,
            intensity: non_negative("I", intensity)?,
            attenuation,
        })
    }

    /// The source's position.
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::ZERO, DVec3::new(0.0, -3.0, 0.0), 0.5, 4.0, 2.0, Attenuation::None)?;
    /// assert_eq!(spot.position(), DVec3::ZERO);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn position(&self) -> DVec3 {
        self.position
    }

    /// The unit axis d of the cone.
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::ZERO, DVec3::new(0.0, -3.0, 0.0), 0.5, 4.0, 2.0, Attenuation::None)?;
    /// assert_eq!(spot.axis(), -DVec3::Y);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn axis(&self) -> DVec3 {
        self.axis
    }

    /// The half-aperture γ (rad).
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::ZERO, DVec3::new(0.0, -3.0, 0.0), 0.5, 4.0, 2.0, Attenuation::None)?;
    /// assert_eq!(spot.aperture(), 0.5);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn aperture(&self) -> f64 {
        self.aperture
    }

    /// The spot exponent c.
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::ZERO, DVec3::new(0.0, -3.0, 0.0), 0.5, 4.0, 2.0, Attenuation::None)?;
    /// assert_eq!(spot.exponent(), 4.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn exponent(&self) -> f64 {
        self.exponent
    }

    /// The spot's fall-off at a point: cos^c θ if θ ≤ γ, else 0, where cos θ = d·(P − S)/|P − S|.
    /// Errors: the point at the source.
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::ZERO, DVec3::X, 1.0, 2.0, 1.0, Attenuation::None)?;
    /// let f = spot.spot_factor(DVec3::new(1.0, 1.0, 0.0))?; // θ = 45°: cos² = 1/2
    /// assert!((f - 0.5).abs() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn spot_factor(&self, point: DVec3) -> Result<f64> {
        let (to_light, _) = direction_and_distance(self.position, point)?;
        let cos_theta = (-to_light).dot(self.axis).clamp(-1.0, 1.0);
        // Compare angles through cosines: θ ≤ γ ⇔ cos θ ≥ cos γ (both in [0, π]).
        Ok(if cos_theta >= self.aperture.cos() && cos_theta > 0.0 {
            cos_theta.powf(self.exponent)
        } else {
            0.0
        })
    }

    /// The light reaching `point`: I · f_at(d) · cos^c θ, zero outside the cone.
    ///
    /// ```
    /// use luz::light::{Attenuation, SpotLight};
    /// use glam::DVec3;
    /// let spot = SpotLight::new(DVec3::ZERO, DVec3::new(0.0, -3.0, 0.0), 0.5, 4.0, 2.0, Attenuation::None)?;
    /// assert_eq!(spot.incidence(DVec3::new(0.0, -1.0, 0.0))?.intensity, 2.0);
    /// assert_eq!(spot.incidence(DVec3::new(1.0, -1.0, 0.0))?.intensity, 0.0); // 45° > 0.5 rad
    /// # Ok::<(), luz::Error>(())
    /// ```
    /// Errors: the point at the source.
    #[inline]
    pub fn incidence(&self, point: DVec3) -> Result<Incidence> {
        let (to_light, d) = direction_and_distance(self.position, point)?;
        let f = self.attenuation.factor_of_valid(d);
        let s = self.spot_factor(point)?;
        Ok(Incidence {
            to_light,
            distance: Some(d),
            source_intensity: self.intensity,
            attenuation: f,
            spot_factor: s,
            intensity: self.intensity * f * s,
        })
    }
}

/// The emitting shape of an extended source.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AreaShape {
    /// The parallelogram `corner + u·edge_u + v·edge_v`, u, v ∈ [0, 1] (a rectangle when the
    /// edges are perpendicular).
    Rectangle {
        /// One corner.
        corner: DVec3,
        /// The first edge from the corner.
        edge_u: DVec3,
        /// The second edge from the corner.
        edge_v: DVec3,
    },
    /// The disc of `radius` around `center` in the plane with normal `normal`.
    Disc {
        /// The disc's centre.
        center: DVec3,
        /// The disc's normal (any length but zero).
        normal: DVec3,
        /// The disc's radius (> 0).
        radius: f64,
    },
}

/// An extended (distributed) source (§6.2): a rectangle or a disc whose intensity I is shared
/// among sample points, so that an occluder casts a penumbra. Sampling is stratified and
/// deterministic for a given seed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AreaLight {
    shape: AreaShape,
    intensity: f64,
    attenuation: Attenuation,
}

impl AreaLight {
    /// An extended source of total intensity I ≥ 0. Errors: a zero-area shape (parallel or zero
    /// edges, a radius ≤ 0, a zero normal), a negative intensity, bad attenuation.
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let panel = AreaLight::new(AreaShape::Rectangle { corner: DVec3::ZERO, edge_u: DVec3::X,
    ///     edge_v: DVec3::Z }, 8.0, Attenuation::None)?;
    /// assert_eq!(panel.area(), 1.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(shape: AreaShape, intensity: f64, attenuation: Attenuation) -> Result<Self> {
        attenuation.validate()?;
        match shape {
            AreaShape::Rectangle {
                corner,
                edge_u,
                edge_v,
            } => {
                finite_point("corner", corner)?;
                finite_point("edge_u", edge_u)?;
                finite_point("edge_v", edge_v)?;
                if edge_u.cross(edge_v).length_squared() == 0.0 {
                    return Err(Error::Degenerate {
                        what: "the rectangle's edges are zero or parallel (zero area)",
                    });
                }
            }
            AreaShape::Disc {
                center,
                normal,
                radius,
            } => {
                finite_point("center", center)?;
                unit("normal", normal)?;
                positive("radius", radius)?;
            }
        }
        Ok(Self {
            shape,
            intensity: non_negative("I", intensity)?,
            attenuation,
        })
    }

    /// The emitting shape.
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let shape = AreaShape::Rectangle { corner: DVec3::ZERO, edge_u: DVec3::X * 2.0, edge_v: DVec3::Z };
    /// let panel = AreaLight::new(shape, 3.0, Attenuation::None)?;
    /// assert_eq!(panel.shape(), shape);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn shape(&self) -> AreaShape {
        self.shape
    }

    /// The total intensity I.
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let shape = AreaShape::Rectangle { corner: DVec3::ZERO, edge_u: DVec3::X * 2.0, edge_v: DVec3::Z };
    /// let panel = AreaLight::new(shape, 3.0, Attenuation::None)?;
    /// assert_eq!(panel.intensity(), 3.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn intensity(&self) -> f64 {
        self.intensity
    }

    /// The area of the emitting shape: |u × v| or π r².
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let shape = AreaShape::Rectangle { corner: DVec3::ZERO, edge_u: DVec3::X * 2.0, edge_v: DVec3::Z };
    /// let panel = AreaLight::new(shape, 3.0, Attenuation::None)?;
    /// assert_eq!(panel.area(), 2.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn area(&self) -> f64 {
        match self.shape {
            AreaShape::Rectangle { edge_u, edge_v, .. } => edge_u.cross(edge_v).length(),
            AreaShape::Disc { radius, .. } => PI * radius * radius,
        }
    }

    /// `count` points on the source, stratified: a k × k grid of jittered cells with
    /// k = ⌈√count⌉, the first `count` cells taken in order, jitter drawn from a SplitMix64
    /// stream started at `seed`. The same arguments always give the same points. On a disc the
    /// square is mapped by Shirley and Chiu's concentric map, which keeps the strata compact.
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let disc = AreaLight::new(AreaShape::Disc { center: DVec3::ZERO, normal: DVec3::Y,
    ///     radius: 2.0 }, 1.0, Attenuation::None)?;
    /// let pts = disc.sample_points(16, 7);
    /// assert_eq!(pts, disc.sample_points(16, 7));
    /// assert!(pts.iter().all(|p| p.y.abs() < 1e-12 && p.length() <= 2.0 + 1e-12));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn sample_points(&self, count: usize, seed: u64) -> Vec<DVec3> {
        let k = (count as f64).sqrt().ceil().max(1.0) as usize;
        let mut rng = SplitMix64(seed);
        (0..count)
            .map(|i| {
                let (row, col) = (i / k, i % k);
                let u = (col as f64 + rng.next_unit()) / k as f64;
                let v = (row as f64 + rng.next_unit()) / k as f64;
                self.point_at(u, v)
            })
            .collect()
    }

    /// The point of the source at parameters (u, v) ∈ [0, 1]²: corner + u·edge_u + v·edge_v on a
    /// rectangle, the concentric map of (u, v) on a disc.
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let shape = AreaShape::Rectangle { corner: DVec3::ZERO, edge_u: DVec3::X * 2.0, edge_v: DVec3::Z };
    /// let panel = AreaLight::new(shape, 3.0, Attenuation::None)?;
    /// assert_eq!(panel.point_at(0.5, 1.0), DVec3::new(1.0, 0.0, 1.0));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn point_at(&self, u: f64, v: f64) -> DVec3 {
        match self.shape {
            AreaShape::Rectangle {
                corner,
                edge_u,
                edge_v,
            } => corner + u * edge_u + v * edge_v,
            AreaShape::Disc {
                center,
                normal,
                radius,
            } => {
                let (t1, t2) = normal.normalize().any_orthonormal_pair();
                let (x, y) = concentric_disc(u, v);
                center + radius * (x * t1 + y * t2)
            }
        }
    }

    /// The source as `count` point sources at [`sample_points`](Self::sample_points), each with
    /// intensity I/count and the source's attenuation. `count` = 0 is an error.
    ///
    /// ```
    /// use luz::light::{AreaLight, AreaShape, Attenuation};
    /// use glam::DVec3;
    /// let panel = AreaLight::new(AreaShape::Rectangle { corner: DVec3::ZERO, edge_u: DVec3::X,
    ///     edge_v: DVec3::Z }, 8.0, Attenuation::None)?;
    /// let lamps = panel.point_lights(4, 1)?;
    /// assert_eq!(lamps.iter().map(|l| l.intensity()).sum::<f64>(), 8.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn point_lights(&self, count: usize, seed: u64) -> Result<Vec<PointLight>> {
        if count == 0 {
            return Err(Error::Domain {
                name: "samples",
                value: 0.0,
                expected: "at least 1 sample",
            });
        }
        let share = self.intensity / count as f64;
        self.sample_points(count, seed)
            .into_iter()
            .map(|p| PointLight::new(p, share, self.attenuation))
            .collect()
    }
}

/// Any of the chapter's sources that can be evaluated at a point directly. (An [`AreaLight`] is
/// first turned into point sources with [`AreaLight::point_lights`].)
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Light {
    /// See [`DistantLight`].
    Distant(DistantLight),
    /// See [`PointLight`].
    Point(PointLight),
    /// See [`SpotLight`].
    Spot(SpotLight),
}

impl Light {
    /// What this source delivers to `point`. Errors: the point at a point or spot source.
    ///
    /// ```
    /// use luz::light::{Attenuation, Light, PointLight};
    /// use glam::DVec3;
    /// let l = Light::Point(PointLight::new(DVec3::Z, 4.0, Attenuation::None)?);
    /// assert_eq!(l.incidence(DVec3::ZERO)?.to_light, DVec3::Z);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[inline(always)]
    pub fn incidence(&self, point: DVec3) -> Result<Incidence> {
        match self {
            Light::Distant(l) => Ok(l.incidence(point)),
            Light::Point(l) => l.incidence(point),
            Light::Spot(l) => l.incidence(point),
        }
    }

    /// Where the source is: `None` for a distant source, which has no position.
    ///
    /// ```
    /// use luz::light::{Attenuation, DistantLight, Light, PointLight};
    /// use glam::DVec3;
    /// let lamp = Light::Point(PointLight::new(DVec3::Y, 4.0, Attenuation::None)?);
    /// assert_eq!(lamp.position(), Some(DVec3::Y));
    /// let sun = Light::Distant(DistantLight::new(-DVec3::Y, 1.0)?);
    /// assert_eq!(sun.position(), None);
    /// # Ok::<(), luz::Error>(())
    /// ```
    #[must_use]
    pub fn position(&self) -> Option<DVec3> {
        match self {
            Light::Distant(_) => None,
            Light::Point(l) => Some(l.position()),
            Light::Spot(l) => Some(l.position()),
        }
    }
}

fn finite_point(name: &'static str, p: DVec3) -> Result<()> {
    if p.is_finite() {
        Ok(())
    } else {
        Err(Error::Domain {
            name,
            value: [p.x, p.y, p.z]
                .into_iter()
                .find(|c| !c.is_finite())
                .unwrap_or(f64::NAN),
            expected: "finite coordinates",
        })
    }
}

/// Unit vector from `point` to `source`, and the distance.
#[inline]
fn direction_and_distance(source: DVec3, point: DVec3) -> Result<(DVec3, f64)> {
    let v = source - point;
    let d = v.length();
    if !(d.is_finite() && d > 0.0) {
        return Err(Error::Degenerate {
            what: "the lit point is at the light source (no direction to the light)",
        });
    }
    Ok((v / d, d))
}

/// Shirley & Chiu (1997), "A low distortion map between disk and square": [0,1]² → unit disc.
fn concentric_disc(u: f64, v: f64) -> (f64, f64) {
    let (a, b) = (2.0 * u - 1.0, 2.0 * v - 1.0);
    if a == 0.0 && b == 0.0 {
        return (0.0, 0.0);
    }
    let (r, phi) = if a.abs() > b.abs() {
        (a, PI / 4.0 * (b / a))
    } else {
        (b, PI / 2.0 - PI / 4.0 * (a / b))
    };
    (r * phi.cos(), r * phi.sin())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concentric_map_stays_in_the_disc_and_hits_the_rim() {
        for i in 0..=10 {
            for j in 0..=10 {
                let (x, y) = concentric_disc(i as f64 / 10.0, j as f64 / 10.0);
                assert!(x * x + y * y <= 1.0 + 1e-12);
            }
        }
        let (x, y) = concentric_disc(1.0, 0.5);
        assert!((x - 1.0).abs() < 1e-15 && y.abs() < 1e-15);
    }
}
