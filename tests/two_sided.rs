//! Decision 23: two-sided lighting — a front and a back material bound to one scene, a back
//! face shaded with the back material and `−n` — against the back material's own shader (bit
//! for bit), the double-double reference, and the batch.

use phong::{DiffuseOnly, Light, Material, Rgb, Scene, Side, Spectrum, Specular, Vec3, strategy};
use phong_testkit::{MaterialSpec, reference, sp64, tolerance_reference::descriptor};
use proptest::prelude::*;

fn materials() -> (Material<f32, 3>, Material<f32, 3>) {
    let front = Material::new(
        Rgb::splat(0.5),
        Rgb::from([0.75, 0.0, 0.0]),
        Rgb::splat(0.25),
        16.0,
    )
    .unwrap();
    let back = Material::new(
        Rgb::splat(0.25),
        Rgb::from([0.0, 0.0, 0.5]),
        Rgb::splat(0.0),
        1.0,
    )
    .unwrap()
    .with_emission(Rgb::from([0.0, 0.125, 0.0]))
    .unwrap();
    (front, back)
}

/// A light below a surface whose normal is `+z`: the front faces away from it, the back
/// faces it. Each side's value is its closed form (exact in binary for these values).
#[test]
fn each_side_takes_its_material_and_its_normal() {
    let lights = [Light::directional(-Vec3::Z, Rgb::splat(1.0)).unwrap()];
    let scene = Scene::new(Rgb::splat(0.5), &lights).unwrap();
    let (front, back) = materials();
    let sides = scene.two_sided(&front, &back);
    let eye = Vec3::new(0.0, 0.0, -2.0);
    // Front: I_a·R_a only (the light is behind n).
    assert_eq!(
        sides.shade(Side::Front, Vec3::ZERO, Vec3::Z, eye).0,
        [0.25; 3]
    );
    // Back: E + I_a·R_a + I·R_d·cos 0 (R_w = 0).
    assert_eq!(
        sides.shade(Side::Back, Vec3::ZERO, Vec3::Z, eye).0,
        [0.125, 0.125 + 0.125, 0.125 + 0.5]
    );
    // The separate colours of a side are that side's.
    let parts = sides.shade_separate(Side::Back, Vec3::ZERO, Vec3::Z, eye);
    assert_eq!(
        (parts.primary.0, parts.secondary),
        ([0.125, 0.25, 0.625], Spectrum::ZERO)
    );
    // The bound is the side's material's.
    assert_eq!(
        sides.bound(Side::Back, Vec3::ZERO),
        sides.back().bound(Vec3::ZERO)
    );
    assert_eq!(
        sides.bound(Side::Front, Vec3::ZERO),
        sides.front().bound(Vec3::ZERO)
    );
    // Knobs apply to both sides: leaving the ambient term out leaves the back's E + R_d.
    let diffuse = sides.effects::<DiffuseOnly>();
    assert_eq!(
        diffuse.shade(Side::Back, Vec3::ZERO, Vec3::Z, eye).0,
        [0.0, 0.0, 0.5]
    );
    assert_eq!(
        diffuse.shade(Side::Front, Vec3::ZERO, Vec3::Z, eye).0,
        [0.0; 3]
    );
}

/// The batch of a side: its lengths checked as `shade_batch`'s, and one point at a time's
/// bits (the back's normals negated as read, the slice untouched).
#[test]
fn a_back_face_batch_negates_as_it_reads() {
    let lights = [Light::directional(Vec3::new(0.3, -0.2, -1.0), Rgb::splat(1.0)).unwrap()];
    let scene = Scene::new(Rgb::splat(0.1), &lights).unwrap();
    let (front, back) = materials();
    let sides = scene.two_sided(&front, &back).reference();
    let points: Vec<Vec3<f32>> = (0..70)
        .map(|i| Vec3::new(i as f32 * 0.1, 0.0, 0.0))
        .collect();
    let normals: Vec<Vec3<f32>> = (0..70)
        .map(|i| Vec3::new(0.0, (i as f32 - 35.0) / 35.0, 1.0))
        .collect();
    let kept = normals.clone();
    let eye = Vec3::new(0.0, 0.0, -5.0);
    let mut out = vec![Spectrum::ZERO; 70];
    sides
        .shade_batch(Side::Back, &points, &normals, eye, &mut out)
        .unwrap();
    assert_eq!(normals, kept);
    for ((o, &p), &n) in out.iter().zip(&points).zip(&normals) {
        assert_eq!(*o, sides.back().shade(p, -n, eye));
    }
    assert!(
        sides
            .shade_batch(Side::Back, &points, &normals[..69], eye, &mut out)
            .is_err()
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// A back face is the back material's shader with `−n`, bit for bit, and within that
    /// point's tolerance of the double-double reference for the back material and the negated
    /// normal; a front face is the front shader.
    #[test]
    fn a_back_face_is_the_back_material_with_the_negated_normal(
        (case, back, side) in strategy::two_sided_case::<f32, 3>(),
    ) {
        let scene = case.scene();
        let sides = scene.two_sided(case.material(), &back);
        let (p, n, e) = (case.point(), case.normal(), case.eye());
        prop_assert_eq!(sides.shade(Side::Front, p, n, e), scene.shade(case.material(), p, n, e));
        // check is the side's shader's: its own result passes, and a result off by twice
        // the side's tolerance does not (the tolerance is a few ε of B ≥ the result, so the
        // sum moves; MIN_POSITIVE where both are 0).
        let (ours, tol) = (sides.shade(side, p, n, e), sides.tolerance(side, p, n, e));
        prop_assert!(sides.check(side, p, n, e, ours, 0.0).is_ok());
        let off = Spectrum(core::array::from_fn(|b| ours[b] + 2.0 * tol[b] + f32::MIN_POSITIVE));
        let caught = sides.check(side, p, n, e, off, 0.0).unwrap_err();
        prop_assert_eq!(caught.normal, if side == Side::Back { -n } else { n });
        if side == Side::Front {
            return Ok(());
        }
        let got = sides.shade(Side::Back, p, n, e);
        prop_assert_eq!(got, sides.back().shade(p, -n, e));
        // The reference: the case with the back material and −n.
        let mut d = descriptor(&case);
        d.normal = d.normal.map(|c| -c);
        d.material = MaterialSpec {
            ambient: sp64(back.ambient()),
            diffuse: sp64(back.diffuse()),
            specular: sp64(back.specular()),
            shininess: f64::from(back.shininess()),
            blinn: back.specular_model() == Specular::BlinnPhong,
            emission: sp64(back.emission()),
        };
        let (want, _) = reference::shade::<f32>(&d);
        let tol = sides.tolerance(Side::Back, p, n, e);
        for b in 0..3 {
            let off = (f64::from(got[b]) - want[b].to_f64()).abs();
            prop_assert!(off <= f64::from(tol[b]), "band {b}: off by {off:e} > {:e}", tol[b]);
        }
    }
}

/// The strategy reaches the hard region on purpose: back faces whose first light is behind
/// the front's normal (so that the back face is the lit side). Half the draws are back faces;
/// a third of those are turned so, and the rest are so by chance, as often as a front face's
/// normal has its light behind it. 6 000 draws: the bounds below are 5σ wide (3σ for the
/// front faces' 0.02).
#[test]
fn two_sided_cases_reach_lit_back_faces() {
    let cases = strategy::two_sided_case::<f32, 3>();
    let mut runner = phong_testkit::runner();
    let (mut lit_back, mut front, mut front_behind) = (0, 0, 0);
    const DRAWS: usize = 6000;
    for _ in 0..DRAWS {
        let (case, _, side) = phong_testkit::draw(&cases, &mut runner);
        let light = case.lights().first().expect("every drawn case has a light");
        let towards = match *light.source() {
            phong::Source::Directional { towards_light } => towards_light,
            phong::Source::Point { position, .. } => position - case.point(),
            _ => unreachable!(),
        };
        let behind = case.normal().dot(towards) < 0.0;
        match side {
            Side::Back => lit_back += usize::from(behind),
            Side::Front => (front, front_behind) = (front + 1, front_behind + usize::from(behind)),
        }
    }
    let share = |k: usize| k as f64 / DRAWS as f64;
    // q: how often a drawn normal has its first light behind it, measured on the untouched
    // front faces (0.433 here: the case strategy's normals lean towards the light). The back
    // faces are then lit with ½·(⅓ + ⅔·q); without the turned third it would be ½·q.
    let q = front_behind as f64 / front as f64;
    let expected = 0.5 * (1.0 / 3.0 + 2.0 / 3.0 * q);
    println!(
        "lit back faces {:.3} (expected {expected:.3}, q = {q:.3}), front faces {:.3}",
        share(lit_back),
        share(front)
    );
    // The share's standard error over 6 000 draws is 0.6 %, q's over 3 000 adds 0.3 % of a
    // third: 5σ of both is 0.034.
    assert!(
        (share(lit_back) - expected).abs() <= 0.034,
        "lit back faces: {} against {expected}",
        share(lit_back)
    );
    assert!(
        (share(front) - 0.5).abs() <= 0.02,
        "front faces: {}",
        share(front)
    );
}
