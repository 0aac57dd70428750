//! The benches' scene: `count` attenuated point lights and the material, as phong and the glam
//! peers (`peer.rs`) see them, and the workloads' points as either crate's vectors.
#![allow(dead_code, reason = "each bench uses what it needs")]

use super::peer;
use phong::{Attenuation, Light, Material, Spectrum, Vec3};
use phong_testkit::workloads::{C, INTENSITY, RA, RD, RW, light_positions};

pub fn v3(a: &[[f32; 3]]) -> Vec<Vec3<f32>> {
    a.iter().map(|&p| Vec3::from(p)).collect()
}

pub fn g3(a: &[[f32; 3]]) -> Vec<glam::Vec3> {
    a.iter().map(|&p| glam::Vec3::from(p)).collect()
}

/// One scene as phong and the peer see it: `count` attenuated point lights.
pub struct Setup {
    pub lights: Vec<Light<f32, 3>>,
    pub peer_lights: Vec<(glam::Vec3, glam::Vec3)>,
    pub material: Material<f32, 3>,
    pub peer_material: peer::Material<glam::Vec3, f32>,
}

pub fn setup(count: usize, nu: f32) -> Setup {
    let positions = light_positions(count);
    let clamped = Attenuation::clamped(C[0], C[1], C[2]).unwrap();
    Setup {
        lights: positions
            .iter()
            .map(|&p| Light::point(Vec3::from(p), Spectrum::splat(INTENSITY), clamped).unwrap())
            .collect(),
        peer_lights: positions
            .iter()
            .map(|&p| (glam::Vec3::from(p), glam::Vec3::splat(INTENSITY)))
            .collect(),
        material: Material::new(RA.into(), RD.into(), RW.into(), nu).unwrap(),
        peer_material: peer::Material {
            ambient: RA.into(),
            diffuse: RD.into(),
            specular: RW.into(),
            shininess: nu,
        },
    }
}
