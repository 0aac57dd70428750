//! Spot lights' cones: OpenGL's (`GL_SPOT_DIRECTION`, `GL_SPOT_EXPONENT`, `GL_SPOT_CUTOFF`,
//! GL 2.1 §2.14.1) and glTF's smooth one (`KHR_lights_punctual`'s inner and outer cone
//! angles). Beyond the lecture ([decision 16](crate#decisions-where-the-lecture-is-silent)).

use crate::math::power::{Base, Exact, Power};
use crate::model::error::{Error, Field, Problem, check_point};
use crate::{Real, Vec3};

/// The largest spot exponent OpenGL accepts (GL 2.1 §2.14.1, `GL_SPOT_EXPONENT`).
pub const MAX_SPOT_EXPONENT: f64 = 128.0;

/// glTF's floor on `cos(inner) − cos(outer)` in its smooth cone's scale, so that a cone whose
/// two angles (almost) coincide has a steep but finite edge (`KHR_lights_punctual`'s sample
/// implementation).
pub const SMOOTH_EDGE_FLOOR: f64 = 0.001;

/// The largest outer angle [`Cone::smooth`] accepts: 1.5707964, π/2 rounded up to eight
/// digits, for f32 and f64 alike, so that `π/2` in either type is accepted, and so is its
/// shortest decimal in a file (f32's `FRAC_PI_2` is 4.4·10⁻⁸ above π/2 and is written
/// `1.5707964`). A cosine of such an angle, at worst −4.7·10⁻⁸, lets no more light through
/// than π/2's.
pub const MAX_OUTER_ANGLE: f64 = 1.570_796_4;

/// How a [`Cone`] falls off from its axis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ConeShape<T> {
    /// OpenGL's cone: `spot = c^e` for `c ≥ cos(cutoff)`, else 0, with `c = −r̂·â` the cosine
    /// between the axis and the direction from the light to the point.
    Gl {
        /// The exponent `e` (`GL_SPOT_EXPONENT`), in `[0, 128]`.
        exponent: T,
        /// The cutoff angle in degrees (`GL_SPOT_CUTOFF`), in `[0, 90]`.
        cutoff: T,
        /// `cos(cutoff)`, computed in f64 (within an ulp of it, exactly 0 at 90°) and rounded
        /// to `T` once: the cone test is `c ≥ cos_cutoff`.
        cos_cutoff: T,
    },
    /// glTF's smooth cone: `spot = t²` with `t = clamp((c − cos(outer))·scale, 0, 1)` and
    /// `scale = 1/max(0.001, cos(inner) − cos(outer))` — glTF's `clamp(c·scale + offset, 0, 1)`
    /// with `offset = −cos(outer)·scale`, in the form that does not cancel: near the edge
    /// `c·scale + offset` loses `ε·|offset|` (up to `1000ε` with the floor), the difference
    /// `c − cos(outer)` nothing (it is exact there).
    Smooth {
        /// The inner cone angle in radians (`innerConeAngle`): full light within it.
        inner: T,
        /// The outer cone angle in radians (`outerConeAngle`): no light beyond it.
        outer: T,
        /// `scale`, rounded to `T` once.
        scale: T,
        /// `cos(outer)`, rounded to `T` once.
        cos_outer: T,
    },
}

/// A spot light's cone: the unit axis `â` it shines along and its [`ConeShape`]. The spot factor
/// of a point whose direction towards the light is `r̂` is [`spot`]`(cone, −r̂·â)`; it
/// multiplies the light's attenuation factor `f_l` (so it applies where attenuation does,
/// [decision 16](crate#decisions-where-the-lecture-is-silent)).
///
/// ```
/// use phong::{Cone, Vec3};
/// let down = Cone::gl(Vec3::new(0.0_f64, 0.0, -2.0), 2.0, 60.0)?;
/// assert_eq!(down.axis(), -Vec3::Z);             // normalised
/// assert_eq!(down.factor(1.0), 1.0);             // on the axis
/// assert_eq!(down.factor(0.75), 0.5625);         // 0.75², inside (cos 60° = 0.5)
/// assert_eq!(down.factor(0.25), 0.0);            // outside the cutoff
/// assert!(Cone::gl(Vec3::Z, 2.0_f64, 120.0).is_err()); // GL: 0…90 or 180
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone<T> {
    axis: Vec3<T>,
    shape: ConeShape<T>,
}

impl<T: Real> Cone<T> {
    /// OpenGL's cone along `direction` (`GL_SPOT_DIRECTION`, normalised here, once, unless it
    /// is unit length already) with
    /// exponent `exponent` (`GL_SPOT_EXPONENT`) and cutoff `cutoff` in degrees
    /// (`GL_SPOT_CUTOFF`). A cutoff of exactly 180 is OpenGL's "no cone" (spot factor 1 for
    /// every exponent): [`Light::with_cone`](crate::Light::with_cone) takes it as such, and
    /// this constructor returns it as a cone whose [`factor`](Self::factor) is 1 everywhere.
    ///
    /// # Errors
    /// A non-finite or zero `direction` ([`Field::SpotDirection`]); an exponent that is not
    /// finite, negative or above 128 ([`Field::SpotExponent`]); a cutoff that is not finite,
    /// negative, or neither in `[0, 90]` nor 180 ([`Field::SpotCutoff`],
    /// [`Problem::NotACutoff`]).
    pub fn gl(direction: Vec3<T>, exponent: T, cutoff: T) -> Result<Self, Error> {
        let axis = unit_axis(direction)?;
        let e = exponent.to_f64();
        if !e.is_finite() {
            return Err(Error::new(Field::SpotExponent, None, e, Problem::NotFinite));
        }
        if e < 0.0 {
            return Err(Error::new(Field::SpotExponent, None, e, Problem::Negative));
        }
        if e > MAX_SPOT_EXPONENT {
            let limit = MAX_SPOT_EXPONENT;
            return Err(Error::new(
                Field::SpotExponent,
                None,
                e,
                Problem::TooLarge { limit },
            ));
        }
        let c = cutoff.to_f64();
        let problem = if !c.is_finite() {
            Some(Problem::NotFinite)
        } else if c < 0.0 {
            Some(Problem::Negative)
        } else if c > 90.0 && c != 180.0 {
            Some(Problem::NotACutoff)
        } else {
            None
        };
        if let Some(problem) = problem {
            return Err(Error::new(Field::SpotCutoff, None, c, problem));
        }
        // 180: every cosine passes (−1 ≤ c); the factor is then 1 (see `factor`).
        let cos_cutoff = if c == 180.0 {
            -T::ONE
        } else {
            T::from_f64(cos_degrees(c))
        };
        Ok(Self {
            axis,
            shape: ConeShape::Gl {
                exponent: exponent + T::ZERO,
                cutoff: cutoff + T::ZERO,
                cos_cutoff,
            },
        })
    }

    /// glTF's smooth cone along `direction` (a spot light's −z axis in glTF; normalised here)
    /// with `inner` and `outer` cone angles in radians (`innerConeAngle`, default 0;
    /// `outerConeAngle`, default π/4).
    ///
    /// # Errors
    /// A non-finite or zero `direction` ([`Field::SpotDirection`]); glTF's ranges
    /// `0 ≤ inner < outer ≤ π/2` ([`Field::ConeInner`], [`Field::ConeOuter`],
    /// [`Problem::NotBetween`]), with π/2 as f32 rounds it ([`MAX_OUTER_ANGLE`]).
    ///
    /// ```
    /// use phong::{Cone, Vec3};
    /// let c = Cone::smooth(Vec3::new(0.0_f64, 0.0, -1.0), 0.0, core::f64::consts::FRAC_PI_4)?;
    /// assert_eq!(c.factor(1.0), 1.0);
    /// assert_eq!(c.factor(0.5), 0.0);  // beyond 45°
    /// assert!(Cone::smooth(Vec3::Z, 0.5_f64, 0.5).is_err()); // inner must be below outer
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn smooth(direction: Vec3<T>, inner: T, outer: T) -> Result<Self, Error> {
        let axis = unit_axis(direction)?;
        let (i, o) = (inner.to_f64(), outer.to_f64());
        let half_pi = MAX_OUTER_ANGLE;
        let outside = |x: f64, min: f64, max: f64| !(x >= min && x <= max);
        if outside(o, 0.0, half_pi) || o == 0.0 {
            let problem = Problem::NotBetween {
                min: 0.0,
                max: half_pi,
            };
            return Err(Error::new(Field::ConeOuter, None, o, problem));
        }
        if outside(i, 0.0, o) || i == o {
            let problem = Problem::NotBetween { min: 0.0, max: o };
            return Err(Error::new(Field::ConeInner, None, i, problem));
        }
        let (ci, co) = (libm::cos(i), libm::cos(o));
        let scale = 1.0 / (ci - co).max(SMOOTH_EDGE_FLOOR);
        Ok(Self {
            axis,
            shape: ConeShape::Smooth {
                inner: inner + T::ZERO,
                outer,
                scale: T::from_f64(scale),
                cos_outer: T::from_f64(co),
            },
        })
    }

    /// The unit axis `â`, from the light into the scene.
    #[must_use]
    pub const fn axis(&self) -> Vec3<T> {
        self.axis
    }

    /// How the cone falls off.
    #[must_use]
    pub const fn shape(&self) -> &ConeShape<T> {
        &self.shape
    }

    /// `true` for OpenGL's cutoff 180, which lets every direction through with factor 1.
    #[must_use]
    pub fn is_open(&self) -> bool {
        matches!(self.shape, ConeShape::Gl { cutoff, .. } if cutoff.to_f64() == 180.0)
    }

    /// The spot factor for `cos = −r̂·â`, the cosine between the axis and the direction from
    /// the light to the point; the same as [`spot`].
    #[inline]
    #[must_use]
    pub fn factor(&self, cos: T) -> T {
        match self.shape {
            ConeShape::Gl {
                exponent,
                cos_cutoff,
                ..
            } => {
                let inside = cos >= cos_cutoff;
                let open = cos_cutoff <= -T::ONE;
                // x⁰ = 1 even for x = 0 (decision 3, GL §2.1.1); the cosine is clamped to
                // [0, 1] (inside a cone of at most 90° it is ≥ 0 but for rounding).
                let s = <Exact as Power<T>>::pow(&exponent, Base::from_cos(cos));
                if open {
                    T::ONE
                } else if inside {
                    s
                } else {
                    T::ZERO
                }
            }
            ConeShape::Smooth {
                scale, cos_outer, ..
            } => {
                let t = ((cos - cos_outer) * scale).clamp(T::ZERO, T::ONE);
                t * t
            }
        }
    }
}

impl<T: Real> Cone<T> {
    /// [`factor`](Self::factor) for the unit direction `towards` from a point to the light,
    /// never inlined: the kernel's spot lights call it once per lane, so that its power (an
    /// `exp` and a `ln`, in software on a chip without an FPU) is one copy per scalar type
    /// rather than one per kernel instance (without it the Cortex-M0 firmware grew by 44 kB and
    /// no longer fit its 256 kB of flash).
    #[inline(never)]
    pub(crate) fn factor_towards(&self, towards: Vec3<T>) -> T {
        self.factor(-towards.dot(self.axis))
    }
}

/// The spot factor of `cone` for `cos = −r̂·â` (GL 2.1 §2.14.1's `spot_i`, or glTF's smooth
/// angular attenuation): see [`ConeShape`] for each formula.
///
/// Edge cases: OpenGL's cone is 0 for `cos < cos(cutoff)` (with `cos(cutoff)` rounded to `T`
/// once, [decision 16](crate#decisions-where-the-lecture-is-silent)) and `cos^0 = 1` even at
/// `cos = 0`; cutoff 180 gives 1 everywhere. The smooth cone is continuous, 1 within the
/// inner angle and 0 beyond the outer one.
///
/// Accuracy: OpenGL's factor is the crate's default power of the cosine
/// ([`Exact`], its row of the precision table); an error `δ` in the cosine becomes at most
/// `e·δ` in the factor for `e ≥ 1`, but for `0 < e < 1` up to `e·δ·c^(e−1)`, which grows
/// without bound as `c → 0` (`δ^e` at worst: a cone of 90° with a small exponent is steep at
/// its edge). The smooth factor's `t` is within `scale·δ + ε` of the exact one for
/// the stored `scale` and `cos(outer)` (a difference and a product, each rounded once), its
/// square within twice that, plus `ε`.
///
/// ```
/// use phong::{Cone, Vec3, spot};
/// let c = Cone::gl(Vec3::Z, 0.0_f32, 90.0)?;
/// assert_eq!(spot(&c, 0.0), 1.0);  // 0⁰ = 1 at the cutoff
/// assert_eq!(spot(&c, -0.1), 0.0); // outside
/// # Ok::<(), phong::Error>(())
/// ```
#[inline]
#[must_use]
pub fn spot<T: Real>(cone: &Cone<T>, cos: T) -> T {
    cone.factor(cos)
}

/// `cos(x°)` for `x` in `[0, 90]`, within an ulp of f64 and exactly 0 at 90: as `sin((90 − x)°)`
/// from 45° on, where the cosine is small and `cos` of a rounded `x·π/180` would carry the
/// rounding of `π/2` (`cos(π/2)` is `6.1·10⁻¹⁷` in f64, not 0).
fn cos_degrees(x: f64) -> f64 {
    let radians = core::f64::consts::PI / 180.0;
    if x < 45.0 {
        libm::cos(x * radians)
    } else {
        libm::sin((90.0 - x) * radians)
    }
}

/// The cone's axis: finite and non-zero, normalised — or kept bit for bit where it is unit
/// length already (squared length within `4ε` of 1, as every stored axis is), so that a cone
/// rebuilt from its own axis is the same cone (as decision 12 keeps a stored direction).
fn unit_axis<T: Real>(direction: Vec3<T>) -> Result<Vec3<T>, Error> {
    let given = check_point(Field::SpotDirection, direction)?;
    if (given.length_squared() - T::ONE).abs() <= T::EPSILON * T::from_f64(4.0) {
        return Ok(given);
    }
    given.try_normalize().ok_or(Error::new(
        Field::SpotDirection,
        None,
        0.0,
        Problem::ZeroLength,
    ))
}

/// Widening, exact (every cosine and scale stored in f32 is an f64).
impl From<Cone<f32>> for Cone<f64> {
    fn from(c: Cone<f32>) -> Self {
        Self {
            axis: c.axis.into(),
            shape: match c.shape {
                ConeShape::Gl {
                    exponent,
                    cutoff,
                    cos_cutoff,
                } => ConeShape::Gl {
                    exponent: exponent.into(),
                    cutoff: cutoff.into(),
                    cos_cutoff: cos_cutoff.into(),
                },
                ConeShape::Smooth {
                    inner,
                    outer,
                    scale,
                    cos_outer,
                } => ConeShape::Smooth {
                    inner: inner.into(),
                    outer: outer.into(),
                    scale: scale.into(),
                    cos_outer: cos_outer.into(),
                },
            },
        }
    }
}
