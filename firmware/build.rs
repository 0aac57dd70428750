//! Puts the memory layout of the QEMU machine for the target into the link search path
//! (`memory.x` for cortex-m-rt, `link-virt.x` for RISC-V), and sets `cfg(probe)` for the
//! code-size probe builds (any `size-*` feature).
use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    if target.starts_with("riscv32") {
        fs::copy("link-virt.x", out.join("link-virt.x")).unwrap();
    } else {
        let layout = if target.starts_with("thumbv6m") {
            "memory-microbit.x"
        } else {
            "memory-mps2-an386.x"
        };
        fs::copy(layout, out.join("memory.x")).unwrap();
    }
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo::rustc-check-cfg=cfg(probe)");
    if env::vars().any(|(k, _)| k.starts_with("CARGO_FEATURE_SIZE_")) {
        println!("cargo:rustc-cfg=probe");
    }
    for f in [
        "build.rs",
        "link-virt.x",
        "memory-microbit.x",
        "memory-mps2-an386.x",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
}
