//! glTF's punctual lights (`KHR_lights_punctual`) as phong's [`Light`]s: the mapping stated,
//! each field checked against glTF's own range, no glTF parser needed (the caller reads the
//! file with the crate of its choice and passes the fields and the node's placement).
//!
//! | glTF | phong |
//! | --- | --- |
//! | `type: "directional"` | [`Light::directional`] towards `−direction` (no attenuation, no range: glTF defines none) |
//! | `type: "point"` | [`Light::point`]: `I/d²` (for `d ≥` [`NEAR`]) windowed by `clamp(1 − (d/range)⁴, 0, 1)` |
//! | `type: "spot"` | the point light with [`Cone::smooth`]`(direction, innerConeAngle, outerConeAngle)` |
//! | `color` (linear RGB, default `[1, 1, 1]`) × `intensity` (default 1) | the light's `I_l` per band, rounded once |
//! | `range` (default: none, infinite) | [`Attenuation::with_range`] |
//! | the node's position and its −z axis | `position`, `direction` (world space, from the caller) |
//!
//! glTF's intensity is photometric (candela for point and spot lights, lux for directional
//! ones) and phong's `I_l` is not: the mapping takes the number as it is, so a scene's exposure
//! is the caller's (scale with [`Light::scaled`], or choose the material's coefficients).
//! glTF's `1/d²` is unbounded at the light; phong's is `min(1/d², 1/NEAR²)`
//! ([decision 17](crate#decisions-where-the-lecture-is-silent)): the light stores `I/NEAR²`
//! as its intensity and the lecture's clamped inverse square with `c2 = 1/NEAR²` as its
//! attenuation, whose product is glTF's `I/d²` exactly wherever `d ≥ NEAR` (`NEAR` is a
//! power of two, so neither scaling rounds), and the value at `NEAR` inside it.
//!
//! ```
//! use phong::gltf::{Kind, PunctualLight};
//! use phong::{Material, Rgb, Scene, Vec3};
//! // {"type": "spot", "color": [1, 0.9, 0.8], "intensity": 40, "range": 12,
//! //  "spot": {"outerConeAngle": 0.6}} on a node at (0, 4, 0) looking down (−z turned to −y).
//! let spot = PunctualLight {
//!     kind: Kind::Spot { inner_cone_angle: 0.0, outer_cone_angle: 0.6 },
//!     color: [1.0_f32, 0.9, 0.8],
//!     intensity: 40.0,
//!     range: Some(12.0),
//! };
//! let lights = [spot.light(Vec3::new(0.0, 4.0, 0.0), -Vec3::Y)?];
//! let scene = Scene::new(Rgb::splat(0.0), &lights)?;
//! let m = Material::new(Rgb::splat(0.0), Rgb::splat(0.5), Rgb::splat(0.0), 1.0)?;
//! // Straight below at d = 4: 40·(1 − (4/12)⁴)/4² times R_d = 0.5 (in the red band).
//! let lit = scene.shade(&m, Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 1.0, 1.0));
//! let want = 40.0 * (1.0 - (4.0_f32 / 12.0).powi(4)) / 16.0 * 0.5;
//! assert!((lit[0] - want).abs() <= 4.0 * f32::EPSILON * want);
//! assert_eq!(scene.shade(&m, Vec3::new(0.0, 0.0, 13.0), Vec3::Y, Vec3::Y)[0], 0.0); // beyond the range
//! # Ok::<(), phong::Error>(())
//! ```

use crate::model::error::{Error, Field, coefficient_problem};
use crate::{Attenuation, Cone, Light, Real, Rgb, Spectrum, Vec3};

/// The distance within which a glTF point or spot light's `1/d²` stops growing: 2⁻⁷ = 7.8 mm
/// in glTF's metres ([decision 17](crate#decisions-where-the-lecture-is-silent)). A power of
/// two, so that the mapping is exact; small enough that a lamp's bulb is inside it, large
/// enough that a light of intensity up to `value_limit·NEAR²` (2.8·10¹⁴ in f32) is valid.
pub const NEAR: f64 = 0.007_812_5;

/// A glTF light's `type`, with a spot light's `spot` object.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Kind<T> {
    /// `"directional"`: light along the node's −z axis, from infinitely far.
    Directional,
    /// `"point"`: light in every direction from the node's position.
    Point,
    /// `"spot"`: a point light within a cone around the node's −z axis.
    Spot {
        /// `spot.innerConeAngle` in radians (glTF's default 0): full light inside it.
        inner_cone_angle: T,
        /// `spot.outerConeAngle` in radians (glTF's default π/4): no light beyond it.
        outer_cone_angle: T,
    },
}

impl<T: Real> Kind<T> {
    /// A spot light with glTF's default angles: inner 0, outer π/4.
    #[must_use]
    pub fn spot() -> Self {
        Self::Spot {
            inner_cone_angle: T::ZERO,
            outer_cone_angle: T::from_f64(core::f64::consts::FRAC_PI_4),
        }
    }
}

/// One light of `KHR_lights_punctual`'s `lights` array, its fields as glTF names them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PunctualLight<T> {
    /// `type` (and `spot`).
    pub kind: Kind<T>,
    /// `color`: linear RGB, each in `[0, 1]` (default `[1, 1, 1]`).
    pub color: [T; 3],
    /// `intensity`: at least 0 (default 1).
    pub intensity: T,
    /// `range`: above 0, or `None` for glTF's infinite range (the default). Ignored for a
    /// directional light, as glTF says.
    pub range: Option<T>,
}

impl<T: Real> PunctualLight<T> {
    /// A light of `kind` with glTF's defaults: white, intensity 1, no range.
    #[must_use]
    pub fn new(kind: Kind<T>) -> Self {
        Self {
            kind,
            color: [T::ONE; 3],
            intensity: T::ONE,
            range: None,
        }
    }

    /// The light placed at `position` shining along `direction` (the node's world position
    /// and its −z axis, which need not have unit length), as the module's table maps it.
    ///
    /// # Errors
    /// A `color` band outside `[0, 1]` or not finite ([`Field::GltfColor`], with the band); an
    /// `intensity` below 0 or not finite ([`Field::GltfIntensity`]); a `range` not above 0
    /// ([`Field::AttenuationRange`]); cone angles outside `0 ≤ inner < outer ≤ π/2`
    /// ([`Field::ConeInner`], [`Field::ConeOuter`]); a non-finite position, or a direction
    /// that is not finite or zero ([`Field::LightPosition`], [`Field::LightDirection`],
    /// [`Field::SpotDirection`]); `color × intensity` above [`value_limit`](crate::value_limit)
    /// ([`Field::LightIntensity`]).
    ///
    /// ```
    /// use phong::gltf::{Kind, PunctualLight};
    /// use phong::{Field, Problem, Source, Vec3};
    /// let sun = PunctualLight { intensity: 3.0_f64, ..PunctualLight::new(Kind::Directional) };
    /// let light = sun.light(Vec3::ZERO, Vec3::new(0.0, -2.0, 0.0))?;
    /// assert_eq!(*light.source(), Source::Directional { towards_light: Vec3::Y });
    /// assert_eq!(light.intensity()[1], 3.0);
    /// let too_bright = PunctualLight { color: [1.5, 1.0, 1.0], ..sun };
    /// let e = too_bright.light(Vec3::ZERO, -Vec3::Y).unwrap_err();
    /// assert_eq!((e.field(), e.index(), e.problem()), (Field::GltfColor, Some(0), Problem::TooLarge { limit: 1.0 }));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn light(&self, position: Vec3<T>, direction: Vec3<T>) -> Result<Light<T, 3>, Error> {
        let i = self.checked_intensity()?;
        let cone = match self.kind {
            Kind::Directional => return Light::directional(-direction, i),
            Kind::Point => None,
            Kind::Spot {
                inner_cone_angle,
                outer_cone_angle,
            } => Some(Cone::smooth(direction, inner_cone_angle, outer_cone_angle)?),
        };
        let (falloff, inv) = near_inverse_square()?;
        let falloff = match self.range {
            Some(r) => falloff.with_range(r)?,
            None => falloff,
        };
        let light = Light::point(position, i * inv, falloff)?;
        Ok(cone.map_or(light, |c| light.with_cone(c)))
    }

    /// `min(1/d², 1/NEAR²)`, the distance falloff glTF's point and spot lights get (without the
    /// range's window), for a test or a port to compare with: exactly the factor times the
    /// intensity scaling that [`light`](Self::light) stores, in `T`.
    ///
    /// ```
    /// use phong::gltf::{NEAR, PunctualLight};
    /// assert_eq!(PunctualLight::<f32>::falloff(2.0), 0.25);
    /// assert_eq!(PunctualLight::<f64>::falloff(0.0), 1.0 / (NEAR * NEAR));
    /// ```
    #[must_use]
    pub fn falloff(d: T) -> T {
        near_inverse_square().map_or(T::ZERO, |(a, inv)| a.factor(d) * inv)
    }

    /// `color × intensity` per band, each factor checked against glTF's range first (an
    /// intensity has no upper limit there; the product is checked by the light).
    fn checked_intensity(&self) -> Result<Rgb<T>, Error> {
        for (band, &c) in self.color.iter().enumerate() {
            if let Some(problem) = coefficient_problem(c, T::ONE) {
                return Err(Error::new(
                    Field::GltfColor,
                    Some(band),
                    c.to_f64(),
                    problem,
                ));
            }
        }
        let x = self.intensity;
        if let Some(problem) = coefficient_problem(x, T::MAX) {
            return Err(Error::new(Field::GltfIntensity, None, x.to_f64(), problem));
        }
        Ok(Spectrum(self.color) * x)
    }
}

/// glTF's point-light falloff as stored: the lecture's clamped inverse square with
/// `c2 = 1/NEAR²` and the intensity scaling `1/NEAR²`, so that
/// `I·min(1/d², 1/NEAR²) = (I/NEAR²)·min(NEAR²/d², 1)`, both scalings exact (a power of two).
fn near_inverse_square<T: Real>() -> Result<(Attenuation<T>, T), Error> {
    let inv = T::from_f64(1.0 / (NEAR * NEAR));
    Ok((Attenuation::clamped(T::ZERO, T::ZERO, inv)?, inv))
}
