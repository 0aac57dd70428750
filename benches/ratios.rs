//! One-process ratios: phong and the glam peers alternating in one process, median of
//! [`ROUNDS`] rounds, so every ratio compares figures taken milliseconds apart (`BENCHMARKS.md`,
//! "One-process ratios"). criterion (`benches/shade.rs`) measures each benchmark for seconds
//! on its own; on a shared machine the ratio of two such figures moves by ±30 %, the ratio of
//! two alternating medians by a few per cent.
//!
//! `cargo bench --bench ratios` (all groups), `cargo bench --bench ratios -- box` (groups whose
//! name contains `box`), `-- --strategies` adds every power strategy and normaliser on `box`.
//! For AVX2: `RUSTFLAGS="-C target-cpu=x86-64-v3" cargo bench --bench ratios`.
//!
//! Workloads as in `benches/shade.rs` (`phong_testkit::workloads`): f32 RGB, one attenuated
//! point light, ν = 40 unless the name says otherwise. Forms, for phong and each peer:
//! - *per call*: each input through `black_box` (opaque to the optimiser, as a rasteriser's
//!   fragment shader calls it);
//! - *loop*: a plain loop over the slices into an output slice (the compiler may inline and
//!   vectorise the body);
//! - phong's `shade_batch`.
//!
//! Peers (`benches/common/peer.rs`): *slice*, over the scene's light slice; *single*, one fixed
//! light with its body written out (only for one light).

use phong::{
    Attenuation, Coefficients, Light, LightSums, Material, Normalizer, Power, Scene, Separate,
    Side, Spectrum, Vec3,
};
use phong_testkit::workloads::*;
use std::hint::black_box;
use std::time::Instant;

#[path = "common/peer.rs"]
mod peer;
#[path = "common/setup.rs"]
mod setup;
use setup::{g3, setup, v3};

/// Rounds per group: each round runs every contender once, in turn.
const ROUNDS: usize = 41;
/// Passes over the workload per timed sample (a pass is 4096 points, 0.1–3 ms).
const PASSES: usize = 4;

/// A named pass over the workload.
type Pass<'a> = (String, Box<dyn FnMut() + 'a>);

/// The median ns per point of each pass, measured alternately.
fn medians(passes: &mut [Pass<'_>]) -> Vec<f64> {
    for (_, run) in passes.iter_mut() {
        run(); // warm-up
    }
    let mut samples = vec![Vec::with_capacity(ROUNDS); passes.len()];
    for _ in 0..ROUNDS {
        for ((_, run), s) in passes.iter_mut().zip(&mut samples) {
            let start = Instant::now();
            for _ in 0..PASSES {
                run();
            }
            s.push(start.elapsed().as_secs_f64() * 1e9 / (PASSES * POINTS) as f64);
        }
    }
    samples
        .into_iter()
        .map(|mut s| {
            s.sort_by(f64::total_cmp);
            s[ROUNDS / 2]
        })
        .collect()
}

/// Measures `passes` and prints one table: ns per point and the ratio to each of the peers
/// named in `against`.
fn report(group: &str, passes: &mut [Pass<'_>], against: &[&str]) {
    let ns = medians(passes);
    let names: Vec<&str> = passes.iter().map(|(n, _)| n.as_str()).collect();
    let at = |name: &str| names.iter().position(|n| *n == name).map(|i| ns[i]);
    println!("\n#### {group}\n");
    print!("| form | ns / point |");
    for a in against {
        print!(" / {a} |");
    }
    println!();
    println!("|{}", " --- |".repeat(2 + against.len()));
    for (name, t) in names.iter().zip(&ns) {
        print!("| {name} | {t:.1} |");
        for a in against {
            match at(a) {
                Some(base) => print!(" {:.2}× |", t / base),
                None => print!(" |"),
            }
        }
        println!();
    }
}

/// `$body` (an expression in `$p`, `$n`) per call, each input through `black_box`, and as a
/// plain loop over the slices into an output slice: the passes `{name}, per call` and
/// `{name}, loop`. A macro, not a generic function over a closure: the body is then written
/// out in each loop, as a user writes it, and LLVM inlines it into both (given one closure
/// called from two places, it kept one out-of-line copy, and the loop no longer vectorised).
macro_rules! two_forms {
    ($name:expr, $pts:expr, $nrm:expr, $zero:expr, |$p:ident, $n:ident| $body:expr) => {{
        let (p1, n1) = ($pts.to_vec(), $nrm.to_vec());
        let (p2, n2) = ($pts.to_vec(), $nrm.to_vec());
        let mut out = vec![$zero; p2.len()];
        let per_call: Pass<'_> = (
            format!("{}, per call", $name),
            Box::new(move || {
                for (&$p, &$n) in p1.iter().zip(&n1) {
                    let ($p, $n) = (black_box($p), black_box($n));
                    black_box($body);
                }
            }),
        );
        let looped: Pass<'_> = (
            format!("{}, loop", $name),
            Box::new(move || {
                for ((o, &$p), &$n) in out.iter_mut().zip(black_box(&p2)).zip(black_box(&n2)) {
                    *o = $body;
                }
                black_box(&mut out);
            }),
        );
        [per_call, looped]
    }};
}

/// The f32 peer passes: the light-slice peer and, for one light, the single-light peer, each
/// per call and as a loop.
fn peer_passes<'a>(
    w: &'a Workload,
    lights: &'a [(glam::Vec3, glam::Vec3)],
    m: &'a peer::Material<glam::Vec3, f32>,
) -> Vec<Pass<'a>> {
    let (pts, nrm) = (g3(&w.points), g3(&w.normals));
    let (ia, eye) = (glam::Vec3::from(IA), glam::Vec3::from(EYE));
    let zero = glam::Vec3::ZERO;
    let mut passes = Vec::from(two_forms!("peer slice", pts, nrm, zero, |p, n| {
        peer::shade::<true, true, true, true>(ia, lights, m, C, p, n, eye)
    }));
    if let [light] = lights {
        let light = *light;
        passes.extend(two_forms!("peer single", pts, nrm, zero, |p, n| {
            peer::single(ia, light, m, C, p, n, eye)
        }));
    }
    passes
}

/// `shader` per call, in a plain loop and batched, named `{prefix}shade…`.
fn shader_passes<'a, T: phong::Real, P: Power<T> + 'a, R: Normalizer<T> + 'a>(
    prefix: &str,
    shader: phong::Shader<'a, T, 3, P, R>,
    pts: Vec<Vec3<T>>,
    nrm: Vec<Vec3<T>>,
    eye: impl phong::View<T> + 'a,
) -> Vec<Pass<'a>> {
    let mut passes = Vec::from(two_forms!(
        format!("{prefix}shade"),
        pts,
        nrm,
        Spectrum::ZERO,
        |p, n| shader.shade(p, n, eye)
    ));
    let mut out = vec![Spectrum::ZERO; pts.len()];
    passes.push((
        format!("{prefix}shade_batch"),
        Box::new(move || {
            shader
                .shade_batch(black_box(&pts), black_box(&nrm), eye, &mut out)
                .unwrap();
            black_box(&mut out);
        }),
    ));
    passes
}

/// The light sums of `shader` batched (`light_sums_batch`), and with per-point coefficients
/// applied (`+ apply_batch`, the material's coefficients per point, trusted): the textured
/// path beside `shade_batch`.
fn sums_passes<'a, T: phong::Real>(
    shader: phong::Shader<'a, T, 3>,
    material: &Material<T, 3>,
    pts: Vec<Vec3<T>>,
    nrm: Vec<Vec3<T>>,
    eye: Vec3<T>,
) -> Vec<Pass<'a>> {
    let texels = vec![Coefficients::of(material); pts.len()];
    let (p2, n2) = (pts.clone(), nrm.clone());
    let mut sums = vec![LightSums::ZERO; pts.len()];
    let mut sums2 = sums.clone();
    let mut out = vec![Spectrum::ZERO; pts.len()];
    vec![
        (
            "light_sums_batch".to_owned(),
            Box::new(move || {
                shader
                    .light_sums_batch(black_box(&pts), black_box(&nrm), eye, &mut sums)
                    .unwrap();
                black_box(&mut sums);
            }),
        ),
        (
            "light_sums_batch + apply_batch".to_owned(),
            Box::new(move || {
                shader
                    .light_sums_batch(black_box(&p2), black_box(&n2), eye, &mut sums2)
                    .unwrap();
                LightSums::apply_batch(&sums2, black_box(&texels), &mut out).unwrap();
                black_box(&mut out);
            }),
        ),
    ]
}

/// OpenGL's separate colours (decision 21) of `shader`: per call, in a plain loop and batched
/// (`shade_separate…`), beside the single-colour passes of the same shader.
fn separate_passes<'a, T: phong::Real>(
    shader: phong::Shader<'a, T, 3>,
    pts: Vec<Vec3<T>>,
    nrm: Vec<Vec3<T>>,
    eye: Vec3<T>,
) -> Vec<Pass<'a>> {
    let mut passes = Vec::from(two_forms!(
        "shade_separate",
        pts,
        nrm,
        Separate::ZERO,
        |p, n| shader.shade_separate(p, n, eye)
    ));
    let mut out = vec![Separate::ZERO; pts.len()];
    passes.push((
        "shade_separate_batch".to_owned(),
        Box::new(move || {
            shader
                .shade_separate_batch(black_box(&pts), black_box(&nrm), eye, &mut out)
                .unwrap();
            black_box(&mut out);
        }),
    ));
    passes
}

/// Two-sided lighting's back faces (decision 23) of `scene` with `material` on both sides:
/// per call and batched (`back: …`), beside the front's passes of the same binding.
fn back_passes<'a, T: phong::Real>(
    scene: &Scene<'a, T, 3>,
    material: &Material<T, 3>,
    pts: Vec<Vec3<T>>,
    nrm: Vec<Vec3<T>>,
    eye: Vec3<T>,
) -> Vec<Pass<'a>> {
    let sides = scene.two_sided(material, material);
    // The back faces of the workload's own surface: its normals negated, so that the back
    // material sees the same cosines as the front does.
    let flipped: Vec<Vec3<T>> = nrm.iter().map(|&n| -n).collect();
    let [per_call, _] = two_forms!("back: shade", pts, flipped, Spectrum::ZERO, |p, n| sides
        .shade(Side::Back, p, n, eye));
    let mut out = vec![Spectrum::ZERO; pts.len()];
    vec![
        per_call,
        (
            "back: shade_batch".to_owned(),
            Box::new(move || {
                sides
                    .shade_batch(
                        Side::Back,
                        black_box(&pts),
                        black_box(&flipped),
                        eye,
                        &mut out,
                    )
                    .unwrap();
                black_box(&mut out);
            }),
        ),
    ]
}

/// The peer passes every ratio is taken against (the single-light ones only for one light).
const PEERS: [&str; 4] = [
    "peer slice, per call",
    "peer slice, loop",
    "peer single, per call",
    "peer single, loop",
];

fn group(name: &str, w: &Workload, count: usize, strategies: bool) {
    let s = setup(count, w.nu);
    let scene = Scene::new(Spectrum::from(IA), &s.lights).unwrap();
    let mut passes = peer_passes(w, &s.peer_lights, &s.peer_material);
    let (pts, nrm, eye) = (v3(&w.points), v3(&w.normals), Vec3::from(EYE));
    let (scene_ref, m) = (&scene, &s.material);
    let [per_call, _] = two_forms!("scene.shade", pts, nrm, Spectrum::ZERO, |p, n| scene_ref
        .shade(m, p, n, eye));
    passes.push(per_call);
    let shader = scene.shader(&s.material);
    passes.extend(shader_passes("", shader, pts.clone(), nrm.clone(), eye));
    passes.extend(sums_passes(shader, m, pts.clone(), nrm.clone(), eye));
    passes.extend(separate_passes(shader, pts.clone(), nrm.clone(), eye));
    passes.extend(back_passes(&scene, m, pts.clone(), nrm.clone(), eye));
    let reference = shader.reference();
    passes.extend(shader_passes(
        "reference: ",
        reference,
        pts.clone(),
        nrm.clone(),
        eye,
    ));
    if strategies {
        macro_rules! knob {
            ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
                let prefix = format!("{}: ", phong_testkit::knobs::knob_name($pname, $rname));
                let knobbed = shader.power::<$p>().normalizer::<$r>();
                passes.extend(shader_passes(
                    &prefix,
                    knobbed,
                    pts.clone(),
                    nrm.clone(),
                    eye,
                ));
            };
        }
        use phong_testkit::for_each_power_and_normalizer;
        for_each_power_and_normalizer!(knob);
    }
    let against: Vec<&str> = PEERS
        .iter()
        .copied()
        .filter(|p| count == 1 || p.contains("slice"))
        .collect();
    report(name, &mut passes, &against);
}

/// f64 on `box`: the f64 peers against phong's default shader and the reference grade.
fn group_f64(w: &Workload) {
    let d3 = |a: [f32; 3]| Vec3::new(a[0].into(), a[1].into(), a[2].into());
    let dv = |a: [f32; 3]| glam::DVec3::new(a[0].into(), a[1].into(), a[2].into());
    let position = light_positions(1)[0];
    let clamped = Attenuation::clamped(C[0].into(), C[1].into(), C[2].into()).unwrap();
    let lights =
        [Light::point(d3(position), Spectrum::splat(f64::from(INTENSITY)), clamped).unwrap()];
    let scene = Scene::new(Spectrum::from(IA.map(f64::from)), &lights).unwrap();
    let m = Material::new(
        RA.map(f64::from).into(),
        RD.map(f64::from).into(),
        RW.map(f64::from).into(),
        f64::from(w.nu),
    )
    .unwrap();
    let shader = scene.shader(&m);
    let pts: Vec<Vec3<f64>> = w.points.iter().map(|&p| d3(p)).collect();
    let nrm: Vec<Vec3<f64>> = w.normals.iter().map(|&p| d3(p)).collect();
    let gp: Vec<glam::DVec3> = w.points.iter().map(|&p| dv(p)).collect();
    let gn: Vec<glam::DVec3> = w.normals.iter().map(|&p| dv(p)).collect();
    let peer_light = (dv(position), glam::DVec3::splat(f64::from(INTENSITY)));
    let pm = peer::Material {
        ambient: dv(RA),
        diffuse: dv(RD),
        specular: dv(RW),
        shininess: f64::from(w.nu),
    };
    let (pm, cc, gia, geye) = (&pm, C.map(f64::from), dv(IA), dv(EYE));
    let slice_lights = [peer_light];
    let lights_ref = &slice_lights;
    let zero = glam::DVec3::ZERO;
    let mut passes = Vec::from(two_forms!("peer slice", gp, gn, zero, |p, n| {
        peer::shade64::<true, true, true, true>(gia, lights_ref, pm, cc, p, n, geye)
    }));
    passes.extend(two_forms!("peer single", gp, gn, zero, |p, n| {
        peer::single64(gia, peer_light, pm, cc, p, n, geye)
    }));
    let eye = d3(EYE);
    passes.extend(shader_passes("", shader, pts.clone(), nrm.clone(), eye));
    passes.extend(sums_passes(shader, &m, pts.clone(), nrm.clone(), eye));
    passes.extend(separate_passes(shader, pts.clone(), nrm.clone(), eye));
    passes.extend(shader_passes(
        "reference: ",
        shader.reference(),
        pts,
        nrm,
        eye,
    ));
    report("f64, box, 1 light", &mut passes, &PEERS);
}

/// A light's variant for [`variant_group`]: its name (a prefix of its passes) and how it
/// changes a positional light.
type Variant<'a> = (
    &'a str,
    &'a dyn Fn(&Light<f32, 3>, Vec3<f32>) -> Light<f32, 3>,
);

/// What a light's extra costs: the same scene with every positional light changed as each
/// variant says (given the light and its position), against phong's own passes of the first
/// variant in the same process.
fn variant_group(name: &str, w: &Workload, count: usize, variants: &[Variant<'_>]) {
    let s = setup(count, w.nu);
    let ia = Spectrum::from(IA);
    let lights: Vec<(&str, Vec<Light<f32, 3>>)> = variants
        .iter()
        .map(|(prefix, change)| {
            let changed = s
                .lights
                .iter()
                .map(|l| match *l.source() {
                    phong::Source::Point { position, .. } => change(l, position),
                    _ => *l,
                })
                .collect();
            (*prefix, changed)
        })
        .collect();
    let (pts, nrm, eye) = (v3(&w.points), v3(&w.normals), Vec3::from(EYE));
    let mut passes = Vec::new();
    for (prefix, lights) in &lights {
        let scene = Scene::new(ia, lights).unwrap();
        let shader = scene.shader(&s.material);
        passes.extend(shader_passes(prefix, shader, pts.clone(), nrm.clone(), eye));
    }
    let first = variants[0].0;
    let against = ["shade, per call", "shade, loop", "shade_batch"].map(|f| format!("{first}{f}"));
    let against: Vec<&str> = against.iter().map(String::as_str).collect();
    report(name, &mut passes, &against);
}

/// What a cone costs (decision 16): the same scene without cones, with OpenGL's cones and
/// with glTF's smooth ones, each light's cone aimed at the box's centre (OpenGL: cutoff 30°,
/// exponent 8; smooth: inner 15°, outer 30°, so that some points lie outside, some on the
/// edge, some inside).
fn spot_group(name: &str, w: &Workload, count: usize) {
    let gl =
        |l: &Light<f32, 3>, at: Vec3<f32>| l.with_cone(phong::Cone::gl(-at, 8.0, 30.0).unwrap());
    let smooth = |l: &Light<f32, 3>, at: Vec3<f32>| {
        l.with_cone(phong::Cone::smooth(-at, 15f32.to_radians(), 30f32.to_radians()).unwrap())
    };
    let variants: [Variant<'_>; 3] = [
        ("no cone: ", &|l, _| *l),
        ("gl cone: ", &gl),
        ("smooth cone: ", &smooth),
    ];
    variant_group(name, w, count, &variants);
}

/// What glTF's range costs (decision 17): the same scene without ranges and with each light's
/// range at its distance from the box's centre (the box's far half beyond it, the window
/// falling across the near half).
fn range_group(name: &str, w: &Workload, count: usize) {
    let ranged = |l: &Light<f32, 3>, at: Vec3<f32>| match *l.source() {
        phong::Source::Point { attenuation, .. } => {
            let a = attenuation.with_range(at.length()).unwrap();
            let light = Light::point(at, l.intensity(), a).unwrap();
            l.cone().map_or(light, |c| light.with_cone(*c))
        }
        _ => *l,
    };
    let variants: [Variant<'_>; 2] = [("no range: ", &|l, _| *l), ("range: ", &ranged)];
    variant_group(name, w, count, &variants);
}

/// What OpenGL's light colours cost (decision 20): the same scene with the lecture's lights,
/// with each light's specular intensity set apart (half its intensity: bound into the same
/// products, nothing per point) and with an ambient part besides (a tenth of its intensity:
/// one more term per light and point).
fn colors_group(name: &str, w: &Workload, count: usize) {
    let specular = |l: &Light<f32, 3>, _: Vec3<f32>| {
        let i = l.intensity();
        l.with_colors(Spectrum::ZERO, i, i * 0.5).unwrap()
    };
    let ambient = |l: &Light<f32, 3>, _: Vec3<f32>| {
        let i = l.intensity();
        l.with_colors(i * 0.1, i, i * 0.5).unwrap()
    };
    let variants: [Variant<'_>; 3] = [
        ("lecture: ", &|l, _| *l),
        ("specular apart: ", &specular),
        ("ambient part: ", &ambient),
    ];
    variant_group(name, w, count, &variants);
}

/// What OpenGL's infinite viewer costs (decision 19): the same scene and material seen by the
/// eye at `EYE` and by a viewer at infinity in the direction of `EYE` (from the box's centre,
/// the origin), against the local viewer's passes in the same process.
fn viewer_group(name: &str, w: &Workload, count: usize) {
    let s = setup(count, w.nu);
    let scene = Scene::new(Spectrum::from(IA), &s.lights).unwrap();
    let shader = scene.shader(&s.material);
    let (pts, nrm, eye) = (v3(&w.points), v3(&w.normals), Vec3::from(EYE));
    let mut passes = shader_passes("local: ", shader, pts.clone(), nrm.clone(), eye);
    passes.extend(shader_passes(
        "infinite: ",
        shader,
        pts,
        nrm,
        phong::Viewer::Infinite(eye),
    ));
    let against = [
        "local: shade, per call",
        "local: shade, loop",
        "local: shade_batch",
    ];
    report(name, &mut passes, &against);
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let strategies = args.iter().any(|a| a == "--strategies");
    let filter: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let wanted = |name: &str| filter.is_empty() || filter.iter().any(|f| name.contains(f.as_str()));
    println!(
        "One-process ratios: median of {ROUNDS} alternating rounds, {PASSES} passes of {POINTS} points each."
    );
    let boxed = random_box("box", 40.0);
    for (name, w, count) in [
        ("sphere, 1 light", sphere(), 1),
        ("box, 1 light", random_box("box", 40.0), 1),
        ("box_sharp, 1 light", random_box("box_sharp", 1000.0), 1),
        ("box, 4 lights", random_box("box", 40.0), 4),
        ("box, 16 lights", random_box("box", 40.0), 16),
    ] {
        if wanted(name) {
            group(name, &w, count, strategies && name == "box, 1 light");
        }
    }
    if wanted("f64, box, 1 light") {
        group_f64(&boxed);
    }
    for (name, count) in [("spot, box, 1 light", 1), ("spot, box, 4 lights", 4)] {
        if wanted(name) {
            spot_group(name, &boxed, count);
        }
    }
    for (name, count) in [("range, box, 1 light", 1), ("range, box, 4 lights", 4)] {
        if wanted(name) {
            range_group(name, &boxed, count);
        }
    }
    for (name, count) in [("viewer, box, 1 light", 1), ("viewer, box, 4 lights", 4)] {
        if wanted(name) {
            viewer_group(name, &boxed, count);
        }
    }
    for (name, count) in [("colors, box, 1 light", 1), ("colors, box, 4 lights", 4)] {
        if wanted(name) {
            colors_group(name, &boxed, count);
        }
    }
}
