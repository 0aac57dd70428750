//! How a [`Shader`](crate::Shader) chooses its kernel: from the data ([`FromData`]) or a
//! compile-time [`EffectSet`].

use crate::model::specular::{BlinnPhongLobe, Lobe, PhongLobe};
use crate::{EffectSet, Effects, Specular, Terms};

/// How a [`Shader`](crate::Shader) chooses the terms it evaluates: from the data ([`FromData`], the
/// default) or fixed at compile time (any [`EffectSet`]: [`Terms`], [`Full`](crate::Full), [`DiffuseOnly`](crate::DiffuseOnly),
/// …), chosen with [`Shader::effects`](crate::Shader::effects).
///
/// Implemented for [`FromData`] and every [`EffectSet`] (so for every [`Terms`]); its hidden
/// methods name crate-private types, so it cannot be implemented elsewhere.
pub trait Selection {
    /// The terms evaluated when the data can make `data` non-zero.
    fn terms(data: Effects) -> Effects;
    /// The kernel to run, settled once per binding.
    #[doc(hidden)]
    fn plan(data: Effects, model: Specular) -> Plan;
    /// Runs `call` with the kernel's compile-time parameters for `plan`.
    #[doc(hidden)]
    fn run<C: Call>(plan: Plan, call: C) -> C::Output;
}

/// The default [`Selection`]: the terms are settled from the scene's and the material's data
/// ([`Scene::effects`](crate::Scene::effects)), once per binding, and the kernel compiled for them runs. The results
/// are bit-identical to evaluating every term.
///
/// The choice is made among seven kernels: no light term (the constant part only), or Lambert
/// with no specular term, Phong or Blinn–Phong, each with or without attenuation and spot
/// lights (one dimension: a kernel with them runs a light without attenuation at `f = 1`
/// exactly, and one without a cone at `spot = 1`, so two more dimensions would add code
/// without changing a bit; a light without a cone costs one branch per light). The constant
/// part (the ambient product and the emission, summed once per binding) and the diffuse term
/// cost nothing to leave on (a constant, and one product per band next to the specular one),
/// so they are not kernel dimensions. Nor are the lights' ambient parts (OpenGL's `a_cl`,
/// [decision 20](crate#decisions-where-the-lecture-is-silent)): every lit kernel adds them
/// where the binding has them (settled once per binding, one branch per call, the sum out of
/// line), and a scene whose only light term they are runs a lit kernel (its diffuse term adds
/// exact zeros).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct FromData;

/// Which kernel a binding runs (crate-internal; public in a private module).
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plan {
    /// No light term.
    Unlit,
    /// Light terms: the specular lobe, if any, and whether attenuation is evaluated.
    Lit {
        /// `None`: no specular term.
        specular: Option<Specular>,
        /// Distance attenuation and spot lights' cones on.
        attenuation: bool,
    },
}

/// A kernel invocation, generic over the compile-time parameters (crate-internal).
#[doc(hidden)]
pub trait Call {
    /// What the kernel returns.
    type Output;
    /// Runs the kernel for the terms `E` and the lobe `L`.
    fn call<E: EffectSet, L: Lobe>(self) -> Self::Output;
}

impl Selection for FromData {
    #[inline]
    fn terms(data: Effects) -> Effects {
        data
    }

    fn plan(data: Effects, model: Specular) -> Plan {
        // The lights' ambient parts vary per point: a lit kernel adds them (its diffuse term
        // adds exact zeros where `R_d = 0`).
        if data.diffuse || data.specular || data.light_ambient {
            Plan::Lit {
                specular: data.specular.then_some(model),
                attenuation: data.attenuation || data.spot,
            }
        } else {
            Plan::Unlit
        }
    }

    #[inline(always)]
    fn run<C: Call>(plan: Plan, call: C) -> C::Output {
        /// The lit kernel with specular term `S`, lobe `L` and attenuation and cones as the
        /// plan says.
        #[inline(always)]
        fn lit<C: Call, const S: bool, L: Lobe>(attenuation: bool, call: C) -> C::Output {
            if attenuation {
                call.call::<Terms<true, true, S, true, true, true, true>, L>()
            } else {
                call.call::<Terms<true, true, S, false, true, false, true>, L>()
            }
        }
        match plan {
            Plan::Unlit => call.call::<Terms<true, false, false, false, true>, PhongLobe>(),
            Plan::Lit {
                specular,
                attenuation,
            } => match specular {
                None => lit::<C, false, PhongLobe>(attenuation, call),
                Some(Specular::Phong) => lit::<C, true, PhongLobe>(attenuation, call),
                Some(Specular::BlinnPhong) => lit::<C, true, BlinnPhongLobe>(attenuation, call),
            },
        }
    }
}

impl<E: EffectSet> Selection for E {
    #[inline]
    fn terms(_data: Effects) -> Effects {
        Self::EFFECTS
    }

    fn plan(_data: Effects, model: Specular) -> Plan {
        Plan::Lit {
            specular: Self::EFFECTS.specular.then_some(model),
            attenuation: Self::EFFECTS.attenuation,
        }
    }

    #[inline(always)]
    fn run<C: Call>(plan: Plan, call: C) -> C::Output {
        let blinn = matches!(
            plan,
            Plan::Lit {
                specular: Some(Specular::BlinnPhong),
                ..
            }
        );
        if Self::EFFECTS.specular && blinn {
            call.call::<Self, BlinnPhongLobe>()
        } else {
            call.call::<Self, PhongLobe>()
        }
    }
}
