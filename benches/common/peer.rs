//! The glam peers of the benches: the crate docs' formula written as a user would —
//! `normalize()`, an early return or `continue` when unlit, std's `powf` — in two forms:
//!
//! - [`shade`] / [`shade64`]: over a light slice (a renderer's scene), for the terms `A`, `D`,
//!   `S`, `F` (ambient, diffuse, specular, attenuation);
//! - [`single`] / [`single64`]: one fixed light, the whole body for it written out (a fixed
//!   scene, as firmware or a demo writes it): the form the compiler inlines into a plain loop
//!   and vectorises as far as `powf` lets it.
#![allow(dead_code, reason = "each bench uses the forms it compares")]

use glam::{DVec3, Vec3};

pub struct Material<V, S> {
    pub ambient: V,
    pub diffuse: V,
    pub specular: V,
    pub shininess: S,
}

macro_rules! peer {
    ($name:ident, $single:ident, $v:ty, $s:ty) => {
        #[inline]
        #[allow(
            clippy::too_many_arguments,
            reason = "the formula's inputs, as a user would pass them"
        )]
        pub fn $name<const A: bool, const D: bool, const S: bool, const F: bool>(
            ia: $v,
            lights: &[($v, $v)],
            m: &Material<$v, $s>,
            c: [$s; 3],
            p: $v,
            n: $v,
            eye: $v,
        ) -> $v {
            let mut out = if A { ia * m.ambient } else { <$v>::ZERO };
            if !(D || S) {
                return out;
            }
            let n = n.normalize();
            let v = if S { (eye - p).normalize() } else { <$v>::ZERO };
            for &(position, intensity) in lights {
                let to = position - p;
                let d = to.length();
                let r = to / d;
                let ndr = n.dot(r);
                if ndr <= 0.0 {
                    continue;
                }
                let mut reflected = if D {
                    m.diffuse * ndr.min(1.0)
                } else {
                    <$v>::ZERO
                };
                if S {
                    let s = 2.0 * ndr * n - r;
                    reflected += m.specular * v.dot(s).clamp(0.0, 1.0).powf(m.shininess);
                }
                let f = if F {
                    (1.0 / (c[0] + c[1] * d + c[2] * d * d)).min(1.0)
                } else {
                    1.0
                };
                out += f * intensity * reflected;
            }
            out
        }

        /// The full model for one attenuated point light `(position, intensity)`, written out.
        #[inline]
        #[allow(
            clippy::too_many_arguments,
            reason = "the formula's inputs, as a user would pass them"
        )]
        pub fn $single(
            ia: $v,
            light: ($v, $v),
            m: &Material<$v, $s>,
            c: [$s; 3],
            p: $v,
            n: $v,
            eye: $v,
        ) -> $v {
            let ambient = ia * m.ambient;
            let n = n.normalize();
            let to = light.0 - p;
            let d = to.length();
            let r = to / d;
            let ndr = n.dot(r);
            if ndr <= 0.0 {
                return ambient;
            }
            let v = (eye - p).normalize();
            let s = 2.0 * ndr * n - r;
            let spec = v.dot(s).clamp(0.0, 1.0).powf(m.shininess);
            let f = (1.0 / (c[0] + c[1] * d + c[2] * d * d)).min(1.0);
            ambient + f * light.1 * (m.diffuse * ndr.min(1.0) + m.specular * spec)
        }
    };
}

peer!(shade, single, Vec3, f32);
peer!(shade64, single64, DVec3, f64);
