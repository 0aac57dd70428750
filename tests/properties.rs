//! Property tests: every invariant the crate docs state (the model and its decisions 1–10),
//! written once and run for f32 and f64.
//!
//! Seeds are fixed ([`support::config`]); a failing case is written to
//! `tests/properties.proptest-regressions` and committed.

use phong_testkit as support;

use phong::{
    AmbientOnly, DiffuseOnly, DiffuseSpecular, EffectSet, Exact, Full, Light, Material, Power,
    Real, Scene, Spectrum, Vec3, ambient, blinn_phong, lambert, mirror, phong,
};
use proptest::prelude::*;
use support::*;

/// Linearity in one light's intensity: `f·(k·I)·c` against `k·(f·I·c)`, three roundings apart
/// at most, plus one for the multiplication by k in the test itself.
const LINEARITY_ULPS: f64 = 4.0;

/// An orthonormal companion of unit `a`, from a raw vector `t` (None if `t ∥ a`).
fn perpendicular(a: [f64; 3], t: [f64; 3]) -> Option<[f64; 3]> {
    let k = dot64(t, a);
    let p = [t[0] - k * a[0], t[1] - k * a[1], t[2] - k * a[2]];
    (len64(p) > 1e-3).then(|| unit64(p))
}

/// `cos θ·a + sin θ·t` for orthonormal `a`, `t`.
fn turned(a: [f64; 3], t: [f64; 3], theta: f64) -> [f64; 3] {
    let (s, c) = theta.sin_cos();
    [
        c * a[0] + s * t[0],
        c * a[1] + s * t[1],
        c * a[2] + s * t[2],
    ]
}

fn reflect_invariants<T: Real>(n: [f64; 3], r: [f64; 3]) -> Result<(), TestCaseError> {
    let (nt, rt) = (v::<T>(n).normalize(), v::<T>(r).normalize());
    let tol = REFLECT_ULPS * eps::<T>();
    let s = mirror(nt, rt);
    prop_close("|s|", s.length().to_f64(), 1.0, tol)?;
    prop_close("n·s = n·r", nt.dot(s).to_f64(), nt.dot(rt).to_f64(), tol)?;
    let two_c = 2.0 * dot64(v64(nt), v64(rt));
    for (i, ((si, ri), ni)) in v64(s).into_iter().zip(v64(rt)).zip(v64(nt)).enumerate() {
        prop_close(
            &format!("(s + r)[{i}] = 2(n·r)n[{i}]"),
            si + ri,
            two_c * ni,
            tol,
        )?;
    }
    // Reflecting twice gives r back, componentwise (phong's `approx` impls).
    let (back, want) = (Vec3::from(v64(mirror(nt, s))), Vec3::from(v64(rt)));
    prop_assert!(
        approx::abs_diff_eq!(back, want, epsilon = 2.0 * tol),
        "mirror twice: {:?} vs {:?}",
        back,
        want
    );
    Ok(())
}

fn lambert_invariants<T: Real>(
    n: [f64; 3],
    t: [f64; 3],
    phi: f64,
    dphi: f64,
) -> Result<(), TestCaseError> {
    let Some(t) = perpendicular(n, t) else {
        return Err(TestCaseError::reject("t parallel to n"));
    };
    let at =
        |phi: f64| lambert(v::<T>(n).normalize(), v::<T>(turned(n, t, phi)).normalize()).to_f64();
    let tol = DOT_ULPS * eps::<T>();
    let l = at(phi);
    prop_assert!((0.0..=1.0).contains(&l), "lambert = {l} outside [0, 1]");
    prop_close("lambert = max(0, cos φ)", l, phi.cos().max(0.0), tol)?;
    let further = at((phi + dphi).min(core::f64::consts::PI));
    prop_assert!(
        further <= l + 2.0 * tol,
        "not non-increasing: {l} at φ, {further} at φ + {dphi}"
    );
    Ok(())
}

#[allow(
    clippy::too_many_arguments,
    reason = "one property, its generated inputs"
)]
fn phong_invariants<T: Real>(
    n: [f64; 3],
    r: [f64; 3],
    t: [f64; 3],
    psi: f64,
    dpsi: f64,
    nu: f64,
    dnu: f64,
) -> Result<(), TestCaseError> {
    let (nt, rt) = (v::<T>(n).normalize(), v::<T>(r).normalize());
    let nu_t = T::from_f64(nu);
    let factor = |eye: [f64; 3], nu: T| phong(nt, rt, v::<T>(eye).normalize(), nu).to_f64();
    let s = v64(mirror(nt, rt));
    let Some(t) = perpendicular(s, t) else {
        return Err(TestCaseError::reject("t parallel to s"));
    };
    let at = |psi: f64| factor(turned(s, t, psi), nu_t);
    let sv = at(psi);
    prop_assert!((0.0..=1.0).contains(&sv), "phong = {sv} outside [0, 1]");
    if dot64(n, r) <= 0.0 {
        prop_assert_eq!(sv, 0.0, "a light behind the surface gives no highlight");
        return Ok(());
    }
    // An absolute error δ in the base becomes at most max(ν, 1)·δ in x^ν on [0, 1] (ν ≥ 1 here).
    let delta = (REFLECT_ULPS + DOT_ULPS) * eps::<T>();
    let tol = nu.max(1.0) * delta;
    prop_close("phong at v = s", factor(s, nu_t), 1.0, tol)?;
    let further = at((psi + dpsi).min(core::f64::consts::PI));
    prop_assert!(
        further <= sv + 2.0 * tol,
        "not non-increasing in ψ: {sv}, then {further}"
    );
    // Non-increasing in ν for a base in (0, 1): libm's pow is within 1 ulp, so compare with 2 ulp.
    let sharper = factor(turned(s, t, psi), T::from_f64(nu + dnu));
    prop_assert!(
        sharper <= sv * (1.0 + 2.0 * eps::<T>()),
        "ν {nu} → {}: {sv} grew to {sharper}",
        nu + dnu
    );
    // The same for the power alone, on a base drawn from the geometry.
    let base = phong::Base::from_cos(T::from_f64(psi.cos().abs().clamp(1e-6, 1.0 - 1e-6)));
    let p1 = Exact::pow(&<Exact as Power<T>>::prepare(nu_t), base).to_f64();
    let p2 = Exact::pow(&<Exact as Power<T>>::prepare(T::from_f64(nu + dnu)), base).to_f64();
    prop_assert!(
        p2 <= p1 * (1.0 + 2.0 * eps::<T>()),
        "pow not non-increasing in ν: {p1} then {p2}"
    );
    // Blinn–Phong obeys the same range rule.
    let bp = blinn_phong(nt, rt, v::<T>(turned(s, t, psi)).normalize(), nu_t).to_f64();
    prop_assert!(
        (0.0..=1.0).contains(&bp),
        "blinn_phong = {bp} outside [0, 1]"
    );
    Ok(())
}

fn attenuation_invariants<T: Real>(c: [f64; 3], d1: f64, d2: f64) -> Result<(), TestCaseError> {
    let [c0, c1, c2] = c.map(T::from_f64);
    let (lo, hi) = (T::from_f64(d1.min(d2)), T::from_f64(d1.max(d2)));
    if let Ok(a) = phong::Attenuation::clamped(c0, c1, c2) {
        let (f_lo, f_hi) = (a.factor(lo), a.factor(hi));
        prop_assert!(
            f_lo > T::ZERO && f_lo <= T::ONE,
            "clamped factor {f_lo} outside (0, 1]"
        );
        prop_assert!(f_hi <= f_lo, "clamped factor rose from {f_lo} to {f_hi}");
        let den =
            1.0 / factor64(
                &phong::Attenuation::opengl(T::ONE, c1, c2).unwrap(),
                lo.to_f64(),
            ) + c0.to_f64()
                - 1.0;
        if den <= 1.0 - ATTENUATION_ULPS * eps::<T>() {
            prop_assert_eq!(f_lo, T::ONE, "denominator {} ≤ 1 must give exactly 1", den);
        }
    }
    if let Ok(a) = phong::Attenuation::opengl(c0, c1, c2) {
        let f = a.factor(lo).to_f64();
        let exact = factor64(&a, lo.to_f64());
        prop_close(
            "OpenGL factor",
            f,
            exact,
            ATTENUATION_ULPS * eps::<T>() * exact,
        )?;
        prop_assert!(a.factor(hi).to_f64() <= f, "OpenGL factor rose");
    }
    Ok(())
}

/// Builds the case's scene and material in `T` and hands them to `check`.
fn with_scene<T: Real, R>(
    case: &Case,
    check: impl FnOnce(&Scene<'_, T, 3>, &Material<T, 3>) -> R,
) -> R {
    let lights = case.lights::<T>();
    let scene = Scene::new(sp(case.ambient), &lights).unwrap();
    check(&scene, &case.material.build())
}

/// `case` with the lecture's lights: OpenGL's colours (decision 20) taken away.
fn lecture(case: &Case) -> Case {
    let mut c = case.clone();
    c.lights.iter_mut().for_each(|l| l.colors = None);
    c
}

/// The scene's ambient part ignores the geometry and the lights — for the lecture's lights,
/// whose ambient parts are 0 (`tests/colors.rs` has theirs).
fn ambient_invariants<T: Real>(case: &Case, other: &Case) -> Result<(), TestCaseError> {
    let (case, other) = (&lecture(case), &lecture(other));
    with_scene::<T, _>(case, |scene, m| {
        let expected = ambient(scene.ambient(), m.ambient());
        // Moving P, turning n, moving the eye: the ambient part stays the same, exactly.
        for g in [case, other] {
            let out = scene.shader(m).effects::<AmbientOnly>().shade(
                v(g.point),
                v(g.normal),
                g.viewer::<T>(),
            );
            prop_assert_eq!(out, expected);
        }
        // Adding lights: an ambient-only material shades to I_a·R_a whatever the lights.
        let only_ambient =
            Material::new(m.ambient(), Spectrum::ZERO, Spectrum::ZERO, T::ONE).unwrap();
        let more: Vec<Light<T, 3>> = case
            .lights::<T>()
            .into_iter()
            .chain(other.lights::<T>())
            .collect();
        if let Ok(bigger) = Scene::new(scene.ambient(), &more) {
            let out = bigger.shade(
                &only_ambient,
                v(other.point),
                v(other.normal),
                other.viewer::<T>(),
            );
            prop_assert_eq!(out, expected);
        }
        Ok(())
    })
}

fn diffuse_ignores_eye<T: Real>(case: &Case, eye: [f64; 3]) -> Result<(), TestCaseError> {
    with_scene::<T, _>(case, |scene, m| {
        let matte = Material::new(m.ambient(), m.diffuse(), Spectrum::ZERO, m.shininess()).unwrap();
        let (p, n) = (v(case.point), v(case.normal));
        prop_assert_eq!(
            scene.shade(&matte, p, n, case.viewer::<T>()),
            scene.shade(&matte, p, n, v(eye))
        );
        Ok(())
    })
}

/// Lights add up bit for bit in light order and scale — for the lecture's lights; a light's
/// ambient part (decision 20) is added after every light's other terms, which
/// `tests/colors.rs` checks within the rounding of the sum.
fn linearity<T: Real>(case: &Case, k: f64) -> Result<(), TestCaseError> {
    let case = &lecture(case);
    let lights = case.lights::<T>();
    let m = case.material.build::<T>();
    let (p, n, e) = (v(case.point), v(case.normal), case.viewer::<T>());
    let scene = Scene::new(sp(case.ambient), &lights).unwrap();
    // The result is the constant part (the emission plus the ambient product, summed once:
    // decision 15) plus the sum of single contributions, in light order; a single light's
    // contribution is shaded without the emission.
    let mut sum = m.emission() + ambient(scene.ambient(), m.ambient());
    let dark = m.with_emission(Spectrum::ZERO).unwrap();
    for light in &lights {
        let alone = Scene::new(Spectrum::ZERO, core::slice::from_ref(light)).unwrap();
        let c = alone.shade(&dark, p, n, e);
        sum += c;
        // Scaling I_l scales that light's contribution.
        let scaled = [light.scaled(T::from_f64(k)).unwrap()];
        let cs = Scene::new(Spectrum::ZERO, &scaled)
            .unwrap()
            .shade(&dark, p, n, e);
        for (b, (x, y)) in sp64(cs).into_iter().zip(sp64(c)).enumerate() {
            let expected = T::from_f64(k).to_f64() * y;
            let tol = LINEARITY_ULPS * (eps::<T>() * expected + eta::<T>());
            prop_close(&format!("scaled contribution band {b}"), x, expected, tol)?;
        }
    }
    prop_assert_eq!(scene.shade(&m, p, n, e), sum);
    Ok(())
}

fn bands_independent<T: Real>(case: &Case, band: usize, scale: f64) -> Result<(), TestCaseError> {
    let mut changed = case.clone();
    let poke = |s: &mut [f64; 3]| s[band] *= scale;
    poke(&mut changed.ambient);
    changed.lights.iter_mut().for_each(|l| {
        poke(&mut l.intensity);
        if let Some([a, s]) = &mut l.colors {
            poke(a);
            poke(s);
        }
    });
    poke(&mut changed.material.ambient);
    poke(&mut changed.material.diffuse);
    poke(&mut changed.material.specular);
    poke(&mut changed.material.emission);
    let (a, b) = (case.shade::<T>(), changed.shade::<T>());
    for i in (0..3).filter(|&i| i != band) {
        prop_assert_eq!(a[i], b[i], "band {} changed when band {} did", i, band);
    }
    Ok(())
}

/// Rotation by `angle` about unit `axis` (Rodrigues), in f64.
fn rotate(axis: [f64; 3], angle: f64, p: [f64; 3]) -> [f64; 3] {
    let (s, c) = angle.sin_cos();
    let k = dot64(axis, p) * (1.0 - c);
    let x = [
        axis[1] * p[2] - axis[2] * p[1],
        axis[2] * p[0] - axis[0] * p[2],
        axis[0] * p[1] - axis[1] * p[0],
    ];
    [0, 1, 2].map(|i| p[i] * c + x[i] * s + axis[i] * k)
}

fn rigid_motion<T: Real>(
    case: &Case,
    axis: [f64; 3],
    angle: f64,
    shift: [f64; 3],
) -> Result<(), TestCaseError> {
    let rot = |p: [f64; 3]| rotate(axis, angle, p);
    let mov = |p: [f64; 3]| {
        let q = rot(p);
        [q[0] + shift[0], q[1] + shift[1], q[2] + shift[2]]
    };
    let mut moved = case.clone();
    moved.point = mov(case.point);
    // A viewer at infinity (decision 19) turns with the scene and does not move.
    moved.eye = if case.infinite {
        rot(case.eye)
    } else {
        mov(case.eye)
    };
    moved.normal = rot(case.normal);
    let n = unit64(case.normal);
    let v = unit64(case.to_eye());
    let mut d_min = if case.infinite {
        f64::INFINITY
    } else {
        len64(case.to_eye())
    };
    let mut spot_slope: f64 = 0.0;
    let mut magnitude = len64(case.point).max(len64(moved.point));
    if !case.infinite {
        magnitude = magnitude.max(len64(case.eye)).max(len64(moved.eye));
    }
    for l in &mut moved.lights {
        let r = match &mut l.source {
            support::SourceSpec::Point { position, .. } => {
                let to = sub64(*position, case.point);
                d_min = d_min.min(len64(to));
                magnitude = magnitude.max(len64(*position));
                *position = mov(*position);
                magnitude = magnitude.max(len64(*position));
                unit64(to)
            }
            support::SourceSpec::Directional { towards } => {
                let r = unit64(*towards);
                *towards = rot(*towards);
                r
            }
        };
        // A spot light's cone turns with the scene. Its edge is a second discontinuity
        // (decision 16), its factor as steep as the exponent or smooth scale make it: keep
        // a hundredth away from the edge, and count the steepness in `spot_slope` below.
        if let Some(cone) = &mut l.cone {
            let c = -dot64(r, cone.axis());
            let (edge, slope) = match *cone {
                support::ConeSpec::Gl {
                    cutoff, exponent, ..
                } => {
                    // c^e: slope e, or e·c^(e−1) for e < 1 away from c = 0.
                    let slope = if exponent < 1.0 && c > 0.0 {
                        exponent * c.powf(exponent - 1.0)
                    } else {
                        exponent
                    };
                    ((c - cutoff.to_radians().cos()).abs(), slope)
                }
                support::ConeSpec::Smooth { inner, outer, .. } => {
                    let scale = 1.0 / (inner.cos() - outer.cos()).max(phong::SMOOTH_EDGE_FLOOR);
                    let near = (c - outer.cos()).abs().min((c - inner.cos()).abs());
                    (near, 2.0 * scale)
                }
            };
            prop_assume!(edge >= 1e-2, "ill-conditioned: a point at a cone's edge");
            spot_slope = spot_slope.max(slope);
            match cone {
                support::ConeSpec::Gl { axis, .. } | support::ConeSpec::Smooth { axis, .. } => {
                    *axis = rot(*axis);
                }
            }
        }
        // The model is discontinuous where a light grazes (the highlight switches off at
        // n·r = 0) and Blinn–Phong's half vector is undefined at r = −v: keep away from both.
        let half = [r[0] + v[0], r[1] + v[1], r[2] + v[2]];
        prop_assume!(
            dot64(n, r).abs() >= 1e-2 && len64(half) >= 1e-1,
            "ill-conditioned: grazing light or short half vector"
        );
    }
    prop_assume!(
        d_min >= 0.1,
        "a light or the eye too close to move the scene"
    );
    // Rounding the moved coordinates to T shifts each direction by about ε·magnitude/d_min;
    // normalising adds UNIT_ULPS. Lambert and attenuation carry that through a few times
    // (≤ 8×), the highlight's base (v·s, three directions) 4× and the power max(ν, 1)× more,
    // a spot factor its slope in the cosine (twice: the axis turns too).
    let delta = eps::<T>() * (UNIT_ULPS + 4.0 * magnitude / d_min);
    let nu = case.material.shininess.max(1.0);
    with_scene::<T, _>(case, |scene, m| {
        let b = upper_bound(scene, m, support::v(case.point));
        let (a, c) = (case.shade::<T>(), moved.shade::<T>());
        for i in 0..3 {
            prop_close(
                &format!("band {i} after a rigid motion"),
                c[i],
                a[i],
                b[i] * delta * (8.0 + 4.0 * nu + 2.0 * spot_slope),
            )?;
        }
        Ok(())
    })
}

fn bounds<T: Real>(case: &Case) -> Result<(), TestCaseError> {
    with_scene::<T, _>(case, |scene, m| {
        let p = v(case.point);
        let out = scene.shade(m, p, v(case.normal), case.viewer::<T>());
        check_bounds("random case", out, scene, m, p);
        Ok(())
    })
}

fn only_needed_effects<T: Real>(case: &Case) -> Result<(), TestCaseError> {
    with_scene::<T, _>(case, |scene, m| {
        let (p, n, e) = (v(case.point), v(case.normal), case.viewer::<T>());
        let all = scene.shader(m).effects::<Full>().shade(p, n, e);
        prop_assert_eq!(scene.shade(m, p, n, e), all);
        prop_assert_eq!(scene.shader(m).shade(p, n, e), all);
        let needed = scene.effects(m);
        let fixed = [
            (
                AmbientOnly::EFFECTS,
                scene.shader(m).effects::<AmbientOnly>().shade(p, n, e),
            ),
            (
                DiffuseOnly::EFFECTS,
                scene.shader(m).effects::<DiffuseOnly>().shade(p, n, e),
            ),
            (
                DiffuseSpecular::EFFECTS,
                scene.shader(m).effects::<DiffuseSpecular>().shade(p, n, e),
            ),
        ];
        for (set, out) in fixed {
            if set.contains(needed) {
                prop_assert_eq!(out, all, "{:?} covers {:?}", set, needed);
            }
        }
        Ok(())
    })
}

macro_rules! properties_for {
    ($module:ident, $t:ty) => {
        mod $module {
            use super::*;

            proptest! {
                #![proptest_config(config(512))]

                #[test]
                fn reflect_laws(n in unit(), r in unit()) {
                    reflect_invariants::<$t>(n, r)?;
                }

                #[test]
                fn lambert_laws(n in unit(), t in unit(), phi in 0.0..=core::f64::consts::PI, dphi in 0.0..1.0f64) {
                    lambert_invariants::<$t>(n, t, phi, dphi)?;
                }

                #[test]
                fn phong_laws(n in unit(), r in unit(), t in unit(), psi in 0.0..=3.2f64, dpsi in 0.0..1.0f64,
                              nu in 1.0..=200.0f64, dnu in 0.0..=50.0f64) {
                    phong_invariants::<$t>(n, r, t, psi, dpsi, nu, dnu)?;
                }

                #[test]
                fn attenuation_laws(c in bands(10.0), e1 in -6.0..=6.0f64, e2 in -6.0..=6.0f64, zero in any::<bool>()) {
                    let d1 = if zero { 0.0 } else { 10f64.powf(e1) };
                    attenuation_invariants::<$t>(c, d1, 10f64.powf(e2))?;
                }

                #[test]
                fn ambient_ignores_geometry_and_lights(case in case(), other in case()) {
                    ambient_invariants::<$t>(&case, &other)?;
                }

                #[test]
                fn diffuse_ignores_the_eye(case in case(), eye in vec_in(20.0)) {
                    diffuse_ignores_eye::<$t>(&case, eye)?;
                }

                #[test]
                fn lights_add_up_and_scale(case in case(), k in 0.0..=4.0f64) {
                    linearity::<$t>(&case, k)?;
                }

                #[test]
                fn bands_do_not_interact(case in case(), band in 0..3usize, scale in 0.0..=2.0f64) {
                    bands_independent::<$t>(&case, band, scale)?;
                }

                #[test]
                fn rigid_motion_leaves_light_unchanged(case in case(), axis in unit(), angle in -3.2..=3.2f64,
                                                       shift in vec_in(10.0)) {
                    rigid_motion::<$t>(&case, axis, angle, shift)?;
                }

                #[test]
                fn output_within_spec_bounds(case in case()) {
                    bounds::<$t>(&case)?;
                }

                #[test]
                fn needed_effects_equal_all_effects(case in case()) {
                    only_needed_effects::<$t>(&case)?;
                }
            }
        }
    };
}

properties_for!(single, f32);
properties_for!(double, f64);

#[test]
fn directional_normalises_once() {
    let l =
        Light::directional(Vec3::new(0.0_f32, 0.0, 7.0), Spectrum::<f32, 1>::splat(1.0)).unwrap();
    assert_eq!(
        *l.source(),
        phong::Source::Directional {
            towards_light: Vec3::Z
        }
    );
}

/// The rejection limit of `support::config` is real: a property that rejects 60 % of its
/// inputs aborts, one that rejects 30 % runs.
#[test]
fn a_property_rejecting_most_inputs_fails() {
    use proptest::test_runner::{TestError, TestRunner};
    let run = |share: u32| {
        let mut config = support::config(200);
        config.failure_persistence = None;
        TestRunner::new(config).run(&(0u32..100), |x| {
            prop_assume!(x >= share);
            Ok(())
        })
    };
    assert!(
        matches!(run(60), Err(TestError::Abort(_))),
        "60 % rejected must fail"
    );
    assert!(run(30).is_ok(), "30 % rejected runs");
}
