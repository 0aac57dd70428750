//! The fixed-point path against the exact f64 evaluation, after the LED output step (linear
//! gamma): on the accuracy example's scene set and on the firmware's LED ring, every 8-bit
//! output within ±1, and the counts of equal and off-by-one outputs exactly those that
//! `src/precision.md` states ("Fixed point"), so the page cannot drift from the code in either
//! direction.

#[path = "../firmware/src/scene.rs"]
#[allow(dead_code, reason = "the firmware uses parts the host test does not")]
mod ring;

use phong::fixed::{self, Direction, Point};
use phong::led::LedOutput;
use phong::{Light, Material, Scene, Spectrum, Vec3};
use phong_testkit::for_each_compile_time_effect_set;
use phong_testkit::scene_set::{Built, EYE, scenes, sphere_points, v};

/// How the fixed-point outputs compare with the reference's.
#[derive(Debug, Default, PartialEq, Eq)]
struct Counts {
    outputs: usize,
    equal: usize,
    off_by_one: usize,
    worse: usize,
}

impl Counts {
    fn add(&mut self, fixed: &[u8], exact: &[u8]) {
        for (a, b) in fixed.iter().zip(exact) {
            self.outputs += 1;
            match a.abs_diff(*b) {
                0 => self.equal += 1,
                1 => self.off_by_one += 1,
                _ => self.worse += 1,
            }
        }
    }
}

/// The default LED output step of both paths, and the accuracy example's eye (fixed and f64).
fn outputs_and_eye() -> (fixed::Output, LedOutput<f64>, Point, Vec3<f64>) {
    let eye64 = v::<f64>(EYE);
    (
        fixed::Output::new(&LedOutput::<f64>::new()).unwrap(),
        LedOutput::<f64>::new(),
        Point::new(eye64).unwrap(),
        eye64,
    )
}

/// The accuracy example's 512 scenes × 256 sphere points × 3 bands.
fn scene_set() -> Counts {
    let (specs, points) = (scenes(512), sphere_points(256));
    let b = Built::<f64>::new(&specs, &points);
    let (out, exact_out, eye, eye64) = outputs_and_eye();
    let mut counts = Counts::default();
    for (scene, m) in b.scenes().iter().zip(&b.materials) {
        let shader = fixed::Shader::<3, 4>::new(scene, m).unwrap();
        for &p in &b.points {
            let got =
                out.encode(shader.shade(Point::new(p).unwrap(), Direction::new(p).unwrap(), eye));
            let want = exact_out.encode(scene.shade(m, p, p, eye64));
            counts.add(&got, &want);
        }
    }
    counts
}

/// The firmware's ring, every frame of one orbit: the fixed-point path (as the firmware runs
/// it, `ring::shade_frame_fixed`) against the f64 evaluation of the same scene, both through
/// the ring's output step (80 % brightness, keep-lit).
fn led_ring() -> Counts {
    let m = Material::<f64, 3>::from(ring::material());
    let out = LedOutput::<f64>::new()
        .with_brightness(f64::from(0.8f32))
        .unwrap()
        .keep_lit(true);
    let eye = Vec3::new(0.0, 0.0, f64::from(ring::EYE.z));
    let mut counts = Counts::default();
    for frame in 0..ring::FRAMES_PER_TURN {
        let lights = ring::lights(frame).map(Light::<f64, 3>::from);
        let scene = Scene::new(Spectrum::splat(f64::from(ring::AMBIENT)), &lights).unwrap();
        let mut got: ring::Frame = [[0; 3]; ring::LEDS];
        ring::shade_frame_fixed(frame, &mut got);
        for (i, px) in got.iter().enumerate() {
            let (p, n) = ring::led(i);
            counts.add(px, &out.encode(scene.shade(&m, p.into(), n.into(), eye)));
        }
    }
    counts
}

/// The counts `src/precision.md` states for `set`: its row `| set | outputs | equal | off by
/// one | worse |`.
fn stated(set: &str) -> Counts {
    let page = include_str!("../src/precision.md");
    let row = page
        .lines()
        .find(|l| l.starts_with(&format!("| {set} |")))
        .unwrap_or_else(|| panic!("src/precision.md has no fixed-point row for {set}"));
    let n: Vec<usize> = row
        .split('|')
        .skip(2)
        .filter_map(|c| c.split('(').next()?.trim().replace(' ', "").parse().ok())
        .collect();
    assert_eq!(n.len(), 4, "{row}");
    Counts {
        outputs: n[0],
        equal: n[1],
        off_by_one: n[2],
        worse: n[3],
    }
}

#[test]
fn fixed_point_outputs_are_within_one_and_as_stated() {
    for (set, counts) in [
        ("accuracy scene set", scene_set()),
        ("LED ring", led_ring()),
    ] {
        println!("{set}: {counts:?}");
        assert_eq!(counts.worse, 0, "{set}: an output off by more than one");
        assert!(
            counts.equal * 100 >= counts.outputs * 99,
            "{set}: fewer than 99 % equal"
        );
        assert_eq!(counts, stated(set), "{set}: src/precision.md's counts");
    }
}

/// Every scalar the path accepts binds the same: an f32 scene and its exact f64 copy give
/// the same shader, so the choice of float type for the set-up does not change a bit.
#[test]
fn f32_and_f64_set_ups_bind_the_same() {
    for frame in 0..ring::FRAMES_PER_TURN {
        let l32 = ring::lights(frame);
        let l64 = l32.map(Light::<f64, 3>::from);
        let s32 = Scene::new(Spectrum::splat(ring::AMBIENT), &l32).unwrap();
        let s64 = Scene::new(Spectrum::splat(f64::from(ring::AMBIENT)), &l64).unwrap();
        let (m32, m64) = (ring::material(), Material::<f64, 3>::from(ring::material()));
        assert_eq!(
            fixed::Shader::<3, 2>::new(&s32, &m32).unwrap(),
            fixed::Shader::<3, 2>::new(&s64, &m64).unwrap()
        );
    }
}

/// The fuzzer's findings on the way (fuzz target `fixed`), kept as hard cases: a tiny
/// quadratic coefficient at a large distance (once rounded to Q8.24: 5·10⁻⁶ relative in the
/// factor), and an OpenGL light with a small `c0` close to the point (its distance once
/// truncated: 1.5·10⁻⁶ relative). Both must be within `Shader::shade`'s documented bound of
/// the f64 evaluation of the same values: `B·2⁻²⁰ + (6L + 1)·2⁻²⁴ + f²·(c1 + 2c2·d)·2⁻²⁵`
/// (ν = 0 here, so no highlight term).
#[test]
fn attenuation_keeps_its_precision_for_small_coefficients_and_near_lights() {
    use phong::Attenuation;
    let q = |x: f64| (x * 16_777_216.0).round() / 16_777_216.0; // on the Q8.24 grid
    let cases = [
        // (light position, attenuation, point)
        (
            [58.0, 0.243_133_544_921_875, 0.0],
            Attenuation::clamped(0.0, 0.0, 0.000_244_144_350_347_142_75),
            [-17.006_862_759_590_15, 0.000_716_090_202_331_543, 0.0],
        ),
        (
            [0.0, 0.0, 0.0],
            Attenuation::opengl(0.05, 3.968_749_523_155_566, 0.674_509_803_921_568_7),
            [
                -0.003_906_25,
                0.000_933_349_132_537_841_8,
                0.000_747_680_664_062_5,
            ],
        ),
    ];
    for (at, a, p) in cases {
        let a = a.unwrap();
        let light = [Light::point(Vec3::from(at.map(q)), Spectrum::splat(1.5), a).unwrap()];
        let scene = Scene::new(Spectrum::splat(0.0), &light).unwrap();
        let m = Material::new(
            Spectrum::splat(0.0),
            Spectrum::splat(0.5),
            Spectrum::splat(0.25),
            0.0,
        )
        .unwrap();
        let p = Vec3::from(p.map(q));
        let to_light = Vec3::from(at.map(q)) - p;
        let (n, eye) = (to_light, p + to_light * (1.0 / to_light.length()));
        let shader = fixed::Shader::<3, 1>::new(&scene, &m).unwrap();
        let got = shader.shade(
            Point::new(p).unwrap(),
            Direction::new(n).unwrap(),
            Point::new(eye).unwrap(),
        );
        let exact = scene.shade(&m, p, n, eye);
        let d = to_light.length();
        let f = a.factor(d);
        let b = scene.shader(&m).bound(p)[0];
        let tol = b * 2f64.powi(-20)
            + 7.0 * 2f64.powi(-24)
            + f * f * (a.linear() + 2.0 * a.quadratic() * d) * 2f64.powi(-25) * 1.5 * 0.75;
        let x = f64::from(got[0]) / f64::from(fixed::ONE);
        assert!(
            (x - exact[0]).abs() <= tol,
            "{at:?}: fixed {x} vs f64 {} (tol {tol:e})",
            exact[0]
        );
    }
}

/// The fuzz target's oracle (`testkit/src/fixed_oracle.rs`: no panic or overflow on any input,
/// every band within the documented bound of the f64 evaluation where well-posed, the output
/// step within one step) on 4 096 seeded random byte strings, so that `cargo test` runs it too.
#[test]
fn the_fuzz_oracle_holds_on_random_bytes() {
    let mut rng = phong_testkit::Rng(0x5eed_f1c5);
    let mut bytes = vec![0u8; 512];
    let mut checked = 0;
    for _ in 0..4096 {
        for b in &mut bytes {
            *b = rng.next_u64().to_le_bytes()[7];
        }
        checked += usize::from(
            phong_testkit::fixed_oracle::run(&mut arbitrary::Unstructured::new(&bytes)) == Ok(true),
        );
    }
    println!("{checked} of 4096 byte strings bound and checked");
    // Most random scenes bind: a test where few did would check little.
    assert!(
        checked >= 1024,
        "only {checked} of 4096 scenes were checked"
    );
}

/// The `fixed` fuzz target's first finding with cones (2026-12-23), kept as its input: a
/// directional light with an OpenGL cone of cutoff 0 (`cos = 1`) whose direction is 2·10⁻¹⁰
/// off the axis, unlit in f64 (so `B` is the other light's alone) and lit in fixed point,
/// whose Q28 cosine rounds to 1. The oracle now lets a cone's share switch within 2⁻²⁰ of its
/// edge; with this input it held the shade above `B`.
#[test]
fn the_oracle_allows_a_cone_to_switch_at_its_edge() {
    let bytes = [
        227, 1, 208, 107, 66, 1, 48, 0, 0, 0, 0, 0, 103, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255,
        255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 1, 159, 0, 0, 52, 37, 127, 224, 37, 37,
        5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5,
        5, 5, 5, 1, 0, 0, 0, 0, 0, 0, 2, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5,
        5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 42, 5, 5, 5, 5, 255, 255, 255, 255, 5, 5, 255, 5, 5,
    ];
    let checked = phong_testkit::fixed_oracle::run(&mut arbitrary::Unstructured::new(&bytes));
    assert_eq!(checked, Ok(true), "the case binds and is checked");
}

/// A coordinate is limited after rounding to Q8.24: `64 − 2⁻²⁶` rounds to `2³⁰` units and is
/// refused with its own value; `64 − 2⁻²⁴` is the largest point (`2³⁰ − 1` units). Points from
/// raw units obey the same limit, and their error names the value in units of 1.
#[test]
fn points_are_limited_after_rounding() {
    use phong::{Field, Problem};
    let limit = Problem::NotBelow { limit: 64.0 };
    let just_below = 64.0 - 2f64.powi(-26);
    let e = Point::new(Vec3::new(0.0, -just_below, 0.0)).unwrap_err();
    assert_eq!(
        (e.field(), e.index(), e.value(), e.problem()),
        (Field::FixedPoint, Some(1), -just_below, limit)
    );
    let largest = 64.0 - 2f64.powi(-24);
    assert_eq!(
        Point::new(Vec3::new(largest, -largest, 0.0)).unwrap().raw(),
        [(1 << 30) - 1, -(1 << 30) + 1, 0]
    );
    assert_eq!(
        Point::new(Vec3::new(0.0, 0.0, 1e300))
            .unwrap_err()
            .problem(),
        limit
    );
    assert_eq!(
        Point::new(Vec3::new(f64::NAN, 0.0, 0.0))
            .unwrap_err()
            .problem(),
        Problem::NotFinite
    );
    // The error names the coordinate's value: −2³⁰ units are −64.
    let e = Point::from_raw([0, 0, -(1 << 30)]).unwrap_err();
    assert_eq!((e.value(), e.problem()), (-64.0, limit));
    assert_eq!(
        Point::from_raw([0, 0, i32::MIN]).unwrap_err().index(),
        Some(2)
    );
}

/// Keep-lit lights a band that receives light but rounds to 0, as `LedOutput` does: not at
/// brightness 0 (no light arrives), but at the smallest brightness Q31 holds (2⁻³¹).
#[test]
fn keep_lit_needs_light_that_arrives() {
    let dark = LedOutput::<f64>::new()
        .with_brightness(0.0)
        .unwrap()
        .keep_lit(true);
    let dim = LedOutput::<f64>::new()
        .with_brightness(2f64.powi(-31))
        .unwrap()
        .keep_lit(true);
    let x = fixed::ONE / 1000;
    let light = f64::from(x) / f64::from(fixed::ONE);
    for (output, want) in [(dark, 0), (dim, 1)] {
        assert_eq!(output.encode_band(light), want);
        assert_eq!(
            fixed::Output::new(&output).unwrap().encode([x, 0]),
            [want, 0]
        );
    }
}

/// Each compile-time effect set runs exactly its terms in fixed point too: on the accuracy
/// example's first 32 scenes (attenuated point lights, shiny materials) every 8-bit output of
/// `fixed::Shader::effects::<E>()` is within one step of the f64 evaluation with the same
/// effect set — a diffuse-only set still lights, a set without attenuation does not attenuate.
#[test]
fn compile_time_effect_sets_match_the_float_path() {
    let (specs, points) = (scenes(32), sphere_points(64));
    let b = Built::<f64>::new(&specs, &points);
    let (out, exact_out, eye, eye64) = outputs_and_eye();
    macro_rules! compare {
        ($e:ty, $name:expr) => {{
            let mut counts = Counts::default();
            let mut lit = false;
            for (scene, m) in b.scenes().iter().zip(&b.materials) {
                let shader = fixed::Shader::<3, 4, $e>::new(scene, m).unwrap();
                let float = scene.shader(m).effects::<$e>();
                for &p in &b.points {
                    let n = Direction::new(p).unwrap();
                    let got = out.encode(shader.shade(Point::new(p).unwrap(), n, eye));
                    let want = exact_out.encode(float.shade(p, p, eye64));
                    lit |= want.iter().any(|&w| w > 8);
                    counts.add(&got, &want);
                }
            }
            assert_eq!(counts.worse, 0, "{}: {counts:?}", $name);
            assert!(lit, "{}: nothing lit, the comparison would be empty", $name);
        }};
    }
    for_each_compile_time_effect_set!(compare);
}

/// ν up to `SHININESS_LIMIT` (65 535, an integer) binds; above it is refused as too large.
#[test]
fn shininess_is_limited_to_its_largest_integer() {
    use phong::{Field, Problem};
    let lights = [Light::directional(Vec3::new(0.0_f64, 0.0, 1.0), Spectrum::splat(1.0)).unwrap()];
    let scene = Scene::new(Spectrum::splat(0.0), &lights).unwrap();
    let with = |nu: f64| {
        let m = Material::new(
            Spectrum::ZERO,
            Spectrum::splat(0.5),
            Spectrum::splat(0.5),
            nu,
        );
        fixed::Shader::<3, 1>::new(&scene, &m.unwrap())
    };
    let limit = f64::from(fixed::SHININESS_LIMIT);
    assert!(with(limit).is_ok());
    for nu in [limit + 1.0, 70_000.0, 1e6] {
        let e = with(nu).unwrap_err();
        assert_eq!(
            (e.field(), e.value(), e.problem()),
            (Field::MaterialShininess, nu, Problem::TooLarge { limit })
        );
    }
}

/// A normal with an `i32::MIN` component (the only magnitude without a leading zero, halved
/// before normalising) shades exactly like the same direction at half the scale, which
/// takes the ordinary path: the halving must apply to every component.
#[test]
fn a_normal_at_the_integer_limit_shades_like_its_half() {
    let lights = [
        Light::directional(Vec3::new(-1.0_f64, 1.0, 0.5), Spectrum::splat(1.0)).unwrap(),
        Light::directional(Vec3::new(-1.0, -0.3, 2.0), Spectrum::splat(1.0)).unwrap(),
    ];
    let scene = Scene::new(Spectrum::splat(0.0), &lights).unwrap();
    let m = Material::new(
        Spectrum::ZERO,
        Spectrum::splat(0.5),
        Spectrum::splat(0.5),
        8.0,
    )
    .unwrap();
    let shader = fixed::Shader::<3, 2>::new(&scene, &m).unwrap();
    let (p, eye) = (
        Point::new(Vec3::<f64>::ZERO).unwrap(),
        Point::new(Vec3::new(-1.0, 0.5, 1.0)).unwrap(),
    );
    for (y, z) in [(1 << 30, 0), (-(1 << 29), 1 << 30), (12_345, -(1 << 30))] {
        let limit = shader.shade(p, Direction::from_raw([i32::MIN, y, z]), eye);
        let half = shader.shade(p, Direction::from_raw([-(1 << 30), y / 2, z / 2]), eye);
        assert_eq!(limit, half, "({y}, {z})");
        assert!(half[0] > 0, "({y}, {z}): lit");
    }
}

/// `fixed::Output::encode_rgbw` moves the common part `min(R, G, B)` to the white channel and
/// encodes every band as `encode` does: the doc example, and the same as the float path's
/// `LedOutput::encode_rgbw` (within one step) on a grid of lights.
#[test]
fn rgbw_output_moves_the_common_part_to_white() {
    let led = LedOutput::<f64>::new();
    let out = fixed::Output::new(&led).unwrap();
    let one = fixed::ONE;
    assert_eq!(out.encode_rgbw([one, one / 2, one / 4]), [191, 64, 0, 64]);
    for r in (0..=one).step_by(one as usize / 7) {
        for g in (0..=one).step_by(one as usize / 5) {
            let b = one / 3;
            let w = r.min(g).min(b);
            let got = out.encode_rgbw([r, g, b]);
            assert_eq!(got, out.encode([r - w, g - w, b - w, w]));
            let q = |x: u32| f64::from(x) / f64::from(one);
            let want = led.encode_rgbw(Spectrum::from([q(r), q(g), q(b)]));
            for (a, e) in got.iter().zip(want) {
                assert!(a.abs_diff(e) <= 1, "{r} {g} {b}: {got:?} vs {want:?}");
            }
        }
    }
}

/// Decision 15 in fixed point: the emission is part of the constant, rounded to Q8.24 apart
/// from the ambient product so that every effect set's constant is exact: `Full` has both,
/// `AmbientOnly` the product alone, a set with only the emission flag the emission alone; a
/// back face sees the constant and nothing else.
#[test]
fn emission_is_the_constant_part_of_every_set_that_names_it() {
    use phong::{AmbientOnly, Full, Terms};
    let lights = [Light::directional(Vec3::new(0.0_f32, 0.0, 1.0), Spectrum::splat(1.0)).unwrap()];
    let scene = Scene::new(Spectrum::splat(0.5), &lights).unwrap();
    let m = Material::new(
        Spectrum::splat(0.5),
        Spectrum::splat(0.5),
        Spectrum::ZERO,
        1.0,
    )
    .unwrap()
    .with_emission(Spectrum::from([0.125, 0.0, 1.0]))
    .unwrap();
    let shader = fixed::Shader::<3, 1>::new(&scene, &m).unwrap();
    let p = Point::new(Vec3::<f32>::ZERO).unwrap();
    let back = Direction::from_raw([0, 0, -1]);
    let q = |x: f64| (x * f64::from(fixed::ONE)) as u32; // exact: multiples of 2⁻²⁴
    // 0.25 ambient product (0.5·0.5), plus the emission.
    assert_eq!(shader.shade(p, back, p), [q(0.375), q(0.25), q(1.25)]);
    assert_eq!(
        fixed::Shader::<3, 1, Full>::new(&scene, &m)
            .unwrap()
            .shade(p, back, p),
        [q(0.375), q(0.25), q(1.25)]
    );
    assert_eq!(
        fixed::Shader::<3, 1, AmbientOnly>::new(&scene, &m)
            .unwrap()
            .shade(p, back, p),
        [q(0.25); 3]
    );
    type EmissionOnly = Terms<false, false, false, false, true>;
    let glow = fixed::Shader::<3, 1, EmissionOnly>::new(&scene, &m).unwrap();
    let glow = glow.shade(p, back, p);
    assert_eq!(glow, [q(0.125), 0, q(1.0)]);
    // Facing the light: + R_d·cos 0° = 0.5, and the same in f64.
    let front = shader.shade(p, Direction::from_raw([0, 0, 1]), p);
    assert_eq!(front, [q(0.875), q(0.75), q(1.75)]);
    let exact = scene.shade(&m, Vec3::ZERO, Vec3::Z, Vec3::Z);
    assert_eq!(exact.0.map(|x| q(f64::from(x))), front);
    // Its check counts E: an emission that takes a band over the limit is refused.
    let hot = m.with_emission(Spectrum::splat(63.0)).unwrap();
    let e = fixed::Shader::<3, 1>::new(&scene, &hot).unwrap_err();
    assert_eq!(e.field(), phong::Field::FixedLight);
}

/// Shades the origin (normal `+z`, eye at `(0, 0.5, 2)`) with `scene` and `m` bound for the
/// set `E` in fixed point and in f64, asserts that every band agrees within 10⁻⁵ — well inside
/// the documented bound (a few units of 2⁻²⁰ here) and far below what a wrongly scaled or
/// missing term would show — and returns band 0 of the f64 result.
fn matches_float<E: phong::EffectSet, const L: usize>(
    scene: &Scene<'_, f64, 3>,
    m: &Material<f64, 3>,
) -> f64 {
    let (p, eye64, n) = (Vec3::ZERO, Vec3::new(0.0, 0.5, 2.0), Vec3::Z);
    let got = fixed::Shader::<3, L, E>::new(scene, m).unwrap().shade(
        Point::new(p).unwrap(),
        Direction::new(n).unwrap(),
        Point::new(eye64).unwrap(),
    );
    let want = scene.shader(m).effects::<E>().shade(p, n, eye64);
    for b in 0..3 {
        let got = f64::from(got[b]) / f64::from(fixed::ONE);
        assert!(
            (got - want[b]).abs() < 1e-5,
            "band {b}: {got} against {}",
            want[b]
        );
    }
    want[0]
}

/// A set without attenuation shades every light at `f = 1`, as the float path does, also a
/// light whose largest factor is not 1: OpenGL's `c0 = 1/2` (`max f = 2`) and the lecture's
/// `c0 = 4` (`max f = 1/4`). The binding scales each light's products by its largest factor
/// only where the set attenuates.
#[test]
fn a_set_without_attenuation_shades_at_a_factor_of_one() {
    use phong::{Attenuation, DiffuseOnly, DiffuseSpecular};
    let m = Material::new(
        Spectrum::splat(0.0),
        Spectrum::splat(0.25),
        Spectrum::splat(0.25),
        4.0,
    )
    .unwrap();
    for att in [
        Attenuation::opengl(0.5, 0.0, 0.0).unwrap(),
        Attenuation::clamped(4.0, 0.0, 0.0).unwrap(),
    ] {
        let lights = [Light::point(Vec3::new(1.0, 0.5, 2.0), Spectrum::splat(1.0), att).unwrap()];
        let scene = Scene::new(Spectrum::splat(0.0), &lights).unwrap();
        matches_float::<DiffuseOnly, 1>(&scene, &m);
        matches_float::<DiffuseSpecular, 1>(&scene, &m);
    }
}

/// A binding for a compile-time set converts and checks only that set's terms: what `Full`
/// refuses for a term the set leaves out binds (ν that is not an integer without specular
/// light, glTF's range without attenuation, a cone's fractional exponent without cones, a
/// light's ambient part without the lights' ambient term, any light at all without light
/// terms), and shades as the float path does with the same set; a term the set keeps is
/// still refused by name.
#[test]
fn each_set_binds_and_checks_only_its_terms() {
    use phong::{AmbientOnly, Cone, DiffuseOnly, Field, Problem, Terms};
    let att = phong::Attenuation::clamped(1.0, 0.0, 0.5)
        .unwrap()
        .with_range(8.0)
        .unwrap();
    let lights = [
        Light::point(Vec3::new(0.5_f64, 0.5, 2.0), Spectrum::splat(1.0), att)
            .unwrap()
            .with_cone(Cone::gl(Vec3::new(0.0, 0.0, -1.0), 2.5, 60.0).unwrap())
            .with_colors(
                Spectrum::splat(0.25),
                Spectrum::splat(1.0),
                Spectrum::splat(1.0),
            )
            .unwrap(),
    ];
    let scene = Scene::new(Spectrum::splat(0.125), &lights).unwrap();
    let m = Material::new(
        Spectrum::splat(0.5),
        Spectrum::splat(0.5),
        Spectrum::splat(0.25),
        10.5,
    )
    .unwrap();
    let refused = |e: phong::Error| (e.field(), e.problem());
    let full = fixed::Shader::<3, 1>::new(&scene, &m).unwrap_err();
    assert_eq!(
        refused(full),
        (Field::MaterialShininess, Problem::NotInteger)
    );
    // Each term the set keeps, refused by name.
    type NoSpecular = Terms<true, true, false, true, false, true, true>;
    let e = fixed::Shader::<3, 1, NoSpecular>::new(&scene, &m).unwrap_err();
    assert_eq!(refused(e), (Field::SpotExponent, Problem::NotInteger));
    type Lamps = Terms<true, true, false, true, false, false, true>;
    let e = fixed::Shader::<3, 1, Lamps>::new(&scene, &m).unwrap_err();
    assert_eq!(refused(e), (Field::LightAmbient, Problem::Unsupported));
    type Falloff = Terms<true, true, false, true>;
    let e = fixed::Shader::<3, 1, Falloff>::new(&scene, &m).unwrap_err();
    assert_eq!(refused(e), (Field::AttenuationRange, Problem::Unsupported));
    // The sets without them bind, and shade as the float path with the same set.
    assert_eq!(matches_float::<AmbientOnly, 0>(&scene, &m), 0.0625); // no light bound: no room needed
    assert!(matches_float::<DiffuseOnly, 1>(&scene, &m) > 0.1); // the light reaches the point
}

/// A float direction's length does not matter, at any magnitude: `Direction::new` of `v`
/// scaled by a power of two (up to 2⁹⁰⁰, far past `i32`, and down to 2⁻⁹⁰⁰) is the very
/// direction of `v` — the conversion first brings the largest component into `[2²⁹, 2³⁰)`
/// by powers of two, which scale exactly — and it points where `v` points. A float vector
/// with small integer components is the integer vector's direction (`from_raw`), negative
/// components too (each rounded half away from zero: here exactly).
#[test]
fn a_float_direction_is_the_same_at_every_scale() {
    for v in [
        Vec3::new(0.3_f64, -0.7, 0.2),
        Vec3::new(-3.0, 4.0, 0.0),
        Vec3::new(5.0, -12.0, -7.0),
        Vec3::new(1e-3, 1.0, -1e-3),
    ] {
        let unit = Direction::new(v).unwrap();
        for k in [-900, -40, -1, 1, 31, 40, 900] {
            assert_eq!(
                Direction::new(v * 2f64.powi(k)).unwrap(),
                unit,
                "{v:?}·2^{k}"
            );
        }
        if v.x.fract() == 0.0 {
            #[allow(clippy::cast_possible_truncation, reason = "small integers")]
            let raw = <[f64; 3]>::from(v).map(|c| c as i32);
            assert_eq!(unit, Direction::from_raw(raw), "{v:?}");
        }
        // Within the documented 29 units of 2⁻³⁰ per component of the exact unit vector.
        let exact = v.normalize();
        for (got, want) in unit.raw().into_iter().zip(<[f64; 3]>::from(exact)) {
            assert!(
                (f64::from(got) - want * 2f64.powi(30)).abs() <= 29.0,
                "{v:?}"
            );
        }
    }
}

/// An attenuation coefficient binds while `c_i·max(f_l)` is below 256 (decision 10: its
/// 32-bit mantissa with an exponent of its own) and is refused from 256 on, naming the
/// coefficient, the light and the largest value it may have, `256/max(f_l)`: the lecture's
/// `c0 = 1` (`max f = 1`) and OpenGL's `c0 = 1/2` (`max f = 2`, so the limit halves). The
/// constant term never gets there: `c0·max(f) = min(c0, 1)`, or 1 in OpenGL's form.
#[test]
fn attenuation_coefficients_are_limited_where_the_fixed_format_ends() {
    use phong::{Attenuation, Field, Problem};
    let m = Material::new(
        Spectrum::splat(0.0),
        Spectrum::splat(0.25),
        Spectrum::splat(0.25),
        8.0,
    )
    .unwrap();
    let lamp = |att| {
        [
            Light::directional(Vec3::new(0.0_f64, 0.0, 1.0), Spectrum::splat(0.5)).unwrap(),
            Light::point(Vec3::new(0.0, 1.0, 1.0), Spectrum::splat(1.0), att).unwrap(),
        ]
    };
    let bind = |att| {
        let lights = lamp(att);
        let scene = Scene::new(Spectrum::splat(0.0), &lights).unwrap();
        fixed::Shader::<3, 2>::new(&scene, &m).map(|_| ())
    };
    for (c0, limit, with) in [
        (1.0, 256.0, Attenuation::clamped as fn(f64, f64, f64) -> _),
        (0.5, 128.0, Attenuation::opengl),
    ] {
        let below = limit - 1.0 / 64.0;
        for (field, at) in [
            (Field::AttenuationLinear, [c0, limit, 0.0]),
            (Field::AttenuationQuadratic, [c0, 0.0, limit]),
        ] {
            let att = with(at[0], at[1], at[2]).unwrap();
            let e = bind(att).unwrap_err();
            assert_eq!(
                (e.field(), e.problem(), e.light(), e.value()),
                (field, Problem::NotBelow { limit }, Some(1), limit),
                "c0 = {c0}"
            );
            let just = at.map(|c| if c == limit { below } else { c });
            assert!(
                bind(with(just[0], just[1], just[2]).unwrap()).is_ok(),
                "{field:?} {just:?}"
            );
        }
        // The constant term at its largest: 10⁶ (the lecture's min(c0, 1) = 1).
        assert!(bind(with(1e6, 0.0, 0.0).unwrap()).is_ok());
    }
}

/// The fixed binding's limit is on a band's whole sum,
/// `E + I_a·R_a + Σ_l max(f_l)·I_l·(R_d + R_w)`, each light's two products together and the
/// lights in turn: a light whose two products are each within 63 but not together is
/// refused, and so are two lights that are each within it but not together, naming the band
/// and the light that took the sum over; the same scene binds with one light less.
#[test]
fn the_fixed_limit_is_on_the_whole_sum_of_a_band() {
    use phong::{Field, Problem};
    let sun = |i: f64| {
        Light::directional(Vec3::new(0.0_f64, 0.0, 1.0), Spectrum::from([1.0, i, 1.0])).unwrap()
    };
    let m = |rd: f64, rw: f64| {
        Material::new(
            Spectrum::splat(0.0),
            Spectrum::splat(rd),
            Spectrum::splat(rw),
            4.0,
        )
        .unwrap()
    };
    let over = |e: phong::Error| (e.field(), e.index(), e.light(), e.problem(), e.value());
    let limit = Problem::TooLarge {
        limit: fixed::LIGHT_LIMIT,
    };
    // One light, band 1: 40·(1 + 0.75) = 70 > 63, each product alone at most 40.
    let one = [sun(40.0)];
    let scene = Scene::new(Spectrum::splat(0.0), &one).unwrap();
    let e = fixed::Shader::<3, 2>::new(&scene, &m(1.0, 0.75)).unwrap_err();
    assert_eq!(over(e), (Field::FixedLight, Some(1), Some(0), limit, 70.0));
    assert!(fixed::Shader::<3, 2>::new(&scene, &m(1.0, 0.5)).is_ok()); // 60
    // Two lights, band 1: 40 + 30 = 70 with the second.
    let two = [sun(40.0), sun(30.0)];
    let scene = Scene::new(Spectrum::splat(0.0), &two).unwrap();
    let e = fixed::Shader::<3, 2>::new(&scene, &m(1.0, 0.0)).unwrap_err();
    assert_eq!(over(e), (Field::FixedLight, Some(1), Some(1), limit, 70.0));
    let scene = Scene::new(Spectrum::splat(0.0), &two[..1]).unwrap();
    assert!(fixed::Shader::<3, 2>::new(&scene, &m(1.0, 0.0)).is_ok());
}
