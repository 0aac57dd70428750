//! RV32IMC on QEMU `-M virt -bios none`: a minimal start (stack pointer, then Rust), the
//! 16550 UART for text, the SiFive test device for the exit status, and the `minstret`
//! counter for instructions (exact under `-icount shift=0`).

use core::ptr::write_volatile;

/// The chip, for the report.
pub const CHIP: &str = "riscv32imc-unknown-none-elf (RV32IMC)";

const UART: *mut u8 = 0x1000_0000 as *mut u8;
const TEST_DEVICE: *mut u32 = 0x0010_0000 as *mut u32;

core::arch::global_asm!(
    ".section .text.init, \"ax\"",
    ".global _start",
    "_start:",
    "la sp, _stack_top",
    "call {main}",
    "1: j 1b",
    main = sym entry,
);

extern "C" fn entry() -> ! {
    crate::main()
}

/// Writes text to the UART.
pub fn write(s: &str) {
    for b in s.bytes() {
        // SAFETY: QEMU virt's 16550 transmit register; it accepts every byte at once.
        unsafe { write_volatile(UART, b) };
    }
}

/// Ends the run: the QEMU exit status is 0 only for `ok`.
pub fn exit(ok: bool) -> ! {
    let code = if ok { 0x5555 } else { (1 << 16) | 0x3333 };
    // SAFETY: QEMU virt's SiFive test device: the write stops the machine.
    unsafe { write_volatile(TEST_DEVICE, code) };
    loop {}
}

/// Counts executed instructions with `minstret`.
pub struct Counter;

impl Counter {
    /// Checks the counter against a loop of known length (two instructions per iteration,
    /// at two lengths): the difference must match within 4 instructions of 400 000, or the
    /// run fails. (QEMU updates the count per translated block; depending on where the
    /// reads fall, a read can see the count up to a block's end: a constant offset of a few
    /// instructions, below the per-LED figures' last digit.)
    pub fn new() -> Self {
        let (short, long) = (20_000u32, 220_000u32);
        let (a, b) = (instret(|| spin(short)), instret(|| spin(long)));
        let expected = 2 * u64::from(long - short);
        crate::say!(
            "calibration: {} loop instructions counted {} by minstret ({} and {} for {} and {} iterations)",
            expected,
            b - a,
            a,
            b,
            short,
            long
        );
        if b.abs_diff(a + expected) > 4 {
            crate::say!("FAIL: minstret does not count instructions");
            exit(false);
        }
        Counter
    }

    /// The resolution of [`tenths`](Self::tenths), in tenths: `minstret` counts every
    /// instruction.
    pub fn resolution_tenths(&self) -> u64 {
        10
    }

    /// Instructions spent in `f`, in tenths.
    pub fn tenths(&self, f: impl FnOnce()) -> u64 {
        instret(f) * 10
    }
}

fn read() -> u32 {
    let x: u32;
    // SAFETY: reads a counter CSR (machine mode).
    unsafe { core::arch::asm!("csrr {0}, minstret", out(reg) x, options(nomem, nostack)) };
    x
}

/// `minstret` ticks spent in `f` (the low word; intervals stay far below 2³²).
fn instret(f: impl FnOnce()) -> u64 {
    let start = read();
    f();
    u64::from(read().wrapping_sub(start))
}

/// Exactly `n` iterations of a two-instruction loop.
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop; touches no memory and no stack.
    unsafe {
        core::arch::asm!("2:", "addi {0}, {0}, -1", "bnez {0}, 2b", inout(reg) n => _, options(nomem, nostack));
    }
}
