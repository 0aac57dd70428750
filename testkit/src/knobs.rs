//! The one list of the crate's strategies and knobs. The fuzz targets, the no-panic check, the
//! exhaustive sweeps, the benches and the accuracy example all iterate these macros, and
//! `tests/strategies.rs` fails when a `Power` or `Normalizer` impl of `src/` is missing here,
//! so a new strategy cannot be left out of any of them.
//!
//! Each macro calls `$m!(Type, "name" $(, extra)*)` once per entry; use them as
//! `phong_testkit::for_each_power!(…)` (they are exported at the kit's root). The `no_std`
//! no-panic check cannot link the kit and includes this one file with `#[path]`.

/// Every power strategy (the `Table` sizes the docs measure, and `Naive` over the default and
/// over the reference grade's power).
#[macro_export]
macro_rules! for_each_power {
    ($m:ident $(, $extra:tt)*) => {
        $m!(::phong::Exact, "Exact" $(, $extra)*);
        $m!(::phong::FastPow, "FastPow" $(, $extra)*);
        $m!(::phong::IntegerPower, "IntegerPower" $(, $extra)*);
        $m!(::phong::Table<256>, "Table<256>" $(, $extra)*);
        $m!(::phong::Table<1024>, "Table<1024>" $(, $extra)*);
        $m!(::phong::Schlick, "Schlick" $(, $extra)*);
        $m!(::phong::Powf, "Powf" $(, $extra)*);
        $m!(::phong::Naive<::phong::FastPow>, "Naive<FastPow>" $(, $extra)*);
        $m!(::phong::Naive<::phong::Exact>, "Naive<Exact>" $(, $extra)*);
    };
}

/// Every normaliser.
#[macro_export]
macro_rules! for_each_normalizer {
    ($m:ident $(, $extra:tt)*) => {
        $m!(::phong::ExactSqrt, "ExactSqrt" $(, $extra)*);
        $m!(::phong::Reciprocal, "Reciprocal" $(, $extra)*);
        $m!(::phong::FastInvSqrt, "FastInvSqrt" $(, $extra)*);
    };
}

/// Every effect selection: the run-time one and the named compile-time sets.
#[macro_export]
macro_rules! for_each_effect_set {
    ($m:ident $(, $extra:tt)*) => {
        $m!(::phong::FromData, "FromData" $(, $extra)*);
        $crate::for_each_compile_time_effect_set!($m $(, $extra)*);
    };
}

/// The named compile-time effect sets (the `EffectSet`s: what `fixed::Shader`'s third parameter takes).
#[macro_export]
macro_rules! for_each_compile_time_effect_set {
    ($m:ident $(, $extra:tt)*) => {
        $m!(::phong::AmbientOnly, "AmbientOnly" $(, $extra)*);
        $m!(::phong::DiffuseOnly, "DiffuseOnly" $(, $extra)*);
        $m!(::phong::DiffuseSpecular, "DiffuseSpecular" $(, $extra)*);
        $m!(::phong::Full, "Full" $(, $extra)*);
        $m!(::phong::Terms<true, true, true, true>, "the lecture's four terms" $(, $extra)*);
        $m!(
            ::phong::Terms<true, true, true, false, true, true>,
            "cones without attenuation" $(, $extra)*
        );
    };
}

/// Every power strategy with every normaliser: `$m!(P, "P", R, "R" $(, extra)*)`.
#[macro_export]
macro_rules! for_each_power_and_normalizer {
    ($r:ty, $rname:expr, [normalizer], ($p:ty, $pname:expr), $m:ident $(, $extra:tt)*) => {
        $m!($p, $pname, $r, $rname $(, $extra)*);
    };
    ($p:ty, $pname:expr, [power], $m:ident $(, $extra:tt)*) => {
        $crate::for_each_normalizer!(
            for_each_power_and_normalizer, [normalizer], ($p, $pname), $m $(, $extra)*
        );
    };
    ($m:ident $(, $extra:tt)*) => {
        $crate::for_each_power!(for_each_power_and_normalizer, [power], $m $(, $extra)*);
    };
}

/// A knob pair's display name: the power alone with the default normaliser, else `P+R`.
#[cfg(not(target_os = "none"))]
#[allow(
    dead_code,
    reason = "used by the benches and the accuracy example only"
)]
pub fn knob_name(power: &str, normalizer: &str) -> String {
    if normalizer == "ExactSqrt" {
        power.to_owned()
    } else {
        format!("{power}+{normalizer}")
    }
}
