//! The golden values for the firmware: the ring scene of `firmware/src/scene.rs` (the very file
//! the firmware compiles) shaded on the host with this crate, in f32 to
//! `firmware/golden/ring.bin` and in fixed point to `firmware/golden/ring-fixed.bin`. The
//! firmware shades the same frames on every chip and must match every byte.
//!
//! The files are (re)written only with `PHONG_BLESS=1`; otherwise this test fails when a file
//! is missing or no longer matches what the crate computes.

#[path = "../firmware/src/scene.rs"]
#[allow(dead_code, reason = "the firmware uses parts the host test does not")]
mod scene;

use phong::{DiffuseOnly, Full};
use scene::{Frame, GOLDEN_FRAMES, GOLDEN_LEN, LEDS};

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/firmware/golden/ring.bin");
const GOLDEN_FIXED: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/firmware/golden/ring-fixed.bin"
);

/// The golden frames, each shaded by `shade`.
fn frames_with(shade: impl Fn(u32, &mut Frame)) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(GOLDEN_LEN);
    for f in 0..GOLDEN_FRAMES {
        let mut frame: Frame = [[0; 3]; LEDS];
        shade(f, &mut frame);
        bytes.extend(frame.iter().flatten());
    }
    bytes
}

fn frames() -> Vec<u8> {
    frames_with(scene::shade_frame::<Full>)
}

#[test]
fn golden_file_matches_the_crate() {
    check_golden(GOLDEN, &frames());
}

#[test]
fn fixed_point_golden_file_matches_the_crate() {
    let bytes = frames_with(scene::shade_frame_fixed);
    // The two paths differ (they round differently) but by at most one step.
    let f32_bytes = frames();
    assert!(
        bytes
            .iter()
            .zip(&f32_bytes)
            .all(|(a, b)| a.abs_diff(*b) <= 1)
    );
    check_golden(GOLDEN_FIXED, &bytes);
}

/// `bytes` against the file at `path`, or written there with `PHONG_BLESS=1`.
fn check_golden(path: &str, bytes: &[u8]) {
    assert_eq!(bytes.len(), GOLDEN_LEN);
    let bless = std::env::var_os("PHONG_BLESS").is_some_and(|v| v == "1");
    if bless {
        std::fs::write(path, bytes).unwrap();
        return;
    }
    // A missing golden file fails: writing it here would bless whatever the crate computes.
    let old = std::fs::read(path).unwrap_or_else(|e| {
        panic!("{path} is missing ({e}): write it with PHONG_BLESS=1 and commit it")
    });
    assert!(
        old == bytes,
        "{path} is stale: rerun with PHONG_BLESS=1 and commit it"
    );
}

#[test]
fn the_scene_is_lit_and_varied() {
    // A golden file of zeros (or all-255) would let a broken firmware pass: check the scene
    // exercises the range, that the moving light moves the highlight, and that the keep-lit
    // rule holds.
    let bytes = frames();
    let distinct: std::collections::BTreeSet<u8> = bytes.iter().copied().collect();
    assert!(
        distinct.len() > 64,
        "only {} distinct values",
        distinct.len()
    );
    let brightest = |f: usize| {
        (0..LEDS)
            .max_by_key(|&i| bytes[(f * LEDS + i) * 3])
            .unwrap()
    };
    assert_ne!(
        brightest(0),
        brightest(1),
        "the highlight follows the light"
    );
    assert!(
        bytes.iter().all(|&b| b >= 1),
        "every LED is lit by the ambient light, so none is black"
    );
    // A reduced set drops terms: the diffuse-only frame differs from the full one.
    let mut diffuse: Frame = [[0; 3]; LEDS];
    scene::shade_frame::<DiffuseOnly>(0, &mut diffuse);
    assert_ne!(
        diffuse.iter().flatten().copied().collect::<Vec<_>>(),
        bytes[..LEDS * 3].to_vec()
    );
}
