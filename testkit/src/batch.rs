//! `shade_batch` against per-point `shade`, and `light_sums_batch` against `light_sums`, bit
//! for bit: the drawn buffers (ordinary points mixed with the inputs that take the slow paths,
//! at every position in a block and in the tail) and the sets of shaders they run through,
//! shared by `tests/batch.rs` (each knob once) and `tests/batch_matrix.rs` (every combination,
//! run when asked).

use crate::{Case, SourceSpec, sp64, v, vec_in};
use phong::{
    AmbientOnly, DiffuseOnly, DiffuseSpecular, Exact, ExactSqrt, FastInvSqrt, FastPow, Full,
    IntegerPower, Light, LightSums, Material, Naive, Normalizer, Power, Powf, Real, Reciprocal,
    Scene, Schlick, Selection, Separate, Shader, Side, Spectrum, Table, Terms, TwoSided, Vec3,
    View, Viewer,
};
use proptest::prelude::*;

/// One input of a batch, as drawn: which kind, and three raw numbers for it.
#[derive(Clone, Debug)]
pub struct Input {
    pub kind: u8,
    pub a: [f64; 3],
    pub b: [f64; 3],
}

pub fn input() -> impl Strategy<Value = Input> {
    // Kind 0–5 ordinary (most of the buffer), 6–13 one special case each.
    (0u8..14, vec_in(5.0), vec_in(1.0)).prop_map(|(kind, a, b)| Input { kind, a, b })
}

/// `(point, normal)` for an input; the eye and the first light position are passed in so that
/// an input can sit exactly on them.
pub fn geometry<T: Real>(i: &Input, eye: [f64; 3], light: Option<[f64; 3]>) -> (Vec3<T>, Vec3<T>) {
    let (p, n) = (v::<T>(i.a), v::<T>(i.b));
    let scaled = |k: f64| v::<T>(i.b.map(|c| c * k));
    match i.kind {
        6 => (p, Vec3::ZERO),
        7 => (p, scaled(1e-30)), // squares underflow in f32: the scaled path
        8 => (p, scaled(1e200)), // overflow in f64, ∞ in f32: the scaled path or no normal
        9 => (p, Vec3::new(T::from_f64(f64::NAN), n.y, n.z)),
        10 => (v(eye), n),                   // the eye at the point
        11 => (light.map_or(p, v), n),       // a light at the point
        12 => (v(i.a.map(|c| c * 1e30)), n), // far away: huge distances
        13 => (Vec3::new(T::from_f64(f64::INFINITY), p.y, p.z), n),
        _ => (p, n),
    }
}

pub fn same_bits<T: Real, const N: usize>(a: Spectrum<T, N>, b: Spectrum<T, N>) -> bool {
    (0..N).all(|k| a[k].to_f64().to_bits() == b[k].to_f64().to_bits())
}

/// `shade_batch` against `shade`, bit for bit, for one shader; and the light sums, which run
/// the same kernel: `light_sums_batch` against `light_sums`.
pub fn batch_matches<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    what: &str,
    shader: &Shader<'_, T, N, P, R, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: impl View<T>,
) -> Result<(), TestCaseError> {
    gathered(
        (what, "shade"),
        (points, normals),
        Spectrum::splat(T::from_f64(-1.0)),
        |out| shader.shade_batch(points, normals, eye, out),
        |p, n| shader.shade(p, n, eye),
        |a, b| same_bits(*a, *b),
    )?;
    gathered(
        (what, "light_sums"),
        (points, normals),
        LightSums::ZERO,
        |out| shader.light_sums_batch(points, normals, eye, out),
        |p, n| shader.light_sums(p, n, eye),
        |a, b| {
            same_bits(a.ambient, b.ambient)
                && same_bits(a.diffuse, b.diffuse)
                && same_bits(a.specular, b.specular)
        },
    )
}

/// `shade_separate_batch` against `shade_separate` (decision 21), bit for bit, for one
/// shader: the same kernel as [`batch_matches`]' two, gathering a third way.
pub fn separate_matches<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    what: &str,
    shader: &Shader<'_, T, N, P, R, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: impl View<T>,
) -> Result<(), TestCaseError> {
    gathered(
        (what, "shade_separate"),
        (points, normals),
        Separate::ZERO,
        |out| shader.shade_separate_batch(points, normals, eye, out),
        |p, n| shader.shade_separate(p, n, eye),
        |a, b| same_bits(a.primary, b.primary) && same_bits(a.secondary, b.secondary),
    )
}

/// Two-sided lighting (decision 23): each side's `shade_batch` and `shade_separate_batch`
/// against its `shade` and `shade_separate`, bit for bit, and the back side against the back
/// material's shader with every normal negated.
pub fn two_sided_matches<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    what: &str,
    sides: &TwoSided<'_, T, N, P, R, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: impl View<T>,
) -> Result<(), TestCaseError> {
    for side in [Side::Front, Side::Back] {
        gathered(
            (what, "two-sided shade"),
            (points, normals),
            Spectrum::splat(T::from_f64(-1.0)),
            |out| sides.shade_batch(side, points, normals, eye, out),
            |p, n| sides.shade(side, p, n, eye),
            |a, b| same_bits(*a, *b),
        )?;
        gathered(
            (what, "two-sided shade_separate"),
            (points, normals),
            Separate::ZERO,
            |out| sides.shade_separate_batch(side, points, normals, eye, out),
            |p, n| sides.shade_separate(side, p, n, eye),
            |a, b| same_bits(a.primary, b.primary) && same_bits(a.secondary, b.secondary),
        )?;
    }
    for (&p, &n) in points.iter().zip(normals) {
        let (two, back) = (
            sides.shade(Side::Back, p, n, eye),
            sides.back().shade(p, -n, eye),
        );
        prop_assert!(
            same_bits(two, back),
            "{what}: back face {two:?} but the back shader with −n {back:?}"
        );
        let (two, front) = (
            sides.shade(Side::Front, p, n, eye),
            sides.front().shade(p, n, eye),
        );
        prop_assert!(
            same_bits(two, front),
            "{what}: front face {two:?} but the front shader {front:?}"
        );
    }
    Ok(())
}

/// One gathering's batch (`batch`, into a buffer filled with `fill`) against `one` point at a
/// time, compared by `same`; `name` = (the shader's, the call's).
fn gathered<T: Real, O: Copy + core::fmt::Debug>(
    (what, call): (&str, &str),
    (points, normals): (&[Vec3<T>], &[Vec3<T>]),
    fill: O,
    batch: impl FnOnce(&mut [O]) -> Result<(), phong::Error>,
    one: impl Fn(Vec3<T>, Vec3<T>) -> O,
    same: impl Fn(&O, &O) -> bool,
) -> Result<(), TestCaseError> {
    let mut out = vec![fill; points.len()];
    batch(&mut out).map_err(|e| TestCaseError::fail(format!("{what}: {e}")))?;
    for (i, ((&p, &n), o)) in points.iter().zip(normals).zip(&out).enumerate() {
        let one = one(p, n);
        prop_assert!(
            same(&one, o),
            "{what}: point {i} of {}: {call} {one:?} but {call}_batch {o:?} (p = {p:?}, n = {n:?})",
            points.len()
        );
    }
    Ok(())
}

/// Every power strategy and normaliser with the selection `E`.
pub fn every_strategy<T: Real, const N: usize, P: Power<T>, R: Normalizer<T>, E: Selection>(
    base: Shader<'_, T, N, P, R, E>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Viewer<T>,
) -> Result<(), TestCaseError> {
    macro_rules! each {
        ($($name:literal: $p:ty),* $(,)?) => {$(
            let p = base.power::<$p>();
            batch_matches(concat!($name, " + Reciprocal"), &p.normalizer::<Reciprocal>(), points, normals, eye)?;
            batch_matches(concat!($name, " + ExactSqrt"), &p.normalizer::<ExactSqrt>(), points, normals, eye)?;
            batch_matches(concat!($name, " + FastInvSqrt"), &p.normalizer::<FastInvSqrt>(), points, normals, eye)?;
        )*};
    }
    each!(
        "Exact": Exact,
        "Naive<Exact>": Naive<Exact>,
        "Naive<FastPow>": Naive<FastPow>,
        "FastPow": FastPow,
        "Schlick": Schlick,
        "IntegerPower": IntegerPower,
        "Table<64>": Table<64>,
        "Powf": Powf,
    );
    Ok(())
}

/// Which shaders a batch case is run through: [`every_knob`], [`each_knob`] or
/// [`default_knobs`] (each a set of kernel instantiations, and instantiations are what a test
/// binary's build time is made of).
pub type Knobs<T, const N: usize> =
    fn(Shader<'_, T, N>, &[Vec3<T>], &[Vec3<T>], Viewer<T>) -> Result<(), TestCaseError>;

/// The case's scene with `N` bands (band `k` takes the case's band `k mod 3`), shaded in a
/// batch of the drawn inputs through the shaders of `knobs`.
pub fn batch_case<T: Real, const N: usize>(
    case: &Case,
    inputs: &[Input],
    blinn: bool,
    knobs: Knobs<T, N>,
) -> Result<(), TestCaseError> {
    let widen =
        |s: [f64; 3]| Spectrum::<T, N>::from(core::array::from_fn(|k| T::from_f64(s[k % 3])));
    let lights: Vec<Light<T, N>> = case
        .lights
        .iter()
        .map(|l| {
            let three = l.build::<T>();
            let i: [f64; 3] = sp64(three.intensity());
            let light = Light::from_source(*three.source(), widen(i)).unwrap();
            let light = match three.cone() {
                Some(&cone) => light.with_cone(cone),
                None => light,
            };
            // OpenGL's colours (decision 20), where the case's light has them.
            if l.colors.is_some() {
                let [a, s] = [three.ambient_intensity(), three.specular_intensity()].map(sp64);
                light.with_colors(widen(a), widen(i), widen(s)).unwrap()
            } else {
                light
            }
        })
        .collect();
    let Ok(scene) = Scene::new(widen(case.ambient), &lights) else {
        return Err(TestCaseError::reject("per-band light sum above the limit"));
    };
    let m3 = case.material.build::<T>();
    let model = if blinn {
        phong::Specular::BlinnPhong
    } else {
        m3.specular_model()
    };
    let m = Material::new(
        widen(sp64(m3.ambient())),
        widen(sp64(m3.diffuse())),
        widen(sp64(m3.specular())),
        m3.shininess(),
    )
    .unwrap()
    .with_specular_model(model);
    let first_light = case.lights.iter().find_map(|l| match l.source {
        SourceSpec::Point { position, .. } => Some(position),
        SourceSpec::Directional { .. } => None,
    });
    let (points, normals): (Vec<Vec3<T>>, Vec<Vec3<T>>) = inputs
        .iter()
        .map(|i| geometry::<T>(i, case.eye, first_light))
        .unzip();
    knobs(scene.shader(&m), &points, &normals, case.viewer::<T>())?;
    // Two-sided lighting: the case's material in front, its coefficients rotated behind.
    let back = Material::new(m.diffuse(), m.specular(), m.ambient(), m.shininess())
        .unwrap()
        .with_specular_model(model);
    let sides = scene.two_sided(&m, &back);
    let eye = case.viewer::<T>();
    two_sided_matches("two-sided", &sides, &points, &normals, eye)?;
    two_sided_matches(
        "two-sided, Full",
        &sides.effects::<Full>(),
        &points,
        &normals,
        eye,
    )
}

/// Every effect selection × every power strategy × both normalisers (84 shaders): the matrix
/// of `tests/batch_matrix.rs`, which runs when asked.
pub fn every_knob<T: Real, const N: usize>(
    shader: Shader<'_, T, N>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Viewer<T>,
) -> Result<(), TestCaseError> {
    every_strategy(shader, points, normals, eye)?; // FromData, the default
    every_strategy(shader.effects::<Full>(), points, normals, eye)?;
    every_strategy(shader.effects::<AmbientOnly>(), points, normals, eye)?;
    every_strategy(shader.effects::<DiffuseOnly>(), points, normals, eye)?;
    every_strategy(shader.effects::<DiffuseSpecular>(), points, normals, eye)?;
    every_strategy(
        shader.effects::<Terms<false, false, true, true>>(),
        points,
        normals,
        eye,
    )?;
    every_strategy(
        shader.effects::<Terms<false, false, false, false, false, false, true>>(),
        points,
        normals,
        eye,
    )
}

/// Each knob's every value once, the others at their defaults (18 shaders): every power
/// strategy with the run-time selection, the other normalisers, and every compile-time effect
/// set. `tests/batch.rs` runs it; the pairs of non-default knobs are [`every_knob`]'s.
pub fn each_knob<T: Real, const N: usize>(
    shader: Shader<'_, T, N>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Viewer<T>,
) -> Result<(), TestCaseError> {
    macro_rules! each {
        ($($name:literal: $s:expr),* $(,)?) => {$(
            batch_matches($name, &$s, points, normals, eye)?;
        )*};
    }
    // The separate colours (decision 21) with each effect set: what they gather apart
    // depends on the terms, not on the power or the normaliser.
    macro_rules! separate {
        ($($name:literal: $s:expr),* $(,)?) => {$(
            separate_matches($name, &$s, points, normals, eye)?;
        )*};
    }
    separate!(
        "separate, FastPow (the default)": shader,
        "separate, Full": shader.effects::<Full>(),
        "separate, AmbientOnly": shader.effects::<AmbientOnly>(),
        "separate, DiffuseOnly": shader.effects::<DiffuseOnly>(),
        "separate, specular and attenuation": shader.effects::<Terms<false, false, true, true>>(),
        "separate, the lights' ambient parts alone": shader.effects::<Terms<false, false, false, true, false, true, true>>(),
    );
    each!(
        "FastPow (the default)": shader,
        "Exact": shader.power::<Exact>(),
        "Naive<Exact>": shader.power::<Naive<Exact>>(),
        "Naive<FastPow>": shader.power::<Naive<FastPow>>(),
        "the reference grade": shader.reference(),
        "Schlick": shader.power::<Schlick>(),
        "IntegerPower": shader.power::<IntegerPower>(),
        "Table<64>": shader.power::<Table<64>>(),
        "Powf": shader.power::<Powf>(),
        "Reciprocal": shader.normalizer::<Reciprocal>(),
        "FastInvSqrt": shader.normalizer::<FastInvSqrt>(),
        "Full": shader.effects::<Full>(),
        "AmbientOnly": shader.effects::<AmbientOnly>(),
        "DiffuseOnly": shader.effects::<DiffuseOnly>(),
        "DiffuseSpecular": shader.effects::<DiffuseSpecular>(),
        "Terms<false, false, true, true>": shader.effects::<Terms<false, false, true, true>>(),
        "cones without attenuation": shader.effects::<Terms<true, true, true, false, true, true>>(),
        "the lights' ambient parts alone": shader.effects::<Terms<false, false, false, true, false, true, true>>(),
    );
    Ok(())
}

/// Only the default shader (the run-time selection, `FastPow`, `ExactSqrt`).
pub fn default_knobs<T: Real, const N: usize>(
    shader: Shader<'_, T, N>,
    points: &[Vec3<T>],
    normals: &[Vec3<T>],
    eye: Viewer<T>,
) -> Result<(), TestCaseError> {
    batch_matches("default", &shader, points, normals, eye)?;
    separate_matches("default, separate", &shader, points, normals, eye)
}

/// The property tests of one scalar type for the knob set `$knobs` (one of this module's
/// [`Knobs`] functions): RGB with Phong and Blinn–Phong, and one and seven bands with
/// `$other_bands`.
#[macro_export]
macro_rules! batch_properties {
    ($module:ident, $t:ty, $knobs:ident, $other_bands:ident) => {
        mod $module {
            use $crate::batch::*;
            use $crate::{case, config};
            use proptest::prelude::*;

            proptest! {
                #![proptest_config(config(64))]

                #[test]
                fn batch_is_per_point_rgb(case in case(), inputs in proptest::collection::vec(input(), 0..200), blinn in any::<bool>()) {
                    batch_case::<$t, 3>(&case, &inputs, blinn, $knobs)?;
                }

                #[test]
                fn batch_is_per_point_mono_and_spectral(case in case(), inputs in proptest::collection::vec(input(), 0..140)) {
                    batch_case::<$t, 1>(&case, &inputs, false, $other_bands)?;
                    batch_case::<$t, 7>(&case, &inputs, true, $other_bands)?;
                }
            }
        }
    };
}
