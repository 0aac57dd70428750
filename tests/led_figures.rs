//! The `led` module's 8-bit figures, measured: on the accuracy example's fixed scene set
//! (`testkit/src/scene_set.rs`, 512 scenes × 256 sphere points × 3 bands, seeded), the
//! share of 8-bit outputs (`led::quantise`) of each f32 power strategy that differ from the
//! exact f64 evaluation must be the share the module's docs state.

use phong::led::quantise;
use phong::{Exact, FastPow, IntegerPower, Power, Real, Schlick, Table};
use phong_testkit::scene_set::{Built, EYE, scenes, sphere_points, v};

/// Every band of every point of every scene, shaded with power `P` in `T`.
fn shade_all<T: Real, P: Power<T>>(b: &Built<T>) -> Vec<f64> {
    let eye = v(EYE);
    let mut out = Vec::new();
    for (scene, m) in b.scenes().iter().zip(&b.materials) {
        let shader = scene.shader(m).power::<P>();
        for &p in &b.points {
            out.extend(shader.shade(p, p, eye).0.map(Real::to_f64));
        }
    }
    out
}

/// How many 8-bit outputs differ from the reference.
fn differing(values: &[f64], reference: &[f64]) -> usize {
    values
        .iter()
        .zip(reference)
        .filter(|(a, b)| quantise(**a) != quantise(**b))
        .count()
}

/// The count of differing outputs the `led` docs' table states for `strategy` (its row
/// `//!   | `strategy` | N … |`).
fn stated(strategy: &str) -> usize {
    let docs = include_str!("../src/output/led.rs");
    let row = format!("| `{strategy}` | ");
    let at = docs
        .find(&row)
        .unwrap_or_else(|| panic!("src/output/led.rs has no row for {strategy}"));
    let number: String = docs[at + row.len()..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == ' ')
        .filter(char::is_ascii_digit)
        .collect();
    number
        .parse()
        .unwrap_or_else(|_| panic!("no count in the row for {strategy}"))
}

#[test]
fn the_documented_8_bit_figures_hold() {
    let (specs, points) = (scenes(512), sphere_points(256));
    let reference = shade_all::<f64, Exact>(&Built::new(&specs, &points));
    assert_eq!(reference.len(), 393_216, "the docs' output count");
    let b = Built::<f32>::new(&specs, &points);
    let mut first_four = Vec::new();
    for (name, values) in [
        ("Exact", shade_all::<f32, Exact>(&b)),
        ("FastPow", shade_all::<f32, FastPow>(&b)),
        ("IntegerPower", shade_all::<f32, IntegerPower>(&b)),
        ("Table<1024>", shade_all::<f32, Table<1024>>(&b)),
        ("Table<256>", shade_all::<f32, Table<256>>(&b)),
        ("Schlick", shade_all::<f32, Schlick>(&b)),
    ] {
        let n = differing(&values, &reference);
        println!("{name}: {n} of {} 8-bit outputs differ", reference.len());
        assert_eq!(n, stated(name), "{name}: the led docs' count");
        if first_four.len() < 4 {
            let at: Vec<usize> = (0..values.len())
                .filter(|&i| quantise(values[i]) != quantise(reference[i]))
                .collect();
            first_four.push(at);
        }
    }
    // "the same output": the four exact strategies miss the very same one.
    assert!(
        first_four.windows(2).all(|w| w[0] == w[1]),
        "{first_four:?}"
    );
}
