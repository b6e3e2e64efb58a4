//! Heap memory per ship present: a counting allocator around the system
//! one records the bytes live on the heap, and saturated fairways of 25 m
//! ships (4 km wide, warm-started on the strip lattice and stepped until
//! the entrance has filled) are built at several lengths. A run holds
//! fixed costs (the scenario, the fleet tables, the grid's cells) and a
//! cost per ship (the ship itself, its grid item and index, the vectors'
//! spare capacity); the second is what the table's last column shows: the
//! bytes added per ship added, between consecutive lengths.
//!
//! `cargo bench --bench memory` prints the table; with `--test` (as
//! `cargo bench -- --test` passes it) only the shortest case is built.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

mod common;
use common::lattice_started;

/// The system allocator, counting the bytes it has handed out and not yet
/// been given back.
struct Counting;

static LIVE_BYTES: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is passed on to `System` unchanged; the counter only
// records sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's guarantees for `layout` are passed on.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            LIVE_BYTES.fetch_add(layout.size(), Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` with this `layout`.
        unsafe { System.dealloc(ptr, layout) };
        LIVE_BYTES.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `alloc` and `dealloc`.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE_BYTES.fetch_sub(layout.size(), Ordering::Relaxed);
            LIVE_BYTES.fetch_add(new_size, Ordering::Relaxed);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Width of the fairways, m.
const WIDTH_M: f64 = 4000.0;
/// Lengths of the fairways, m: 9 000 to 72 000 ships present.
const LENGTHS_M: [f64; 4] = [50_000.0, 100_000.0, 200_000.0, 400_000.0];

fn main() {
    let quick = std::env::args().any(|a| a == "--test");
    let lengths: &[f64] = if quick { &LENGTHS_M[..1] } else { &LENGTHS_M };
    println!(
        "heap of a saturated {:.0} km wide fairway of 25 m ships",
        WIDTH_M / 1000.0
    );
    println!(
        "{:>10} {:>8} {:>14} {:>10} {:>16}",
        "length_km", "ships", "live_bytes", "per_ship", "added_per_ship"
    );
    let mut previous: Option<(usize, usize)> = None;
    for &length_m in lengths {
        let before = LIVE_BYTES.load(Ordering::Relaxed);
        let sim = lattice_started(WIDTH_M, length_m, 200);
        let bytes = LIVE_BYTES.load(Ordering::Relaxed) - before;
        let ships = sim.ships().len();
        assert!(
            ships > 0,
            "a saturated fairway of {length_m} m holds no ship"
        );
        let added = previous
            .map(|(s, b)| format!("{:.0}", (bytes - b) as f64 / (ships - s) as f64))
            .unwrap_or_else(|| "-".into());
        println!(
            "{:>10.0} {:>8} {:>14} {:>10.0} {:>16}",
            length_m / 1000.0,
            ships,
            bytes,
            bytes as f64 / ships as f64,
            added
        );
        previous = Some((ships, bytes));
        drop(sim);
    }
}
