//! The workloads and the scene constants of `benches/shade.rs`, shared with
//! `benches/before` (the same inputs for both comparisons).

pub const POINTS: usize = 4096;
pub const EYE: [f32; 3] = [0.3, 0.2, 5.0];
pub const C: [f32; 3] = [1.0, 0.1, 0.02];
pub const IA: [f32; 3] = [0.1; 3];
pub const RA: [f32; 3] = [0.2, 0.1, 0.1];
pub const RD: [f32; 3] = [0.7, 0.2, 0.2];
pub const RW: [f32; 3] = [0.5; 3];
pub const INTENSITY: f32 = 0.8;

/// A fixed-seed linear congruential generator: the same inputs in every run. It is the bench
/// workloads' own (not the kit's [`Rng`](crate::Rng)) because `benches/before` includes this
/// file alone, and so that the workloads stay the inputs every figure of `BENCHMARKS.md` was
/// measured on.
pub struct Lcg(pub u64);

impl Lcg {
    /// Uniform in [−1, 1).
    pub fn signed(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    }
    pub fn vec(&mut self) -> [f32; 3] {
        [self.signed(), self.signed(), self.signed()]
    }
}

/// A workload: points, normals, ν.
pub struct Workload {
    pub name: &'static str,
    pub points: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub nu: f32,
}

pub fn sphere() -> Workload {
    let mut rng = Lcg(0x5eed);
    let points: Vec<[f32; 3]> = (0..POINTS)
        .map(|_| {
            let mut n = rng.vec();
            n[2] = n[2].abs() + 0.1;
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            n.map(|c| c / l)
        })
        .collect();
    Workload {
        name: "sphere",
        normals: points.clone(),
        points,
        nu: 40.0,
    }
}

pub fn random_box(name: &'static str, nu: f32) -> Workload {
    let mut rng = Lcg(0xb0c5);
    let points = (0..POINTS).map(|_| rng.vec().map(|c| c * 2.0)).collect();
    let normals = (0..POINTS)
        .map(|_| {
            let [x, y, z] = rng.vec();
            [x, y, z + 0.4]
        })
        .collect();
    Workload {
        name,
        points,
        normals,
        nu,
    }
}

pub fn light_positions(count: usize) -> Vec<[f32; 3]> {
    let mut rng = Lcg(0x11);
    (0..count)
        .map(|_| rng.vec().map(|c| c * 4.0))
        .map(|[x, y, z]| [x, y, z.abs() + 2.0])
        .collect()
}

/// The per-point forms of both benches, by name.
pub const PER_POINT_FORMS: [&str; 3] = ["shade per call", "shade per call, by ref", "shade loop"];

/// Runs the per-point form `$form` (one of [`PER_POINT_FORMS`]) of `$shader` on the bencher
/// `$b`: per call with the inputs through `black_box` copies, per call by reference, or as a
/// plain loop the compiler may vectorise. A macro because the two benches' shaders are types
/// of two different crates (`phong` now and `phong_before`).
#[macro_export]
macro_rules! per_point_form {
    ($b:expr, $form:expr, $shader:expr, $pts:expr, $nrm:expr, $eye:expr, $out:expr) => {
        match $form {
            "shade per call" => $b.iter(|| {
                for (&p, &n) in $pts.iter().zip($nrm.iter()) {
                    black_box($shader.shade(black_box(p), black_box(n), $eye));
                }
            }),
            "shade per call, by ref" => $b.iter(|| {
                for (p, n) in $pts.iter().zip($nrm.iter()) {
                    black_box($shader.shade(*black_box(p), *black_box(n), $eye));
                }
            }),
            "shade loop" => $b.iter(|| {
                for ((o, &p), &n) in $out
                    .iter_mut()
                    .zip(black_box(&$pts).iter())
                    .zip(black_box(&$nrm).iter())
                {
                    *o = $shader.shade(p, n, $eye);
                }
                black_box(&mut $out);
            }),
            other => unreachable!("{other}"),
        }
    };
}
