//! The test-reference kit: the proptest strategies draw only valid values and reach their
//! documented regions with the documented weights, and `Shader::tolerance` holds against the
//! double-double reference on 10⁵ drawn cases per scalar, for every strategy and normaliser
//! of the one list (`checks/strategies.rs`).

mod support;

#[macro_use]
#[path = "../checks/strategies.rs"]
mod strategies;

use phong::case::{Case, Region};
use phong::{Falloff, Light, Material, Normalizer, Power, Real, Scene, Source, Vec3, strategy};
use support::dd::Dd;
use support::{LightSpec, MaterialSpec, SourceSpec, draw, reference, runner, v64};

/// Draws per strategy in the validity test (the 10⁵).
const DRAWS: usize = 100_000;

/// Rebuilds `light` through its public constructor: it must be accepted and equal.
fn reconstruct<T: Real, const N: usize>(light: &Light<T, N>) {
    let again = match *light.source() {
        Source::Point {
            position,
            attenuation,
        } => {
            let (c0, c1, c2) = (
                attenuation.constant(),
                attenuation.linear(),
                attenuation.quadratic(),
            );
            let a = match attenuation.falloff() {
                Falloff::Clamped => phong::Attenuation::clamped(c0, c1, c2),
                Falloff::OpenGl => phong::Attenuation::opengl(c0, c1, c2),
            }
            .expect("drawn attenuation is valid");
            Light::point(position, light.intensity(), a)
        }
        Source::Directional { towards_light } => {
            Light::directional(towards_light, light.intensity())
        }
    }
    .expect("drawn light is valid");
    assert_eq!(again.intensity(), light.intensity());
}

fn reconstruct_material<T: Real, const N: usize>(m: &Material<T, N>) {
    let again = Material::new(m.ambient(), m.diffuse(), m.specular(), m.shininess())
        .expect("drawn material is valid")
        .with_specular_model(m.specular_model());
    assert_eq!(&again, m);
}

fn all_construct<T: Real, const N: usize>() {
    let mut r = runner();
    let (cases, lights, materials) = (
        strategy::case::<T, N>(),
        strategy::lights::<T, N>(8),
        strategy::material::<T, N>(),
    );
    let (vectors, units, spectra, atts) = (
        strategy::vector::<T>(),
        strategy::unit_vector::<T>(),
        strategy::spectrum::<T, N>(2.0),
        strategy::attenuation::<T>(),
    );
    for _ in 0..DRAWS {
        let case = draw(&cases, &mut r);
        let scene = Scene::new(case.ambient(), case.lights()).expect("drawn scene is valid");
        case.lights().iter().for_each(reconstruct);
        reconstruct_material(case.material());
        assert!(case.point().is_finite() && case.normal().is_finite() && case.eye().is_finite());
        // The whole case shades within decision 9, the property every draw must keep.
        let out = scene.shade(case.material(), case.point(), case.normal(), case.eye());
        let b = scene.shader(case.material()).bound(case.point());
        for i in 0..N {
            let slack = 64.0 * T::EPSILON.to_f64() * b[i].to_f64() + 1e-300;
            assert!(out[i] >= T::ZERO && out[i].to_f64() <= b[i].to_f64() + slack);
        }
        let ls = draw(&lights, &mut r);
        Scene::new(phong::Spectrum::ZERO, &ls).expect("drawn lights are valid");
        ls.iter().for_each(reconstruct);
        reconstruct_material(&draw(&materials, &mut r));
        assert!(draw(&vectors, &mut r).is_finite());
        let u = draw(&units, &mut r);
        assert!((u.length().to_f64() - 1.0).abs() <= 4.0 * T::EPSILON.to_f64());
        let s = draw(&spectra, &mut r);
        Scene::new(s, &[]).expect("drawn spectrum is a valid ambient light");
        let a = draw(&atts, &mut r);
        Light::point(Vec3::ZERO, s, a).expect("drawn attenuation is valid");
    }
}

#[test]
fn every_drawn_value_constructs_f32() {
    all_construct::<f32, 3>();
}

#[test]
fn every_drawn_value_constructs_f64_and_other_band_counts() {
    all_construct::<f64, 1>();
    all_construct::<f32, 4>();
}

/// The documented weights, within 1 % absolute: with 10⁵ draws a share's standard deviation is
/// at most 0.16 %, so 1 % is six of them (a real change of a weight moves it by 5 % or more).
const SHARE_TOLERANCE: f64 = 0.01;

#[test]
fn cases_reach_their_regions_with_the_documented_weights() {
    let mut r = runner();
    let cases = strategy::case::<f32, 3>();
    let regions = [
        (Region::General, 0.30),
        (Region::BackFacing, 0.10),
        (Region::Grazing, 0.10),
        (Region::Highlight, 0.20),
        (Region::NearFar, 0.10),
        (Region::Scale, 0.10),
        (Region::ManyLights, 0.10),
    ];
    let mut counts = [0usize; 7];
    let (mut nu_zero, mut blinn, mut directional, mut all_lights) = (0, 0, 0, 0);
    for _ in 0..DRAWS {
        let case = draw(&cases, &mut r);
        let k = regions
            .iter()
            .position(|&(g, _)| g == case.region())
            .unwrap();
        counts[k] += 1;
        let n = case.normal().normalize_and_length().map(|(n, _)| v64(n));
        let first = case.lights()[0];
        let r0 = match *first.source() {
            Source::Directional { towards_light } => Some(v64(towards_light)),
            Source::Point { position, .. } => {
                case.point().direction_to(position).map(|(r, _)| v64(r))
            }
        };
        let cos = match (n, r0) {
            (Some(n), Some(r)) => n[0] * r[0] + n[1] * r[1] + n[2] * r[2],
            _ => f64::NAN,
        };
        match case.region() {
            Region::BackFacing => assert!(cos <= 1e-6, "back-facing light at cos {cos}"),
            // The tangent plane ±10⁻², plus the rounding of the f32 positions (10⁻⁵ at most).
            Region::Grazing => assert!(cos.abs() <= 1e-2 + 1e-5, "grazing light at cos {cos}"),
            Region::Highlight => assert!(case.material().shininess() >= 50.0),
            Region::ManyLights => assert!((16..=64).contains(&case.lights().len())),
            _ => assert!((1..=4).contains(&case.lights().len())),
        }
        if case.region() != Region::Highlight {
            nu_zero += usize::from(case.material().shininess() == 0.0);
        }
        blinn += usize::from(case.material().specular_model() == phong::Specular::BlinnPhong);
        for l in case.lights() {
            all_lights += 1;
            directional += usize::from(matches!(l.source(), Source::Directional { .. }));
        }
    }
    for (&(region, weight), &count) in regions.iter().zip(&counts) {
        let share = count as f64 / DRAWS as f64;
        assert!(
            (share - weight).abs() <= SHARE_TOLERANCE,
            "{region:?}: drawn {share}, documented {weight}"
        );
    }
    let share = |n: usize, of: usize| n as f64 / of as f64;
    let outside_highlight = DRAWS - counts[3];
    assert!((share(nu_zero, outside_highlight) - 0.10).abs() <= SHARE_TOLERANCE);
    assert!((share(blinn, DRAWS) - 0.30).abs() <= SHARE_TOLERANCE);
    assert!((share(directional, all_lights) - 0.30).abs() <= SHARE_TOLERANCE);
}

// ---------------------------------------------------------------------------------------
// The tolerance against the double-double reference.
// ---------------------------------------------------------------------------------------

/// The f64 descriptor of a drawn case, for the double-double reference (every value of `T`
/// converts to f64 exactly).
fn descriptor<T: Real>(case: &Case<T, 3>) -> support::Case {
    let sp = |s: phong::Spectrum<T, 3>| s.0.map(Real::to_f64);
    let m = case.material();
    support::Case {
        ambient: sp(case.ambient()),
        lights: case
            .lights()
            .iter()
            .map(|l| LightSpec {
                source: match *l.source() {
                    Source::Point {
                        position,
                        attenuation: a,
                    } => SourceSpec::Point {
                        position: v64(position),
                        c: [a.constant(), a.linear(), a.quadratic()].map(Real::to_f64),
                        opengl: a.falloff() == Falloff::OpenGl,
                    },
                    Source::Directional { towards_light } => SourceSpec::Directional {
                        towards: v64(towards_light),
                    },
                },
                intensity: sp(l.intensity()),
            })
            .collect(),
        material: MaterialSpec {
            ambient: sp(m.ambient()),
            diffuse: sp(m.diffuse()),
            specular: sp(m.specular()),
            shininess: m.shininess().to_f64(),
            blinn: m.specular_model() == phong::Specular::BlinnPhong,
        },
        point: v64(case.point()),
        normal: v64(case.normal()),
        eye: v64(case.eye()),
    }
}

/// The largest `|phong − exact| / tolerance` seen for one knob set, and where; and the
/// largest over well-posed cases only (no light within 10⁻³ of grazing, no short half vector:
/// where the tolerance is `ε·B` figures alone, not a whole switchable highlight), which says
/// how tight those figures are.
#[derive(Default)]
struct Tightness {
    worst: f64,
    at: String,
    well_posed: f64,
    checked: usize,
}

fn measure<T: Real, P: Power<T>, R: Normalizer<T>>(
    case: &Case<T, 3>,
    exact: &[Dd; 3],
    well_posed: bool,
    t: &mut Tightness,
) {
    let scene = case.scene();
    let shader = scene.shader(case.material()).power::<P>().normalizer::<R>();
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let out = shader.shade(p, n, e);
    let tol = shader.tolerance(p, n, e);
    for i in 0..3 {
        let diff = (Dd::from(out[i].to_f64()) - exact[i]).to_f64().abs();
        let ratio = if diff == 0.0 {
            0.0
        } else {
            diff / tol[i].to_f64()
        };
        t.checked += 1;
        if well_posed {
            t.well_posed = t.well_posed.max(ratio);
        }
        if ratio > t.worst {
            t.worst = ratio;
            t.at = format!(
                "band {i}: phong {:e}, exact {:e}, {case:?}",
                out[i].to_f64(),
                exact[i].to_f64()
            );
        }
    }
}

/// `Shader::bound` against the reference's `B`: the crate forms each light's distance in `T`
/// (1.5 ε, the table's `Vec3::length`; a factor ∝ 1/d² doubles that to 3 ε), its attenuation
/// factor in `T` (1.5 ε) and the rest in f64, and rounds `B` to `T` (½ ε): 5 ε, so 6 ε of `T`
/// relative, plus the subnormal spacing for factors that underflow.
fn bound_matches<T: Real>(case: &Case<T, 3>, exact: &[Dd; 3]) {
    let b = case.scene().shader(case.material()).bound(case.point());
    let eta = (T::MIN_POSITIVE * T::EPSILON).to_f64() * case.lights().len() as f64 * 4.0;
    for i in 0..3 {
        let (got, want) = (b[i].to_f64(), exact[i].to_f64());
        assert!(
            (got - want).abs() <= 6.0 * T::EPSILON.to_f64() * want + eta,
            "band {i}: Shader::bound {got:e}, reference {want:e} in {case:?}"
        );
    }
}

/// Cases per scalar for the tolerance check (the 10⁵).
const TOLERANCE_CASES: usize = 100_000;

/// The tolerance for every power strategy with every normaliser of the one list
/// (`checks/strategies.rs`), on the same drawn cases.
fn tolerance_holds<T: Real>() {
    let mut r = runner();
    let cases = strategy::case::<T, 3>();
    let mut seen: Vec<(&'static str, Tightness)> = Vec::new();
    for _ in 0..TOLERANCE_CASES {
        let case = draw(&cases, &mut r);
        let d = descriptor(&case);
        let (exact, bound) = reference::shade::<T>(&d);
        bound_matches(&case, &bound);
        let well_posed = d.is_well_posed() && case.material().shininess() >= T::ONE;
        let mut k = 0;
        macro_rules! with_both {
            ($p:ty, $pname:expr, $r:ty, $rname:expr) => {
                if seen.len() == k {
                    seen.push((concat!($pname, " + ", $rname), Tightness::default()));
                }
                measure::<T, $p, $r>(&case, &exact, well_posed, &mut seen[k].1);
                k += 1;
            };
        }
        for_each_power_and_normalizer!(with_both);
        let _ = k; // the last increment is not read
    }
    for (name, t) in &seen {
        println!(
            "{} {name}: worst |phong − exact| = {:.3} × tolerance over {} bands, \
             {:.4} × where well-posed",
            core::any::type_name::<T>(),
            t.worst,
            t.checked,
            t.well_posed
        );
    }
    for (name, t) in &seen {
        assert!(
            t.worst <= 1.0,
            "{name}: tolerance exceeded ×{} at {}",
            t.worst,
            t.at
        );
    }
}

#[test]
fn tolerance_holds_against_the_reference_f32() {
    tolerance_holds::<f32>();
}

#[test]
fn tolerance_holds_against_the_reference_f64() {
    tolerance_holds::<f64>();
}
