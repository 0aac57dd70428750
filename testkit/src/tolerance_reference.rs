//! `Shader::tolerance` against the double-double reference on drawn cases (10⁵ per scalar
//! with `PHONG_FULL`, a tenth without; OpenGL's separate colours too), and `Shader::bound`
//! against the reference's `B`:
//! shared by `tests/tolerance.rs` (each knob's every value) and `tests/tolerance_matrix.rs`
//! (every knob pair).

use crate::dd::Dd;
use crate::for_each_power_and_normalizer;
use crate::{ConeSpec, LightSpec, MaterialSpec, SourceSpec, draw, reference, runner, v64};
use phong::case::Case;
use phong::{Falloff, Normalizer, Power, Real, Source, Spectrum, strategy};

/// The f64 descriptor of a drawn case, for the double-double reference (every value of `T`
/// converts to f64 exactly).
pub fn descriptor<T: Real>(case: &Case<T, 3>) -> crate::Case {
    let sp = |s: phong::Spectrum<T, 3>| s.0.map(Real::to_f64);
    let m = case.material();
    crate::Case {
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
                        range: a.range().map(Real::to_f64),
                    },
                    Source::Directional { towards_light } => SourceSpec::Directional {
                        towards: v64(towards_light),
                    },
                    _ => unimplemented!("a light kind this code does not know"),
                },
                intensity: sp(l.intensity()),
                colors: LightSpec::colors_of(l),
                cone: l.cone().map(ConeSpec::of),
            })
            .collect(),
        material: MaterialSpec {
            ambient: sp(m.ambient()),
            diffuse: sp(m.diffuse()),
            specular: sp(m.specular()),
            shininess: m.shininess().to_f64(),
            blinn: m.specular_model() == phong::Specular::BlinnPhong,
            emission: sp(m.emission()),
        },
        point: v64(case.point()),
        normal: v64(case.normal()),
        eye: match case.eye() {
            phong::Viewer::Local(e) | phong::Viewer::Infinite(e) => v64(e),
        },
        infinite: matches!(case.eye(), phong::Viewer::Infinite(_)),
    }
}

/// The largest `|phong − exact| / tolerance` seen for one knob set, and where; and the
/// largest over well-posed cases only (no light within 10⁻³ of grazing, no short half vector:
/// where the tolerance is `ε·B` figures alone, not a whole switchable highlight), which says
/// how tight those figures are.
#[derive(Default)]
pub struct Tightness {
    worst: f64,
    at: String,
    well_posed: f64,
    checked: usize,
}

pub fn measure<T: Real, P: Power<T>, R: Normalizer<T>>(
    case: &Case<T, 3>,
    exact: &[Dd; 3],
    well_posed: bool,
    t: &mut Tightness,
) {
    let scene = case.scene();
    let shader = scene.shader(case.material()).power::<P>().normalizer::<R>();
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let tol = shader.tolerance(p, n, e);
    see(case, shader.shade(p, n, e), exact, tol, well_posed, t);
}

/// The same for OpenGL's separate colours (decision 21) with the default knobs: each part
/// against the reference's part, within the point's tolerance (`exact` = `[primary,
/// secondary]`).
pub fn measure_separate<T: Real>(
    case: &Case<T, 3>,
    exact: &[[Dd; 3]; 2],
    well_posed: bool,
    t: &mut Tightness,
) {
    let scene = case.scene();
    let shader = scene.shader(case.material());
    let (p, n, e) = (case.point(), case.normal(), case.eye());
    let tol = shader.tolerance(p, n, e);
    let parts = shader.shade_separate(p, n, e);
    see(case, parts.primary, &exact[0], tol, well_posed, t);
    see(case, parts.secondary, &exact[1], tol, well_posed, t);
}

/// One result's `|phong − exact| / tolerance` per band into `t`.
fn see<T: Real>(
    case: &Case<T, 3>,
    out: Spectrum<T, 3>,
    exact: &[Dd; 3],
    tol: Spectrum<T, 3>,
    well_posed: bool,
    t: &mut Tightness,
) {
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
/// relative, plus each spot light's cone error (see `cone_allowance`), plus the subnormal
/// spacing for factors that underflow: four per light, and a
/// factor rounded to a subnormal carries up to half of it, which the light's `I·(R_d + R_w)`
/// multiplies (a fuzzer finding: a light at 10¹⁸ with a factor near 10⁻⁴¹ and `I·R_d` near
/// 10³¹).
pub fn bound_matches<T: Real>(case: &Case<T, 3>, exact: &[Dd; 3]) {
    let b = case.scene().shader(case.material()).bound(case.point());
    let eta = crate::eta::<T>();
    let m = case.material();
    for i in 0..3 {
        // Decision 20's colours: `a·R_a + I·R_d + s·R_w`.
        let share = |l: &phong::Light<T, 3>| crate::share(l, m, i);
        let lights = case.lights().iter();
        let underflow: f64 = lights.clone().map(|l| eta * (4.0 + share(l))).sum();
        let cones: f64 = lights
            .map(|l| {
                share(l) * (cone_allowance(l, case.point()) + window_allowance(l, case.point()))
            })
            .sum();
        // The relative part applies to the crate's own B, which a cone's edge may put `cones`
        // above the exact one.
        let (got, want) = (b[i].to_f64(), exact[i].to_f64());
        assert!(
            (got - want).abs() <= 6.0 * T::EPSILON.to_f64() * (want + cones) + underflow + cones,
            "band {i}: Shader::bound {got:e}, reference {want:e} in {case:?}"
        );
    }
}

/// A spot light's share of `B` may differ from the exact one by its cone's error (decision
/// 16: the spot factor is part of `f_l`), as `Shader::tolerance` states it with the exact
/// normaliser, times the attenuation alone.
fn cone_allowance<T: Real>(light: &phong::Light<T, 3>, point: phong::Vec3<T>) -> f64 {
    let (Some(cone), Some(seen)) = (light.cone(), light.reach(point)) else {
        return 0.0;
    };
    let att = match (*light.source(), seen.distance) {
        (Source::Point { attenuation, .. }, Some(d)) => attenuation.factor(d).to_f64(),
        _ => 1.0,
    };
    let col = usize::from(T::EPSILON.to_f64() < 1e-10);
    let delta = 2.0 * T::EPSILON.to_f64() * crate::documented("`lambert`")[col];
    let cos = -crate::dot64(v64(seen.direction), v64(cone.axis()));
    att * crate::tolerance_formula::spot_error::<T>(cone, cos, delta)
}

/// A light's share of `B` with a range may differ from the exact one by its window's error
/// (decision 17), as `Shader::tolerance` states it with the exact normaliser (`k = 1`): the
/// window's figure and four times a distance's relative error (`Vec3::length`'s figure and
/// the difference vector's ½ ε), times the factor without the window.
fn window_allowance<T: Real>(light: &phong::Light<T, 3>, point: phong::Vec3<T>) -> f64 {
    let (Source::Point { attenuation, .. }, Some(seen)) = (*light.source(), light.reach(point))
    else {
        return 0.0;
    };
    let (Some(_), Some(d)) = (attenuation.range(), seen.distance) else {
        return 0.0;
    };
    let e_w = crate::tolerance_formula::window_error::<T>(1.0);
    let bare = crate::without_range(attenuation).factor(d).to_f64();
    let spot = light
        .cone()
        .map_or(1.0, |c| c.factor(-seen.direction.dot(c.axis())).to_f64());
    bare * spot * e_w
}

/// Cases per scalar for the tolerance check (10⁵ with `PHONG_FULL`, a tenth without).
const TOLERANCE_CASES: usize = 100_000;

/// The tolerance on the same drawn cases for every power strategy with `ExactSqrt` and
/// `Exact` with `FastInvSqrt` (`every_pair = false`, the quick suite's), or for every power
/// strategy with every normaliser of the one list (`testkit/src/knobs.rs`).
pub fn tolerance_holds<T: Real>(every_pair: bool) {
    let mut r = runner();
    let cases = strategy::case::<T, 3>();
    let mut seen: Vec<(&'static str, Tightness)> = Vec::new();
    for _ in 0..crate::samples(TOLERANCE_CASES) {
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
        if every_pair {
            for_each_power_and_normalizer!(with_both);
        } else {
            macro_rules! with_power {
                ($p:ty, $pname:expr) => {
                    with_both!($p, $pname, ::phong::ExactSqrt, "ExactSqrt");
                };
            }
            crate::for_each_power!(with_power);
            with_both!(::phong::Exact, "Exact", ::phong::FastInvSqrt, "FastInvSqrt");
        }
        if seen.len() == k {
            seen.push((
                "separate colours, FastPow + ExactSqrt",
                Tightness::default(),
            ));
        }
        let [primary, secondary, _] = reference::separate::<T>(&d);
        measure_separate::<T>(&case, &[primary, secondary], well_posed, &mut seen[k].1);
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
