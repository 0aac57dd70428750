//! the crate docs' model evaluated in double-double on the exact binary values of the inputs: the
//! yardstick for the f32 and f64 evaluators and term functions.

use crate::dd::{self, Dd, V};
use crate::{Case, SourceSpec, v, v64};
use phong::{Real, Vec3};

/// The exact `T` value of an f64 descriptor coordinate, in dd.
fn exact<T: Real>(x: f64) -> Dd {
    Dd::from(T::from_f64(x).to_f64())
}

fn exact_v<T: Real>(a: [f64; 3]) -> V {
    dd::vdd(v64(v::<T>(a)))
}

/// The attenuation factor in dd for coefficients `c` at distance `d`.
pub fn attenuation(c: [Dd; 3], opengl: bool, d: Dd) -> Dd {
    if d.hi > 1e100 {
        // d² would leave f64's range: f = (1/d)·1/(c0/d + c1 + c2·d). Usually f < 1 here, but
        // not with c1 = c2 = 0 and c0 < 1 (f = 1/c0): the clamp still applies.
        let inv = Dd::ONE / d;
        let f = inv * (Dd::ONE / (c[0] * inv + c[1] + c[2] * d));
        return if opengl { f } else { f.min(Dd::ONE) };
    }
    let den = c[0] + c[1] * d + c[2] * d * d;
    if opengl {
        Dd::ONE / den
    } else if den.hi <= 1.0 {
        Dd::ONE // also covers den = 0 (c0 = 0 at d = 0)
    } else {
        Dd::ONE / den
    }
}

/// glTF's range window `clamp(1 − (d/r)⁴, 0, 1)` in dd (decision 17).
pub fn window(r: Dd, d: Dd) -> Dd {
    let t = d / r;
    if t.hi >= 1.0 {
        return Dd::ZERO; // also where t⁴ would overflow
    }
    let t2 = t * t;
    Dd::ONE - t2 * t2
}

/// `clamp(cos, 0, 1)^ν` with `x⁰ = 1`.
pub fn power(cos: Dd, nu: Dd) -> Dd {
    cos.clamp01().powf(nu)
}

/// Phong's factor on the directions of `n`, `r`, `v` (0 when `n·r ≤ 0`).
pub fn phong(n: V, r: V, v: V, nu: Dd) -> Dd {
    let (Some((n, _)), Some((r, _)), Some((v, _))) =
        (dd::normalize(n), dd::normalize(r), dd::normalize(v))
    else {
        return Dd::ZERO;
    };
    let c = dd::dot(n, r);
    if c.hi <= 0.0 {
        return Dd::ZERO;
    }
    let s = dd::vsub(dd::vscale(n, c + c), r);
    power(dd::dot(v, s), nu)
}

/// Blinn–Phong's factor on the directions of `n`, `r`, `v` (0 when `n·r ≤ 0`).
pub fn blinn_phong(n: V, r: V, v: V, nu: Dd) -> Dd {
    let (Some((n, _)), Some((r, _)), Some((v, _))) =
        (dd::normalize(n), dd::normalize(r), dd::normalize(v))
    else {
        return Dd::ZERO;
    };
    if dd::dot(n, r).hi <= 0.0 {
        return Dd::ZERO;
    }
    let cos = dd::normalize(dd::vadd(r, v)).map_or(Dd::ZERO, |(h, _)| dd::dot(n, h));
    power(cos, nu)
}

/// The spot factor (decision 16) in dd for the unit direction `r` towards the light, from
/// the cone as `T` stores it: its unit axis `â` exactly as the descriptor holds it, and
/// `cos(cutoff)`, `scale` and `cos(outer)` as the crate's constructor rounds them (those are
/// the documented inputs); then `c = −r·â` and OpenGL's `c ≥ cos(cutoff) ? c^e : 0` or glTF's
/// `clamp((c − cos(outer))·scale, 0, 1)²`, exactly.
pub fn spot<T: Real>(cone: &crate::ConeSpec, r: V) -> Dd {
    let axis = exact_v::<T>(cone.axis());
    let c = Dd::ZERO - dd::dot(r, axis);
    match *cone.build::<T>().shape() {
        phong::ConeShape::Gl {
            exponent,
            cos_cutoff,
            ..
        } => {
            let inside = c.hi > cos_cutoff.to_f64() || (c.hi == cos_cutoff.to_f64() && c.lo >= 0.0);
            if inside {
                power(c, Dd::from(exponent.to_f64()))
            } else {
                Dd::ZERO
            }
        }
        phong::ConeShape::Smooth {
            scale, cos_outer, ..
        } => {
            let t = ((c - Dd::from(cos_outer.to_f64())) * Dd::from(scale.to_f64())).clamp01();
            t * t
        }
        _ => unimplemented!("a cone shape this code does not know"),
    }
}

/// One light as a point sees it, in dd: its intensities (`I_l` or OpenGL's `d_cl`, `s_cl`,
/// `a_cl`), its factor `f_l`, whether it reaches the point at all (a direction and a normal
/// exist), and (where it reaches the point from in front) the cosine factor and the specular
/// factor.
struct Seen {
    il: [Dd; 3],
    is: [Dd; 3],
    ia: [Dd; 3],
    f: Dd,
    reaches: bool,
    lit: Option<(Dd, Dd)>,
}

/// Every light of `case` as its point sees it, as `T` sees the inputs.
fn seen<T: Real>(case: &Case) -> Vec<Seen> {
    let m = &case.material;
    let nu = exact::<T>(m.shininess);
    let p = exact_v::<T>(case.point);
    let normal = dd::normalize(exact_v::<T>(case.normal)).map(|(n, _)| n);
    // Decision 19: towards the eye, or the direction of a viewer at infinity.
    let to_eye = if case.infinite {
        exact_v::<T>(case.eye)
    } else {
        dd::vsub(exact_v::<T>(case.eye), p)
    };
    let to_eye = dd::normalize(to_eye).map(|(e, _)| e);
    let mut out = Vec::new();
    for light in &case.lights {
        let il = light.intensity.map(exact::<T>);
        // Decision 20: `s_cl` and `a_cl` set apart, or the lecture's `I_l` and 0.
        let [ia, is] = light.ambient_specular().map(|b| b.map(exact::<T>));
        let (r, f) = match light.source {
            SourceSpec::Directional { towards } => match dd::normalize(exact_v::<T>(towards)) {
                Some((r, _)) => (Some(r), Dd::ONE),
                None => (None, Dd::ZERO),
            },
            SourceSpec::Point {
                position,
                c,
                opengl,
                range,
            } => match dd::normalize(dd::vsub(exact_v::<T>(position), p)) {
                Some((r, d)) => {
                    let f = attenuation(c.map(exact::<T>), opengl, d);
                    (
                        Some(r),
                        range.map_or(f, |range| f * window(exact::<T>(range), d)),
                    )
                }
                None => (None, Dd::ZERO),
            },
        };
        let f = match (&light.cone, r) {
            (Some(cone), Some(r)) => f * spot::<T>(cone, r),
            _ => f,
        };
        let lit = match (normal, r) {
            (Some(n), Some(r)) if dd::dot(n, r).hi > 0.0 => {
                let s = match to_eye {
                    None => Dd::ZERO,
                    Some(e) if m.blinn => blinn_phong(n, r, e, nu),
                    Some(e) => phong(n, r, e, nu),
                };
                Some((dd::dot(n, r).min(Dd::ONE), s))
            }
            _ => None,
        };
        // GL 2.1 §2.14.1: the light's ambient part `att·spot·a_cl·a_cm` wherever it has a
        // direction, with or without a normal (decision 20).
        let reaches = r.is_some();
        out.push(Seen {
            il,
            is,
            ia,
            f,
            reaches,
            lit,
        });
    }
    out
}

/// The model's output and the crate docs' decision 9's bound B per band, in dd, for `case` as `T` sees it.
pub fn shade<T: Real>(case: &Case) -> ([Dd; 3], [Dd; 3]) {
    let [primary, secondary, bound] = separate::<T>(case);
    (core::array::from_fn(|i| primary[i] + secondary[i]), bound)
}

/// OpenGL's primary colour (emission, ambient, the lights' ambient parts and diffuse light)
/// and secondary colour (specular light) per band (the crate docs' decision 21), and the bound
/// B, in dd, for `case` as `T` sees it.
pub fn separate<T: Real>(case: &Case) -> [[Dd; 3]; 3] {
    let ia = case.ambient.map(exact::<T>);
    let m = &case.material;
    let (e, ra, rd, rw) = (
        m.emission.map(exact::<T>),
        m.ambient.map(exact::<T>),
        m.diffuse.map(exact::<T>),
        m.specular.map(exact::<T>),
    );
    // Decision 15: the emission E, added unchanged.
    let mut primary: [Dd; 3] = core::array::from_fn(|i| e[i] + ia[i] * ra[i]);
    let mut secondary = [Dd::ZERO; 3];
    let mut bound = primary;
    for l in seen::<T>(case) {
        let f = l.f;
        for i in 0..3 {
            // I·R first: double-double has f64's exponent range, so f·I can underflow
            // where the whole product does not.
            bound[i] = bound[i] + (l.ia[i] * ra[i] + l.il[i] * rd[i] + l.is[i] * rw[i]) * f;
            if l.reaches {
                primary[i] = primary[i] + l.ia[i] * ra[i] * f;
            }
        }
        if let Some((lambert, s)) = l.lit {
            for i in 0..3 {
                primary[i] = primary[i] + l.il[i] * rd[i] * lambert * f;
                secondary[i] = secondary[i] + l.is[i] * rw[i] * s * f;
            }
        }
    }
    [primary, secondary, bound]
}

/// The light sums `A = I_a + Σ f·a_cl`, `D = Σ f·I·λ`, `S = Σ f·s_cl·S` per band, in dd, for
/// `case` as `T` sees it, and their bound `Σ f_l·max(I_l, s_cl, a_cl)` (the largest value
/// each light can add to any of them).
pub fn light_sums<T: Real>(case: &Case) -> [[Dd; 3]; 4] {
    let mut a = case.ambient.map(exact::<T>);
    let (mut d, mut s, mut bound) = ([Dd::ZERO; 3], [Dd::ZERO; 3], [Dd::ZERO; 3]);
    for l in seen::<T>(case) {
        let f = l.f;
        for i in 0..3 {
            bound[i] = bound[i] + l.il[i].max(l.is[i]).max(l.ia[i]) * f;
            if l.reaches {
                a[i] = a[i] + l.ia[i] * f;
            }
            if let Some((lambert, spec)) = l.lit {
                d[i] = d[i] + l.il[i] * lambert * f;
                s[i] = s[i] + l.is[i] * spec * f;
            }
        }
    }
    [a, d, s, bound]
}

/// The reference for the term functions' vector inputs, exact in dd.
pub fn vec_dd<T: Real>(a: Vec3<T>) -> V {
    dd::vdd(v64(a))
}
