//! phong's test kit (not published): what the repository's tests, benches, examples, fuzz
//! targets and checks share, in one place each — named tolerances and the bound rule of the
//! crate docs' decision 9 ([`BOUND_ULPS_PER_LIGHT`]), an approx assertion that reports expected,
//! actual and difference, the seeded generator ([`Rng`]), scene descriptors that build for f32
//! or f64 ([`Case`]) with their proptest strategies, the hard-case catalogue, the
//! double-double reference ([`dd`], [`reference`]), the batch property ([`batch`]), the one
//! list of knobs ([`knobs`]: `for_each_power!` and friends), the accuracy scene set
//! ([`scene_set`]), the bench workloads ([`workloads`]) and the fixed-point oracle
//! ([`fixed_oracle`]).

pub mod batch;
pub mod dd;
pub mod fixed_oracle;
pub mod gl_reference;
pub mod gltf_reference;
pub mod knobs;
pub mod reference;
pub mod scene_set;
pub mod tolerance_formula;
pub mod tolerance_reference;
pub mod workloads;

use phong::{
    Attenuation, Falloff, Light, Material, Real, Rgb, Scene, Spectrum, Specular, Vec3, Viewer,
};
use proptest::prelude::*;

// ---------------------------------------------------------------------------------------
// Tolerances, in units of the scalar type's ε. Each says where its value comes from.
// ---------------------------------------------------------------------------------------

/// A unit vector built in the tested type by `try_normalize` is within 2ε of unit length (its
/// documented bound); an f64 unit vector rounded to f32 adds ½ε per component. 4ε covers both.
pub const UNIT_ULPS: f64 = 4.0;

/// One dot product of two (near-)unit vectors: 3 roundings of terms ≤ 1 (≤ 3ε), plus the
/// inputs' unit-length error (2 × UNIT_ULPS). 12ε.
pub const DOT_ULPS: f64 = 3.0 + 2.0 * UNIT_ULPS + 1.0;

/// `s = 2(n·r)n − r` from near-unit inputs: the dot's error doubled plus two roundings per
/// component and the unit errors of n and r once more: 2·DOT + 2 + 2·UNIT = 34ε.
pub const REFLECT_ULPS: f64 = 2.0 * DOT_ULPS + 2.0 + 2.0 * UNIT_ULPS;

/// Slack on the crate docs' decision 9's upper bound B, per light plus a fixed part: each light adds one
/// rounded product chain (attenuation ≤ 3 ulp, two products, one sum: ≤ 6ε relative to its
/// share of B), the ambient product and the first sum 2ε.
pub const BOUND_ULPS_PER_LIGHT: f64 = 6.0;
/// The fixed part of the bound slack (see [`BOUND_ULPS_PER_LIGHT`]).
pub const BOUND_ULPS_FIXED: f64 = 2.0;

/// OpenGL attenuation against the f64 formula: Horner's two products and two sums (4 ulp of
/// the denominator, whose terms are all ≥ 0 so there is no cancellation) plus the division.
pub const ATTENUATION_ULPS: f64 = 5.0;

/// A bound on the absolute error of one operation whose result is subnormal: the spacing of
/// subnormals, `MIN_POSITIVE·ε` (the η of the error model `fl(x∘y) = (x∘y)(1 + δ) + η`; the
/// error is at most half of it, but half the f64 spacing is not representable in f64).
/// Relative tolerances add `ops ×` this so that they also hold for tiny results.
pub fn eta<T: Real>() -> f64 {
    (T::MIN_POSITIVE * T::EPSILON).to_f64()
}

/// ε of `T` as f64.
pub fn eps<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

/// Asserts `|actual − expected| ≤ tol`, reporting all three and the difference.
#[track_caller]
pub fn assert_close(what: &str, actual: f64, expected: f64, tol: f64) {
    let diff = (actual - expected).abs();
    assert!(
        diff <= tol,
        "{what}: expected {expected:e}, actual {actual:e}, |diff| {diff:e} > tolerance {tol:e}"
    );
}

/// The proptest version of [`assert_close`].
pub fn prop_close(what: &str, actual: f64, expected: f64, tol: f64) -> Result<(), TestCaseError> {
    let diff = (actual - expected).abs();
    prop_assert!(
        diff <= tol,
        "{}: expected {:e}, actual {:e}, |diff| {:e} > tolerance {:e}",
        what,
        expected,
        actual,
        diff,
        tol
    );
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Conversions between f64 descriptors and the tested type.
// ---------------------------------------------------------------------------------------

pub fn v<T: Real>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2]))
}

pub fn v64<T: Real>(a: Vec3<T>) -> [f64; 3] {
    [a.x.to_f64(), a.y.to_f64(), a.z.to_f64()]
}

pub fn sp<T: Real>(a: [f64; 3]) -> Rgb<T> {
    Spectrum::from(a.map(T::from_f64))
}

pub fn sp64<T: Real, const N: usize>(s: Spectrum<T, N>) -> [f64; N] {
    s.bands().map(Real::to_f64)
}

pub fn dot64(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn sub64(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn len64(a: [f64; 3]) -> f64 {
    dot64(a, a).sqrt()
}

pub fn unit64(a: [f64; 3]) -> [f64; 3] {
    let l = len64(a);
    [a[0] / l, a[1] / l, a[2] / l]
}

// ---------------------------------------------------------------------------------------
// Descriptors: plain f64 data a strategy generates; `build` makes the tested type's objects.
// ---------------------------------------------------------------------------------------

#[derive(Clone, Debug)]
pub enum SourceSpec {
    Point {
        position: [f64; 3],
        c: [f64; 3],
        opengl: bool,
        /// glTF's range (decision 17), if the light has one.
        range: Option<f64>,
    },
    Directional {
        towards: [f64; 3],
    },
}

/// A spot light's cone (decision 16): the axis as the light stores it (unit) and OpenGL's
/// exponent and cutoff in degrees, or glTF's inner and outer angles in radians.
#[derive(Clone, Debug)]
pub enum ConeSpec {
    Gl {
        axis: [f64; 3],
        exponent: f64,
        cutoff: f64,
    },
    Smooth {
        axis: [f64; 3],
        inner: f64,
        outer: f64,
    },
}

impl ConeSpec {
    /// The crate's cone in `T` (its axis normalised again by the constructor).
    pub fn build<T: Real>(&self) -> phong::Cone<T> {
        let t = T::from_f64;
        match *self {
            ConeSpec::Gl {
                axis,
                exponent,
                cutoff,
            } => phong::Cone::gl(v(axis), t(exponent), t(cutoff)),
            ConeSpec::Smooth { axis, inner, outer } => {
                phong::Cone::smooth(v(axis), t(inner), t(outer))
            }
        }
        .expect("a valid cone")
    }

    /// The axis as stored.
    pub fn axis(&self) -> [f64; 3] {
        match *self {
            ConeSpec::Gl { axis, .. } | ConeSpec::Smooth { axis, .. } => axis,
        }
    }

    /// The descriptor of the crate's cone.
    pub fn of<T: Real>(cone: &phong::Cone<T>) -> Self {
        let axis = v64(cone.axis());
        match *cone.shape() {
            phong::ConeShape::Gl {
                exponent, cutoff, ..
            } => ConeSpec::Gl {
                axis,
                exponent: exponent.to_f64(),
                cutoff: cutoff.to_f64(),
            },
            phong::ConeShape::Smooth { inner, outer, .. } => ConeSpec::Smooth {
                axis,
                inner: inner.to_f64(),
                outer: outer.to_f64(),
            },
            _ => unimplemented!("a cone shape this code does not know"),
        }
    }
}

#[derive(Clone, Debug)]
pub struct LightSpec {
    pub source: SourceSpec,
    /// `I_l`, OpenGL's `d_cl` where `colors` sets the others apart.
    pub intensity: [f64; 3],
    /// OpenGL's ambient and specular intensities `[a_cl, s_cl]` set apart (decision 20);
    /// `None`: the lecture's light (`a = 0`, `s = I`).
    pub colors: Option<[[f64; 3]; 2]>,
    pub cone: Option<ConeSpec>,
}

impl LightSpec {
    /// A light's colours as `colors` holds them: `None` for the lecture's.
    pub fn colors_of<T: Real, const N: usize>(l: &Light<T, N>) -> Option<[[f64; 3]; 2]> {
        let three = |s: Spectrum<T, N>| core::array::from_fn(|i| s.0[i % N].to_f64());
        let (a, s) = (l.ambient_intensity(), l.specular_intensity());
        (s != l.intensity() || !a.is_zero()).then(|| [three(a), three(s)])
    }

    /// `[a_cl, s_cl]`: the set-apart colours, or the lecture's `[0, I]`.
    pub fn ambient_specular(&self) -> [[f64; 3]; 2] {
        self.colors.unwrap_or([[0.0; 3], self.intensity])
    }

    pub fn build<T: Real>(&self) -> Light<T, 3> {
        let light = match self.source {
            SourceSpec::Point {
                position,
                c,
                opengl,
                range,
            } => {
                let [c0, c1, c2] = c.map(T::from_f64);
                let a = if opengl {
                    Attenuation::opengl(c0, c1, c2)
                } else {
                    Attenuation::clamped(c0, c1, c2)
                };
                let a = match range {
                    Some(r) => a.and_then(|a| a.with_range(T::from_f64(r))),
                    None => a,
                };
                Light::point(v(position), sp(self.intensity), a.unwrap()).unwrap()
            }
            SourceSpec::Directional { towards } => {
                Light::directional(v(towards), sp(self.intensity)).unwrap()
            }
        };
        let light = match self.colors {
            Some([a, s]) => light.with_colors(sp(a), sp(self.intensity), sp(s)).unwrap(),
            None => light,
        };
        match &self.cone {
            Some(cone) => light.with_cone(cone.build::<T>()),
            None => light,
        }
    }
}

/// A light's unattenuated share of `B` in band `i`: `a·R_a + I·R_d + s·R_w` (decision 20's
/// colours; `I·(R_d + R_w)` for the lecture's light).
pub fn share<T: Real, const N: usize>(l: &Light<T, N>, m: &Material<T, N>, i: usize) -> f64 {
    l.ambient_intensity()[i].to_f64() * m.ambient()[i].to_f64()
        + l.intensity()[i].to_f64() * m.diffuse()[i].to_f64()
        + l.specular_intensity()[i].to_f64() * m.specular()[i].to_f64()
}

#[derive(Clone, Debug)]
pub struct MaterialSpec {
    pub ambient: [f64; 3],
    pub diffuse: [f64; 3],
    pub specular: [f64; 3],
    pub shininess: f64,
    pub blinn: bool,
    /// `E` per band (all 0: no emission).
    pub emission: [f64; 3],
}

impl MaterialSpec {
    pub fn build<T: Real>(&self) -> Material<T, 3> {
        let model = if self.blinn {
            Specular::BlinnPhong
        } else {
            Specular::Phong
        };
        Material::new(
            sp(self.ambient),
            sp(self.diffuse),
            sp(self.specular),
            T::from_f64(self.shininess),
        )
        .unwrap()
        .with_specular_model(model)
        .with_emission(sp(self.emission))
        .unwrap()
    }
}

#[derive(Clone, Debug)]
pub struct Case {
    pub ambient: [f64; 3],
    pub lights: Vec<LightSpec>,
    pub material: MaterialSpec,
    pub point: [f64; 3],
    pub normal: [f64; 3],
    /// The eye's position, or with `infinite` the direction towards a viewer at infinity.
    pub eye: [f64; 3],
    /// A viewer at infinity in direction `eye` (decision 19) instead of an eye at `eye`.
    pub infinite: bool,
}

impl Case {
    pub fn lights<T: Real>(&self) -> Vec<Light<T, 3>> {
        self.lights.iter().map(LightSpec::build).collect()
    }

    /// The case's viewer in `T`.
    pub fn viewer<T: Real>(&self) -> Viewer<T> {
        if self.infinite {
            Viewer::Infinite(v(self.eye))
        } else {
            Viewer::Local(v(self.eye))
        }
    }

    /// The vector from the point towards the viewer, in f64 (not normalised).
    pub fn to_eye(&self) -> [f64; 3] {
        if self.infinite {
            self.eye
        } else {
            sub64(self.eye, self.point)
        }
    }

    /// Shades the case in `T` with the default knobs (`Scene::shade`).
    pub fn shade<T: Real>(&self) -> [f64; 3] {
        self.shade_by::<T>(false)
    }

    /// Shades the case in `T` at the reference grade (`Shader::reference`).
    pub fn shade_reference<T: Real>(&self) -> [f64; 3] {
        self.shade_by::<T>(true)
    }

    /// The case's light sums in `T` (default knobs: `A`, `D`, `S`), and them applied to the
    /// case's material coefficients (`LightSums::apply`).
    pub fn light_sums<T: Real>(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        let lights = self.lights::<T>();
        let scene = Scene::new(sp(self.ambient), &lights).unwrap();
        let material = self.material.build();
        let (p, n, e) = (v(self.point), v(self.normal), self.viewer::<T>());
        let s = scene.shader(&material).light_sums(p, n, e);
        let applied = s.apply(&phong::Coefficients::of(&material));
        (
            [sp64(s.ambient), sp64(s.diffuse), sp64(s.specular)],
            sp64(applied),
        )
    }

    /// Shades the case in `T` with the default knobs as OpenGL's primary and secondary
    /// colours (`Shader::shade_separate`).
    pub fn shade_separate<T: Real>(&self) -> [[f64; 3]; 2] {
        let lights = self.lights::<T>();
        let scene = Scene::new(sp(self.ambient), &lights).unwrap();
        let material = self.material.build();
        let (p, n, e) = (v(self.point), v(self.normal), self.viewer::<T>());
        let parts = scene.shader(&material).shade_separate(p, n, e);
        [sp64(parts.primary), sp64(parts.secondary)]
    }

    fn shade_by<T: Real>(&self, reference: bool) -> [f64; 3] {
        let lights = self.lights::<T>();
        let scene = Scene::new(sp(self.ambient), &lights).unwrap();
        let material = self.material.build();
        let (p, n, e) = (v(self.point), v(self.normal), self.viewer::<T>());
        sp64(if reference {
            scene.shader(&material).reference().shade(p, n, e)
        } else {
            scene.shade(&material, p, n, e)
        })
    }
}

/// the crate docs' decision 9's upper bound `I_a·R_a + Σ_l f_l(P)·I_l·(R_d + R_w)` per band: the
/// crate's own `Shader::bound` (one formula, in f64 on the tested type's values), itself
/// checked against the double-double reference's bound in `tests/tolerance.rs`.
pub fn upper_bound<T: Real, const N: usize>(
    scene: &Scene<'_, T, N>,
    material: &Material<T, N>,
    point: Vec3<T>,
) -> [f64; N] {
    sp64(scene.shader(material).bound(point))
}

/// The attenuation factor for the tested type's coefficients at distance `d`: the
/// double-double reference's formula (the one copy the tests keep), rounded to f64.
pub fn factor64<T: Real>(a: &Attenuation<T>, d: f64) -> f64 {
    let c = [a.constant(), a.linear(), a.quadratic()].map(|x| dd::Dd::from(x.to_f64()));
    reference::attenuation(c, a.falloff() == Falloff::OpenGl, dd::Dd::from(d)).to_f64()
}

/// Checks the crate docs' decision 9 for one result against the crate's own bound at the
/// point (`Shader::bound`, see [`upper_bound`]), with [`check_bound`]'s slack.
pub fn check_bounds<T: Real, const N: usize>(
    what: &str,
    out: Spectrum<T, N>,
    scene: &Scene<'_, T, N>,
    material: &Material<T, N>,
    point: Vec3<T>,
) {
    let bound = scene.shader(material).bound(point);
    check_bound(what, out, bound, scene.lights(), material, 0.0);
}

/// The one bound rule of the repository's tests and fuzz targets (the crate docs' decision 9):
/// every band of `out` is finite, `≥ 0` and at most, against `B` = `bound` (the crate's
/// `Shader::bound` at the point for the shader that produced `out`, which
/// `tests/tolerance.rs` checks against the double-double reference),
///
/// ```text
/// B·(1 + relative) + (BOUND_ULPS_FIXED + BOUND_ULPS_PER_LIGHT·L)·(ε·B + η·f_max)
///   + Σ_l 2·(1 + f_max)·η·I_l·(R_d + R_w)
/// ```
///
/// for `L` lights: [`BOUND_ULPS_FIXED`] and [`BOUND_ULPS_PER_LIGHT`] are the rounding of the
/// products and sums (their docs say why); `η = MIN_POSITIVE·ε` is one subnormal spacing per
/// operation for results below `MIN_POSITIVE` (a fuzzer finding: a correctly rounded
/// subnormal ambient product lies up to η/2 above the exact one), times the largest factor
/// `f_max` a light can have, since the kernel forms `I·R` before any factor, so a subnormal
/// intermediate can only be amplified afterwards, by an OpenGL factor `f > 1`; `relative` is
/// the caller's extra relative slack, for an approximate normaliser whose lengths are off by
/// its error `e` (8e covers a factor `1/(c2·d²)`'s 2e, a fuzzer finding, and the directions).
/// The sum over the lights is for an attenuation factor, a power or a product `f·λ`, `f·S`
/// that underflows (a fuzzer finding: a light at 10¹⁸ whose factor `1/(c2·d²)` is subnormal):
/// each carries up to `η/2`, which the light's `I·R` multiplies afterwards (and the power's
/// also `f`); `B`'s own factor is rounded once more, and another normaliser's distance may round
/// it the other way, so twice the `(1 + f)·η·I·R` of `Shader::tolerance`. With `relative`
/// (another normaliser's directions), a spot light's whole share `max(f_l)·I_l·(R_d + R_w)`
/// may also switch at its cone's edge, which `B` takes with the exact direction, and a ranged
/// light's window (decision 17) may be up to `4·relative/8` above `B`'s, times its share
/// `max(f_l)·I_l·(R_d + R_w)`.
///
/// # Panics
/// Where `out` breaks the rule: the message names `what`, the band and both values.
pub fn check_bound<T: Real, const N: usize>(
    what: &str,
    out: Spectrum<T, N>,
    bound: Spectrum<T, N>,
    lights: &[Light<T, N>],
    material: &Material<T, N>,
    relative: f64,
) {
    let ulps = BOUND_ULPS_FIXED + BOUND_ULPS_PER_LIGHT * lights.len() as f64;
    let f_max = lights
        .iter()
        .map(|l| l.max_factor().to_f64())
        .fold(1.0, f64::max);
    for (i, (&o, &b)) in out.bands().iter().zip(bound.bands()).enumerate() {
        let (o, b) = (o.to_f64(), b.to_f64());
        assert!(o.is_finite(), "{what}: band {i} is {o}");
        assert!(o >= 0.0, "{what}: band {i} is negative: {o:e}");
        let underflow: f64 = lights
            .iter()
            .map(|l| 2.0 * (1.0 + f_max) * eta::<T>() * share(l, material, i))
            .sum();
        // An approximate normaliser's direction may put the point on the other side of a
        // spot light's cone edge than `B`'s exact one (a fuzzer finding: `B` = 0 outside a
        // cone, `FastInvSqrt`'s output lit inside it), so with `relative` a spot light's
        // whole share may switch.
        let cones: f64 = lights
            .iter()
            .filter(|l| relative > 0.0 && l.cone().is_some())
            .map(|l| l.max_factor().to_f64() * share(l, material, i))
            .sum();
        // A range's window (decision 17) is continuous, but absolute: a distance off by the
        // relative `relative/8` moves it by up to 4 times that, also where `B`'s window is 0
        // (just beyond the range), so with `relative` a ranged light adds that much of its
        // unwindowed share.
        let windows: f64 = lights
            .iter()
            .filter(|l| {
                relative > 0.0
                    && matches!(*l.source(), phong::Source::Point { attenuation, .. } if attenuation.range().is_some())
            })
            .map(|l| relative / 2.0 * l.max_factor().to_f64() * share(l, material, i))
            .sum();
        let tol = relative * (b + cones)
            + ulps * (eps::<T>() * (b + cones) + eta::<T>() * f_max)
            + underflow
            + cones
            + windows;
        assert!(
            o <= b + tol,
            "{what}: band {i} = {o:e} exceeds the bound {b:e}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// Strategies.
// ---------------------------------------------------------------------------------------

pub fn coord(scale: f64) -> impl Strategy<Value = f64> {
    -scale..=scale
}

pub fn vec_in(scale: f64) -> impl Strategy<Value = [f64; 3]> {
    [coord(scale), coord(scale), coord(scale)]
}

/// A unit vector in f64, uniformly enough distributed for invariants.
pub fn unit() -> impl Strategy<Value = [f64; 3]> {
    vec_in(1.0).prop_filter_map("too short to normalise well", |a| {
        (len64(a) > 1e-3).then(|| unit64(a))
    })
}

pub fn bands(max: f64) -> impl Strategy<Value = [f64; 3]> {
    [0.0..=max, 0.0..=max, 0.0..=max]
}

/// A spectrum that is all zero a quarter of the time, so that reduced effect sets occur.
pub fn bands_or_zero(max: f64) -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![1 => Just([0.0; 3]), 3 => bands(max)]
}

/// `a` without glTF's range (decision 17): the same coefficients and falloff, rebuilt through
/// the public constructors, for the factor a range's window multiplies.
pub fn without_range<T: Real>(a: Attenuation<T>) -> Attenuation<T> {
    let (c0, c1, c2) = (a.constant(), a.linear(), a.quadratic());
    match a.falloff() {
        phong::Falloff::OpenGl => Attenuation::opengl(c0, c1, c2),
        _ => Attenuation::clamped(c0, c1, c2),
    }
    .expect("the coefficients of a valid attenuation")
}

/// Attenuation coefficients from a draw, the one rule both generators use: OpenGL needs
/// `c0 > 0`, kept away from 0 (`0.1 + c0`) so factors stay moderate (≤ 10); clamped
/// attenuation may not be all zero (then it is none: `(1, 0, 0)`).
fn coefficients(c: [f64; 3], c0: f64, opengl: bool) -> [f64; 3] {
    if opengl {
        [0.1 + c0, c[1], c[2]]
    } else if c == [0.0; 3] {
        [1.0, 0.0, 0.0]
    } else {
        c
    }
}

pub fn light() -> impl Strategy<Value = LightSpec> {
    // glTF's range (decision 17) on a sixth of the attenuated lights, from 0.5 to 40: most
    // lights of a case are then inside it, some beyond, some near its boundary.
    let range = proptest::option::weighted(1.0 / 6.0, 0.5..=40.0f64);
    let point = (vec_in(10.0), bands(1.0), 0.0..=2.0f64, any::<bool>(), range).prop_map(
        |(position, c, c0, opengl, range)| {
            let c = coefficients(c, c0, opengl);
            SourceSpec::Point {
                position,
                c,
                opengl,
                range,
            }
        },
    );
    let none = vec_in(10.0).prop_map(|position| SourceSpec::Point {
        position,
        c: [1.0, 0.0, 0.0],
        opengl: false,
        range: None,
    });
    let directional = unit().prop_map(|towards| SourceSpec::Directional { towards });
    // OpenGL's colours apart (decision 20) on a fifth of the lights: an ambient part and a
    // specular intensity, each all zero in a quarter.
    let colors = proptest::option::weighted(0.2, (bands_or_zero(0.5), bands_or_zero(2.0)));
    (
        prop_oneof![2 => point, 1 => none, 1 => directional],
        bands_or_zero(2.0),
        proptest::option::weighted(0.2, cone()),
        colors,
    )
        .prop_map(|(source, intensity, cone, colors)| LightSpec {
            source,
            intensity,
            colors: colors.map(|(a, s)| [a, s]),
            cone,
        })
}

/// A spot light's cone (decision 16), along a unit axis: OpenGL's (exponent 0, 128 or in
/// between; cutoff 90 or in `[0, 90]`) or glTF's smooth one (outer in `(0, π/2]`, inner
/// below it, 0 in a fifth).
pub fn cone() -> impl Strategy<Value = ConeSpec> {
    let exponent = prop_oneof![1 => Just(0.0), 1 => Just(128.0), 3 => 0.0..=128.0f64];
    let cutoff = prop_oneof![1 => Just(90.0), 4 => 0.0..=90.0f64];
    let gl = (unit(), exponent, cutoff).prop_map(|(axis, exponent, cutoff)| ConeSpec::Gl {
        axis,
        exponent,
        cutoff,
    });
    let smooth = (
        unit(),
        1e-3..=core::f64::consts::FRAC_PI_2,
        0.0..1.0f64,
        any::<bool>(),
    )
        .prop_map(|(axis, outer, k, zero)| ConeSpec::Smooth {
            axis,
            // Below the outer angle by at least a part in 10⁶, so that f32 keeps them apart.
            inner: if zero { 0.0 } else { outer * k * (1.0 - 1e-6) },
            outer,
        });
    prop_oneof![3 => gl, 2 => smooth]
}

pub fn material() -> impl Strategy<Value = MaterialSpec> {
    (
        bands_or_zero(1.0),
        bands_or_zero(1.0),
        bands_or_zero(1.0),
        0.0..=200.0f64,
        any::<bool>(),
        prop_oneof![7 => Just([0.0; 3]), 3 => bands(1.0)],
    )
        .prop_map(
            |(ambient, diffuse, specular, shininess, blinn, emission)| MaterialSpec {
                ambient,
                diffuse,
                specular,
                shininess,
                blinn,
                emission,
            },
        )
}

pub fn case() -> impl Strategy<Value = Case> {
    (
        bands_or_zero(0.5),
        proptest::collection::vec(light(), 0..5),
        material(),
        vec_in(5.0),
        vec_in(1.0).prop_filter("normal too short", |n| len64(*n) > 1e-3),
        vec_in(20.0),
        proptest::bool::weighted(0.1),
    )
        .prop_map(
            |(ambient, lights, material, point, normal, eye, infinite)| Case {
                ambient,
                lights,
                material,
                point,
                normal,
                eye,
                infinite,
            },
        )
}

/// The proptest configuration of every property: a fixed seed source (the file's regressions
/// and a deterministic RNG), so CI runs are repeatable.
///
/// A property that rejects (`prop_assume!`, strategy filters) more than half as many inputs as
/// it runs cases fails: a filter that hides most of the input space must not look green.
pub fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        max_global_rejects: cases / 2,
        max_local_rejects: cases / 2,
        rng_algorithm: proptest::test_runner::RngAlgorithm::ChaCha,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x7068_6f6e_6721),
        ..ProptestConfig::default()
    }
}

/// `|got − want| / B` in units of ε of `T` (0 when both are 0): the error measure of the
/// precision table.
pub fn err_eps<T: Real>(got: f64, want: dd::Dd, b: f64) -> f64 {
    let diff = (dd::Dd::from(got) - want).to_f64().abs();
    if diff == 0.0 {
        0.0
    } else {
        diff / b / eps::<T>()
    }
}

/// A runner with [`config`]'s fixed seed, for drawing values from strategies directly.
pub fn runner() -> proptest::test_runner::TestRunner {
    proptest::test_runner::TestRunner::new(config(1))
}

/// One value of `s`.
pub fn draw<S: Strategy>(s: &S, runner: &mut proptest::test_runner::TestRunner) -> S::Value {
    use proptest::strategy::ValueTree;
    s.new_tree(runner).unwrap().current()
}

// ---------------------------------------------------------------------------------------
// A seeded generator for large samples (proptest's machinery is too slow for 10⁶ cases):
// the distributions of the strategies above, with one difference on purpose: ν is drawn in
// [1, 200], not [0, 200], because these samples measure precision, and below 1 `x^ν` is not
// Lipschitz (the strategies test invariants, which hold for every ν).
// ---------------------------------------------------------------------------------------

/// SplitMix64: small, fast, and the same sequence on every machine.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn coin(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    pub fn vec_in(&mut self, scale: f64) -> [f64; 3] {
        [0; 3].map(|_| self.range(-scale, scale))
    }
    pub fn unit_vec(&mut self) -> [f64; 3] {
        loop {
            let a = self.vec_in(1.0);
            if len64(a) > 1e-3 {
                return unit64(a);
            }
        }
    }
    pub fn bands(&mut self, max: f64) -> [f64; 3] {
        [0; 3].map(|_| self.range(0.0, max))
    }
    pub fn bands_or_zero(&mut self, max: f64) -> [f64; 3] {
        if self.coin(0.25) {
            [0.0; 3]
        } else {
            self.bands(max)
        }
    }
    pub fn light(&mut self) -> LightSpec {
        let source = match self.next_u64() % 4 {
            0 | 1 => {
                let (position, c, c0, opengl) = (
                    self.vec_in(10.0),
                    self.bands(1.0),
                    self.range(0.0, 2.0),
                    self.coin(0.5),
                );
                let c = coefficients(c, c0, opengl);
                SourceSpec::Point {
                    position,
                    c,
                    opengl,
                    range: None,
                }
            }
            2 => SourceSpec::Point {
                position: self.vec_in(10.0),
                c: [1.0, 0.0, 0.0],
                opengl: false,
                range: None,
            },
            _ => SourceSpec::Directional {
                towards: self.unit_vec(),
            },
        };
        LightSpec {
            source,
            intensity: self.bands_or_zero(2.0),
            colors: None,
            cone: None,
        }
    }
    pub fn material(&mut self) -> MaterialSpec {
        MaterialSpec {
            ambient: self.bands_or_zero(1.0),
            diffuse: self.bands_or_zero(1.0),
            specular: self.bands_or_zero(1.0),
            // ν ≥ 1: below 1, x^ν is not Lipschitz at 0 (an error δ in the cosine becomes up
            // to δ^ν), so its forward error says nothing about the implementation.
            shininess: self.range(1.0, 200.0),
            blinn: self.coin(0.5),
            emission: [0.0; 3],
        }
    }
    /// A random well-posed scene: 0–4 lights, the geometry of [`case`].
    pub fn case(&mut self) -> Case {
        let lights = (0..self.next_u64() % 5).map(|_| self.light()).collect();
        let normal = loop {
            let n = self.vec_in(1.0);
            if len64(n) > 1e-3 {
                break n;
            }
        };
        Case {
            ambient: self.bands_or_zero(0.5),
            lights,
            material: self.material(),
            point: self.vec_in(5.0),
            normal,
            eye: self.vec_in(20.0),
            infinite: false,
        }
    }
    /// `case` emitting `E` with bands uniform in `[0, 1)`, drawn from a side stream that
    /// leaves this one where it is: the measurements shade every random scene as drawn and
    /// again with an emission, and the scenes after it are those drawn before emission existed.
    pub fn glowing(&self, case: &Case) -> Case {
        let mut side = Rng(self.0 ^ 0x6a09_e667_f3bc_c908);
        let mut glowing = case.clone();
        glowing.material.emission = side.bands(1.0);
        glowing
    }
    /// `case` with OpenGL's colours apart on every light (decision 20: an ambient part in
    /// `[0, 0.5)` and a specular intensity in `[0, 2)` per band), from a side stream of its
    /// own, as [`glowing`](Self::glowing).
    pub fn colored(&self, case: &Case) -> Case {
        let mut side = Rng(self.0 ^ 0xbb67_ae85_84ca_a73b);
        let mut colored = case.clone();
        for light in &mut colored.lights {
            light.colors = Some([side.bands(0.5), side.bands(2.0)]);
        }
        colored
    }
}

// ---------------------------------------------------------------------------------------
// The hard-case catalogue as data, for the precision measurements (hard_cases.rs checks the
// same situations one by one, with their exact expectations).
// ---------------------------------------------------------------------------------------

fn white_point(position: [f64; 3], c: [f64; 3], opengl: bool) -> LightSpec {
    LightSpec {
        source: SourceSpec::Point {
            position,
            c,
            opengl,
            range: None,
        },
        intensity: [1.0; 3],
        colors: None,
        cone: None,
    }
}

fn shiny(nu: f64) -> MaterialSpec {
    MaterialSpec {
        ambient: [0.25; 3],
        diffuse: [0.5; 3],
        specular: [0.5; 3],
        shininess: nu,
        blinn: false,
        emission: [0.0; 3],
    }
}

/// Every situation of the hard-case catalogue, for f32 and f64 scales alike (a case whose
/// values the tested type cannot hold is skipped by the caller).
pub fn hard_catalogue() -> Vec<(&'static str, Case)> {
    let none = [1.0, 0.0, 0.0];
    let base = |lights: Vec<LightSpec>, nu: f64, normal: [f64; 3], eye: [f64; 3]| Case {
        ambient: [0.5; 3],
        lights,
        material: shiny(nu),
        point: [0.0; 3],
        normal,
        eye,
        infinite: false,
    };
    let z = [0.0, 0.0, 1.0];
    let mut cases = vec![
        (
            "light behind",
            base(
                vec![white_point([1.0, 0.0, -1.0], none, false)],
                5.0,
                z,
                [-1.0, 0.0, -1.0],
            ),
        ),
        (
            "light grazing",
            base(
                vec![white_point([3.0, 0.0, 0.0], none, false)],
                5.0,
                z,
                [-3.0, 0.0, 0.0],
            ),
        ),
        (
            "eye behind",
            base(
                vec![white_point([1.0, 0.0, 1.0], none, false)],
                5.0,
                z,
                [-1.0, 0.0, -0.1],
            ),
        ),
        (
            "ν = 0",
            base(
                vec![white_point([1.0, 0.0, 1.0], none, false)],
                0.0,
                z,
                [1.0, 0.0, 1.0],
            ),
        ),
        (
            "ν = 10⁴ on the mirror direction",
            base(
                vec![white_point([1.0, 0.0, 1.0], none, false)],
                1e4,
                z,
                [-1.0, 0.0, 1.0],
            ),
        ),
        (
            "ν = 10⁴ just off it",
            base(
                vec![white_point([1.0, 0.0, 1.0], none, false)],
                1e4,
                z,
                [-1.0, 1e-3, 1.0],
            ),
        ),
        (
            "zero normal",
            base(
                vec![white_point([1.0, 0.0, 1.0], none, false)],
                5.0,
                [0.0; 3],
                [1.0, 0.0, 1.0],
            ),
        ),
        (
            "light at P",
            base(
                vec![white_point([0.0; 3], [0.0, 0.0, 1.0], false)],
                5.0,
                z,
                [1.0, 0.0, 1.0],
            ),
        ),
        (
            "eye at P",
            base(
                vec![white_point([1.0, 0.0, 1.0], none, false)],
                5.0,
                z,
                [0.0; 3],
            ),
        ),
        (
            "c0 = 0, light 1e-30 away",
            base(
                vec![white_point([0.0, 0.0, 1e-30], [0.0, 0.0, 1.0], false)],
                5.0,
                z,
                z,
            ),
        ),
        (
            "inverse square at 1e20",
            base(
                vec![white_point([0.0, 0.0, 1e20], [0.0, 0.0, 1.0], false)],
                5.0,
                z,
                z,
            ),
        ),
        (
            "inverse square at 1e160",
            base(
                vec![white_point([0.0, 0.0, 1e160], [0.0, 0.0, 1.0], false)],
                5.0,
                z,
                z,
            ),
        ),
    ];
    for scale in [1e-40, 1e30, 1e-310, 1e300] {
        let s = [0.0, 0.0, scale];
        cases.push((
            "extreme lengths",
            base(
                vec![white_point(s, none, false)],
                20.0,
                s,
                [0.0, scale, scale],
            ),
        ));
    }
    for count in [10usize, 1000] {
        let lights = (0..count)
            .map(|i| {
                let a = i as f64 * 2.399_963;
                let zc = 1.0 - (i as f64 + 0.5) / count as f64;
                LightSpec {
                    source: SourceSpec::Point {
                        position: [a.cos() * 3.0, a.sin() * 3.0, zc * 3.0 + 0.1],
                        c: [1.0, 0.1, 0.01],
                        opengl: false,
                        range: None,
                    },
                    intensity: [1.0 / count as f64; 3],
                    colors: None,
                    cone: None,
                }
            })
            .collect();
        cases.push(("many lights", base(lights, 40.0, z, [0.3, 0.0, 2.0])));
    }
    // A viewer at infinity (decision 19): the same direction at every point, on and just off
    // a sharp highlight, from a far point (where an eye's `eye − P` would cancel), behind the
    // surface, and degenerate (no specular light).
    let infinite = |mut c: Case| {
        c.infinite = true;
        c
    };
    let lamp = || vec![white_point([1.0, 0.0, 1.0], none, false)];
    cases.extend([
        (
            "viewer at infinity, ν = 10⁴ on the mirror direction",
            infinite(base(lamp(), 1e4, z, [-1.0, 0.0, 1.0])),
        ),
        (
            "viewer at infinity, ν = 10⁴ just off it",
            infinite(base(lamp(), 1e4, z, [-1.0, 1e-3, 1.0])),
        ),
        (
            "viewer at infinity, a point far from the origin",
            infinite(Case {
                point: [1e7, -3e6, 0.0],
                lights: vec![white_point([1e7 + 1.0, -3e6, 1.0], none, false)],
                ..base(vec![], 40.0, z, [-1.0, 0.0, 1.0])
            }),
        ),
        (
            "viewer at infinity behind the surface",
            infinite(base(lamp(), 5.0, z, [-1.0, 0.0, -0.1])),
        ),
        (
            "viewer at infinity, zero direction",
            infinite(base(lamp(), 5.0, z, [0.0; 3])),
        ),
    ]);
    // OpenGL's colours apart (decision 20) on an attenuated light: behind the surface (its
    // ambient part alone), on a sharp highlight with a specular intensity unlike the diffuse
    // one, at the point, and over a zero normal (no light term, the ambient part neither).
    let colored = |position: [f64; 3]| {
        vec![LightSpec {
            colors: Some([[0.25, 0.5, 1.0], [2.0, 0.0, 0.5]]),
            ..white_point(position, [1.0, 0.25, 0.125], true)
        }]
    };
    cases.extend([
        (
            "coloured light behind",
            base(colored([1.0, 0.0, -1.0]), 5.0, z, [-1.0, 0.0, -1.0]),
        ),
        (
            "coloured light, ν = 10⁴ on the mirror direction",
            base(colored([1.0, 0.0, 1.0]), 1e4, z, [-1.0, 0.0, 1.0]),
        ),
        ("coloured light at P", base(colored([0.0; 3]), 5.0, z, z)),
        (
            "coloured light, zero normal",
            base(colored([1.0, 0.0, 1.0]), 5.0, [0.0; 3], z),
        ),
    ]);
    cases
}

/// The conditioning limits of a well-posed case (the precision table holds for these).
///
/// - The model is discontinuous where a light grazes the surface: the highlight switches off
///   at `n·r = 0`. Within `GRAZING` of it, rounding may legitimately decide either way.
pub const GRAZING: f64 = 1e-3;
/// - Blinn–Phong's half vector `normalize(r + v)` amplifies rounding in `r` and `v` by
///   `1/|r + v|`; keeping `|r̂ + v̂| ≥ HALF_VECTOR` caps that at 10.
pub const HALF_VECTOR: f64 = phong::internals::HALF_VECTOR;

impl Case {
    /// `true` when no light is within [`GRAZING`] of the tangent plane and, for Blinn–Phong,
    /// no half vector is shorter than [`HALF_VECTOR`] (directions from the f64 descriptors).
    pub fn is_well_posed(&self) -> bool {
        let n = unit64(self.normal);
        let v = self.to_eye();
        let v = if len64(v) > 0.0 {
            Some(unit64(v))
        } else {
            None
        };
        self.lights.iter().all(|l| {
            let r = match l.source {
                SourceSpec::Point { position, .. } => sub64(position, self.point),
                SourceSpec::Directional { towards } => towards,
            };
            if len64(r) == 0.0 {
                return true;
            }
            let r = unit64(r);
            let half_ok = match v {
                Some(v) if self.material.blinn => {
                    len64([r[0] + v[0], r[1] + v[1], r[2] + v[2]]) >= HALF_VECTOR
                }
                _ => true,
            };
            dot64(n, r).abs() >= GRAZING && half_ok
        })
    }

    /// `true` when every value of the case is representable (finite) in `T`.
    pub fn fits<T: Real>(&self) -> bool {
        let ok = |a: [f64; 3]| a.iter().all(|&x| T::from_f64(x).is_finite());
        ok(self.point)
            && ok(self.normal)
            && ok(self.eye)
            && self.lights.iter().all(|l| match l.source {
                SourceSpec::Point { position, .. } => ok(position),
                SourceSpec::Directional { towards } => {
                    ok(towards) && v::<T>(towards).try_normalize().is_some()
                }
            })
    }
}

// ---------------------------------------------------------------------------------------
// The crate's precision page, parsed here on its own (the crate reads it at compile time).
// ---------------------------------------------------------------------------------------

const PRECISION_PAGE: &str = include_str!("../../src/precision.md");

/// The exponents of the page's strategies table, its columns in order.
pub const STRATEGY_NUS: [f64; 6] = phong::internals::STRATEGY_NU;

/// The numeric cells of the page's table row whose first cell is `key`.
pub fn documented(key: &str) -> Vec<f64> {
    let row = PRECISION_PAGE
        .lines()
        .filter(|l| l.starts_with('|'))
        .map(|l| {
            l.split('|')
                .map(str::trim)
                .filter(|c| !c.is_empty())
                .collect::<Vec<_>>()
        })
        .find(|cells| cells.first() == Some(&key))
        .unwrap_or_else(|| panic!("src/precision.md has no row {key}"));
    row[1..].iter().filter_map(|c| c.parse().ok()).collect()
}

/// Bases as the evaluator makes them for the highlight formula `form`: `2^log2_n` values of
/// t spread uniformly over [0, 1], and as many near the highlight, `h = x/ν` with x in
/// [0, 30], where the power falls from 1 to e^(−30) and a strategy's error shows. The stable
/// formula hands a strategy `h` itself (`Base::from_one_minus_cos`); the naive one the
/// cosine `t = 1 − h` (`Base::from_cos`, whose `h = 1 − t` is then exact for `t ≥ ½`).
fn bases<T: Real>(nu: f64, log2_n: u32, form: phong::Highlight) -> Vec<phong::Base<T>> {
    let n = 1u32 << log2_n;
    let uniform = (0..=n).map(|i| phong::Base::from_cos(T::from_f64(f64::from(i) / f64::from(n))));
    let highlight = (0..n).map(move |i| {
        let h = 30.0 * f64::from(i) / f64::from(n) / nu.max(1.0);
        match form {
            phong::Highlight::Stable => phong::Base::from_one_minus_cos(T::from_f64(h)),
            phong::Highlight::Naive => phong::Base::from_cos(T::from_f64(1.0 - h)),
            _ => unimplemented!("a highlight form this code does not know"),
        }
    });
    uniform.chain(highlight).collect()
}

/// The largest `|P(t) − t^ν|` for the strategy `P` over the [`bases`] for `log2_n`, exact
/// (double-double) against the input it uses: `1 − h` for the stable strategies, `t` itself
/// for the naive ones.
pub fn strategy_error<T: Real, P: phong::Power<T>>(nu: f64, log2_n: u32) -> f64 {
    let nu_t = T::from_f64(nu);
    let prepared = P::prepare(nu_t);
    let nu_dd = dd::Dd::from(nu_t.to_f64());
    let mut worst = 0.0f64;
    for b in bases::<T>(nu, log2_n, P::HIGHLIGHT) {
        let got = P::pow(&prepared, b).to_f64();
        assert!(
            (0.0..=1.0).contains(&got),
            "{} at {b:?}, ν = {nu}: {got}",
            core::any::type_name::<P>()
        );
        let x = match P::HIGHLIGHT {
            phong::Highlight::Stable => dd::Dd::ONE - dd::Dd::from(b.one_minus_cos.to_f64()),
            phong::Highlight::Naive => dd::Dd::from(b.cos.to_f64()),
            _ => unimplemented!("a highlight form this code does not know"),
        };
        let want = x.powf(nu_dd);
        worst = worst.max((dd::Dd::from(got) - want).to_f64().abs());
    }
    worst
}

/// `PHONG_FULL=1` asks for the long measurements at their documented sizes (10⁶ samples per
/// precision row, 10⁵ tolerance cases), which also enforce that no documented figure is loose;
/// without it `cargo test` measures a tenth of the samples and enforces only that every figure
/// holds (a smaller sample can only find a smaller worst case). CI runs both.
pub fn full() -> bool {
    std::env::var_os("PHONG_FULL").is_some()
}

/// `n` samples with [`full`], a tenth of them without.
pub fn samples(n: usize) -> usize {
    if full() { n } else { n / 10 }
}
