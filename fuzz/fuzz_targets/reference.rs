//! The test-reference kit under the fuzzer: valid cases from `phong::case::Case`'s
//! `Arbitrary` impl (the crate's own generator, hard regions included), each shaded in f32
//! and — on the same values, exactly converted — in f64, whose error is 2²⁹ times smaller: the
//! f32 result must lie within `Shader::tolerance` (f32's plus f64's) of the f64 one, for the
//! default knobs and for `FastPow`, and `shade_batch` must give `shade`'s bits.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong::case::Case;
use phong::{Attenuation, Falloff, FastPow, Light, Material, Scene, Source, Spectrum, Vec3};

fn v64(v: Vec3<f32>) -> Vec3<f64> {
    Vec3::new(v.x.into(), v.y.into(), v.z.into())
}

fn s64(s: Spectrum<f32, 3>) -> Spectrum<f64, 3> {
    Spectrum(s.0.map(f64::from))
}

/// The same light in f64: every f32 value is an f64 value, and within the f64 limits.
fn light64(l: &Light<f32, 3>) -> Light<f64, 3> {
    match *l.source() {
        Source::Directional { towards_light } => {
            Light::directional(v64(towards_light), s64(l.intensity()))
        }
        Source::Point {
            position,
            attenuation: a,
        } => {
            let c = [a.constant(), a.linear(), a.quadratic()].map(f64::from);
            let a = match a.falloff() {
                Falloff::Clamped => Attenuation::clamped(c[0], c[1], c[2]),
                Falloff::OpenGl => Attenuation::opengl(c[0], c[1], c[2]),
            }
            .unwrap();
            Light::point(v64(position), s64(l.intensity()), a)
        }
    }
    .unwrap()
}

fuzz_target!(|case: Case<f32, 3>| {
    let m = case.material();
    let m64 = Material::new(
        s64(m.ambient()),
        s64(m.diffuse()),
        s64(m.specular()),
        m.shininess().into(),
    )
    .unwrap()
    .with_specular_model(m.specular_model());
    let lights64: Vec<_> = case.lights().iter().map(light64).collect();
    let scene64 = Scene::new(s64(case.ambient()), &lights64).unwrap();
    let scene = case.scene();
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let (p64, n64, e64) = (v64(p), v64(n), v64(e));
    let exact = scene64.shader(&m64);
    let near = exact.shade(p64, n64, e64);
    let tol64 = exact.tolerance(p64, n64, e64);
    let shader = scene.shader(m);
    let out = shader.shade(p, n, e);
    let tol = shader.tolerance(p, n, e);
    let fast = scene.shader(m).power::<FastPow>();
    let (out_fast, tol_fast) = (fast.shade(p, n, e), fast.tolerance(p, n, e));
    for i in 0..3 {
        let d = (f64::from(out[i]) - near[i]).abs();
        assert!(
            d <= f64::from(tol[i]) + tol64[i],
            "band {i}: f32 {} vs f64 {}: {d:e} > {:e} + {:e} in {case:?}",
            out[i],
            near[i],
            tol[i],
            tol64[i]
        );
        let d = (f64::from(out_fast[i]) - near[i]).abs();
        assert!(
            d <= f64::from(tol_fast[i]) + tol64[i],
            "FastPow band {i}: {} vs f64 {}: {d:e} in {case:?}",
            out_fast[i],
            near[i]
        );
    }
    let mut batch = [Spectrum::ZERO; 3];
    shader.shade_batch(&[p; 3], &[n; 3], e, &mut batch).unwrap();
    assert!(batch.iter().all(|b| *b == out));
});
