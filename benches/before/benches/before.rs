//! `Shader::shade` now against the same call at commit c90f7f5 (before issue 8), in one process:
//! per call (inputs through `black_box`), per call by reference, and in a plain loop, on the
//! workloads of `benches/shade.rs` (sphere, box, box_sharp; one attenuated point light, f32 RGB).

#[allow(
    dead_code,
    reason = "shared with benches/shade.rs, which uses all of it"
)]
#[path = "../../../testkit/src/workloads.rs"]
#[macro_use]
mod workloads;

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use workloads::*;

/// The three per-point forms for the crate `$krate` (both versions have this API).
macro_rules! forms {
    ($group:ident, $krate:ident, $label:literal, $w:expr) => {{
        use $krate::{Attenuation, Light, Material, Scene, Spectrum, Vec3};
        let w = $w;
        let [c0, c1, c2] = C;
        let lights = [Light::point(
            Vec3::from(light_positions(1)[0]),
            Spectrum::splat(INTENSITY),
            Attenuation::clamped(c0, c1, c2).unwrap(),
        )
        .unwrap()];
        let scene = Scene::new(Spectrum::from(IA), &lights).unwrap();
        let m = Material::new(
            Spectrum::from(RA),
            Spectrum::from(RD),
            Spectrum::from(RW),
            w.nu,
        )
        .unwrap();
        let shader = scene.shader(&m);
        let pts: Vec<Vec3<f32>> = w.points.iter().map(|&p| Vec3::from(p)).collect();
        let nrm: Vec<Vec3<f32>> = w.normals.iter().map(|&p| Vec3::from(p)).collect();
        let eye = Vec3::from(EYE);
        let mut out = vec![Spectrum::<f32, 3>::ZERO; POINTS];
        for form in PER_POINT_FORMS {
            $group.bench_function(format!("{}/{form}", $label), |b| {
                per_point_form!(b, form, shader, pts, nrm, eye, out)
            });
        }
    }};
}

fn bench(c: &mut Criterion) {
    let workloads: [fn() -> Workload; 3] = [
        sphere,
        || random_box("box", 40.0),
        || random_box("box_sharp", 1000.0),
    ];
    for w in workloads {
        let mut group = c.benchmark_group(w().name);
        forms!(group, phong_before, "before (c90f7f5)", w());
        forms!(group, phong, "now", w());
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
