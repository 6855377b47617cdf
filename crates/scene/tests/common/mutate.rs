//! Scene mutations for the fuzz tests of the scene reader (`crates/scene/tests/fuzz_scenes.rs`)
//! and of `liquidsim check` (`crates/cli/tests/fuzz_check.rs`), seeded from the bundled scenes.

use proptest::prelude::*;

/// The bundled scenes, compiled in (a missing file is a build error, not a skipped test).
pub const SEEDS: [&str; 15] = [
    include_str!("../../../../scenes/calm_pool.toml"),
    include_str!("../../../../scenes/dam_break.toml"),
    include_str!("../../../../scenes/four_layers.toml"),
    include_str!("../../../../scenes/glass_sphere.toml"),
    include_str!("../../../../scenes/glass_sphere_absorbing.toml"),
    include_str!("../../../../scenes/green_blob.toml"),
    include_str!("../../../../scenes/honey.toml"),
    include_str!("../../../../scenes/honey_over_model.toml"),
    include_str!("../../../../scenes/red_fountain.toml"),
    include_str!("../../../../scenes/showcase.toml"),
    include_str!("../../../../scenes/splishsplash_dam_break.toml"),
    include_str!("../../../../scenes/torus_drop.toml"),
    include_str!("../../../../scenes/water_drops.toml"),
    include_str!("../../../../scenes/water_surface.toml"),
    include_str!("../../../../scenes/wave_tank.toml"),
];

/// Values a mutation writes in place of a value: extremes, wrong types, malformed TOML.
pub const VALUES: [&str; 24] = [
    "0",
    "-1",
    "1e30",
    "-1e30",
    "1e-30",
    "nan",
    "inf",
    "-inf",
    "4294967295",
    "18446744073709551615",
    "0.0000001",
    "\"\"",
    "\"x\"",
    "[]",
    "[0, 0]",
    "[1e30, 1e30, 1e30]",
    "[nan, 0, 0]",
    "{}",
    "true",
    "{ kind = \"sphere\", center = [0, 0, 0], radius = 1e-9 }",
    "[",
    "\"",
    "1979-05-27",
    "{ kind = \"box\", min = [0, 0, 0], max = [1e9, 1e9, 1e9] }",
];

#[derive(Debug, Clone)]
pub enum Mutation {
    /// Replace the value of the n-th `key = value` line.
    Value(usize, usize),
    /// Delete the n-th line.
    Delete(usize),
    /// Duplicate the n-th line.
    Duplicate(usize),
    /// Insert a byte at a position.
    Insert(usize, u8),
    /// Cut the file at a position.
    Truncate(usize),
    /// Multiply every number of the n-th `key = value` line by 10 to the given power.
    Scale(usize, i32),
    /// Negate every number of the n-th `key = value` line.
    Negate(usize),
}

/// Mutations of the numbers of a scene: scaled by powers of ten, negated, or replaced by an
/// extreme value (zero, huge, tiny, NaN, a string).
#[allow(dead_code)]
pub fn numeric_mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), prop_oneof![-6..=-1i32, 1..=6i32])
            .prop_map(|(l, k)| Mutation::Scale(l, k)),
        1 => any::<usize>().prop_map(Mutation::Negate),
        2 => (any::<usize>(), 0..VALUES.len()).prop_map(|(l, v)| Mutation::Value(l, v)),
    ]
}

/// Indices of the `key = value` lines of `lines` (not comments).
fn keyed(lines: &[&str]) -> Vec<usize> {
    (0..lines.len())
        .filter(|&i| lines[i].contains(" = ") && !lines[i].trim_start().starts_with('#'))
        .collect()
}

/// `value` with every number in it passed through `f` (an integer stays one where `f` keeps it
/// whole); names and strings are left alone.
fn map_numbers(value: &str, f: impl Fn(f64) -> f64) -> String {
    let bytes = value.as_bytes();
    let mut out = String::new();
    let mut i = 0;
    let mut in_string = false;
    while i < bytes.len() {
        let c = bytes[i] as char;
        if c == '"' {
            in_string = !in_string;
        }
        let starts_number = !in_string
            && (c.is_ascii_digit() || c == '-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
            && (i == 0 || !(bytes[i - 1] as char).is_ascii_alphanumeric() && bytes[i - 1] != b'_');
        if !starts_number {
            out.push(c);
            i += 1;
            continue;
        }
        let start = i;
        i += 1;
        while i < bytes.len()
            && (bytes[i].is_ascii_digit()
                || b".eE_".contains(&bytes[i])
                || (b"+-".contains(&bytes[i]) && b"eE".contains(&bytes[i - 1])))
        {
            i += 1;
        }
        let literal = &value[start..i];
        match literal.replace('_', "").parse::<f64>() {
            Ok(x) => {
                let y = f(x);
                let integer = !literal.contains(['.', 'e', 'E']);
                if integer && y.fract() == 0.0 && y.abs() < 9e15 {
                    out.push_str(&format!("{}", y as i64));
                } else {
                    out.push_str(&format!("{y:e}"));
                }
            }
            Err(_) => out.push_str(literal),
        }
    }
    out
}

pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), 0..VALUES.len()).prop_map(|(l, v)| Mutation::Value(l, v)),
        1 => any::<usize>().prop_map(Mutation::Delete),
        1 => any::<usize>().prop_map(Mutation::Duplicate),
        1 => (any::<usize>(), any::<u8>()).prop_map(|(at, b)| Mutation::Insert(at, b)),
        1 => any::<usize>().prop_map(Mutation::Truncate),
    ]
}

pub fn apply(text: &str, m: &Mutation) -> String {
    let lines: Vec<&str> = text.lines().collect();
    if lines.is_empty() {
        return text.to_string();
    }
    match *m {
        Mutation::Scale(n, _) | Mutation::Negate(n) => {
            let keyed = keyed(&lines);
            let Some(&i) = keyed.get(n % keyed.len().max(1)) else {
                return text.to_string();
            };
            let Some((key, value)) = lines[i].split_once(" = ") else {
                return text.to_string();
            };
            let value = match *m {
                Mutation::Scale(_, k) => map_numbers(value, |x| x * 10f64.powi(k)),
                _ => map_numbers(value, |x| -x),
            };
            let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            out[i] = format!("{key} = {value}");
            out.join("\n")
        }
        Mutation::Value(n, v) => {
            let keyed = keyed(&lines);
            let Some(&i) = keyed.get(n % keyed.len().max(1)) else {
                return text.to_string();
            };
            let key = lines[i].split(" = ").next().unwrap_or_default();
            let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            out[i] = format!("{key} = {}", VALUES[v]);
            out.join("\n")
        }
        Mutation::Delete(n) => {
            let mut out = lines.clone();
            out.remove(n % lines.len());
            out.join("\n")
        }
        Mutation::Duplicate(n) => {
            let mut out = lines.clone();
            let i = n % lines.len();
            out.insert(i, lines[i]);
            out.join("\n")
        }
        Mutation::Insert(at, b) => {
            let mut bytes = text.as_bytes().to_vec();
            bytes.insert(at % (bytes.len() + 1), b);
            String::from_utf8_lossy(&bytes).into_owned()
        }
        Mutation::Truncate(at) => {
            let mut cut = at % (text.len() + 1);
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            text[..cut].to_string()
        }
    }
}
