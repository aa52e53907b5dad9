//! A pinhole camera: position, look-at point, up vector, vertical field of view and image size.
//! It gives the view and projection matrices of the rasterised displays and the primary rays of
//! the tracer, so both see the same picture.

use crate::error::{Error, Result, in_range};
use crate::intersect::Ray;
use crate::report::Texts;
use glam::{DMat4, DVec3, DVec4};
use serde::{Deserialize, Serialize};

/// A pinhole camera. Build it with [`Camera::new`] (or deserialize it and call
/// [`Camera::validate`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// Where the eye is.
    pub position: DVec3,
    /// The point it looks at.
    pub look_at: DVec3,
    /// The world's up direction (any length; not parallel to the view direction).
    pub up: DVec3,
    /// Vertical field of view in degrees, in (0, 180).
    pub vfov: f64,
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
}

impl Camera {
    /// A camera, checked. Errors: a non-finite position, the eye at the look-at point, an up
    /// vector parallel to the view, a field of view outside (0°, 180°), a zero image size.
    ///
    /// ```
    /// use luz::camera::Camera;
    /// use glam::DVec3;
    /// let cam = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 60.0, 64, 48)?;
    /// assert!(Camera::new(DVec3::ZERO, DVec3::ZERO, DVec3::Y, 60.0, 64, 48).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(
        position: DVec3,
        look_at: DVec3,
        up: DVec3,
        vfov: f64,
        width: usize,
        height: usize,
    ) -> Result<Self> {
        let c = Self {
            position,
            look_at,
            up,
            vfov,
            width,
            height,
        };
        c.validate()?;
        Ok(c)
    }

    /// Checks a camera built directly (as by serde). See [`Camera::new`].
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let mut c = Camera::new(DVec3::Z, DVec3::ZERO, DVec3::Y, 60.0, 8, 8)?;
    /// c.up = DVec3::Z;
    /// assert!(c.validate().is_err()); // up parallel to the view
    /// c.up = DVec3::ZERO;
    /// assert!(c.validate().is_err()); // no up at all
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn validate(&self) -> Result<()> {
        if !(self.position.is_finite() && self.look_at.is_finite() && self.up.is_finite()) {
            return Err(Error::invalid(
                "camera",
                Texts::by(|l| {
                    l.pick(
                        "position, look_at and up must be finite",
                        "position, look_at e up devem ser finitos",
                    )
                    .into()
                }),
            ));
        }
        let view = self.look_at - self.position;
        if !view.length().is_finite() {
            return Err(Error::invalid(
                "camera.look_at",
                Texts::by(|l| {
                    l.pick(
                        "is too far from position (the distance overflows)",
                        "está longe demais de position (a distância passa do maior número representável)",
                    )
                    .into()
                }),
            ));
        }
        let forward = view.try_normalize().ok_or_else(|| {
            Error::invalid(
                "camera.look_at",
                Texts::by(|l| {
                    l.pick(
                        "is the camera's own position",
                        "é a própria posição da câmera",
                    )
                    .into()
                }),
            )
        })?;
        // Up is normalised first, so that neither a zero nor a huge nor a tiny vector passes.
        let parallel = self
            .up
            .try_normalize()
            .is_none_or(|up| forward.cross(up).length_squared() < 1e-20);
        if parallel {
            let up = self.up.to_array();
            return Err(Error::invalid(
                "camera.up",
                Texts::by(|l| {
                    format!(
                        "{} {}",
                        l.vector(&up),
                        l.pick(
                            "is zero or parallel to the view direction",
                            "é nulo ou paralelo à direção de visão",
                        )
                    )
                }),
            ));
        }
        let in_camera = |e: Error| Error::invalid("camera", Texts::by(|l| e.message(l)));
        in_range("vfov", self.vfov, 1e-6, 180.0 - 1e-6, "degrees in (0, 180)")
            .map_err(in_camera)?;
        crate::image::Image::check_size(self.width, self.height)
            .map(|_| ())
            .map_err(in_camera)
    }

    /// The orthonormal frame (right, up, forward) of the camera.
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 60.0, 8, 8)?;
    /// assert_eq!(c.frame(), (DVec3::X, DVec3::Y, -DVec3::Z));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn frame(&self) -> (DVec3, DVec3, DVec3) {
        let forward = (self.look_at - self.position).normalize();
        let right = forward.cross(self.up).normalize();
        (right, right.cross(forward), forward)
    }

    /// The width over the height.
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// assert_eq!(Camera::new(DVec3::Z, DVec3::ZERO, DVec3::Y, 60.0, 64, 32)?.aspect(), 2.0);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn aspect(&self) -> f64 {
        self.width as f64 / self.height as f64
    }

    /// The primary ray through the point (px, py) of the image plane, in pixel units from the
    /// top-left corner (the centre of pixel (i, j) is (i + ½, j + ½)). Unit direction.
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 60.0, 8, 8)?;
    /// let r = c.ray(4.0, 4.0); // the centre of the image
    /// assert!((r.direction - -DVec3::Z).length() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn ray(&self, px: f64, py: f64) -> Ray {
        self.rays().ray(px, py)
    }

    /// A generator of primary rays with the camera's frame computed once; its rays are those of
    /// [`Camera::ray`].
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 60.0, 8, 6)?;
    /// let g = c.rays();
    /// assert!((g.ray(1.5, 2.5).direction - c.ray(1.5, 2.5).direction).length() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn rays(&self) -> PrimaryRays {
        let (right, up, forward) = self.frame();
        let h = (self.vfov.to_radians() / 2.0).tan();
        PrimaryRays {
            origin: self.position,
            right: right * (h * self.aspect()),
            up: up * h,
            forward,
            inv_w: 2.0 / self.width as f64,
            inv_h: 2.0 / self.height as f64,
        }
    }

    /// The view matrix (world to camera, right-handed, looking down −z).
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 60.0, 8, 8)?;
    /// assert!((c.view().transform_point3(DVec3::ZERO) - DVec3::new(0.0, 0.0, -5.0)).length() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn view(&self) -> DMat4 {
        let (r, u, f) = self.frame();
        let e = self.position;
        DMat4::from_cols(
            DVec4::new(r.x, u.x, -f.x, 0.0),
            DVec4::new(r.y, u.y, -f.y, 0.0),
            DVec4::new(r.z, u.z, -f.z, 0.0),
            DVec4::new(-r.dot(e), -u.dot(e), f.dot(e), 1.0),
        )
    }

    /// The projection matrix (camera to clip space, depth in [0, 1]) with the given near and
    /// far planes.
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::{DVec3, DVec4};
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 90.0, 8, 8)?;
    /// let clip = c.projection(1.0, 10.0) * DVec4::new(0.0, 0.0, -1.0, 1.0);
    /// assert!((clip.z / clip.w).abs() < 1e-15); // the near plane maps to depth 0
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn projection(&self, near: f64, far: f64) -> DMat4 {
        // The right-handed perspective with depth in [0, 1]: z = −near ↦ 0, z = −far ↦ 1.
        let f = 1.0 / (self.vfov.to_radians() / 2.0).tan();
        let k = far / (near - far);
        DMat4::from_cols(
            DVec4::new(f / self.aspect(), 0.0, 0.0, 0.0),
            DVec4::new(0.0, f, 0.0, 0.0),
            DVec4::new(0.0, 0.0, k, -1.0),
            DVec4::new(0.0, 0.0, k * near, 0.0),
        )
    }

    /// The viewport matrix: clip-space x, y ∈ [−1, 1] to pixels (x to the right from 0 to
    /// width, y down from 0 to height), depth kept.
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let c = Camera::new(DVec3::Z, DVec3::ZERO, DVec3::Y, 60.0, 64, 32)?;
    /// assert_eq!(c.viewport().transform_point3(DVec3::new(-1.0, 1.0, 0.5)), DVec3::new(0.0, 0.0, 0.5));
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn viewport(&self) -> DMat4 {
        let (w, h) = (self.width as f64, self.height as f64);
        DMat4::from_cols(
            DVec4::new(w / 2.0, 0.0, 0.0, 0.0),
            DVec4::new(0.0, -h / 2.0, 0.0, 0.0),
            DVec4::new(0.0, 0.0, 1.0, 0.0),
            DVec4::new(w / 2.0, h / 2.0, 0.0, 1.0),
        )
    }
}

/// Primary rays of a camera, its frame precomputed (see [`Camera::rays`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrimaryRays {
    origin: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    inv_w: f64,
    inv_h: f64,
}

impl PrimaryRays {
    /// The ray through image point (px, py), pixel units from the top-left corner: direction
    /// normalise(forward + s_x right + s_y up), s_x = (2px/W − 1) tan(fov/2) aspect,
    /// s_y = (1 − 2py/H) tan(fov/2).
    ///
    /// ```
    /// # use luz::camera::Camera; use glam::DVec3;
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 90.0, 2, 2)?;
    /// let d = c.rays().ray(2.0, 1.0).direction; // right edge, middle: 45° to the right
    /// assert!((d - DVec3::new(1.0, 0.0, -1.0).normalize()).length() < 1e-15);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn ray(&self, px: f64, py: f64) -> Ray {
        let sx = px * self.inv_w - 1.0;
        let sy = 1.0 - py * self.inv_h;
        Ray {
            origin: self.origin,
            direction: (self.forward + sx * self.right + sy * self.up).normalize(),
        }
    }

    /// The rays through the pixel centres of image row `y`, (x + ½, y + ½) for x = 0, 1, …,
    /// into `out` (one per element): [`PrimaryRays::ray`]'s rays bit for bit, but eight at a
    /// time, so that their square roots and divisions run side by side instead of each waiting
    /// on the last.
    ///
    /// ```
    /// # use luz::camera::Camera; use luz::intersect::Ray; use glam::DVec3;
    /// let c = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 60.0, 11, 6)?;
    /// let g = c.rays();
    /// let mut row = vec![Ray { origin: DVec3::ZERO, direction: DVec3::Z }; 11];
    /// g.row(4, &mut row);
    /// for (x, r) in row.iter().enumerate() {
    ///     assert_eq!(*r, g.ray(x as f64 + 0.5, 4.5));
    /// }
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn row(&self, y: usize, out: &mut [Ray]) {
        const LANES: usize = 8;
        let sy = 1.0 - (y as f64 + 0.5) * self.inv_h;
        for (c, chunk) in out.chunks_mut(LANES).enumerate() {
            let (mut dx, mut dy, mut dz) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            for i in 0..LANES {
                let px = (c * LANES + i) as f64 + 0.5;
                let d = self.forward + (px * self.inv_w - 1.0) * self.right + sy * self.up;
                (dx[i], dy[i], dz[i]) = (d.x, d.y, d.z);
            }
            // glam's normalize: d · (1 / √(d·d)), d·d summed x, y, z.
            let mut k = [0.0; LANES];
            for i in 0..LANES {
                k[i] = 1.0 / (dx[i] * dx[i] + dy[i] * dy[i] + dz[i] * dz[i]).sqrt();
            }
            for (i, r) in chunk.iter_mut().enumerate() {
                *r = Ray {
                    origin: self.origin,
                    direction: DVec3::new(dx[i] * k[i], dy[i] * k[i], dz[i] * k[i]),
                };
            }
        }
    }
}
