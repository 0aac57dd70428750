//! `arbitrary::Arbitrary` for the input types, valid by construction (feature `arbitrary`),
//! for cargo-fuzz targets: the same generator, regions and weights as the proptest
//! strategies ([`phong::case`](mod@crate::case) has the table). The fuzzer's bytes are read as 32-bit
//! words; missing bytes read as 0, which draws the simplest choices.

use crate::case::{self, Case, Draw};
use crate::{Attenuation, Light, Material, Real, Spectrum, Vec3};
use arbitrary::{Arbitrary, Result, Unstructured};

impl Draw for Unstructured<'_> {
    fn word(&mut self) -> u32 {
        u32::arbitrary(self).unwrap_or(0)
    }
}

/// Implements `Arbitrary` by one of the generator's draws.
macro_rules! arbitrary_by {
    ($ty:ty, [$($generic:tt)*], $draw:expr) => {
        impl<'a, $($generic)*> Arbitrary<'a> for $ty {
            fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
                Ok($draw(u))
            }
        }
    };
}

arbitrary_by!(Case<T, N>, [T: Real, const N: usize], Case::draw);
arbitrary_by!(Vec3<T>, [T: Real], case::any_vector);
arbitrary_by!(Spectrum<T, N>, [T: Real, const N: usize], |u| case::spectrum(u, 2.0));
arbitrary_by!(Attenuation<T>, [T: Real], case::attenuation);
arbitrary_by!(Light<T, N>, [T: Real, const N: usize], case::light);
arbitrary_by!(Material<T, N>, [T: Real, const N: usize], case::material);

#[cfg(test)]
mod tests {
    use super::*;

    /// The same words draw the same case through either front end.
    #[test]
    fn bytes_and_words_draw_alike() {
        let words: Vec<u32> = (0..2048_u32)
            .map(|i| i.wrapping_mul(2_654_435_761))
            .collect();
        let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
        let from_bytes = Case::<f32, 3>::arbitrary(&mut Unstructured::new(&bytes)).unwrap();
        let from_words = Case::<f32, 3>::draw(&mut case::Words::new(&words));
        assert_eq!(from_bytes, from_words);
    }
}
