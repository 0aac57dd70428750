//! The lane protocol of the evaluator's kernel: each numeric step in a direct, straight-line
//! form that says where it could not decide (`slow`), and a robust form (`ROBUST = true`) that
//! always decides. Where both decide they give the same bits, so the kernel runs the direct
//! form on a whole block and redoes only the lanes that are `slow`, with the same result as
//! running the robust form everywhere. (The attenuation factor's step in this protocol is
//! `Attenuation::factor_lane`, beside the factor it shares its arithmetic with.)

use crate::math::normalizer::Normalizer;
use crate::math::vec3::in_direct_range;
use crate::{Real, Vec3};

/// A direction as the lane code finds it: the unit vector and the length, whether a direction
/// exists, and whether the direct path could not decide (the robust path must).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Found<T> {
    pub dir: Vec3<T>,
    pub len: T,
    pub found: bool,
    pub slow: bool,
}

impl<T: Real> Found<T> {
    #[inline]
    fn from_option(o: Option<(Vec3<T>, T)>) -> Self {
        match o {
            Some((dir, len)) => Self {
                dir,
                len,
                found: true,
                slow: false,
            },
            None => Self {
                dir: Vec3::ZERO,
                len: T::ZERO,
                found: false,
                slow: false,
            },
        }
    }
}

/// The direction of `v`. `ROBUST = false`: the direct path only, as straight-line code; a
/// vector whose squared length is outside the direct range is `slow` (unless it is exactly
/// zero: no direction). `ROBUST = true`: [`Vec3::normalize_and_length_with`], never `slow`.
#[inline]
pub(crate) fn unit<T: Real, R: Normalizer<T>, const ROBUST: bool>(v: Vec3<T>) -> Found<T> {
    if ROBUST {
        return Found::from_option(v.normalize_and_length_with::<R>());
    }
    let l2 = v.length_squared();
    let (dir, len) = R::unit_and_length(v, l2);
    let found = in_direct_range(l2);
    let zero = T::all_zero(v.x, v.y, v.z);
    Found {
        dir,
        len,
        found,
        slow: !found & !zero,
    }
}

/// The direction and distance from `from` to `target`, as [`unit`] (robust:
/// [`Vec3::direction_to_with`]).
#[inline]
pub(crate) fn toward<T: Real, R: Normalizer<T>, const ROBUST: bool>(
    from: Vec3<T>,
    target: Vec3<T>,
) -> Found<T> {
    if ROBUST {
        Found::from_option(from.direction_to_with::<R>(target))
    } else {
        unit::<T, R, false>(target - from)
    }
}
