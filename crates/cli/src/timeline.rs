//! The timeline of a live run (`view --live`): every change of a setting made while the solver
//! ran, with the step it took effect at, in `timeline.jsonl` in the run directory. `simulate`
//! of that run directory replays it, so a live run is reproducible byte for byte.
//!
//! Format: one JSON object per line. The first line is the header `{"timeline": 1,
//! "scene_crc": C}`, C the CRC-32 of the run directory's `scene.toml` the changes apply to;
//! then one line per change, `{"step": N, "time": T, "key": "fluids[0].linear_viscosity",
//! "old": "0.0", "new": "0.5"}`: the key path and values as `--set` takes them (`old` is `null`
//! where the scene left the key at its default). A change at step N applies to the scene before
//! step N + 1 is taken (after N steps), as `--set key=new` would; `time` is for people.

use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow};
use liquidsim_scene::{Override, Scene};
use serde_json::{Value, json};

use crate::rundir::RunDir;

/// Name of the timeline file in a run directory.
pub const FILE: &str = "timeline.jsonl";

/// One recorded change.
#[derive(Debug, Clone, PartialEq)]
pub struct Change {
    /// Steps taken when it applied (it acts from step `step + 1` on).
    pub step: u64,
    /// Simulated time then, in seconds.
    pub time: f64,
    /// The key path, as `--set` takes it.
    pub key: String,
    /// The value before (TOML), `None` where the key was absent.
    pub old: Option<String>,
    /// The new value (TOML).
    pub new: String,
}

impl Change {
    /// The change as a `--set` override.
    pub fn to_override(&self) -> Override {
        Override {
            path: self.key.clone(),
            value: self.new.clone(),
        }
    }
}

/// The changes of one live run, against the scene text whose CRC-32 is `scene_crc`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Timeline {
    /// CRC-32 of the scene copy the changes apply to.
    pub scene_crc: u32,
    /// The changes in the order they applied (non-decreasing steps).
    pub changes: Vec<Change>,
}

/// Where the timeline of `run` lives.
pub fn path(run: &RunDir) -> PathBuf {
    run.root().join(FILE)
}

impl Timeline {
    /// An empty timeline for changes of `scene_text`.
    pub fn new(scene_text: &str) -> Timeline {
        Timeline {
            scene_crc: crc32fast::hash(scene_text.as_bytes()),
            changes: Vec::new(),
        }
    }

    /// Whether the changes apply to `scene_text`.
    pub fn fits(&self, scene_text: &str) -> bool {
        self.scene_crc == crc32fast::hash(scene_text.as_bytes())
    }

    /// Reads the timeline of `run`, `None` when it has none.
    pub fn read(run: &RunDir) -> anyhow::Result<Option<Timeline>> {
        let p = path(run);
        let text = match std::fs::read_to_string(&p) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(e).with_context(|| format!("cannot read {}", p.display())),
        };
        Timeline::parse(&text)
            .map(Some)
            .with_context(|| format!("{} is not a timeline", p.display()))
    }

    /// Parses the text of a timeline file.
    pub fn parse(text: &str) -> anyhow::Result<Timeline> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, head) = lines.next().ok_or_else(|| anyhow!("empty file"))?;
        let head: Value = serde_json::from_str(head).context("line 1")?;
        if head["timeline"] != json!(1) {
            return Err(anyhow!("line 1: not a version 1 timeline header"));
        }
        let scene_crc = head["scene_crc"]
            .as_u64()
            .and_then(|c| u32::try_from(c).ok())
            .ok_or_else(|| anyhow!("line 1: no scene_crc"))?;
        let mut changes: Vec<Change> = Vec::new();
        for (i, line) in lines {
            let v: Value = serde_json::from_str(line).with_context(|| format!("line {}", i + 1))?;
            let field = |k: &str| {
                v[k].as_str()
                    .map(str::to_string)
                    .ok_or_else(|| anyhow!("line {}: no {k}", i + 1))
            };
            let change = Change {
                step: v["step"]
                    .as_u64()
                    .ok_or_else(|| anyhow!("line {}: no step", i + 1))?,
                time: v["time"].as_f64().unwrap_or(0.0),
                key: field("key")?,
                old: v["old"].as_str().map(str::to_string),
                new: field("new")?,
            };
            if changes.last().is_some_and(|c| c.step > change.step) {
                return Err(anyhow!("line {}: steps out of order", i + 1));
            }
            changes.push(change);
        }
        Ok(Timeline { scene_crc, changes })
    }

    /// The file's text.
    pub fn to_text(&self) -> String {
        let mut out = json!({ "timeline": 1, "scene_crc": self.scene_crc }).to_string();
        out.push('\n');
        for c in &self.changes {
            let line = json!({
                "step": c.step, "time": c.time, "key": c.key, "old": c.old, "new": c.new,
            });
            out.push_str(&line.to_string());
            out.push('\n');
        }
        out
    }

    /// Writes the timeline into `run` (atomically: a crash leaves the old one or the new one).
    pub fn write(&self, run: &RunDir) -> anyhow::Result<()> {
        let p = path(run);
        liquidsim_scene::io::atomic_write(&p, |w| w.write_all(self.to_text().as_bytes()))
            .with_context(|| format!("cannot write {}", p.display()))
    }

    /// Keeps only the changes that applied before step `step` (a restart from a checkpoint of
    /// that step).
    pub fn truncate_at(&mut self, step: u64) {
        self.changes.retain(|c| c.step < step);
    }

    /// The changes as overrides, those that applied before step `step` (all with `u64::MAX`).
    pub fn overrides_before(&self, step: u64) -> Vec<Override> {
        self.changes
            .iter()
            .filter(|c| c.step < step)
            .map(Change::to_override)
            .collect()
    }
}

/// The scene `base` (text of the scene file `file`) with `overrides` applied, validated as
/// any scene: the scene and its text.
pub fn scene_with(
    base: &str,
    file: &Path,
    overrides: &[Override],
) -> anyhow::Result<(Scene, String)> {
    liquidsim_scene::parse_scene_with(base, file, overrides).map_err(|e| anyhow!("{e}"))
}

/// Steps taken by the solver whose checkpoint is `bytes` (its header, `sph::state`).
pub fn checkpoint_steps(bytes: &[u8]) -> Option<u64> {
    // magic (8), version (4), frame (8), time (8), then the step count.
    let b = bytes.get(28..36)?;
    Some(u64::from_le_bytes(b.try_into().ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_timeline_reads_back_what_it_wrote_and_refuses_steps_out_of_order() {
        let mut t = Timeline::new("[simulation]\n");
        t.changes.push(Change {
            step: 3,
            time: 0.003,
            key: "fluids[0].linear_viscosity".into(),
            old: None,
            new: "0.5".into(),
        });
        t.changes.push(Change {
            step: 7,
            time: 0.007,
            key: "simulation.gravity".into(),
            old: Some("[0.0, -9.81, 0.0]".into()),
            new: "[0.0, -5.0, 0.0]".into(),
        });
        let back = Timeline::parse(&t.to_text()).unwrap_or_default();
        assert_eq!(back, t);
        assert!(back.fits("[simulation]\n") && !back.fits("[simulation]\n\n"));
        assert_eq!(back.overrides_before(7).len(), 1);
        let text = t.to_text();
        let mut lines: Vec<&str> = text.lines().collect();
        lines.swap(1, 2);
        assert!(Timeline::parse(&lines.join("\n")).is_err());
        let mut cut = t.clone();
        cut.truncate_at(7);
        assert_eq!(cut.changes.len(), 1);
    }
}
