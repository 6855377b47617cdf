//! Progress display: indicatif bars that vanish under `--quiet` or when stderr is not a terminal
//! (so logs of cluster jobs stay readable), plus Ctrl-C handling shared by the long subcommands.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A progress bar of `len` steps with a `{msg}` slot; hidden when `quiet`.
pub fn bar(len: u64, quiet: bool, template: &str) -> ProgressBar {
    let pb = ProgressBar::new(len);
    if quiet {
        pb.set_draw_target(ProgressDrawTarget::hidden());
    } else {
        pb.set_draw_target(ProgressDrawTarget::stderr_with_hz(10));
    }
    let style = ProgressStyle::with_template(template)
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
    pb.set_style(style);
    pb
}

/// The default template: elapsed, bar, position, ETA and a message.
pub const DEFAULT_TEMPLATE: &str =
    "{prefix:>9} [{elapsed_precise}] [{bar:30}] {pos}/{len} ETA {eta} {msg}";

static INTERRUPTED: OnceLock<Arc<AtomicBool>> = OnceLock::new();

/// A flag set when the user presses Ctrl-C. The first call installs the handler; long loops check
/// the flag between units of work (frames, tiles) and stop cleanly with everything written so far
/// intact. A second Ctrl-C is left to the handler, which exits at once.
pub fn interrupt_flag() -> Arc<AtomicBool> {
    INTERRUPTED
        .get_or_init(|| {
            let flag = Arc::new(AtomicBool::new(false));
            let f = flag.clone();
            let _ = ctrlc::set_handler(move || {
                if f.swap(true, Ordering::SeqCst) {
                    std::process::exit(130);
                }
                eprintln!("\ninterrupted: finishing the current unit of work, then stopping (Ctrl-C again to abort)");
            });
            flag
        })
        .clone()
}

/// Whether Ctrl-C has been pressed (installs the handler on first use).
pub fn interrupted() -> bool {
    interrupt_flag().load(Ordering::SeqCst)
}
