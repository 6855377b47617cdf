//! Command-line overrides of scene settings, `--set key.path=value`, as SPlisHSPlasH's `--param`
//! does. An override is applied to the TOML document before it is parsed and validated, so it
//! meets the very checks the file's own values meet; its problems are reported as
//! `--set key.path=value: reason` rather than at a line of the file. The edited document is the
//! scene a run records in its run directory, so later stages see the same values.
//!
//! A key path is the one validation messages print: dotted keys, with `[i]` for an entry of an
//! array of tables or of an array (`fluids[1].spacing`, `simulation.domain.max`). The value is
//! TOML (`0.5`, `[320, 180]`, `{ kind = "sphere", center = [0, 1, 0], radius = 0.2 }`, `"water"`);
//! a bare word such as `water` is taken as a string. An index one past the end of an array of
//! tables appends a table (`bodies[1]={ fluid = "water", shape = ..., insert_at = 0.5 }` on a
//! file with one body).

use std::fmt;

use toml_edit::{DocumentMut, Item, Table, TableLike, Value};

/// One `--set key.path=value` override.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Override {
    /// Key path, e.g. `render.resolution` or `fluids[0].spacing`.
    pub path: String,
    /// The value as given (TOML, or a bare word taken as a string).
    pub value: String,
}

/// An override that is not of the form `key.path=value`, or cannot be applied to the document.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("--set {given}: {reason}")]
pub struct OverrideError {
    /// The override as the user gave it.
    pub given: String,
    /// Why it was refused.
    pub reason: String,
}

impl fmt::Display for Override {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}", self.path, self.value)
    }
}

impl Override {
    /// Parses `key.path=value`.
    pub fn parse(arg: &str) -> Result<Override, OverrideError> {
        let fail = |reason: &str| OverrideError {
            given: arg.to_string(),
            reason: reason.to_string(),
        };
        let Some((path, value)) = arg.split_once('=') else {
            return Err(fail(
                "expected key.path=value, e.g. --set simulation.duration=0.5",
            ));
        };
        let path = path.trim();
        if path.is_empty() || segments(path).is_none() {
            return Err(fail(
                "the key path must be dotted keys with [index] for arrays, e.g. fluids[0].spacing",
            ));
        }
        Ok(Override {
            path: path.to_string(),
            value: value.trim().to_string(),
        })
    }

    /// Whether a problem at key path `problem` concerns this override: the same key, or a key
    /// inside the table or array it set.
    pub fn covers(&self, problem: &str) -> bool {
        problem == self.path
            || problem
                .strip_prefix(self.path.as_str())
                .is_some_and(|rest| rest.starts_with('.') || rest.starts_with('['))
    }

    fn toml_value(&self) -> Result<Value, OverrideError> {
        if let Ok(v) = self.value.parse::<Value>() {
            return Ok(v);
        }
        let bare = !self.value.is_empty()
            && self
                .value
                .chars()
                .all(|c| c.is_alphanumeric() || "_-./".contains(c));
        if bare {
            return Ok(Value::from(self.value.as_str()));
        }
        Err(OverrideError {
            given: self.to_string(),
            reason:
                "the value is not TOML (quote strings with spaces or brackets: \"...\"; arrays \
                     as [1, 2])"
                    .into(),
        })
    }
}

/// A key path segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Seg<'a> {
    Key(&'a str),
    Index(usize),
}

/// The segments of `fluids[1].spacing`, or `None` when the path is malformed.
fn segments(path: &str) -> Option<Vec<Seg<'_>>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = part.split_once('[').map_or((part, ""), |(k, r)| (k, r));
        let valid_key = !key.is_empty()
            && key
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !valid_key {
            return None;
        }
        out.push(Seg::Key(key));
        while !rest.is_empty() {
            let (idx, after) = rest.split_once(']')?;
            out.push(Seg::Index(idx.parse().ok()?));
            rest = match after {
                "" => "",
                a => a.strip_prefix('[')?,
            };
        }
    }
    Some(out)
}

/// Applies `overrides` in order to the scene text and returns the edited text. Keys that do not
/// exist yet are added (so `--set simulation.springs=true` works on a file that never mentions
/// springs); whether they are known keys is then for the parser to say.
pub fn apply(text: &str, overrides: &[Override]) -> Result<String, OverrideError> {
    if overrides.is_empty() {
        return Ok(text.to_string());
    }
    let Ok(mut doc) = text.parse::<DocumentMut>() else {
        // Leave a malformed file to the parser, which names its line and column.
        return Ok(text.to_string());
    };
    for o in overrides {
        let value = o.toml_value()?;
        let segs = segments(&o.path).ok_or_else(|| OverrideError {
            given: o.to_string(),
            reason: "malformed key path".into(),
        })?;
        set_in_table(doc.as_table_mut(), &segs, value).map_err(|reason| OverrideError {
            given: o.to_string(),
            reason,
        })?;
    }
    Ok(doc.to_string())
}

fn implicit_table() -> Item {
    let mut t = Table::new();
    t.set_implicit(true);
    Item::Table(t)
}

fn set_in_table(t: &mut dyn TableLike, segs: &[Seg<'_>], value: Value) -> Result<(), String> {
    match segs {
        [Seg::Key(k)] => {
            let _ = t.insert(k, Item::Value(value));
            Ok(())
        }
        [Seg::Key(k), rest @ ..] => {
            if t.get(k).is_none() {
                let fresh = match rest {
                    // `bodies[0]={...}` on a file without bodies starts the array.
                    [Seg::Index(0)] => Item::ArrayOfTables(Default::default()),
                    [Seg::Index(_), ..] => return Err(format!("{k} does not exist to index into")),
                    _ => implicit_table(),
                };
                let _ = t.insert(k, fresh);
            }
            match t.get_mut(k) {
                Some(child) => set_in_item(child, k, rest, value),
                None => Err(format!("{k} cannot be set")),
            }
        }
        _ => Err("an [index] needs an array before it".into()),
    }
}

fn set_in_item(item: &mut Item, name: &str, segs: &[Seg<'_>], value: Value) -> Result<(), String> {
    match item {
        Item::Table(t) => set_in_table(t, segs, value),
        Item::ArrayOfTables(a) => {
            let [Seg::Index(i), rest @ ..] = segs else {
                return Err(format!(
                    "{name} is an array of tables: give an index, e.g. {name}[0]"
                ));
            };
            let len = a.len();
            if *i == len && rest.is_empty() {
                // One past the end appends a table (a body added by `view --live`).
                return match value {
                    Value::InlineTable(inline) => {
                        a.push(inline.into_table());
                        Ok(())
                    }
                    _ => Err(format!(
                        "{name}[{i}] is a table: give {{ key = value, ... }}"
                    )),
                };
            }
            let Some(t) = a.get_mut(*i) else {
                return Err(format!(
                    "{name}[{i}] does not exist: the file has {len} {name}"
                ));
            };
            if rest.is_empty() {
                return match value {
                    Value::InlineTable(inline) => {
                        *t = inline.into_table();
                        Ok(())
                    }
                    _ => Err(format!(
                        "{name}[{i}] is a table: give {{ key = value, ... }}"
                    )),
                };
            }
            set_in_table(t, rest, value)
        }
        Item::Value(v) => set_in_value(v, name, segs, value),
        Item::None => Err(format!("{name} cannot be set")),
    }
}

fn set_in_value(v: &mut Value, name: &str, segs: &[Seg<'_>], value: Value) -> Result<(), String> {
    match (v, segs) {
        (Value::InlineTable(t), [Seg::Key(k), rest @ ..]) => {
            if rest.is_empty() {
                let _ = t.insert(*k, value);
                return Ok(());
            }
            if t.get(k).is_none() {
                let _ = t.insert(*k, Value::InlineTable(Default::default()));
            }
            match t.get_mut(k) {
                Some(child) => set_in_value(child, k, rest, value),
                None => Err(format!("{k} cannot be set")),
            }
        }
        (Value::Array(a), [Seg::Index(i), rest @ ..]) => {
            let len = a.len();
            let Some(child) = a.get_mut(*i) else {
                return Err(format!(
                    "{name}[{i}] does not exist: {name} has {len} entries"
                ));
            };
            if rest.is_empty() {
                *child = value;
                Ok(())
            } else {
                set_in_value(child, name, rest, value)
            }
        }
        (_, [Seg::Index(_), ..]) => Err(format!("{name} is not an array")),
        (_, _) => Err(format!("{name} is not a table")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str, args: &[&str]) -> Result<String, OverrideError> {
        let o: Vec<Override> = args.iter().map(|a| Override::parse(a).unwrap()).collect();
        apply(text, &o)
    }

    #[test]
    fn paths_parse_and_cover_their_children() {
        assert_eq!(
            segments("fluids[1].spacing"),
            Some(vec![Seg::Key("fluids"), Seg::Index(1), Seg::Key("spacing")])
        );
        assert_eq!(segments("a[0][2]").map(|s| s.len()), Some(3));
        for bad in ["", "a..b", "a[x]", "a[1", "a]1"] {
            assert_eq!(segments(bad), None, "{bad:?}");
        }
        assert_eq!(
            Override::parse("novalue"),
            Err(OverrideError {
                given: "novalue".into(),
                reason: "expected key.path=value, e.g. --set simulation.duration=0.5".into()
            })
        );
        let o = Override::parse("camera = {fov_y = 30}").unwrap();
        assert!(o.covers("camera") && o.covers("camera.fov_y") && !o.covers("camera_x"));
    }

    #[test]
    fn values_replace_in_place_and_missing_keys_are_added() {
        let text = "# a comment\n[render]\nresolution = [4, 3] # small\n\n[[fluids]]\nname = \"a\"\n\
                    [simulation]\ndomain = { min = [0, 0, 0], max = [1, 1, 1] }\n";
        let out = set(
            text,
            &[
                "render.resolution=[320, 180]",
                "fluids[0].name=water",
                "simulation.domain.max=[2, 2, 2]",
                "mesh.iso_level=0.5",
            ],
        )
        .unwrap();
        assert!(
            out.starts_with("# a comment\n[render]\nresolution = [320, 180]"),
            "{out}"
        );
        assert!(out.contains("name = \"water\""), "{out}");
        assert!(out.contains("max = [2, 2, 2]"), "{out}");
        assert!(out.contains("[mesh]\niso_level = 0.5"), "{out}");
        let e = set(text, &["fluids[3].name=x"]).unwrap_err().to_string();
        assert_eq!(
            e,
            "--set fluids[3].name=x: fluids[3] does not exist: the file has 1 fluids"
        );
        let e = set(text, &["fluids.name=x"]).unwrap_err().to_string();
        assert!(e.contains("give an index"), "{e}");
        let e = set(text, &["render.resolution=[1, 2"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("is not TOML"), "{e}");
    }

    #[test]
    fn an_index_one_past_the_end_appends_a_table() {
        let ball = "{ fluid = \"water\", shape = { kind = \"sphere\", center = [0, 0, 0], radius = 0.1 } }";
        let one = "[[bodies]]\nfluid = \"water\"\n";
        let o = |path: &str| Override::parse(&format!("{path}={ball}")).unwrap();
        let two = apply(one, &[o("bodies[1]")]).unwrap();
        assert_eq!(two.matches("[[bodies]]").count(), 2, "{two}");
        assert!(two.starts_with(one), "{two}");
        assert!(apply(one, &[o("bodies[2]")]).is_err());
        let first = apply("[simulation]\n", &[o("bodies[0]")]).unwrap();
        assert_eq!(first.matches("[[bodies]]").count(), 1, "{first}");
    }
}
