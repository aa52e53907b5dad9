//! Images: a linear RGB buffer, the tone mapping that turns it into 8-bit sRGB-like values, and
//! PNG/PPM encoding into memory (writing files is the command line's job).
//!
//! Tone mapping, stated once: each linear channel value v is scaled by the exposure, clamped to
//! [0, 1], raised to 1/2.2 (a plain display gamma, close to sRGB) and rounded to 0–255.

use crate::error::{Error, Result};

/// A linear RGB image, row-major from the top-left corner.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    width: usize,
    height: usize,
    pixels: Vec<[f64; 3]>,
}

/// The largest image accepted, in pixels (about 64 megapixels).
pub const MAX_PIXELS: usize = 1 << 26;

impl Image {
    /// A black image. Errors: a zero dimension, or more than [`MAX_PIXELS`] pixels.
    ///
    /// ```
    /// use luz::image::Image;
    /// assert_eq!(Image::new(4, 3)?.pixel(3, 2), [0.0; 3]);
    /// assert!(Image::new(0, 3).is_err());
    /// assert!(Image::new(100_000, 100_000).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn new(width: usize, height: usize) -> Result<Self> {
        let n = Self::check_size(width, height)?;
        Ok(Self {
            width,
            height,
            pixels: vec![[0.0; 3]; n],
        })
    }

    /// The number of pixels of a `width` × `height` image, or the error [`Image::new`] gives
    /// for that size, without allocating it.
    ///
    /// ```
    /// use luz::image::Image;
    /// assert_eq!(Image::check_size(640, 480)?, 307_200);
    /// assert!(Image::check_size(0, 3).is_err());
    /// assert!(Image::check_size(usize::MAX, 2).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn check_size(width: usize, height: usize) -> Result<usize> {
        if width == 0 || height == 0 {
            return Err(Error::Domain {
                name: "width × height",
                value: width as f64 * height as f64,
                expected: "at least 1 × 1 pixels",
            });
        }
        match width.checked_mul(height) {
            Some(n) if n <= MAX_PIXELS => Ok(n),
            _ => Err(Error::Domain {
                name: "width × height",
                value: width as f64 * height as f64,
                expected: "at most 2^26 (about 67 million) pixels",
            }),
        }
    }

    /// The width in pixels.
    ///
    /// ```
    /// # use luz::image::Image;
    /// assert_eq!(Image::new(4, 3)?.width(), 4);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn width(&self) -> usize {
        self.width
    }

    /// The height in pixels.
    ///
    /// ```
    /// # use luz::image::Image;
    /// assert_eq!(Image::new(4, 3)?.height(), 3);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn height(&self) -> usize {
        self.height
    }

    /// The pixel at column x, row y (row 0 at the top). Panics outside the image.
    ///
    /// ```
    /// # use luz::image::Image;
    /// let mut im = Image::new(2, 2)?;
    /// im.set(1, 0, [0.5, 0.25, 1.0]);
    /// assert_eq!(im.pixel(1, 0), [0.5, 0.25, 1.0]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn pixel(&self, x: usize, y: usize) -> [f64; 3] {
        self.pixels[y * self.width + x]
    }

    /// Sets the pixel at column x, row y. Panics outside the image.
    ///
    /// ```
    /// # use luz::image::Image;
    /// let mut im = Image::new(2, 2)?;
    /// im.set(0, 1, [1.0; 3]);
    /// assert_eq!(im.pixel(0, 1), [1.0; 3]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn set(&mut self, x: usize, y: usize, rgb: [f64; 3]) {
        self.pixels[y * self.width + x] = rgb;
    }

    /// All pixels, row-major.
    ///
    /// ```
    /// # use luz::image::Image;
    /// assert_eq!(Image::new(2, 3)?.pixels().len(), 6);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn pixels(&self) -> &[[f64; 3]] {
        &self.pixels
    }

    /// All pixels, mutable, row-major.
    ///
    /// ```
    /// # use luz::image::Image;
    /// let mut im = Image::new(2, 1)?;
    /// im.pixels_mut()[1] = [1.0, 0.0, 0.0];
    /// assert_eq!(im.pixel(1, 0), [1.0, 0.0, 0.0]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn pixels_mut(&mut self) -> &mut [[f64; 3]] {
        &mut self.pixels
    }

    /// The image as 8-bit RGB triples, row-major, by [`tone_map`] with the given exposure.
    ///
    /// ```
    /// # use luz::image::Image;
    /// let mut im = Image::new(1, 1)?;
    /// im.set(0, 0, [1.0, 0.5, 0.0]);
    /// assert_eq!(im.to_rgb8(1.0), vec![255, 186, 0]);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn to_rgb8(&self, exposure: f64) -> Vec<u8> {
        ToneMap::new(exposure).apply_pixels(&self.pixels)
    }

    /// The image encoded as a PNG file (8-bit RGB), in memory.
    ///
    /// ```
    /// # use luz::image::Image;
    /// let png = Image::new(2, 2)?.encode_png(1.0)?;
    /// assert_eq!(&png[1..4], b"PNG");
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn encode_png(&self, exposure: f64) -> Result<Vec<u8>> {
        encode_png_rgb8(self.width, self.height, &self.to_rgb8(exposure))
    }

    /// The image encoded as a binary PPM (P6) file, in memory.
    ///
    /// ```
    /// # use luz::image::Image;
    /// let ppm = Image::new(2, 1)?.encode_ppm(1.0);
    /// assert!(ppm.starts_with(b"P6\n2 1\n255\n"));
    /// assert_eq!(ppm.len(), 11 + 6);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn encode_ppm(&self, exposure: f64) -> Vec<u8> {
        encode_ppm_rgb8(self.width, self.height, &self.to_rgb8(exposure))
    }
}

/// 8-bit RGB pixels (row by row, 3 bytes each) encoded as a PNG file, in memory.
/// Precondition: `rgb.len() == 3 · width · height`.
///
/// ```
/// let png = luz::image::encode_png_rgb8(1, 1, &[255, 0, 0])?;
/// assert_eq!(&png[1..4], b"PNG");
/// # Ok::<(), luz::Error>(())
/// ```
pub fn encode_png_rgb8(width: usize, height: usize, rgb: &[u8]) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width as u32, height as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        let failed = |_| Error::Degenerate {
            what: "the PNG encoder failed",
        };
        let mut w = enc.write_header().map_err(failed)?;
        w.write_image_data(rgb).map_err(failed)?;
    }
    Ok(out)
}

/// 8-bit RGB pixels encoded as a binary PPM (P6) file, in memory.
///
/// ```
/// assert_eq!(luz::image::encode_ppm_rgb8(1, 1, &[1, 2, 3]), b"P6\n1 1\n255\n\x01\x02\x03");
/// ```
#[must_use]
pub fn encode_ppm_rgb8(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    let mut out = ppm_header(width, height).into_bytes();
    out.extend_from_slice(rgb);
    out
}

/// The header of a binary PPM (P6) file of 8-bit RGB pixels: what comes before them.
///
/// ```
/// assert_eq!(luz::image::ppm_header(640, 480), "P6\n640 480\n255\n");
/// ```
#[must_use]
pub fn ppm_header(width: usize, height: usize) -> String {
    format!("P6\n{width} {height}\n255\n")
}

/// [`tone_map`] at one exposure, without a power per channel: the 255 thresholds
/// ((L − ½)/255)^2.2 between display levels, found from a table indexed by the value's exponent
/// and top 8 mantissa bits (the level at the bottom of each of these 5,121 buckets, a bucket
/// being narrower than the gap between two thresholds) and one or two comparisons, and the exact
/// formula only for a value within 10⁻⁹ of a threshold — so the result is [`tone_map`]'s, bit
/// for bit.
#[derive(Debug, Clone)]
pub struct ToneMap {
    exposure: f64,
    /// bounds[L]: the smallest exposed value shown as level L (L = 1..=255); bounds[0] = −∞
    /// and bounds[256] = bounds[257] = +∞, so that every level has both its bounds and the
    /// lookups need no range checks.
    bounds: [f64; 258],
    /// buckets[i]: the number of thresholds ≤ the smallest value of bucket i, the values whose
    /// bits shifted right by [`BUCKET_SHIFT`] are [`FIRST_BUCKET`] + i.
    buckets: Vec<u8>,
}

/// Bits of an f64 below a bucket's key: 52 − 8, so a key is the exponent and 8 mantissa bits.
const BUCKET_SHIFT: u32 = 44;
/// The key of 2⁻²⁰ (exponent 1003): below it every value is level 0, as 2⁻²⁰ < (½/255)^2.2.
const FIRST_BUCKET: u64 = 1003 << 8;
/// The key of 1.0 (exponent 1023), the last bucket.
const LAST_BUCKET: u64 = 1023 << 8;

impl ToneMap {
    /// The map at `exposure`.
    ///
    /// ```
    /// use luz::image::{ToneMap, tone_map};
    /// let m = ToneMap::new(1.3);
    /// for k in 0..=10_000 {
    ///     let v = k as f64 / 7_000.0;
    ///     assert_eq!(m.apply(v), tone_map(v, 1.3));
    /// }
    /// ```
    #[must_use]
    pub fn new(exposure: f64) -> Self {
        let mut bounds = [f64::INFINITY; 258];
        bounds[0] = f64::NEG_INFINITY;
        for (level, b) in bounds.iter_mut().enumerate().take(256).skip(1) {
            *b = ((level as f64 - 0.5) / 255.0).powf(2.2);
        }
        let thresholds = &bounds[1..256];
        let buckets = (FIRST_BUCKET..=LAST_BUCKET)
            .map(|key| {
                let lo = f64::from_bits(key << BUCKET_SHIFT);
                thresholds.partition_point(|t| *t <= lo) as u8
            })
            .collect();
        Self {
            exposure,
            bounds,
            buckets,
        }
    }

    /// The display level of a linear value.
    #[must_use]
    #[inline]
    pub fn apply(&self, value: f64) -> u8 {
        let v = value * self.exposure;
        if v.is_nan() || v <= 0.0 {
            return 0;
        }
        let v = v.min(1.0);
        let key = v.to_bits() >> BUCKET_SHIFT;
        if key < FIRST_BUCKET {
            return 0;
        }
        // The number of thresholds ≤ v: the bucket's, plus the one between its bottom and v if
        // there is one (a bucket is narrower than the gap between two thresholds), counted
        // without a branch.
        let below = usize::from(self.buckets[(key - FIRST_BUCKET) as usize]);
        let level = below + usize::from(self.bounds[below + 1] <= v);
        // Near a threshold the two roundings may disagree in the last bit: decide exactly.
        let near = |b: f64| (v - b).abs() <= 1e-9 * v;
        if near(self.bounds[level]) || near(self.bounds[level + 1]) {
            return tone_map(value, self.exposure);
        }
        level as u8
    }

    /// RGB pixels as 8-bit RGB bytes, 3 per pixel, each channel by [`ToneMap::apply`].
    ///
    /// ```
    /// use luz::image::ToneMap;
    /// assert_eq!(ToneMap::new(1.0).apply_pixels(&[[0.0, 1.0, 2.0]]), vec![0, 255, 255]);
    /// ```
    #[must_use]
    pub fn apply_pixels(&self, pixels: &[[f64; 3]]) -> Vec<u8> {
        let mut out = vec![0; 3 * pixels.len()];
        self.apply_pixels_into(pixels, &mut out);
        out
    }

    /// [`ToneMap::apply_pixels`] into `out`, which holds 3 bytes per pixel (extra bytes are
    /// left as they are).
    ///
    /// ```
    /// use luz::image::ToneMap;
    /// let mut out = [9; 6];
    /// ToneMap::new(1.0).apply_pixels_into(&[[0.0, 1.0, 2.0]], &mut out);
    /// assert_eq!(out, [0, 255, 255, 9, 9, 9]);
    /// ```
    pub fn apply_pixels_into(&self, pixels: &[[f64; 3]], out: &mut [u8]) {
        for (p, o) in pixels.iter().zip(out.chunks_exact_mut(3)) {
            o.copy_from_slice(&[self.apply(p[0]), self.apply(p[1]), self.apply(p[2])]);
        }
    }
}

/// One linear channel value to an 8-bit display value: round(255 · clamp(v · exposure, 0, 1)^(1/2.2)).
/// NaN maps to 0.
///
/// ```
/// use luz::image::tone_map;
/// assert_eq!(tone_map(0.0, 1.0), 0);
/// assert_eq!(tone_map(1.0, 1.0), 255);
/// assert_eq!(tone_map(2.0, 1.0), 255); // clamped
/// assert_eq!(tone_map(0.5, 1.0), 186); // 255 · 0.5^(1/2.2) = 186.1
/// assert_eq!(tone_map(f64::NAN, 1.0), 0);
/// ```
pub fn tone_map(value: f64, exposure: f64) -> u8 {
    let v = value * exposure;
    if v.is_nan() || v <= 0.0 {
        return 0;
    }
    (255.0 * v.min(1.0).powf(1.0 / 2.2)).round() as u8
}
