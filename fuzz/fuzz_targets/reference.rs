//! The test-reference kit under the fuzzer: valid cases from `phong::case::Case`'s
//! `Arbitrary` impl (the crate's own generator, hard regions included), each shaded in f32
//! and — on the same values, exactly converted — in f64, whose error is 2²⁹ times smaller: the
//! f32 result must lie within `Shader::tolerance` (f32's plus f64's) of the f64 one, for the
//! default knobs and for `FastPow`, and `shade_batch` must give `shade`'s bits.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong::case::Case;
use phong::{FastPow, Light, Material, Scene, Spectrum, Vec3, Viewer};

fuzz_target!(|case: Case<f32, 3>| {
    let m = case.material();
    let m64 = Material::<f64, 3>::from(*m);
    let lights64: Vec<Light<f64, 3>> = case.lights().iter().map(|&l| l.into()).collect();
    let scene64 = Scene::new(case.ambient().into(), &lights64).unwrap();
    let scene = case.scene();
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let (p64, n64, e64): (Vec3<f64>, Vec3<f64>, Viewer<f64>) = (p.into(), n.into(), e.into());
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
