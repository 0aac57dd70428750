//! [proptest](https://docs.rs/proptest) strategies for every input type, valid by
//! construction (feature `proptest`).
//!
//! For a test suite that checks its own lighting against phong: draw a whole
//! [`Case`] — scene data, point, normal and eye — and compare with
//! [`Shader::check`](crate::Shader::check). Every value drawn passes the crate's
//! constructors (nothing is filtered or rejected), and the cases reach the hard regions on
//! purpose with documented weights ([`phong::case`](mod@crate::case) has the table): back-facing and
//! grazing lights, the eye on the flank of a sharp highlight, near and far lights, tiny and
//! huge coordinates, ν = 0, zero coefficients, many lights.
//!
//! All strategies draw a fixed number of random words and map them to values, the same way
//! the `arbitrary` impls do; proptest shrinks a failure by driving words towards 0, which
//! draws the simplest choices (one light, the first region, the low end of each range).
//!
//! ```
//! use phong::strategy;
//! use proptest::prelude::*;
//!
//! proptest!(|(case in strategy::case::<f32, 3>())| {
//!     let out = case.shade();
//!     let shader = case.scene().shader(case.material());
//!     // A downstream implementation would be compared here; phong agrees with itself.
//!     prop_assert!(shader.check(case.point(), case.normal(), case.eye(), out, 0.0).is_ok());
//! });
//! ```

use crate::case::{self, CASE_WORDS, Case, Draw, Words};
use crate::{Attenuation, Light, Material, Real, Spectrum, Vec3};
use proptest::collection::vec;
use proptest::prelude::{Strategy, any};

/// `n` random words, mapped by `draw`.
fn from_words<V: core::fmt::Debug>(
    n: usize,
    draw: impl Fn(&mut Words<'_>) -> V,
) -> impl Strategy<Value = V> {
    vec(any::<u32>(), n).prop_map(move |w| draw(&mut Words::new(&w)))
}

/// Whole shading cases: a scene's data, the point, the normal and the eye, over the regions
/// and weights of [`phong::case`](mod@crate::case).
pub fn case<T: Real, const N: usize>() -> impl Strategy<Value = Case<T, N>> {
    from_words(CASE_WORDS, |s| Case::draw(s))
}

/// Two-sided cases (decision 23): a [`case()`], a back material drawn as [`material()`] draws
/// one, and the side the viewer sees — [`Side::Back`](crate::Side::Back) half of the time, and
/// then a third of the time with the case's normal turned away from its first light, so that
/// the back face is the lit one (the front's light behind it, the back's in front of it).
/// Shade with `scene.two_sided(case.material(), &back).shade(side, …)`.
pub fn two_sided_case<T: Real, const N: usize>()
-> impl Strategy<Value = (Case<T, N>, Material<T, N>, crate::Side)> {
    (case::<T, N>(), material::<T, N>(), any::<u8>()).prop_map(|(case, back, pick)| {
        let side = if pick % 2 == 0 {
            crate::Side::Front
        } else {
            crate::Side::Back
        };
        let case = match (side, pick % 3, case.scene().lights().first()) {
            (crate::Side::Back, 0, Some(light)) => {
                let n = case.normal();
                let towards = match *light.source() {
                    crate::Source::Directional { towards_light } => towards_light,
                    crate::Source::Point { position, .. } => position - case.point(),
                };
                // The normal turned so that the light is behind it (n·l < 0).
                if n.dot(towards) > T::ZERO {
                    case.with_normal(-n)
                } else {
                    case
                }
            }
            _ => case,
        };
        (case, back, side)
    })
}

/// Vectors of any length: a direction times `10^k`, `k` in `[−1, 1]` (80 %) or across the
/// type's range (`±35` decades for f32, `±305` for f64).
pub fn vector<T: Real>() -> impl Strategy<Value = Vec3<T>> {
    from_words(5, |s| case::any_vector(s))
}

/// Unit vectors (uniform enough on the sphere for invariants), within rounding of length 1.
pub fn unit_vector<T: Real>() -> impl Strategy<Value = Vec3<T>> {
    from_words(3, |s| {
        let d = case::direction(s);
        Vec3::new(T::from_f64(d.x), T::from_f64(d.y), T::from_f64(d.z))
    })
}

/// Spectra with bands in `[0, max)`, all zero with 10 % probability (`max ≤ 10¹⁸` keeps them
/// valid for both scalars).
pub fn spectrum<T: Real, const N: usize>(max: f64) -> impl Strategy<Value = Spectrum<T, N>> {
    let max = max.clamp(0.0, 1e18);
    from_words(N + 1, move |s| case::spectrum(s, max))
}

/// Attenuation: none (30 %), clamped (40 %) or OpenGL (30 %).
pub fn attenuation<T: Real>() -> impl Strategy<Value = Attenuation<T>> {
    from_words(7, |s| case::attenuation(s))
}

/// Lights: positional (70 %, at 0.5–20 from the origin, any attenuation) or directional,
/// intensities in `[0, 2)`; 20 % of them spot lights, the cone placed against the direction
/// from the origin, 15 % of the positional ones with glTF's range, 20 % with OpenGL's colours
/// apart (the module [`case`](crate::case)'s table).
pub fn light<T: Real, const N: usize>() -> impl Strategy<Value = Light<T, N>> {
    from_words(LIGHT_WORDS + 3 * N, |s| case::light(s))
}

/// The words a light takes besides its three spectra (the intensity, and the ambient and
/// specular ones of its colours, a word more each where it is all zero): 15, at most 14 for a
/// cone, 4 for a range and 3 for the colours.
const LIGHT_WORDS: usize = 36;

/// Between `0` and `max` lights, as [`light`] draws them.
pub fn lights<T: Real, const N: usize>(max: usize) -> impl Strategy<Value = Vec<Light<T, N>>> {
    from_words(1 + max * (LIGHT_WORDS + 3 * N), move |s| {
        let count = (s.word() as usize) % (max + 1);
        (0..count).map(|_| case::light(s)).collect()
    })
}

/// Materials: coefficients in `[0, 1)`, ν in `[1, 200]` (60 %), `{1, …, 64}` (10 %),
/// `[200, 10⁴]` (15 %), `(0, 1)` (5 %) or 0 (10 %); Phong (70 %) or Blinn–Phong; emitting
/// nothing (70 %) or `E` in `[0, 1)`.
pub fn material<T: Real, const N: usize>() -> impl Strategy<Value = Material<T, N>> {
    from_words(4 * N + 10, |s| case::material(s))
}
