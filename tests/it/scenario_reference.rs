//! `docs/scenario.md` documents every key of a scenario file, and no key
//! that is gone. The keys are not listed here: serde names them. Every
//! table of `ScenarioFile` is `deny_unknown_fields`, so a key it does not
//! know is refused with the list of the ones it does ("unknown field `x`,
//! expected one of `width_m`, …"); a kind (`kind = "…"`) it does not know
//! with the list of kinds; a choice (`policy = "…"`) with the list of
//! choices. Starting from the built-in default scenario, each table, each
//! kind and each key is probed in turn, and the reference's key tables are
//! held to what the probes find.

use std::collections::{BTreeMap, BTreeSet};

use fairway::scenario::DEFAULT_SCENARIO_TOML;
use fairway::scenario::file::ScenarioFile;
use toml::{Table, Value};

/// A key no table has.
const BOGUS: &str = "zzz_not_a_key";

/// What serde says of a probed document.
#[derive(Debug)]
enum Answer {
    /// An unknown key in a table: the table's keys (none for an empty kind).
    Keys(Vec<String>),
    /// An unknown kind or choice: the ones there are.
    Variants(Vec<String>),
    /// A missing key: for a table without its `kind`, the tag's name.
    Missing(String),
    /// Anything else: accepted, or refused for another reason.
    Other,
}

/// The names in backticks after `prefix` in `message`.
fn backticked_after(message: &str, prefix: &str) -> Option<Vec<String>> {
    let rest = &message[message.find(prefix)? + prefix.len()..];
    Some(
        rest.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect(),
    )
}

fn ask(doc: &Table) -> Answer {
    let text = toml::to_string(doc).expect("a probe serialises");
    let Err(error) = toml::from_str::<ScenarioFile>(&text) else {
        return Answer::Other;
    };
    let message = error.message();
    if let Some(keys) = backticked_after(message, &format!("unknown field `{BOGUS}`, expected")) {
        Answer::Keys(keys)
    } else if message.starts_with(&format!("unknown field `{BOGUS}`, there are no fields")) {
        Answer::Keys(Vec::new())
    } else if let Some(names) =
        backticked_after(message, &format!("unknown variant `{BOGUS}`, expected"))
    {
        Answer::Variants(names)
    } else if let Some(tag) = message.strip_prefix("missing field `") {
        Answer::Missing(tag.trim_end_matches('`').to_string())
    } else {
        Answer::Other
    }
}

/// `table` with `key` set to `value`, in its place if it is there.
fn with(table: &Table, key: &str, value: Value) -> Table {
    let mut table = table.clone();
    table.insert(key.to_string(), value);
    table
}

/// `table` with the bogus key first, before any key that could fail.
fn with_bogus(table: &Table) -> Table {
    let mut probe = Table::new();
    probe.insert(BOGUS.to_string(), Value::Integer(1));
    probe.extend(table.clone());
    probe
}

/// The whole document with a value at the place being probed.
type Place<'a> = &'a dyn Fn(Value) -> Table;

/// What the probes found.
#[derive(Debug, Default)]
struct Found {
    /// Every key, as the reference writes it in the first cell of its row:
    /// `fairway.width_m`, and `fleet.length.kind = "fixed"` for each kind.
    entries: BTreeSet<String>,
    /// The tables and the keys that hold kinds (`fairway`, `fleet.length`).
    tables: BTreeSet<String>,
    /// The tag of each key that holds kinds (`fleet.length` → `kind`).
    tags: BTreeMap<String, String>,
    /// The choices of each key that takes one of a few names.
    choices: BTreeMap<String, Vec<String>>,
}

fn dotted(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// The keys of the table at `path`, given as `context` (what the default
/// scenario holds there), each probed.
fn explore_table(path: &str, context: &Table, place: Place, found: &mut Found) {
    let keys = match ask(&place(Value::Table(with_bogus(context)))) {
        Answer::Keys(keys) => keys,
        other => panic!("`{path}` did not list its keys: {other:?}"),
    };
    for key in keys {
        let at = |value: Value| place(Value::Table(with(context, &key, value)));
        explore_key(&dotted(path, &key), context.get(&key), &at, found);
    }
}

/// One key: a choice, a table, a key of kinds, or a value.
fn explore_key(key: &str, existing: Option<&Value>, place: Place, found: &mut Found) {
    if let Answer::Variants(choices) = ask(&place(Value::String(BOGUS.into()))) {
        found.entries.insert(key.to_string());
        found.choices.insert(key.to_string(), choices);
        return;
    }
    let bogus_table = with_bogus(&Table::new());
    match ask(&place(Value::Table(bogus_table))) {
        Answer::Keys(_) => {
            found.tables.insert(key.to_string());
            let context = existing.and_then(Value::as_table).cloned();
            explore_table(key, &context.unwrap_or_default(), place, found);
        }
        Answer::Missing(tag) => {
            // Either a table of kinds without its tag, or a table the
            // parent accepted and then missed one of its own keys.
            let unknown_kind = with(&Table::new(), &tag, Value::String(BOGUS.into()));
            let Answer::Variants(kinds) = ask(&place(Value::Table(unknown_kind))) else {
                found.entries.insert(key.to_string());
                return;
            };
            found.tables.insert(key.to_string());
            found.tags.insert(key.to_string(), tag.clone());
            for kind in kinds {
                found.entries.insert(format!("{key}.{tag} = \"{kind}\""));
                let context = with(&Table::new(), &tag, Value::String(kind));
                explore_table(key, &context, place, found);
            }
        }
        _ => {
            found.entries.insert(key.to_string());
            // A list of tables (`[[traffic.one_way]]`): its entries' keys,
            // probed in a list of one.
            let in_list = |value: Value| place(Value::Array(vec![value]));
            if let Answer::Keys(_) = ask(&in_list(Value::Table(with_bogus(&Table::new())))) {
                explore_table(key, &Table::new(), &in_list, found);
            }
        }
    }
}

fn default_scenario() -> Table {
    toml::from_str(DEFAULT_SCENARIO_TOML).expect("the default scenario is TOML")
}

fn discover() -> Found {
    let mut found = Found::default();
    let root = |value: Value| match value {
        Value::Table(table) => table,
        _ => unreachable!("the root is a table"),
    };
    explore_table("", &default_scenario(), &root, &mut found);
    found
}

/// The rows of the reference's key tables (whose header's first cell is
/// `key`): the first cell's text in backticks, and the row.
fn documented() -> Vec<(String, String)> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/scenario.md");
    let text = std::fs::read_to_string(path).expect("docs/scenario.md is readable");
    let first_cell = |line: &str| line.split('|').nth(1).unwrap_or("").trim().to_string();
    let mut rows = Vec::new();
    let mut in_key_table = false;
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        if !line.starts_with('|') {
            in_key_table = false;
            continue;
        }
        let separator = lines.peek().is_some_and(|next| next.starts_with("|---"));
        if !in_key_table && separator {
            in_key_table = first_cell(line) == "key";
            lines.next();
            continue;
        }
        if in_key_table {
            let cell = first_cell(line);
            let key = cell
                .strip_prefix('`')
                .and_then(|c| c.strip_suffix('`'))
                .filter(|c| !c.contains('`'))
                .unwrap_or_else(|| panic!("a key row's first cell is one `key`: {line}"));
            rows.push((key.to_string(), line.to_string()));
        }
    }
    rows
}

#[test]
fn discovery_finds_every_key_of_the_default_scenario() {
    fn flatten(path: &str, table: &Table, found: &Found, out: &mut Vec<String>) {
        for (key, value) in table {
            let key_path = dotted(path, key);
            match value {
                Value::Table(inner) if !found.entries.contains(&key_path) => {
                    flatten(&key_path, inner, found, out);
                }
                Value::String(kind) if found.tags.get(path) == Some(key) => {
                    out.push(format!("{key_path} = \"{kind}\""));
                }
                _ => out.push(key_path),
            }
        }
    }
    let found = discover();
    let mut keys = Vec::new();
    flatten("", &default_scenario(), &found, &mut keys);
    let missed: Vec<&String> = keys
        .iter()
        .filter(|k| !found.entries.contains(*k))
        .collect();
    assert!(
        !keys.is_empty() && missed.is_empty(),
        "not discovered: {missed:?}"
    );
}

#[test]
fn every_scenario_key_has_a_row_in_the_reference() {
    let found = discover();
    let rows: BTreeSet<String> = documented().into_iter().map(|(key, _)| key).collect();
    let missing: Vec<&String> = found.entries.difference(&rows).collect();
    assert!(
        missing.is_empty(),
        "docs/scenario.md has no row for these scenario keys (add each with its unit, range \
         and default):\n  {}",
        missing
            .iter()
            .map(|k| format!("`{k}`"))
            .collect::<Vec<_>>()
            .join("\n  ")
    );
}

#[test]
fn the_reference_lists_no_key_a_scenario_lacks() {
    let found = discover();
    let unknown: Vec<String> = documented()
        .into_iter()
        .map(|(key, _)| key)
        .filter(|key| !found.entries.contains(key) && !found.tables.contains(key))
        .collect();
    assert!(
        unknown.is_empty(),
        "docs/scenario.md documents keys a scenario file does not accept:\n  {}",
        unknown
            .iter()
            .map(|k| format!("`{k}`"))
            .collect::<Vec<_>>()
            .join("\n  ")
    );
}

#[test]
fn every_choice_of_a_key_is_named_in_its_row() {
    let found = discover();
    let rows = documented();
    let mut unnamed = Vec::new();
    for (key, choices) in &found.choices {
        let text: String = rows
            .iter()
            .filter(|(k, _)| k == key)
            .map(|(_, row)| row.as_str())
            .collect();
        for choice in choices {
            if !text.contains(&format!("\"{choice}\"")) {
                unnamed.push(format!("`{key}`: \"{choice}\""));
            }
        }
    }
    assert!(
        unnamed.is_empty(),
        "docs/scenario.md does not name these choices in their key's row:\n  {}",
        unnamed.join("\n  ")
    );
}
