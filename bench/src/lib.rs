//! Shared helpers of the benchmarks: a peak-memory counting allocator and table printing.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// Wraps the system allocator and records current and peak bytes in use.
pub struct CountingAlloc;

static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to `System`, only adding atomic bookkeeping.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = CURRENT.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            if new_size > layout.size() {
                let now = CURRENT.fetch_add(new_size - layout.size(), Ordering::Relaxed) + new_size
                    - layout.size();
                PEAK.fetch_max(now, Ordering::Relaxed);
            } else {
                CURRENT.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
            }
        }
        p
    }
}

/// Runs `f` `runs` times; returns the median seconds and the peak bytes allocated above the
/// level before the first run.
pub fn measure<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, usize, T) {
    let base = CURRENT.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let mut times = Vec::with_capacity(runs);
    let mut last = None;
    for _ in 0..runs {
        drop(last.take());
        let t = Instant::now();
        let out = f();
        times.push(t.elapsed().as_secs_f64());
        last = Some(out);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    let peak = PEAK.load(Ordering::Relaxed).saturating_sub(base);
    (times[times.len() / 2], peak, last.expect("runs > 0"))
}

/// The CPU model, its family and model numbers (the model name alone does not tell AMD EPYC
/// generations apart), L3 size and the SIMD path the generators take, for the line above
/// every table.
pub fn machine() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |name: &str| {
        info.lines()
            .find(|l| l.split(':').next().is_some_and(|k| k.trim() == name))
            .and_then(|l| l.split(':').nth(1))
            .map(|v| v.trim().to_string())
    };
    let model = field("model name").unwrap_or_else(|| "unknown CPU".into());
    let generation = match (field("cpu family"), field("model")) {
        (Some(f), Some(m)) => format!(" (family {f} model {m}{})", zen(&f, &m)),
        _ => String::new(),
    };
    let l3 = std::fs::read_to_string("/sys/devices/system/cpu/cpu0/cache/index3/size")
        .map_or(String::new(), |s| format!(", L3 {}", s.trim()));
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!(
        "CPU: {model}{generation}{l3}, {threads} threads, SIMD path {}",
        stbn_core::cpu::simd_path()
    )
}

/// The AMD Zen generation of a family and model, where it is one we know.
fn zen(family: &str, model: &str) -> &'static str {
    let m: u32 = model.parse().unwrap_or(u32::MAX);
    match (family, m) {
        ("23", 0..=0x2f) => ", Zen 1",
        ("23", 0x30..=0xff) => ", Zen 2",
        ("25", 0..=0x0f | 0x20..=0x5f) => ", Zen 3",
        ("25", 0x10..=0x1f | 0x60..=0xff) => ", Zen 4",
        ("26", _) => ", Zen 5",
        _ => "",
    }
}
