//! The fixed-point path's oracle, shared by the fuzz target `fixed` (`fuzz/fuzz_targets/fixed.rs`)
//! and the property test in `tests/fixed.rs`: one scene drawn from raw bytes, bound, shaded
//! and checked. Include with `#[path = ".../checks/fixed_oracle.rs"] mod fixed_oracle;` (it
//! uses `testkit/src/knobs.rs`'s effect-set list, which the includer must have in scope).
//!
//! Scenes drawn from raw bytes within and beyond the
//! path's ranges (positions as raw Q8.24 integers, normals as any `i32` vector, integer ν,
//! coefficients, intensities and attenuations of both forms), bound with `fixed::Shader::new`
//! (out of range: an error, never a panic) and shaded with every compile-time effect set.
//! Oracle: every band is at most decision 9's bound `B = I_a·R_a + Σ f·I·(R_d + R_w)` at the
//! point plus the tolerance below, and — where the scene is well-posed (no light within 10⁻³ of grazing,
//! the lights and the eye at least 2⁻¹⁰ from the point, ν ≤ 1000, and for Blinn–Phong
//! `‖r̂ + v̂‖ ≥ 0.1`, as in the precision page) — within `B·(2⁻²⁰ + ν·2⁻²¹)`
//! of the f64 evaluation of exactly the same values, plus `(6L + 1)·2⁻²⁴` for `L` lights (the band
//! products' truncation) and the distance's resolution; the LED output step within one step of
//! `LedOutput`'s on those values.

use arbitrary::{Arbitrary, Unstructured};

use phong::fixed::{self, Direction, Point};
use phong::led::{Gamma, LedOutput};
use phong::{Attenuation, Cone, ConeShape, Light, Material, Scene, Spectrum, Vec3};

const ONE: f64 = 16_777_216.0; // 2²⁴

fn unit(u: &mut Unstructured<'_>, max: f64) -> arbitrary::Result<f64> {
    Ok(f64::from(u16::arbitrary(u)?) / 65_535.0 * max)
}

fn raw_point(u: &mut Unstructured<'_>) -> arbitrary::Result<[i32; 3]> {
    // Mostly in range, sometimes at or beyond the edge (then binding must refuse).
    let wide = u.ratio(1, 16)?;
    let mut c = [0i32; 3];
    for x in &mut c {
        let r = i32::arbitrary(u)?;
        *x = if wide {
            r
        } else {
            r >> u.int_in_range(2..=12)?
        };
    }
    Ok(c)
}

fn v(c: [i32; 3]) -> Vec3<f64> {
    Vec3::new(
        f64::from(c[0]) / ONE,
        f64::from(c[1]) / ONE,
        f64::from(c[2]) / ONE,
    )
}

fn spectrum(u: &mut Unstructured<'_>, max: f64) -> arbitrary::Result<Spectrum<f64, 3>> {
    Ok(Spectrum::from([
        unit(u, max)?,
        unit(u, max)?,
        unit(u, max)?,
    ]))
}

/// A cone along a drawn axis, or an error where the drawn numbers make none.
fn cone(u: &mut Unstructured<'_>) -> arbitrary::Result<Result<Cone<f64>, phong::Error>> {
    let axis = v(raw_point(u)?);
    Ok(if bool::arbitrary(u)? {
        let exponent = match u.int_in_range(0..=7)? {
            0 => 0.0,
            1 => 128.0,
            2 => unit(u, 128.0)?, // mostly not an integer
            _ => f64::from(u.int_in_range(1u32..=40)?),
        };
        let cutoff = if u.ratio(1, 8)? {
            180.0
        } else {
            unit(u, 90.0)?
        };
        Cone::gl(axis, exponent, cutoff)
    } else {
        let outer = unit(u, core::f64::consts::FRAC_PI_2)?;
        Cone::smooth(axis, unit(u, 1.0)? * outer, outer)
    })
}

/// A spot light's error in the fixed-point kernel, as a fraction of its unspotted share
/// `att·I·(R_d + R_w)` (the fixed-point `Shader::shade` docs): OpenGL's `c^e` moves by
/// `e·δc` for the cosine's error `δc` (below 2⁻²², like the mirror cosine's), so `e·2⁻²¹`
/// with the margin the ν term has, plus 2⁻²⁰ for the factor's own truncation; the smooth
/// cone's `t` by `scale·δc` plus its Q20 step, doubled by the square, with the same margin:
/// `scale·2⁻²⁰ + 2⁻¹⁸`; a directional light's cone the same. The
/// second value is the distance from the point's cosine to an OpenGL cone's edge (∞ for the
/// others), where the factor may switch.
fn spot_error(light: &Light<f64, 3>, to_light: Vec3<f64>) -> (f64, f64) {
    let Some(cone) = light.cone() else {
        return (0.0, f64::INFINITY);
    };
    let c = -to_light.dot(cone.axis());
    match *cone.shape() {
        ConeShape::Gl {
            exponent,
            cos_cutoff,
            ..
        } => (
            exponent * 2f64.powi(-21) + 2f64.powi(-20),
            (c - cos_cutoff).abs(),
        ),
        ConeShape::Smooth { scale, .. } => (scale * 2f64.powi(-20) + 2f64.powi(-18), f64::INFINITY),
        _ => unimplemented!("a cone shape this code does not know"),
    }
}

#[allow(clippy::needless_range_loop, reason = "several arrays, one band index")]
/// Draws one scene from `u`, binds it, shades it and checks the oracle (panics on a
/// violation). `Ok(true)` when the checks ran, `Ok(false)` where the bytes give no bindable
/// scene.
pub fn run(u: &mut Unstructured<'_>) -> arbitrary::Result<bool> {
    let mut lights = Vec::new();
    for _ in 0..u.int_in_range(0..=4)? {
        let i = spectrum(u, 2.0)?;
        let light = if bool::arbitrary(u)? {
            let c = [unit(u, 2.0)?, unit(u, 4.0)?, unit(u, 4.0)?];
            let a = match u.int_in_range(0..=2)? {
                0 => Ok(Attenuation::NONE),
                1 => Attenuation::clamped(c[0], c[1], c[2]),
                _ => Attenuation::opengl(c[0].max(0.05), c[1], c[2]),
            };
            let Ok(a) = a else { continue };
            Light::point(v(raw_point(u)?), i, a)
        } else {
            Light::directional(v(raw_point(u)?), i)
        };
        // A cone in a third of the lights (decision 16): OpenGL's with an integer exponent
        // (now and then not one, which binding must refuse), cutoff 180 among them, or glTF's.
        let light = match light {
            Ok(l) if u.ratio(1, 3)? => cone(u)?.map(|c| l.with_cone(c)),
            other => other,
        };
        // OpenGL's separate specular intensity in a quarter of the lights (decision 20; the
        // fixed-point path binds it into its products), now and then an ambient part, which
        // binding must refuse.
        let light = match light {
            Ok(l) if u.ratio(1, 4)? => {
                let ambient = if u.ratio(1, 8)? {
                    spectrum(u, 0.5)?
                } else {
                    Spectrum::ZERO
                };
                l.with_colors(ambient, i, spectrum(u, 2.0)?)
            }
            other => other,
        };
        if let Ok(l) = light {
            lights.push(l);
        }
    }
    let Ok(scene) = Scene::new(spectrum(u, 0.5)?, &lights) else {
        return Ok(false);
    };
    let nu = f64::from(u.int_in_range(0u32..=2000)?);
    let Ok(m) = Material::new(spectrum(u, 1.0)?, spectrum(u, 1.0)?, spectrum(u, 1.0)?, nu) else {
        return Ok(false);
    };
    let m = if bool::arbitrary(u)? {
        m.with_specular_model(phong::Specular::BlinnPhong)
    } else {
        m
    };
    // Emission (decision 15) in a third of the scenes.
    let m = if u.ratio(1, 3)? {
        let Ok(m) = m.with_emission(spectrum(u, 1.0)?) else {
            return Ok(false);
        };
        m
    } else {
        m
    };
    let Ok(shader) = fixed::Shader::<3, 4>::new(&scene, &m) else {
        return Ok(false);
    };
    let (Ok(p), Ok(e)) = (
        Point::from_raw(raw_point(u)?),
        Point::from_raw(raw_point(u)?),
    ) else {
        return Ok(false);
    };
    let n = Direction::from_raw([i32::arbitrary(u)?, i32::arbitrary(u)?, i32::arbitrary(u)?]);
    macro_rules! every_set {
        ($e:ty, $name:expr) => {
            // Each set checks a subset of what Full checked: it binds too.
            let set = fixed::Shader::<3, 4, $e>::new(&scene, &m);
            let _ = set
                .expect("a set's binding checks less than Full's")
                .shade(p, n, e);
        };
    }
    crate::for_each_compile_time_effect_set!(every_set);
    let got = shader.shade(p, n, e);
    let (pf, ef) = (v(p.raw()), v(e.raw()));
    let nf = Vec3::new(
        f64::from(n.raw()[0]),
        f64::from(n.raw()[1]),
        f64::from(n.raw()[2]),
    );
    let exact = scene.shade(&m, pf, nf, ef);
    // The bound B per band, and well-posedness.
    let bound = scene.shader(&m).bound(pf);
    let mut well_posed = nu <= 1000.0 && (ef - pf).length() >= 1.0 / 1024.0;
    let mut distance = [0.0f64; 3];
    let (mut spots, mut switchable) = ([0.0f64; 3], [0.0f64; 3]);
    for l in &lights {
        // The direction towards the light and its attenuation alone.
        let (r, att) = match *l.source() {
            phong::Source::Point {
                position,
                attenuation: a,
            } => {
                let d = (position - pf).length();
                well_posed &= d >= 1.0 / 1024.0;
                // The distance is rounded to Q8.24 (2⁻²⁵), which moves f by up to
                // f²·(c1 + 2·c2·d)·2⁻²⁵ (doubled for margin; f = 1/x, df = f²·dx).
                let f = a.factor(d);
                let df = f * f * (a.linear() + 2.0 * a.quadratic() * d) * 2f64.powi(-24);
                for b in 0..3 {
                    distance[b] += df * crate::share(l, &m, b);
                }
                ((position - pf).normalize(), f)
            }
            phong::Source::Directional { towards_light } => (towards_light, 1.0),
            _ => unimplemented!("a light kind this code does not know"),
        };
        // The cone's error, of the light's unspotted share; its edge is a discontinuity.
        let (sigma, edge) = spot_error(l, r);
        well_posed &= edge >= 1e-3;
        // Within the kernel's cosine error of an OpenGL cone's edge (2⁻²², and the cutoff's
        // cosine rounded to 2⁻²⁹; here 2⁻²⁰ for margin) the spot factor may switch: B itself
        // is discontinuous there (a fuzz finding: cutoff 0, whose cosine 1 the Q28 cosine of a
        // direction 2·10⁻¹⁰ off the axis also reaches), so the light's whole share may too.
        let switches = edge < 2f64.powi(-20);
        for b in 0..3 {
            let share = att * crate::share(l, &m, b);
            spots[b] += sigma * share;
            if switches {
                switchable[b] += share;
            }
        }
        well_posed &= nf.length() == 0.0 || nf.normalize().dot(r).abs() >= 1e-3;
        // Blinn–Phong's half vector is ill-conditioned where light and eye are nearly opposite.
        well_posed &= m.specular_model() == phong::Specular::Phong
            || (r.normalize() + (ef - pf).normalize()).length() >= 0.1;
    }
    for b in 0..3 {
        let x = f64::from(got[b]) / ONE;
        // Relative: the cosines' error (the mirror cosine 2(n·r)(n·v) − r·v sums three Q28
        // dot products of Q30 vectors, each truncating 9 units of 2⁻²⁸ plus the unit
        // vectors' 2⁻²⁶: about 2⁻²²·³, so ν·2⁻²¹ with margin, times ν through t^ν); absolute:
        // each light's two band products truncate by up to 3 units of 2⁻²⁴, the ambient
        // product and the emission round by ½ each.
        let units = 6.0 * lights.len() as f64 + 1.0;
        let tol = bound[b] * (2f64.powi(-20) + nu * 2f64.powi(-21))
            + units * 2f64.powi(-24)
            + distance[b]
            + spots[b];
        // The exact value is at most B (decision 9), so the fixed one is within tol of it (and
        // of a switching cone's share).
        assert!(
            x <= bound[b] + tol + switchable[b],
            "band {b}: {x} above B = {} (tol {tol:e}), nu {nu}, exact {} in p {pf:?} n {nf:?} e {ef:?} lights {lights:?} m {m:?}",
            bound[b],
            exact[b]
        );
        if well_posed {
            assert!(
                (x - exact[b]).abs() <= tol,
                "band {b}: fixed {x} vs f64 {} (tol {tol:e}) in p {pf:?} n {nf:?} e {ef:?} lights {lights:?} m {m:?}",
                exact[b]
            );
        }
    }
    for gamma in [Gamma::Linear, Gamma::Table28] {
        let o = LedOutput::<f64>::new()
            .with_gamma(gamma)
            .keep_lit(bool::arbitrary(u)?);
        let Ok(o) = o.with_brightness(unit(u, 1.0)?) else {
            continue;
        };
        let fo = fixed::Output::new(&o).unwrap();
        let (a, b) = (
            fo.encode(got),
            o.encode(Spectrum::from(got.map(|x| f64::from(x) / ONE))),
        );
        for k in 0..3 {
            // One step, and for Table28 one step before the table (the table's step after).
            let limit = if gamma == Gamma::Table28 { 8 } else { 1 };
            assert!(a[k].abs_diff(b[k]) <= limit, "output {k}: {a:?} vs {b:?}");
        }
        let _ = fo.encode_rgbw(got);
    }
    Ok(true)
}
