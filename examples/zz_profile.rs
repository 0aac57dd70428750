use phong::*;
use std::hint::black_box;
fn main() {
    let count: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let lights: Vec<Light<f32, 3>> = (0..count)
        .map(|i| {
            Light::point(
                Vec3::new(i as f32 * 0.3 - 2.0, 2.0, 3.0),
                Spectrum::splat(0.8),
                Attenuation::NONE,
            )
            .unwrap()
        })
        .collect();
    let scene = Scene::new(Spectrum::ZERO, &lights).unwrap();
    let m = Material::new(
        Spectrum::ZERO,
        Spectrum::from([0.7, 0.2, 0.2]),
        Spectrum::ZERO,
        1.0,
    )
    .unwrap();
    let sh = scene.shader(&m);
    let mut acc = 0.0;
    for i in 0..100_000 {
        let p = Vec3::new((i % 100) as f32 * 1e-2, 0.5, 0.3);
        acc += black_box(sh.shade(
            black_box(p),
            black_box(Vec3::new(0.1, 0.2, 1.0)),
            Vec3::new(0.0, 0.0, 5.0),
        ))[0];
    }
    println!("{acc}");
}
