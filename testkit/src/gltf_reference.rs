//! glTF's punctual lights transcribed from the text of `KHR_lights_punctual` (the extension's
//! README: "Light Types", "Range Property", "Inner and Outer Cone Angles" and its sample
//! implementation), in double-double, from glTF's own fields — not from phong's code or its
//! mapping (`phong::gltf`). What the specification says, in the order it says it:
//!
//! - *directional*: "light ... emitted in the direction of the local −z axis"; its intensity
//!   (lux) times its colour reaches every point unattenuated;
//! - *point*: "emits light in all directions from its position"; intensity (candela) times
//!   colour, "attenuated ... using the inverse square law": `/ d²`; with a `range`, the
//!   recommended window `max(min(1.0 − (current_distance / range)⁴, 1), 0) / current_distance²`;
//! - *spot*: a point light whose light is scaled by the sample's angular attenuation:
//!   `lightAngleScale = 1.0 / max(0.001, cos(innerConeAngle) − cos(outerConeAngle))`,
//!   `lightAngleOffset = −cos(outerConeAngle) · lightAngleScale`,
//!   `cd = dot(spotlightDir, normalizedLightVector)`,
//!   `angularAttenuation = saturate(cd · lightAngleScale + lightAngleOffset)`, squared.
//!
//! The incident light then enters the lecture's reflection as `I_l·f_l` (the lecture's terms,
//! the test kit's own [`reference`](crate::reference) functions).

use crate::dd::{self, Dd, V};
use crate::reference::{blinn_phong, phong};

/// One light as the glTF file holds it: its fields, and its node's world position and −z
/// axis, each the exact value of the scalar type under test.
#[derive(Clone, Debug)]
pub struct GltfLight {
    /// `"directional"`, `"point"` or `"spot"`.
    pub kind: &'static str,
    pub color: [f64; 3],
    pub intensity: f64,
    pub range: Option<f64>,
    pub inner: f64,
    pub outer: f64,
    pub position: [f64; 3],
    pub direction: [f64; 3],
}

/// The material and geometry, each the exact value of the scalar type under test.
#[derive(Clone, Debug)]
pub struct Surface {
    pub ambient_light: [f64; 3],
    pub ambient: [f64; 3],
    pub diffuse: [f64; 3],
    pub specular: [f64; 3],
    pub shininess: f64,
    pub blinn: bool,
    pub point: [f64; 3],
    pub normal: [f64; 3],
    pub eye: [f64; 3],
}

/// `cos x` for `|x| ≤ 2` by its Taylor series in double-double (the terms fall below 2⁻¹¹⁰
/// by the 24th).
pub fn cos(x: Dd) -> Dd {
    let x2 = x * x;
    let (mut term, mut sum) = (Dd::ONE, Dd::ONE);
    for k in 1..=24 {
        let k = f64::from(k);
        term = Dd::ZERO - term * x2 / Dd::from((2.0 * k - 1.0) * (2.0 * k));
        sum = sum + term;
    }
    sum
}

/// The light arriving at `p` from `light` per band, as the extension defines it; `None` for a
/// positional light at `p` (no direction: glTF's formula is undefined there). Also the unit
/// vector from `p` towards the light.
pub fn incident(light: &GltfLight, p: V) -> Option<([Dd; 3], V)> {
    let colour = light.color.map(|c| Dd::from(c) * Dd::from(light.intensity));
    let (spot_dir, _) = dd::normalize(dd::vdd(light.direction))?;
    if light.kind == "directional" {
        let towards = dd::vscale(spot_dir, Dd::from(-1.0));
        return Some((colour, towards));
    }
    let (towards, d) = dd::normalize(dd::vsub(dd::vdd(light.position), p))?;
    let mut att = Dd::ONE / (d * d);
    if let Some(range) = light.range {
        let q = d / Dd::from(range);
        let q4 = q * q * q * q;
        att = att * (Dd::ONE - q4).min(Dd::ONE).max(Dd::ZERO);
    }
    if light.kind == "spot" {
        let (ci, co) = (cos(Dd::from(light.inner)), cos(Dd::from(light.outer)));
        let scale = Dd::ONE / (ci - co).max(Dd::from(0.001));
        let offset = Dd::ZERO - co * scale;
        // normalizedLightVector: from the light to the point.
        let cd = dd::dot(spot_dir, dd::vscale(towards, Dd::from(-1.0)));
        let a = (cd * scale + offset).clamp01();
        att = att * a * a;
    }
    Some((colour.map(|c| c * att), towards))
}

/// The lecture's model lit by glTF's lights: `I_a·R_a + Σ_l L_l·(R_d·max(0, n̂·r̂) + R_w·S_l)`
/// with `L_l` = [`incident`], per band, in double-double.
pub fn shade(lights: &[GltfLight], s: &Surface) -> [Dd; 3] {
    let p = dd::vdd(s.point);
    let n = dd::normalize(dd::vdd(s.normal)).map(|(n, _)| n);
    let v = dd::vsub(dd::vdd(s.eye), p);
    let nu = Dd::from(s.shininess);
    let mut out: [Dd; 3] =
        core::array::from_fn(|i| Dd::from(s.ambient_light[i]) * Dd::from(s.ambient[i]));
    for light in lights {
        let (Some((l, r)), Some(n)) = (incident(light, p), n) else {
            continue;
        };
        let c = dd::dot(n, r);
        if c.hi <= 0.0 {
            continue;
        }
        let spec = if s.blinn {
            blinn_phong(n, r, v, nu)
        } else {
            phong(n, r, v, nu)
        };
        for i in 0..3 {
            out[i] = out[i]
                + l[i] * (Dd::from(s.diffuse[i]) * c.min(Dd::ONE) + Dd::from(s.specular[i]) * spec);
        }
    }
    out
}
