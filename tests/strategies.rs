//! The one list (`testkit/src/knobs.rs`) is complete: every `Power` and `Normalizer` impl in
//! `src/` is in it, so no check that iterates it can leave a strategy out.
use phong_testkit::{for_each_normalizer, for_each_power};

fn listed() -> Vec<&'static str> {
    let mut names = Vec::new();
    macro_rules! push {
        ($t:ty, $name:expr) => {
            names.push($name);
        };
    }
    for_each_power!(push);
    for_each_normalizer!(push);
    names
}

/// The type names after `for` in `impl<…> Power<T> for X` and `impl<…> Normalizer<T> for X`.
fn implemented() -> Vec<String> {
    let mut out = Vec::new();
    for src in [
        include_str!("../src/math/power.rs"),
        include_str!("../src/math/normalizer.rs"),
    ] {
        for line in src.lines().filter(|l| l.starts_with("impl<")) {
            for tr in ["> Power<T> for ", "> Normalizer<T> for "] {
                if let Some(at) = line.find(tr) {
                    let ty = line[at + tr.len()..].trim_end_matches(" {").trim();
                    out.push(ty.to_owned());
                }
            }
        }
    }
    out
}

#[test]
fn every_strategy_is_listed() {
    let listed = listed();
    let implemented = implemented();
    assert!(implemented.len() >= 9, "found only {implemented:?}");
    for ty in &implemented {
        // Generic impls stand for their listed instances: Table<SIZE> for Table<256>, …
        let stem = ty.split('<').next().unwrap();
        assert!(
            listed.iter().any(|l| l.split('<').next() == Some(stem)),
            "{ty} implements a strategy trait but is not in testkit/src/knobs.rs"
        );
    }
    println!("listed {listed:?}; implemented {implemented:?}");
}
