//! The golden values for the firmware: the ring scene of `firmware/src/scene.rs` (the very file
//! the firmware compiles) shaded on the host with this crate, written to
//! `firmware/golden/ring.bin`. The firmware shades the same frames on the chip and must match
//! every byte.
//!
//! The file is (re)written only with `PHONG_BLESS=1`; otherwise this test fails when the file
//! is missing or no longer matches what the crate computes.

#[path = "../firmware/src/scene.rs"]
#[allow(dead_code, reason = "the firmware uses parts the host test does not")]
mod scene;

use phong::{DiffuseOnly, Full};
use scene::{Frame, GOLDEN_FRAMES, GOLDEN_LEN, LEDS};

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/firmware/golden/ring.bin");

fn frames() -> Vec<u8> {
    let mut bytes = Vec::with_capacity(GOLDEN_LEN);
    for f in 0..GOLDEN_FRAMES {
        let mut frame: Frame = [[0; 3]; LEDS];
        scene::shade_frame::<Full>(f, &mut frame);
        bytes.extend(frame.iter().flatten());
    }
    bytes
}

#[test]
fn golden_file_matches_the_crate() {
    let bytes = frames();
    assert_eq!(bytes.len(), GOLDEN_LEN);
    let bless = std::env::var_os("PHONG_BLESS").is_some_and(|v| v == "1");
    if bless {
        std::fs::write(GOLDEN, &bytes).unwrap();
        return;
    }
    // A missing golden file fails: writing it here would bless whatever the crate computes.
    let old = std::fs::read(GOLDEN).unwrap_or_else(|e| {
        panic!("{GOLDEN} is missing ({e}): write it with PHONG_BLESS=1 and commit it")
    });
    assert!(
        old == bytes,
        "{GOLDEN} is stale: rerun with PHONG_BLESS=1 and commit it"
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
