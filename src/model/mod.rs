//! Layer `model`: the lecture's terms as pure functions ([`ambient`](crate::ambient),
//! [`lambert`](crate::lambert), [`mirror`](crate::mirror), [`phong`](crate::phong),
//! [`attenuation`](crate::attenuation)) and the validated data they read
//! ([`Light`](crate::Light), [`Material`](crate::Material), [`Scene`](crate::Scene),
//! [`Error`](crate::Error)), with [`Effects`](crate::Effects): which terms the data can make
//! non-zero. Built on `math` only.

pub(crate) mod ambient;
pub(crate) mod attenuation;
pub(crate) mod cone;
pub(crate) mod effects;
pub(crate) mod error;
pub(crate) mod lambert;
pub(crate) mod light;
pub(crate) mod material;
pub(crate) mod mirror;
pub(crate) mod scene;
pub(crate) mod specular;
pub(crate) mod viewer;
