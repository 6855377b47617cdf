//! Progress display: indicatif bars that vanish under `--quiet` or when stderr is not a terminal
//! (so logs of cluster jobs stay readable), plus Ctrl-C handling shared by the long subcommands.
//!
//! A [`Display`] is one block of bars on stderr: a bar per stage (frames simulated, meshed,
//! rendered) and, below them, a transient bar for the unit in flight (the tiles of the frame being
//! rendered). A subcommand run alone shows its own stage; `liquidsim run` shows all three stages
//! from the start, each filling as its stage works, so the whole job reads as one display.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The default template: elapsed, bar, position, ETA and a message.
const DEFAULT_TEMPLATE: &str =
    "{prefix:>9} [{elapsed_precise}] [{bar:30}] {pos}/{len} ETA {eta} {msg}";

/// A stage that has not started yet (in a pipeline display).
const WAITING_TEMPLATE: &str = "{prefix:>9}             [{bar:30}] {pos}/{len} {msg}";

/// A stage that has finished (in a pipeline display): its bar stays, with its total time.
const DONE_TEMPLATE: &str = "{prefix:>9} [{elapsed_precise}] [{bar:30}] {pos}/{len} {msg}";

fn style(template: &str) -> ProgressStyle {
    ProgressStyle::with_template(template)
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ")
}

/// One block of progress bars on stderr (see the module docs).
pub struct Display {
    multi: MultiProgress,
    /// Bars created up front, one per stage of a pipeline; empty for a lone subcommand.
    stages: Vec<(&'static str, ProgressBar)>,
}

impl Display {
    /// The display of a subcommand run on its own: its stage bar appears when the stage starts
    /// and is cleared when it ends.
    pub fn standalone(quiet: bool) -> Display {
        Display {
            multi: MultiProgress::with_draw_target(target(quiet)),
            stages: Vec::new(),
        }
    }

    /// The display of a pipeline: a bar per stage, all shown from the start (`len` units each,
    /// waiting until their stage begins) and kept, with their time, when their stage ends.
    pub fn pipeline(quiet: bool, stages: &[&'static str], len: u64) -> Display {
        let multi = MultiProgress::with_draw_target(target(quiet));
        let stages = stages
            .iter()
            .map(|&name| {
                let pb = multi.add(ProgressBar::new(len));
                pb.set_style(style(WAITING_TEMPLATE));
                pb.set_prefix(name);
                pb.set_message("waiting");
                (name, pb)
            })
            .collect();
        Display { multi, stages }
    }

    /// The bar of stage `name`, counting `len` units, started now.
    pub fn stage(&self, name: &'static str, len: u64) -> ProgressBar {
        if let Some((_, pb)) = self.stages.iter().find(|(n, _)| *n == name) {
            pb.set_length(len);
            pb.set_style(style(DEFAULT_TEMPLATE));
            pb.set_message("");
            pb.reset_elapsed();
            pb.reset_eta();
            return pb.clone();
        }
        let pb = self.multi.add(ProgressBar::new(len));
        pb.set_style(style(DEFAULT_TEMPLATE));
        pb.set_prefix(name);
        pb
    }

    /// A transient bar below the stages (the unit in flight), labelled `prefix`.
    pub fn sub(&self, len: u64, prefix: String) -> ProgressBar {
        let pb = self.multi.add(ProgressBar::new(len));
        pb.set_style(style(DEFAULT_TEMPLATE));
        pb.set_prefix(prefix);
        pb
    }

    /// Ends a stage's bar: a pipeline keeps it with `msg`, a lone subcommand clears it.
    pub fn finish(&self, pb: &ProgressBar, msg: String) {
        if !self.stages.is_empty() {
            pb.set_style(style(DONE_TEMPLATE));
            pb.finish_with_message(msg);
        } else {
            pb.finish_and_clear();
            self.multi.remove(pb);
        }
    }

    /// Removes a transient bar.
    pub fn clear(&self, pb: &ProgressBar) {
        pb.finish_and_clear();
        self.multi.remove(pb);
    }

    /// Prints a line to stderr above the bars (plainly when the bars are hidden).
    pub fn println(&self, line: impl AsRef<str>) {
        if self.multi.is_hidden() || self.multi.println(line.as_ref()).is_err() {
            eprintln!("{}", line.as_ref());
        }
    }

    /// Runs `f` (which may print to stdout) with the bars lifted off the terminal.
    pub fn suspend<R>(&self, f: impl FnOnce() -> R) -> R {
        self.multi.suspend(f)
    }
}

fn target(quiet: bool) -> ProgressDrawTarget {
    if quiet {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr_with_hz(10)
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pipeline_stages_share_one_display() {
        let d = Display::pipeline(true, &["simulate", "mesh", "render"], 10);
        assert_eq!(d.stages.len(), 3);
        // A stage started later fills the bar that was shown, waiting, from the start.
        let mesh = d.stage("mesh", 7);
        mesh.inc(3);
        assert_eq!(d.stages[1].1.length(), Some(7));
        assert_eq!(d.stages[1].1.position(), 3);
        d.finish(&mesh, "done".into());
        assert!(d.stages[1].1.is_finished());
        // A pipeline keeps a finished stage on screen with its totals.
        assert_eq!(d.stages[1].1.message(), "done");
        // The others are untouched.
        assert_eq!(d.stages[2].1.position(), 0);
        assert!(!d.stages[2].1.is_finished());
    }

    #[test]
    fn standalone_stage_is_cleared_when_done() {
        let d = Display::standalone(true);
        let pb = d.stage("render", 4);
        assert_eq!(pb.length(), Some(4));
        pb.inc(4);
        d.finish(&pb, "totals".into());
        assert!(pb.is_finished());
        // A lone subcommand clears its bar instead of keeping the totals on it (it prints its
        // own summary line).
        assert_eq!(pb.message(), "");
    }
}
