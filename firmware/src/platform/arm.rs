//! Cortex-M (QEMU `-M microbit`, `-M mps2-an386`): cortex-m-rt's entry, semihosting for text
//! and exit, and instructions counted through SysTick under `-icount`, calibrated on a loop of
//! known length.

use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_semihosting::{debug, hio};

/// The chip, for the report.
pub const CHIP: &str = if cfg!(target_abi = "eabihf") {
    "thumbv7em-none-eabihf (Cortex-M4F)"
} else {
    "thumbv6m-none-eabi (Cortex-M0)"
};

#[cortex_m_rt::entry]
fn entry() -> ! {
    crate::main()
}

/// Writes text to the host (semihosting).
pub fn write(s: &str) {
    if let Ok(mut out) = hio::hstdout() {
        let _ = out.write_all(s.as_bytes());
    }
}

/// Ends the run: the QEMU exit status is 0 only for `ok`.
pub fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {}
}

/// Counts executed instructions: SysTick ticks scaled by the ticks per instruction of a loop
/// of exactly two instructions (`subs`, `bne`), timed at two lengths so that fixed overhead
/// cancels.
pub struct Counter {
    ticks_per_loop: u64,
    loop_instructions: u64,
}

impl Counter {
    /// Starts SysTick and calibrates; reports the calibration.
    pub fn new() -> Self {
        let mut p = cortex_m::Peripherals::take().unwrap();
        p.SYST.set_clock_source(SystClkSource::Core);
        p.SYST.set_reload(0x00ff_ffff);
        p.SYST.clear_current();
        p.SYST.enable_counter();
        let (short, long) = (20_000u32, 220_000u32);
        let t_short = ticks(|| spin(short));
        let t_long = ticks(|| spin(long));
        let c = Self {
            ticks_per_loop: u64::from(t_long - t_short),
            loop_instructions: 2 * u64::from(long - short),
        };
        crate::say!(
            "calibration: {} loop instructions took {} SysTick ticks",
            c.loop_instructions,
            c.ticks_per_loop
        );
        c
    }

    /// The instructions one SysTick tick stands for, in tenths: the resolution of
    /// [`tenths`](Self::tenths) (QEMU's SysTick on the mps2 boards ticks once per 40).
    pub fn resolution_tenths(&self) -> u64 {
        self.loop_instructions * 10 / self.ticks_per_loop
    }

    /// Instructions spent in `f`, in tenths (intervals stay far below 2²⁴ ticks).
    pub fn tenths(&self, f: impl FnOnce()) -> u64 {
        u64::from(ticks(f)) * self.loop_instructions * 10 / self.ticks_per_loop
    }
}

/// SysTick ticks spent in `f` (SysTick counts down).
fn ticks(f: impl FnOnce()) -> u32 {
    let start = SYST::get_current();
    f();
    let end = SYST::get_current();
    start.wrapping_sub(end) & 0x00ff_ffff
}

/// Exactly `n` iterations of a two-instruction loop.
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop; touches no memory and no stack.
    unsafe {
        core::arch::asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) n => _, options(nomem, nostack));
    }
}
