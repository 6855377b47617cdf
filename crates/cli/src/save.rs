//! "Save to scene" of `view --live`: the values a live run changed, written back into the
//! user's scene file with `toml_edit`, so every comment, the order of the keys and the
//! formatting of everything else stay as they were. A value that is already in the file is
//! replaced in place (its comments and spacing kept); a key the file leaves at its default is
//! added as `--set` would add it; a body added live becomes one more `[[bodies]]` table.

use anyhow::{Context, anyhow};
use liquidsim_scene::Override;
use toml_edit::{DocumentMut, Item, Value};

/// The scene text with the changes written back, and the keys that were written.
#[derive(Debug, Clone, PartialEq)]
pub struct Saved {
    /// The new scene file text.
    pub text: String,
    /// The key paths written, in order.
    pub keys: Vec<String>,
}

enum Seg<'a> {
    Key(&'a str),
    Index(usize),
}

/// `fluids[0].linear_viscosity` as keys and indices.
fn segments(path: &str) -> Option<Vec<Seg<'_>>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = part.split_once('[').map_or((part, ""), |(n, r)| (n, r));
        if name.is_empty() {
            return None;
        }
        out.push(Seg::Key(name));
        while !rest.is_empty() {
            let (i, after) = rest.split_once(']')?;
            out.push(Seg::Index(i.parse().ok()?));
            rest = match after {
                "" => "",
                a => a.strip_prefix('[')?,
            };
        }
    }
    Some(out)
}

fn value_of(item: &Item, segs: &[Seg<'_>]) -> Option<Value> {
    let inline = |t: &toml_edit::Table| Value::InlineTable(t.clone().into_inline_table());
    match item {
        Item::Value(v) => value_at(v, segs).cloned(),
        Item::Table(t) => match segs {
            [] => Some(inline(t)),
            [Seg::Key(k), rest @ ..] => value_of(t.get(k)?, rest),
            _ => None,
        },
        Item::ArrayOfTables(a) => match segs {
            [Seg::Index(i), rest @ ..] => {
                let t = a.get(*i)?;
                match rest {
                    [] => Some(inline(t)),
                    [Seg::Key(k), more @ ..] => value_of(t.get(k)?, more),
                    _ => None,
                }
            }
            _ => None,
        },
        Item::None => None,
    }
}

fn value_at<'a>(v: &'a Value, segs: &[Seg<'_>]) -> Option<&'a Value> {
    match (v, segs) {
        (_, []) => Some(v),
        (Value::InlineTable(t), [Seg::Key(k), rest @ ..]) => value_at(t.get(k)?, rest),
        (Value::Array(a), [Seg::Index(i), rest @ ..]) => value_at(a.get(*i)?, rest),
        _ => None,
    }
}

fn value_at_mut<'a>(v: &'a mut Value, segs: &[Seg<'_>]) -> Option<&'a mut Value> {
    match segs {
        [] => Some(v),
        [Seg::Key(k), rest @ ..] => match v {
            Value::InlineTable(t) => value_at_mut(t.get_mut(k)?, rest),
            _ => None,
        },
        [Seg::Index(i), rest @ ..] => match v {
            Value::Array(a) => value_at_mut(a.get_mut(*i)?, rest),
            _ => None,
        },
    }
}

/// The value already written at `segs` (inside tables, arrays of tables and inline values).
fn existing_mut<'a>(item: &'a mut Item, segs: &[Seg<'_>]) -> Option<&'a mut Value> {
    match item {
        Item::Value(v) => value_at_mut(v, segs),
        Item::Table(t) => match segs {
            [Seg::Key(k), rest @ ..] => existing_mut(t.get_mut(k)?, rest),
            _ => None,
        },
        Item::ArrayOfTables(a) => match segs {
            [Seg::Index(i), Seg::Key(k), rest @ ..] => {
                existing_mut(a.get_mut(*i)?.get_mut(k)?, rest)
            }
            _ => None,
        },
        Item::None => None,
    }
}

/// The value at key path `path` of TOML `text`, as TOML (a table as an inline table), without
/// its comments; `None` where the text does not have it.
pub fn get(text: &str, path: &str) -> Option<String> {
    let doc: DocumentMut = text.parse().ok()?;
    let mut v = value_of(doc.as_item(), &segments(path)?)?;
    v.decor_mut().clear();
    Some(v.to_string())
}

/// Writes the values of `keys` in `current` (the live run's scene text) into `original` (the
/// scene file's text), each where it stands or added where the file has none; a key whose value
/// the file already holds is left alone.
pub fn write_back(original: &str, current: &str, keys: &[String]) -> anyhow::Result<Saved> {
    let mut doc: DocumentMut = original
        .parse()
        .context("the scene file is not valid TOML any more")?;
    let mut written = Vec::new();
    for key in keys {
        if written.contains(key) {
            continue;
        }
        let Some(new) = get(current, key) else {
            continue;
        };
        if get(&doc.to_string(), key).as_deref() == Some(new.as_str()) {
            continue;
        }
        let segs = segments(key).ok_or_else(|| anyhow!("malformed key path {key}"))?;
        let value: Value = new
            .parse()
            .map_err(|e| anyhow!("{key} = {new}: not a TOML value: {e}"))?;
        match existing_mut(doc.as_item_mut(), &segs) {
            Some(v) => {
                let decor = v.decor().clone();
                *v = value;
                *v.decor_mut() = decor;
            }
            None => {
                let o = Override {
                    path: key.clone(),
                    value: new,
                };
                let text = liquidsim_scene::overrides::apply(&doc.to_string(), &[o])?;
                doc = text.parse().context("the edited scene is not valid TOML")?;
            }
        }
        written.push(key.clone());
    }
    Ok(Saved {
        text: doc.to_string(),
        keys: written,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "# a scene\n[simulation]\ngravity = [0, -9.81, 0] # down\n\n\
        [[fluids]]\nname = \"water\"\nlinear_viscosity   = 0.1  # honey-ish\n\n\
        [[fluids]]\nname = \"oil\"\n";

    #[test]
    fn values_are_read_by_key_path() {
        assert_eq!(
            get(SCENE, "fluids[0].linear_viscosity").as_deref(),
            Some("0.1")
        );
        assert_eq!(
            get(SCENE, "simulation.gravity[1]").as_deref(),
            Some("-9.81")
        );
        assert_eq!(get(SCENE, "fluids[1].linear_viscosity"), None);
        assert!(get(SCENE, "fluids[1]").is_some_and(|t| t.contains("name = \"oil\"")));
    }

    #[test]
    fn a_value_is_replaced_in_place_and_a_missing_one_added() {
        let current = SCENE.replace("0.1  #", "0.5  #").replace(
            "name = \"oil\"\n",
            "name = \"oil\"\nlinear_viscosity = 2.0\n",
        );
        let keys = [
            "fluids[0].linear_viscosity".to_string(),
            "fluids[1].linear_viscosity".to_string(),
            "simulation.gravity".to_string(),
        ];
        let saved = write_back(SCENE, &current, &keys).unwrap_or_else(|e| panic!("{e}"));
        // Gravity did not change: not written. The comment after the viscosity stays.
        assert_eq!(saved.keys, keys[..2].to_vec());
        assert_eq!(saved.text, current);
    }
}
