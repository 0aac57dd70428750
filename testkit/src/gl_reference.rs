//! OpenGL 2.1's lighting equation (§2.14.1, "Lighting"), transcribed from the specification's
//! text in double-double, for the GL front end's tests: not from phong's code, and sharing
//! nothing with `reference.rs` but the double-double arithmetic. The symbols are GL's:
//!
//! ```text
//! c_pri = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·(a_cm·a_cli + (n ⊙ VP_pli)·d_cm·d_cli)
//! c_sec = Σ_i att_i·spot_i·f_i·(n ⊙ ĥ_i)^s_rm·s_cm·s_cli        (GL_SEPARATE_SPECULAR_COLOR)
//! c     = c_pri + c_sec                                          (GL_SINGLE_COLOR)
//!
//! x ⊙ y  = max(x·y, 0) of unit vectors;  0⁰ = 1 (§2.1.1)
//! VP_pli = the unit vector from the vertex V to the light's position P_pli (w ≠ 0), or the
//!          direction of P_pli (w = 0)
//! ĥ_i    = normalize(VP_pli + VP_e), VP_e the unit vector from V to the eye (0, 0, 0) for a
//!          local viewer, (0, 0, 1) otherwise
//! f_i    = 1 where n ⊙ VP_pli ≠ 0, else 0
//! att_i  = 1 / (k_0i + k_1i·‖VP_pli‖ + k_2i·‖VP_pli‖²) for w ≠ 0 (‖·‖ the distance), else 1
//! spot_i = (P_pli V ⊙ ŝ_dli)^s_rli where c_rli ≠ 180 and P_pli V · ŝ_dli ≥ cos(c_rli),
//!          0 where c_rli ≠ 180 and it is below, 1 where c_rli = 180
//!          (P_pli V the unit vector from the light to V; −VP_pli for a light at infinity)
//! ```
//!
//! With `GL_LIGHT_MODEL_TWO_SIDE` a back-facing vertex is lit with the back material and
//! `−n`. The normal is normalised (`GL_NORMALIZE`); colours are RGB (alpha is the material's diffuse
//! alpha, not lit). The bound is GL's largest value for the same lights,
//! `B = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·(a_cm·a_cli + d_cm·d_cli + s_cm·s_cli)` per band.

use crate::Rng;
use crate::dd::{self, Dd, V};

/// One light's parameters (RGB colours; the position with its `w`).
#[derive(Clone, Debug)]
pub struct GlLight {
    pub ambient: [f64; 3],
    pub diffuse: [f64; 3],
    pub specular: [f64; 3],
    pub position: [f64; 4],
    pub spot_direction: [f64; 3],
    pub spot_exponent: f64,
    pub spot_cutoff: f64,
    pub attenuation: [f64; 3],
}

/// One material's parameters.
#[derive(Clone, Debug)]
pub struct GlMaterial {
    pub ambient: [f64; 3],
    pub diffuse: [f64; 3],
    pub specular: [f64; 3],
    pub emission: [f64; 3],
    pub shininess: f64,
}

/// A vertex lit by a light model, its lights and a material, in eye coordinates.
#[derive(Clone, Debug)]
pub struct GlScene {
    /// `GL_LIGHT_MODEL_AMBIENT`, `a_cs`.
    pub ambient: [f64; 3],
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    pub local_viewer: bool,
    pub lights: Vec<GlLight>,
    pub material: GlMaterial,
    /// `GL_LIGHT_MODEL_TWO_SIDE`, and the back material it reads.
    pub two_side: bool,
    pub back_material: GlMaterial,
    /// The vertex belongs to a back-facing polygon (the rasteriser's facing).
    pub back_face: bool,
    pub vertex: [f64; 3],
    pub normal: [f64; 3],
}

impl GlScene {
    /// The material and the normal GL lights the vertex with: "If two-sided lighting is in
    /// effect, … the back color is computed using back material parameters and −n" (the
    /// front colour otherwise, for both facings).
    pub fn lit_side(&self) -> (&GlMaterial, [f64; 3]) {
        if self.two_side && self.back_face {
            (&self.back_material, self.normal.map(|c| -c))
        } else {
            (&self.material, self.normal)
        }
    }
}

/// `x ⊙ y` of unit vectors.
fn odot(x: V, y: V) -> Dd {
    dd::dot(x, y).max(Dd::ZERO)
}

/// `base^e` for `base ≥ 0`, with `0⁰ = 1`.
fn pow(base: Dd, e: f64) -> Dd {
    base.powf(Dd::from(e))
}

/// `cos` of `degrees`, to f64's precision (the cone test's edge; GL says nothing finer).
fn cos_degrees(degrees: f64) -> Dd {
    Dd::from(degrees.to_radians().cos())
}

/// GL's lighting of `s`: `[c_pri, c_sec, B]` per band, unclamped.
pub fn lighting(s: &GlScene) -> [[Dd; 3]; 3] {
    let (m, normal) = s.lit_side();
    let d3 = |a: [f64; 3]| a.map(Dd::from);
    let (e, a_cm, d_cm, s_cm) = (d3(m.emission), d3(m.ambient), d3(m.diffuse), d3(m.specular));
    let a_cs = d3(s.ambient);
    let v = dd::vdd(s.vertex);
    let n = dd::normalize(dd::vdd(normal)).map(|(n, _)| n);
    let vp_e = if s.local_viewer {
        dd::normalize(dd::vsub(dd::vdd([0.0; 3]), v)).map(|(u, _)| u)
    } else {
        Some(dd::vdd([0.0, 0.0, 1.0]))
    };
    let mut pri: [Dd; 3] = core::array::from_fn(|b| e[b] + a_cm[b] * a_cs[b]);
    let mut sec = [Dd::ZERO; 3];
    let mut bound = pri;
    for l in &s.lights {
        let [x, y, z, w] = l.position;
        // VP_pli and the distance ‖VP_pli‖ (none for a light at infinity).
        let (vp, distance) = if w == 0.0 {
            (dd::normalize(dd::vdd([x, y, z])).map(|(u, _)| u), None)
        } else {
            let w = Dd::from(w);
            let p = [Dd::from(x) / w, Dd::from(y) / w, Dd::from(z) / w];
            match dd::normalize(dd::vsub(p, v)) {
                Some((u, d)) => (Some(u), Some(d)),
                None => (None, None),
            }
        };
        let Some(vp) = vp else { continue }; // the vertex at the light: no direction
        let att = match distance {
            None => Dd::ONE,
            Some(d) => {
                let [k0, k1, k2] = l.attenuation.map(Dd::from);
                Dd::ONE / (k0 + k1 * d + k2 * d * d)
            }
        };
        let spot = if l.spot_cutoff == 180.0 {
            Dd::ONE
        } else {
            let s_d = dd::normalize(dd::vdd(l.spot_direction))
                .expect("a spot direction")
                .0;
            let pv = vp.map(|c| -c); // P_pli V, from the light to the vertex
            let c = dd::dot(pv, s_d);
            if c >= cos_degrees(l.spot_cutoff) {
                pow(c.max(Dd::ZERO), l.spot_exponent)
            } else {
                Dd::ZERO
            }
        };
        let k = att * spot;
        let (a_cl, d_cl, s_cl) = (d3(l.ambient), d3(l.diffuse), d3(l.specular));
        for b in 0..3 {
            bound[b] = bound[b] + k * (a_cm[b] * a_cl[b] + d_cm[b] * d_cl[b] + s_cm[b] * s_cl[b]);
        }
        // Without a normal GL's dot products are 0: the ambient part alone.
        let (n_vp, specular) = match n {
            Some(n) => {
                let n_vp = odot(n, vp);
                let f = if n_vp.hi != 0.0 { Dd::ONE } else { Dd::ZERO };
                let h = vp_e.and_then(|e| dd::normalize(dd::vadd(vp, e)).map(|(h, _)| h));
                let spec = match h {
                    Some(h) => f * pow(odot(n, h), m.shininess),
                    None => Dd::ZERO,
                };
                (n_vp, spec)
            }
            None => (Dd::ZERO, Dd::ZERO),
        };
        for b in 0..3 {
            pri[b] = pri[b] + k * (a_cm[b] * a_cl[b] + n_vp * d_cm[b] * d_cl[b]);
            sec[b] = sec[b] + k * specular * s_cm[b] * s_cl[b];
        }
    }
    [pri, sec, bound]
}

/// How well posed a scene is for an error measurement against `B`: no light within
/// `margin` of grazing, of the cone's edge, or with a half vector shorter than 0.1 (where
/// phong's and GL's values may switch between 0 and a whole term, or the half vector is
/// ill-conditioned), and no vertex within `margin` of a light.
pub fn well_posed(s: &GlScene, margin: f64) -> bool {
    let v = dd::vdd(s.vertex);
    let Some((n, _)) = dd::normalize(dd::vdd(s.lit_side().1)) else {
        return false;
    };
    let e = if s.local_viewer {
        dd::normalize(dd::vsub(dd::vdd([0.0; 3]), v)).map(|(u, _)| u)
    } else {
        Some(dd::vdd([0.0, 0.0, 1.0]))
    };
    let Some(e) = e else { return false };
    s.lights.iter().all(|l| {
        let [x, y, z, w] = l.position;
        let vp = if w == 0.0 {
            dd::normalize(dd::vdd([x, y, z]))
        } else {
            dd::normalize(dd::vsub(dd::vdd([x / w, y / w, z / w]), v))
        };
        let Some((vp, d)) = vp else { return false };
        let cone_ok = l.spot_cutoff == 180.0 || {
            let s_d = dd::normalize(dd::vdd(l.spot_direction)).unwrap().0;
            let c = dd::dot(vp.map(|c| -c), s_d).to_f64();
            (c - l.spot_cutoff.to_radians().cos()).abs() > margin
        };
        let half = dd::dot(dd::vadd(vp, e), dd::vadd(vp, e)).sqrt().to_f64();
        (w == 0.0 || d.to_f64() > margin)
            && dd::dot(n, vp).to_f64().abs() > margin
            && cone_ok
            && half >= 0.1
    })
}

/// A random GL scene: 1–4 lights (a third at infinity; positional ones with `w` a power of
/// two, so that `(x, y, z)/w` is exact; half with a cone, its exponent 0 or 128 a fifth of the
/// time each, its axis towards the vertices' region), GL-style colours (a light's specular
/// colour its diffuse one half of the time, an ambient colour half of the time), attenuation
/// `(1, 0, 0)` two times in five, shininess 0 or 128 a tenth of the time each and otherwise in
/// `[1, 128]`, an emission a third of the time, a local viewer half of the time, two-sided
/// lighting half of the time and a back face half of the time (each side's material drawn);
/// the vertex in `[−1, 1]³`, the normal any direction.
pub fn draw(rng: &mut Rng) -> GlScene {
    let lights = (0..1 + rng.next_u64() % 4)
        .map(|_| {
            let w = if rng.coin(1.0 / 3.0) {
                0.0
            } else {
                [1.0, 1.0, 2.0, 0.5, 4.0][(rng.next_u64() % 5) as usize]
            };
            let at = rng.vec_in(5.0);
            let position = if w == 0.0 {
                [at[0], at[1], at[2], 0.0]
            } else {
                [at[0] * w, at[1] * w, at[2] * w, w]
            };
            let diffuse = rng.bands(1.5);
            let specular = if rng.coin(0.5) {
                diffuse
            } else {
                rng.bands(1.5)
            };
            let ambient = if rng.coin(0.5) {
                rng.bands(0.5)
            } else {
                [0.0; 3]
            };
            let cone = rng.coin(0.5);
            let toward = rng.vec_in(1.0);
            let spot_direction = if w == 0.0 {
                [-at[0] + toward[0], -at[1] + toward[1], -at[2] + toward[2]]
            } else {
                [toward[0] - at[0], toward[1] - at[1], toward[2] - at[2]]
            };
            let spot_exponent = match rng.next_u64() % 5 {
                0 => 0.0,
                1 => 128.0,
                _ => rng.range(0.0, 128.0),
            };
            let attenuation = if rng.coin(0.4) {
                [1.0, 0.0, 0.0]
            } else {
                [
                    rng.range(0.05, 2.0),
                    rng.range(0.0, 1.0),
                    rng.range(0.0, 0.5),
                ]
            };
            GlLight {
                ambient,
                diffuse,
                specular,
                position,
                spot_direction,
                spot_exponent,
                spot_cutoff: if cone { rng.range(5.0, 90.0) } else { 180.0 },
                attenuation,
            }
        })
        .collect();
    let shininess = match rng.next_u64() % 10 {
        0 => 0.0,
        1 => 128.0,
        _ => rng.range(1.0, 128.0),
    };
    let material = material(rng, shininess);
    let back_shininess = rng.range(1.0, 128.0);
    GlScene {
        ambient: rng.bands(0.5),
        local_viewer: rng.coin(0.5),
        lights,
        material,
        two_side: rng.coin(0.5),
        back_material: self::material(rng, back_shininess),
        back_face: rng.coin(0.5),
        vertex: rng.vec_in(1.0),
        normal: rng.unit_vec(),
    }
}

/// A random material with shininess `shininess`: coefficients in `[0, 1]`, an emission a
/// third of the time.
fn material(rng: &mut Rng, shininess: f64) -> GlMaterial {
    GlMaterial {
        ambient: rng.bands(1.0),
        diffuse: rng.bands(1.0),
        specular: rng.bands(1.0),
        emission: if rng.coin(1.0 / 3.0) {
            rng.bands(0.5)
        } else {
            [0.0; 3]
        },
        shininess,
    }
}

/// `s` with every value rounded to `T` (as the tested type sees it), in f64 again.
pub fn rounded<T: phong::Real>(s: &GlScene) -> GlScene {
    let r = |x: f64| T::from_f64(x).to_f64();
    let r3 = |a: [f64; 3]| a.map(r);
    GlScene {
        ambient: r3(s.ambient),
        local_viewer: s.local_viewer,
        lights: s
            .lights
            .iter()
            .map(|l| GlLight {
                ambient: r3(l.ambient),
                diffuse: r3(l.diffuse),
                specular: r3(l.specular),
                position: l.position.map(r),
                spot_direction: r3(l.spot_direction),
                spot_exponent: r(l.spot_exponent),
                spot_cutoff: r(l.spot_cutoff),
                attenuation: l.attenuation.map(r),
            })
            .collect(),
        material: rounded_material::<T>(&s.material),
        two_side: s.two_side,
        back_material: rounded_material::<T>(&s.back_material),
        back_face: s.back_face,
        vertex: r3(s.vertex),
        normal: r3(s.normal),
    }
}

/// `m` with every value rounded to `T`.
fn rounded_material<T: phong::Real>(m: &GlMaterial) -> GlMaterial {
    let r = |x: f64| T::from_f64(x).to_f64();
    GlMaterial {
        ambient: m.ambient.map(r),
        diffuse: m.diffuse.map(r),
        specular: m.specular.map(r),
        emission: m.emission.map(r),
        shininess: r(m.shininess),
    }
}
