//! Conversions and comparisons with the ecosystem's interop crates: `mint` (the vector types
//! that glam, nalgebra, cgmath and euclid all convert to and from) and `approx` (the
//! comparison traits their tests use). Each behind the feature named after its crate.

/// `From`/`Into` between `Vec3<T>` and `mint::Vector3<T>`/`mint::Point3<T>`, and between
/// `Spectrum<T, 3>` and `mint::Vector3<T>`: each through `[T; 3]`, which all of them convert
/// to and from.
///
/// ```
/// // A glam vector through mint, as any of glam, nalgebra, cgmath, euclid would go.
/// let g = glam::Vec3::new(1.0, 2.0, 3.0);
/// let v: phong::Vec3<f32> = mint::Vector3::from(g).into();
/// assert_eq!(v, phong::Vec3::new(1.0, 2.0, 3.0));
/// let back: glam::Vec3 = mint::Vector3::from(v).into();
/// assert_eq!(back, g);
/// let p: phong::Vec3<f64> = mint::Point3 { x: 1.0, y: 0.0, z: -1.0 }.into();
/// assert_eq!(mint::Point3::from(p), mint::Point3 { x: 1.0, y: 0.0, z: -1.0 });
/// // Three bands as (x, y, z): an RGB renderer's colour vector, e.g. glam's `Vec3`.
/// let rgb: phong::Rgb<f32> = mint::Vector3 { x: 0.1, y: 0.2, z: 0.3 }.into();
/// assert_eq!(rgb.0, [0.1, 0.2, 0.3]);
/// assert_eq!(mint::Vector3::from(rgb), mint::Vector3 { x: 0.1, y: 0.2, z: 0.3 });
/// ```
#[cfg(feature = "mint")]
mod with_mint {
    use crate::{Spectrum, Vec3};

    macro_rules! through_array {
        ($($from:ty => $to:ty;)*) => {
            $(
                impl<T> From<$from> for $to {
                    #[inline]
                    fn from(v: $from) -> Self {
                        <[T; 3]>::from(v).into()
                    }
                }
            )*
        };
    }

    through_array! {
        mint::Vector3<T> => Vec3<T>;
        Vec3<T> => mint::Vector3<T>;
        mint::Point3<T> => Vec3<T>;
        Vec3<T> => mint::Point3<T>;
        mint::Vector3<T> => Spectrum<T, 3>;
        Spectrum<T, 3> => mint::Vector3<T>;
    }
}

#[cfg(feature = "approx")]
mod with_approx {
    use crate::{Spectrum, Vec3};
    use approx::{AbsDiffEq, RelativeEq, UlpsEq};

    /// Implements the three `approx` traits for a type whose values are an array of `T`,
    /// componentwise (every component must be within the tolerance).
    macro_rules! componentwise {
        ($ty:ty, [$($generic:tt)*], $parts:expr) => {
            /// Componentwise, with the scalar's tolerance.
            impl<T: AbsDiffEq<Epsilon = T> + Copy, $($generic)*> AbsDiffEq for $ty {
                type Epsilon = T;
                fn default_epsilon() -> T {
                    T::default_epsilon()
                }
                fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                    let parts = $parts;
                    parts(self).iter().zip(parts(other).iter()).all(|(a, b)| a.abs_diff_eq(b, epsilon))
                }
            }

            /// Componentwise, with the scalar's tolerance.
            impl<T: RelativeEq<Epsilon = T> + Copy, $($generic)*> RelativeEq for $ty {
                fn default_max_relative() -> T {
                    T::default_max_relative()
                }
                fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
                    let parts = $parts;
                    parts(self)
                        .iter()
                        .zip(parts(other).iter())
                        .all(|(a, b)| a.relative_eq(b, epsilon, max_relative))
                }
            }

            /// Componentwise, with the scalar's tolerance.
            impl<T: UlpsEq<Epsilon = T> + Copy, $($generic)*> UlpsEq for $ty {
                fn default_max_ulps() -> u32 {
                    T::default_max_ulps()
                }
                fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
                    let parts = $parts;
                    parts(self).iter().zip(parts(other).iter()).all(|(a, b)| a.ulps_eq(b, epsilon, max_ulps))
                }
            }
        };
    }

    componentwise!(Vec3<T>, [], |v: &Vec3<T>| [v.x, v.y, v.z]);
    componentwise!(Spectrum<T, N>, [const N: usize], |s: &Spectrum<T, N>| s.0);

    #[cfg(test)]
    mod tests {
        use crate::{Spectrum, Vec3};
        use approx::{abs_diff_eq, relative_eq, ulps_eq};

        #[test]
        fn every_component_counts() {
            let a = Vec3::new(1.0_f32, 2.0, 3.0);
            let b = Vec3::new(1.0_f32, 2.0, 3.0 + 1e-3);
            assert!(abs_diff_eq!(a, b, epsilon = 2e-3));
            assert!(!abs_diff_eq!(a, b, epsilon = 5e-4));
            assert!(relative_eq!(a, b, max_relative = 4e-4));
            assert!(!relative_eq!(a, b, max_relative = 2e-4));
            let next = Vec3::new(1.0_f32, 2.0, f32::from_bits(3.0_f32.to_bits() + 2));
            assert!(ulps_eq!(a, next, max_ulps = 2) && !ulps_eq!(a, next, max_ulps = 1));
            let s = Spectrum::from([0.5_f64, 0.25]);
            assert!(relative_eq!(
                s,
                Spectrum::from([0.5, 0.25 * (1.0 + f64::EPSILON)])
            ));
            assert!(!relative_eq!(s, Spectrum::from([0.5 + 1e-6, 0.25])));
        }
    }
}
