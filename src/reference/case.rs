//! Valid shading cases drawn from a stream of random words: the one generator behind the
//! `proptest` strategies ([`strategy`](crate::strategy)) and the `arbitrary` impls, so that both
//! reach the same regions with the same weights.
//!
//! Every value is drawn inside the constructors' limits, so a draw is valid by construction
//! (no filtering, nothing rejected). A word of 0 always draws the simplest choice — the first
//! region, the first variant, the low end of a range — so that a shrinking fuzzer or property
//! test, which drives words towards 0, ends at a small case. A number reads its word's bits
//! in reverse (an even spread all the same, every word once), so that the small words a
//! shrink ends on draw simple fractions of the range — word 1 its middle, 2 and 3 its
//! quarters, then eighths — not its low end plus 2⁻³²: a shrunk intensity reads 1 or 0.5, not
//! 4.656613e-10.
//!
//! ## What a [`Case`] covers, and how often
//!
//! | region | weight | what it does on purpose |
//! | --- | --- | --- |
//! | [`General`](Region::General) | 30 % | 1–4 lights around the point, eye anywhere |
//! | [`BackFacing`](Region::BackFacing) | 10 % | the first light behind the surface |
//! | [`Grazing`](Region::Grazing) | 10 % | the first light in the tangent plane (in any direction in it), offset by 0 (20 %) or ±10⁻⁸…10⁻² (log-uniform) |
//! | [`Highlight`](Region::Highlight) | 20 % | ν in 50…10⁵, the eye within a few widths `1/√ν` of the mirror direction (the flank) |
//! | [`NearFar`](Region::NearFar) | 10 % | light distances 10⁻⁴…10⁶ |
//! | [`Scale`](Region::Scale) | 10 % | the whole geometry scaled by `10^k`, `|k|` up to 3 decades inside the type's range |
//! | [`ManyLights`](Region::ManyLights) | 10 % | 16–64 lights |
//!
//! In every region: lights are positional (70 %) or directional, with clamped (40 %), OpenGL
//! (30 %, `c0 ≥ 0.05`) or no attenuation (30 %; a clamped draw of three zero coefficients is
//! none too), each coefficient 0 with 25 % probability, else `c0` in `[0, 2)`, `c1`, `c2` in
//! `[0, 1)`; material coefficients in `[0, 1)` and intensities in `[0, 2)`, each spectrum all
//! zero with 10 % probability; ν is drawn in `[1, 200)` (60 %), `{1, …, 64}` (10 %),
//! `[200, 10⁴)` log-uniform (15 %), `[10⁻³, 1)` (5 %) or 0 (10 %) outside the highlight region;
//! Blinn–Phong 30 %; an emission `E` in `[0, 1)` per band 30 % (drawn last); a cone on 20 %
//! of the lights (drawn after the emission, as `coned` says: OpenGL's or glTF's, the point at
//! the cone's edge in 40 % of them, with exponents 0 and 128 and cutoffs 90 and 180 on purpose); glTF's
//! range on 15 % of the positional lights (drawn after the cones, as `ranged` says: the point
//! at the range's boundary in 40 % of them); a viewer at infinity in 10 % of the cases (drawn
//! after the ranges: its direction the vector from the point to the eye the case would have had, so that the
//! highlight region keeps its flank); OpenGL's colours apart on 20 % of the lights (drawn last,
//! as `colored` says: an ambient part in `[0, 0.5)` and a specular intensity in `[0, 2)`; with
//! the back-facing region's first light, a light that gives its ambient part alone); normals of length `10⁻²…10²` (log-uniform); the point in `[−10, 10)³`,
//! the lights at `0.5…20` from it (log-uniform `10⁻⁴…10⁶` in the near-far region) and the eye
//! at `0.5…50` before any scaling; 1–4 lights (uniform) outside the many-lights region. In the
//! highlight region ν is log-uniform and the eye leaves the mirror direction at
//! `tan θ = √(x/ν)`, `x` uniform in `[0, 4)`, in any direction.

use crate::{
    Attenuation, Error, Light, Material, Real, Scene, Spectrum, Specular, Vec3, View, Viewer,
};

/// A stream of random 32-bit words.
pub(crate) trait Draw {
    /// The next word (0 once the stream is exhausted).
    fn word(&mut self) -> u32;

    /// Uniform in `[0, 1)`: the word's bits in reverse as a binary fraction, so 0 for a word
    /// of 0, ½ for 1, ¼ and ¾ for 2 and 3 (the module docs say why).
    fn unit(&mut self) -> f64 {
        f64::from(self.word().reverse_bits()) / 4_294_967_296.0
    }

    /// Uniform in `[lo, hi)`.
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Log-uniform in `[lo, hi)` (both > 0).
    fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        libm::exp(self.range(libm::log(lo), libm::log(hi)))
    }

    /// Uniform in `[−1, 1)`: the word's bits in reverse as two's complement, so 0 for a word
    /// of 0, −1 for 1, ½ and −½ for 2 and 3.
    fn signed(&mut self) -> f64 {
        #[expect(
            clippy::cast_possible_wrap,
            reason = "the word read as two's complement: uniform in [−2³¹, 2³¹)"
        )]
        let signed = self.word().reverse_bits() as i32;
        f64::from(signed) / 2_147_483_648.0
    }

    /// An index drawn with the given weights; smaller words pick earlier entries.
    fn pick(&mut self, weights: &[u32]) -> usize {
        let total: u64 = weights.iter().map(|&w| u64::from(w)).sum();
        // x < total: the index is that of the first running sum above x, always in range.
        let x = (u64::from(self.word()) * total) >> 32;
        weights
            .iter()
            .scan(0, |sum, &w| {
                *sum += u64::from(w);
                Some(*sum)
            })
            .take_while(|&sum| sum <= x)
            .count()
    }

    /// `true` with probability `percent`/100; `false` for a word of 0.
    fn chance(&mut self, percent: u32) -> bool {
        self.pick(&[100 - percent, percent]) == 1
    }
}

/// Words from a slice, then zeros.
#[cfg(any(feature = "proptest", test))]
pub(crate) struct Words<'a> {
    words: &'a [u32],
}

#[cfg(any(feature = "proptest", test))]
impl<'a> Words<'a> {
    pub(crate) fn new(words: &'a [u32]) -> Self {
        Self { words }
    }
}

#[cfg(any(feature = "proptest", test))]
impl Draw for Words<'_> {
    fn word(&mut self) -> u32 {
        match self.words.split_first() {
            Some((&w, rest)) => {
                self.words = rest;
                w
            }
            None => 0,
        }
    }
}

/// How many words a [`Case`] may consume (64 lights of at most 15 words and their cones of at
/// most 14, and the rest). Ranges, the viewer and the lights' colours come last and read what
/// is left: a case of many lights may run out of words for them (a word of 0 draws no range
/// and no colours), which keeps every case drawn before them the same, with them on top.
#[cfg(feature = "proptest")]
pub(crate) const CASE_WORDS: usize = 2048;

/// The region of the input space a [`Case`] was drawn to reach (the module's table has the
/// weights).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Region {
    /// 1–4 lights around the point, the eye anywhere.
    General,
    /// The first light behind the surface (`n·r < 0`).
    BackFacing,
    /// The first light in the tangent plane, or within 10⁻² of it.
    Grazing,
    /// A large ν and the eye on the highlight's flank.
    Highlight,
    /// Lights very near and very far.
    NearFar,
    /// Tiny or huge coordinates.
    Scale,
    /// 16–64 lights.
    ManyLights,
    /// Not drawn: built by [`Case::new`] (a case pasted from a [`Mismatch`](crate::Mismatch)
    /// report, say).
    Given,
}

const REGIONS: [(Region, u32); 7] = [
    (Region::General, 30),
    (Region::BackFacing, 10),
    (Region::Grazing, 10),
    (Region::Highlight, 20),
    (Region::NearFar, 10),
    (Region::Scale, 10),
    (Region::ManyLights, 10),
];

/// One whole shading case: a scene's data and the point, normal and viewer to shade, valid by
/// construction (every value passed the crate's constructors) and immutable.
///
/// Draw one with the `proptest` strategy [`strategy::case`](crate::strategy::case) or, for
/// cargo-fuzz, `Case::arbitrary` (feature `arbitrary`).
#[derive(Clone, Debug, PartialEq)]
pub struct Case<T, const N: usize> {
    ambient: Spectrum<T, N>,
    lights: Vec<Light<T, N>>,
    material: Material<T, N>,
    point: Vec3<T>,
    normal: Vec3<T>,
    eye: Viewer<T>,
    region: Region,
}

impl<T: Real, const N: usize> Case<T, N> {
    /// A case from its parts, as a [`Mismatch`](crate::Mismatch) report prints them: the
    /// scene's ambient light and lights, the material, and the point, normal and viewer (the
    /// eye's position or a [`Viewer`]); its
    /// [`region`](Self::region) is [`Region::Given`].
    ///
    /// # Errors
    /// As [`Scene::new`] for the ambient light and the lights.
    ///
    /// ```
    /// use phong::case::{Case, Region};
    /// use phong::{Attenuation, Light, Material, Spectrum, Vec3};
    /// let ambient = Spectrum([0.0, 0.0, 0.0]);
    /// let lights = [
    ///     Light::point(Vec3::new(0.0, 0.0, 0.5), Spectrum([0.0, 0.0, 1.0]), Attenuation::NONE)?,
    /// ];
    /// let material = Material::new(Spectrum([0.0; 3]), Spectrum([0.0; 3]), Spectrum([0.0, 0.0, 0.5]), 50.0)?;
    /// let (point, normal, eye) = (Vec3::new(0.0_f32, 0.0, 0.0), Vec3::new(0.0, 0.0, 0.01), Vec3::new(0.1, 0.0, 0.5));
    /// let case = Case::new(ambient, lights.to_vec(), material, point, normal, eye)?;
    /// assert_eq!(case.region(), Region::Given);
    /// assert_eq!(case.shade(), case.scene().shade(&material, point, normal, eye));
    /// # Ok::<(), phong::Error>(())
    /// ```
    pub fn new(
        ambient: Spectrum<T, N>,
        lights: Vec<Light<T, N>>,
        material: Material<T, N>,
        point: Vec3<T>,
        normal: Vec3<T>,
        eye: impl View<T>,
    ) -> Result<Self, Error> {
        Scene::new(ambient, &lights)?;
        Ok(Self {
            ambient,
            lights,
            material,
            point,
            normal,
            eye: eye.viewer(),
            region: Region::Given,
        })
    }

    /// The same case with the normal `normal` (the strategies' two-sided cases).
    #[cfg(feature = "proptest")]
    pub(crate) fn with_normal(self, normal: Vec3<T>) -> Self {
        Self { normal, ..self }
    }

    /// The scene's ambient light `I_a`.
    #[must_use]
    pub const fn ambient(&self) -> Spectrum<T, N> {
        self.ambient
    }
    /// The scene's lights.
    #[must_use]
    pub fn lights(&self) -> &[Light<T, N>] {
        &self.lights
    }
    /// The material.
    #[must_use]
    pub const fn material(&self) -> &Material<T, N> {
        &self.material
    }
    /// The surface point `P`.
    #[must_use]
    pub const fn point(&self) -> Vec3<T> {
        self.point
    }
    /// The surface normal (not unit length in general).
    #[must_use]
    pub const fn normal(&self) -> Vec3<T> {
        self.normal
    }
    /// The viewer: the eye's position ([`Viewer::Local`]) or a viewer at infinity
    /// ([`Viewer::Infinite`]).
    #[must_use]
    pub const fn eye(&self) -> Viewer<T> {
        self.eye
    }
    /// The region this case was drawn to reach.
    #[must_use]
    pub const fn region(&self) -> Region {
        self.region
    }

    /// The case's scene (borrowing its lights).
    #[must_use]
    pub fn scene(&self) -> Scene<'_, T, N> {
        // Valid by construction: `draw` and `new` checked this very scene, and a Case is
        // immutable.
        Scene::new(self.ambient, &self.lights).unwrap_or_else(|_| unreachable!())
    }

    /// `scene().shade(material, point, normal, eye)`.
    #[must_use]
    pub fn shade(&self) -> Spectrum<T, N> {
        self.scene()
            .shade(&self.material, self.point, self.normal, self.eye)
    }

    /// Draws a case; every value is within the constructors' limits.
    pub(crate) fn draw(s: &mut impl Draw) -> Self {
        // Scene::new accepts every drawn set: per-band sums stay below 64 lights · 2 · 20 (the
        // largest OpenGL factor, c0 ≥ 0.05), far under the limit; `scene` relies on it, and
        // tests/tolerance.rs draws 10⁵ cases and builds every scene.
        draw_case(s)
    }
}

fn to_t<T: Real>(v: Vec3<f64>) -> Vec3<T> {
    Vec3::new(T::from_f64(v.x), T::from_f64(v.y), T::from_f64(v.z))
}

/// `v` scaled to unit length (`v` not short).
fn unit(v: Vec3<f64>) -> Vec3<f64> {
    v * (1.0 / libm::sqrt(v.dot(v)))
}

/// A vector with components uniform in `[−scale, scale)`.
pub(crate) fn vector(s: &mut impl Draw, scale: f64) -> Vec3<f64> {
    Vec3::new(s.signed() * scale, s.signed() * scale, s.signed() * scale)
}

/// A unit vector (f64); `+z` when the draw is too short to normalise well.
pub(crate) fn direction(s: &mut impl Draw) -> Vec3<f64> {
    let v = vector(s, 1.0);
    if libm::sqrt(v.dot(v)) > 1e-3 {
        unit(v)
    } else {
        Vec3::Z
    }
}

/// A unit vector orthogonal to the unit vector `n`.
fn tangent(s: &mut impl Draw, n: Vec3<f64>) -> Vec3<f64> {
    let d = direction(s);
    let t = d + n * -d.dot(n);
    if libm::sqrt(t.dot(t)) > 1e-3 {
        unit(t)
    } else {
        // d was (anti)parallel to n: any axis not parallel to it.
        let a = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
        unit(a + n * -a.dot(n))
    }
}

/// A vector of any scale: `10^k` times a direction, `k` uniform in `[−30, 30]` for f32 and
/// `[−300, 300]` for f64 (20 %), or in `[−1, 1]` (80 %).
pub(crate) fn any_vector<T: Real>(s: &mut impl Draw) -> Vec3<T> {
    let decades = if s.chance(20) { max_decade::<T>() } else { 1.0 };
    let k = s.signed() * decades;
    to_t(direction(s) * libm::pow(10.0, k))
}

/// The largest power of ten well inside `T`'s range for coordinates: 3 decades of headroom.
fn max_decade<T: Real>() -> f64 {
    libm::floor(libm::log10(T::MAX.to_f64())) - 3.0
}

/// Bands uniform in `[0, max)`, all zero with 10 % probability.
pub(crate) fn spectrum<T: Real, const N: usize>(s: &mut impl Draw, max: f64) -> Spectrum<T, N> {
    if s.chance(10) {
        return Spectrum::ZERO;
    }
    Spectrum(core::array::from_fn(|_| T::from_f64(s.range(0.0, max))))
}

/// No attenuation (30 %), clamped (40 %) or OpenGL (30 %, `c0 ≥ 0.05`).
pub(crate) fn attenuation<T: Real>(s: &mut impl Draw) -> Attenuation<T> {
    let kind = s.pick(&[40, 30, 30]);
    let mut c = [s.range(0.0, 2.0), s.range(0.0, 1.0), s.range(0.0, 1.0)].map(T::from_f64);
    for x in &mut c {
        if s.chance(25) {
            *x = T::ZERO;
        }
    }
    let valid = match kind {
        0 => {
            if c.iter().all(|&x| x == T::ZERO) {
                c[0] = T::ONE; // all three 0 is no attenuation at all
            }
            Attenuation::clamped(c[0], c[1], c[2])
        }
        1 => Attenuation::opengl(c[0].max(T::from_f64(0.05)), c[1], c[2]),
        _ => Ok(Attenuation::NONE),
    };
    valid.unwrap_or(Attenuation::NONE)
}

/// A material: coefficients in `[0, 1)`, ν as the module says, Phong (70 %) or Blinn–Phong,
/// emitting as [`emitting`] draws.
pub(crate) fn material<T: Real, const N: usize>(s: &mut impl Draw) -> Material<T, N> {
    let nu = shininess(s);
    let m = material_with(s, nu);
    emitting(s, m)
}

/// `m` emitting nothing (70 %) or `E` with bands uniform in `[0, 1)` (drawn last, after
/// everything else of a case, so that a stream draws the same case as before emission
/// existed, with `E` on top).
fn emitting<T: Real, const N: usize>(s: &mut impl Draw, m: Material<T, N>) -> Material<T, N> {
    if !s.chance(30) {
        return m;
    }
    // Valid: bands in [0, 1).
    m.with_emission(spectrum(s, 1.0))
        .unwrap_or_else(|_| unreachable!())
}

fn shininess(s: &mut impl Draw) -> f64 {
    match s.pick(&[60, 10, 15, 5, 10]) {
        0 => s.range(1.0, 200.0),
        1 => libm::floor(s.range(1.0, 65.0)),
        2 => s.log_range(200.0, 1e4),
        3 => s.range(0.0, 1.0).max(1e-3),
        _ => 0.0,
    }
}

fn material_with<T: Real, const N: usize>(s: &mut impl Draw, nu: f64) -> Material<T, N> {
    let model = if s.chance(30) {
        Specular::BlinnPhong
    } else {
        Specular::Phong
    };
    let (a, d, w) = (spectrum(s, 1.0), spectrum(s, 1.0), spectrum(s, 1.0));
    // Valid: coefficients in [0, 1), ν finite in [0, 10⁵].
    Material::new(a, d, w, T::from_f64(nu))
        .unwrap_or_else(|_| unreachable!())
        .with_specular_model(model)
}

/// A light: positional (70 %) at `position`, or directional towards `direction` (its
/// direction from the point when positional), with intensities in `[0, 2)`.
fn light_at<T: Real, const N: usize>(
    s: &mut impl Draw,
    position: Vec3<f64>,
    direction: Vec3<f64>,
) -> Light<T, N> {
    let intensity = spectrum(s, 2.0);
    let directional = s.chance(30);
    let a = attenuation(s);
    let made = if directional {
        Light::directional(to_t(direction), intensity)
    } else {
        Light::point(to_t(position), intensity, a)
    };
    // Valid: a finite position, a unit direction, intensities in [0, 2).
    made.unwrap_or_else(|_| unreachable!())
}

/// A light anywhere near the origin, seen from it; a spot light as [`coned`] draws it, a range
/// as [`ranged`] does.
pub(crate) fn light<T: Real, const N: usize>(s: &mut impl Draw) -> Light<T, N> {
    let d = direction(s);
    let distance = s.range(0.5, 20.0);
    let light = light_at(s, d * distance, d);
    let light = coned(s, light, d);
    let light = ranged(s, light, distance);
    colored(s, light)
}

/// `light` as it was (85 %, and every directional light) or, for a positional light at
/// `distance` from the point, with glTF's range (decision 17) placed against that distance:
/// at the range's boundary (40 %: `r = d·(1 + x)`, `x` up to ±4·10⁻⁷, 0 in a quarter of
/// them), with the point inside it (30 %: `r` in `(d, 4d]`), or anywhere (30 %:
/// log-uniform in `d·[10⁻², 10²)`).
pub(crate) fn ranged<T: Real, const N: usize>(
    s: &mut impl Draw,
    light: Light<T, N>,
    distance: f64,
) -> Light<T, N> {
    let crate::Source::Point {
        position,
        attenuation,
    } = *light.source()
    else {
        return light;
    };
    if !s.chance(15) {
        return light;
    }
    let r = match s.pick(&[40, 30, 30]) {
        0 => {
            let nudge = if s.chance(25) { 0.0 } else { s.signed() * 4e-7 };
            distance * (1.0 + nudge)
        }
        1 => distance * (1.0 + 3.0 * (1.0 - s.unit())),
        _ => distance * s.log_range(1e-2, 1e2),
    };
    let ranged = attenuation
        .with_range(T::from_f64(r))
        .and_then(|a| Light::point(position, light.intensity(), a));
    // Valid by construction (a range rounding to 0 or ∞ in `T` keeps the light as it was).
    match (ranged, light.cone()) {
        (Ok(l), Some(cone)) => l.with_cone(*cone),
        (Ok(l), None) => l,
        (Err(_), _) => light,
    }
}

/// `light` as it was (80 %) or with OpenGL's colours apart (decision 20): its intensity as
/// `d_cl`, an ambient part `a_cl` with bands uniform in `[0, 0.5)` and a specular intensity
/// `s_cl` with bands uniform in `[0, 2)`, each all zero in 10 % as every spectrum (a zero
/// `s_cl` is GL's default for its lights other than the first).
pub(crate) fn colored<T: Real, const N: usize>(
    s: &mut impl Draw,
    light: Light<T, N>,
) -> Light<T, N> {
    if !s.chance(20) {
        return light;
    }
    let ambient = spectrum(s, 0.5);
    let specular = spectrum(s, 2.0);
    // Valid: every band in [0, 2).
    light
        .with_colors(ambient, light.intensity(), specular)
        .unwrap_or_else(|_| unreachable!())
}

/// `light` as it was (80 %) or a spot light (decision 16) whose cone is placed against the
/// unit direction `r` from the point to the light: OpenGL's cone (60 %) with exponent 0
/// (15 %), 128 (15 %) or uniform in `[0, 128)`, cutoff 180 (10 %: no cone), 90 (10 %) or
/// uniform in `[0, 90)`; or glTF's smooth cone, outer angle uniform in `(0, π/2]`, inner 0
/// (20 %), within 10⁻⁴ of the outer (10 %: the steepest edge) or uniform below it. The point
/// then sits at an edge (40 %: OpenGL's cutoff, or either smooth angle, ± up to 4·10⁻⁷ in the
/// cosine, 0 in a quarter of them), inside (30 %) or anywhere (30 %: a random axis).
pub(crate) fn coned<T: Real, const N: usize>(
    s: &mut impl Draw,
    light: Light<T, N>,
    r: Vec3<f64>,
) -> Light<T, N> {
    if !s.chance(20) {
        return light;
    }
    let half_pi = core::f64::consts::FRAC_PI_2;
    let gl = s.chance(60);
    let (a, b) = if gl {
        let exponent = match s.pick(&[70, 15, 15]) {
            0 => s.range(0.0, 128.0),
            1 => 0.0,
            _ => 128.0,
        };
        let cutoff = match s.pick(&[80, 10, 10]) {
            0 => s.range(0.0, 90.0),
            1 => 90.0,
            _ => 180.0,
        };
        (exponent, cutoff)
    } else {
        let outer = half_pi * (1.0 - s.unit()).max(1e-6);
        let inner = match s.pick(&[70, 20, 10]) {
            0 => outer * s.unit(),
            1 => 0.0,
            _ => (outer - 1e-4 * s.unit()).max(0.0),
        };
        (inner, outer.max(inner + 1e-9))
    };
    // The cosine c = −r·â the point is to see: at an edge, inside or anywhere.
    let edge = if gl {
        libm::cos(b.to_radians())
    } else if s.chance(50) {
        libm::cos(b)
    } else {
        libm::cos(a)
    };
    let c = match s.pick(&[40, 30, 30]) {
        0 => {
            let nudge = if s.chance(25) { 0.0 } else { s.signed() * 4e-7 };
            Some((edge + nudge).clamp(-1.0, 1.0))
        }
        1 => Some(edge + (1.0 - edge) * s.unit()),
        _ => None,
    };
    let axis = match c {
        // â = −(c·r + √(1 − c²)·t) for a unit t ⊥ r: then −r·â = c.
        Some(c) => -(r * c + tangent(s, r) * libm::sqrt((1.0 - c * c).max(0.0))),
        None => direction(s),
    };
    let t = T::from_f64;
    let cone = if gl {
        crate::Cone::gl(to_t(axis), t(a), t(b))
    } else {
        crate::Cone::smooth(to_t(axis), t(a), t(b))
    };
    // Valid by construction; a rounding that left glTF's `inner < outer` keeps the light as it was.
    cone.map_or(light, |cone| light.with_cone(cone))
}

fn draw_case<T: Real, const N: usize>(s: &mut impl Draw) -> Case<T, N> {
    let weights = REGIONS.map(|(_, w)| w);
    let region = REGIONS[s.pick(&weights)].0;
    let scale = if region == Region::Scale {
        libm::pow(10.0, s.signed() * max_decade::<T>())
    } else {
        1.0
    };
    let point = vector(s, 10.0);
    let n = direction(s);
    let normal = n * s.log_range(1e-2, 1e2);
    let ambient = spectrum(s, 1.0);
    let nu = if region == Region::Highlight {
        s.log_range(50.0, 1e5)
    } else {
        shininess(s)
    };
    let material = material_with(s, nu);
    let count = if region == Region::ManyLights {
        16 + (s.word() % 49) as usize
    } else {
        1 + (s.word() % 4) as usize
    };
    let mut lights = Vec::with_capacity(count);
    let mut directions = Vec::with_capacity(count);
    let mut distances = Vec::with_capacity(count);
    let mut first = Vec3::Z;
    for i in 0..count {
        let mut r = direction(s);
        if i == 0 {
            r = match region {
                Region::BackFacing if r.dot(n) > 0.0 => -r,
                Region::Grazing => {
                    let offset = if s.chance(20) {
                        0.0
                    } else {
                        s.log_range(1e-8, 1e-2) * if s.chance(50) { 1.0 } else { -1.0 }
                    };
                    let t = tangent(s, n);
                    unit(t + n * offset)
                }
                Region::Highlight if r.dot(n) < 0.1 => {
                    // In front, so that there is a highlight to sit on.
                    unit(r + n * (0.1 - r.dot(n) + s.range(0.0, 0.9)))
                }
                _ => r,
            };
            first = r;
        }
        let distance = if region == Region::NearFar {
            s.log_range(1e-4, 1e6)
        } else {
            s.range(0.5, 20.0)
        };
        let position = point + r * distance;
        lights.push(light_at(s, position * scale, r));
        directions.push(r);
        distances.push(distance * scale);
    }
    let to_eye = if region == Region::Highlight {
        // Mirror direction of the first light, tilted by θ ≈ √(x/ν), x in [0, 4): the flank.
        let m = crate::model::mirror::mirror_with(n, first, n.dot(first));
        let theta = libm::sqrt(s.range(0.0, 4.0) / nu);
        unit(m + tangent(s, m) * theta)
    } else {
        direction(s)
    };
    let eye = point + to_eye * s.range(0.5, 50.0);
    let material = emitting(s, material);
    // Cones last too, so that a stream draws the same case as before cones, with cones on top.
    for (light, &r) in lights.iter_mut().zip(&directions) {
        *light = coned(s, *light, r);
    }
    // And ranges after them, for the same reason.
    for (light, &d) in lights.iter_mut().zip(&distances) {
        *light = ranged(s, *light, d);
    }
    // And the viewer at infinity after them (decision 19), in the direction of the eye.
    let eye = if s.chance(10) {
        Viewer::Infinite(to_t((eye - point) * scale))
    } else {
        Viewer::Local(to_t(eye * scale))
    };
    // And OpenGL's colours after that (decision 20).
    for light in &mut lights {
        *light = colored(s, *light);
    }
    Case {
        ambient,
        lights,
        material,
        point: to_t(point * scale),
        normal: to_t(normal * scale),
        eye,
        region,
    }
}

#[cfg(test)]
mod tests {
    use super::{Draw, Vec3, Words, emitting, material_with, tangent};
    use crate::Spectrum;

    const HALF: u32 = 1 << 31;

    #[test]
    fn words_map_to_the_documented_values() {
        let mut s = Words::new(&[0, 1, 2, 3, u32::MAX, 1, 1]);
        assert_eq!(s.unit(), 0.0);
        assert_eq!(s.unit(), 0.5);
        assert_eq!(s.unit(), 0.25);
        assert_eq!(s.unit(), 0.75);
        assert_eq!(s.unit(), 1.0 - 1.0 / 4_294_967_296.0);
        assert_eq!(s.range(2.0, 6.0), 4.0);
        // e^(½·ln 10⁴) through libm's log and exp: within a few ulps of 100.
        assert!((s.log_range(1.0, 1e4) - 1e2).abs() <= 1e2 * 8.0 * f64::EPSILON);
        // Exhausted: zeros, the low end.
        assert_eq!((s.word(), s.range(2.0, 6.0)), (0, 2.0));
        // Every word is drawn once: reversal is a bijection, so the spread stays even.
        assert_eq!(Words::new(&[HALF]).unit(), 1.0 / 4_294_967_296.0);
    }

    #[test]
    fn signed_words_cover_minus_one_to_one() {
        let r = u32::reverse_bits;
        let words = [0, 1, 2, 3, r(1 << 30), r(HALF - 1)];
        let mut s = Words::new(&words);
        assert_eq!(s.signed(), 0.0);
        assert_eq!(s.signed(), -1.0);
        assert_eq!(s.signed(), 0.5);
        assert_eq!(s.signed(), -0.5);
        assert_eq!(s.signed(), 0.5);
        assert_eq!(s.signed(), 1.0 - 1.0 / 2_147_483_648.0);
    }

    /// `pick` splits the words into ranges proportional to the weights, the smallest words
    /// first: with weights 1, 2, 1 the words below ¼ pick 0, below ¾ pick 1, the rest 2.
    #[test]
    fn pick_splits_the_words_by_weight() {
        let quarter = 1 << 30;
        let cases = [
            (0, 0),
            (quarter - 1, 0),
            (quarter, 1),
            (3 * quarter - 1, 1),
            (3 * quarter, 2),
            (u32::MAX, 2),
        ];
        for (word, index) in cases {
            assert_eq!(
                Words::new(&[word]).pick(&[1, 2, 1]),
                index,
                "word {word:#x}"
            );
        }
        // A zero weight is never picked.
        assert_eq!(Words::new(&[quarter]).pick(&[1, 0, 3]), 2);
        // chance(p): the top p % of the words.
        let top = |percent: u64| u32::try_from(((100 - percent) << 32).div_ceil(100)).unwrap();
        assert!(!Words::new(&[0]).chance(10) && !Words::new(&[top(10) - 1]).chance(10));
        assert!(Words::new(&[top(10)]).chance(10) && Words::new(&[u32::MAX]).chance(10));
    }

    /// `emitting`: the top 30 % of the words draw an emission (its bands from the words after),
    /// the others — a word of 0 first — leave the material as it was.
    #[test]
    fn the_top_thirty_percent_of_words_draw_an_emission() {
        let m = material_with::<f32, 3>(&mut Words::new(&[]), 1.0);
        let top = u32::try_from((70_u64 << 32).div_ceil(100)).unwrap();
        assert_eq!(emitting(&mut Words::new(&[0]), m), m);
        assert_eq!(emitting(&mut Words::new(&[top - 1]), m), m);
        // chance(10) of the spectrum's word 0: not all zero; bands ½, ¼, ¾ from words 1, 2, 3.
        let lit = emitting(&mut Words::new(&[top, 0, 1, 2, 3]), m);
        assert_eq!(lit.emission(), Spectrum::from([0.5, 0.25, 0.75]));
        assert_eq!(lit.with_emission(Spectrum::ZERO).unwrap(), m);
    }

    /// `tangent` gives a unit vector orthogonal to `n` also where the drawn direction is
    /// (anti)parallel to `n` and an axis must serve: `n` along each axis, with words that draw
    /// that very axis (0 words draw `+z`).
    #[test]
    fn a_tangent_is_a_unit_vector_orthogonal_to_n() {
        // Words as `signed` reads them: bit-reversed.
        let most = (i32::MAX as u32).reverse_bits();
        let cases = [
            (Vec3::X, [most, 0, 0]),
            (-Vec3::X, [most, 0, 0]),
            (Vec3::Y, [0, most, 0]),
            (Vec3::Z, [0, 0, 0]),
            (Vec3::new(0.6, 0.8, 0.0), [0, 0, 0]),
            // A direction within 10⁻⁹ of n = (0.6, 0.8, 0): the x axis serves, less its part along n.
            (
                Vec3::new(0.6, 0.8, 0.0),
                [
                    1_288_490_189_u32.reverse_bits(),
                    1_717_986_918_u32.reverse_bits(),
                    0,
                ],
            ),
            (
                Vec3::new(0.0, 0.6, 0.8),
                [
                    (1_u32 << 29).reverse_bits(),
                    (3_u32 << 28).reverse_bits(),
                    (1_u32 << 30).reverse_bits(),
                ],
            ),
        ];
        for (n, words) in cases {
            let t = tangent(&mut Words::new(&words), n);
            assert!(
                (t.length() - 1.0).abs() <= 4.0 * f64::EPSILON
                    && t.dot(n).abs() <= 4.0 * f64::EPSILON,
                "n {n:?}: tangent {t:?}"
            );
        }
    }
}
