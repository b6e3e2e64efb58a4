//! `--set dotted.key=value`: edits applied to the scenario text before it is
//! parsed, so that the result is validated exactly like a file.

use toml_edit::{DocumentMut, Item, Table, TableLike};

/// A bad `--set` argument.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("--set {argument}: {message}")]
pub struct OverrideError {
    /// The argument as given.
    pub argument: String,
    /// What is wrong.
    pub message: String,
}

fn value_item(text: &str) -> Item {
    // A TOML value if it parses as one (numbers, booleans, arrays, inline
    // tables, quoted strings); otherwise the bare text as a string.
    format!("v = {text}")
        .parse::<DocumentMut>()
        .ok()
        .and_then(|doc| doc.get("v").cloned())
        .unwrap_or_else(|| toml_edit::value(text))
}

fn set(doc: &mut DocumentMut, path: &[&str], item: Item) -> Result<(), String> {
    let (last, parents) = path.split_last().ok_or("the key is empty")?;
    let mut table: &mut dyn TableLike = doc.as_table_mut();
    let mut i = 0;
    while i < parents.len() {
        let key = parents[i];
        if table.get(key).is_none() {
            table.insert(key, Item::Table(Table::new()));
        }
        let entry = table.get_mut(key).expect("inserted above");
        if let Item::ArrayOfTables(list) = entry
            && i + 1 == parents.len()
        {
            // The key names a whole entry: an inline table replaces it.
            let index = last.parse::<usize>().map_err(|_| {
                format!("`{key}` is a list of tables: name an entry by its index, as `{key}.0`")
            })?;
            let n = list.len();
            let slot = list
                .get_mut(index)
                .ok_or_else(|| format!("`{key}` has {n} entries: no entry {index}"))?;
            let Some(inline) = item.as_inline_table() else {
                return Err(format!(
                    "`{key}.{index}` is a table: give one as {{key = value, …}}"
                ));
            };
            *slot = inline.clone().into_table();
            return Ok(());
        }
        if let Item::ArrayOfTables(list) = entry {
            // A list of tables (`[[traffic.one_way]]`): the next part of
            // the key is the entry's index.
            let index = parents
                .get(i + 1)
                .and_then(|k| k.parse::<usize>().ok())
                .ok_or_else(|| {
                    format!("`{key}` is a list of tables: name an entry by its index, as `{key}.0`")
                })?;
            let n = list.len();
            table = list
                .get_mut(index)
                .ok_or_else(|| format!("`{key}` has {n} entries: no entry {index}"))?;
            i += 2;
        } else {
            table = entry
                .as_table_like_mut()
                .ok_or_else(|| format!("`{key}` is not a table"))?;
            i += 1;
        }
    }
    table.insert(last, item);
    Ok(())
}

/// Applies `key=value` overrides to scenario `text`, in order.
///
/// ```
/// use fairway::scenario::overrides::apply;
/// let text = "[fairway]\nwidth_m = 250.0\n";
/// let edited = apply(text, &["fairway.width_m=400".to_string()]).unwrap();
/// assert!(edited.contains("width_m = 400"));
/// ```
pub fn apply(text: &str, overrides: &[String]) -> Result<String, OverrideError> {
    let fail = |argument: &str, message: String| OverrideError {
        argument: argument.to_string(),
        message,
    };
    let mut doc: DocumentMut = text.parse().map_err(|e: toml_edit::TomlError| {
        fail("", format!("the scenario does not parse: {}", e.message()))
    })?;
    for argument in overrides {
        let (key, value) = argument
            .split_once('=')
            .ok_or_else(|| fail(argument, "expected dotted.key=value".to_string()))?;
        let path: Vec<&str> = key.trim().split('.').map(str::trim).collect();
        if path.iter().any(|k| k.is_empty()) {
            return Err(fail(argument, format!("`{key}` is not a dotted key")));
        }
        set(&mut doc, &path, value_item(value.trim())).map_err(|m| fail(argument, m))?;
    }
    Ok(doc.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_entry_of_a_list_of_tables_is_named_by_its_index() {
        let text = "[[traffic.one_way]]\nfrom_m = 1.0\n[[traffic.one_way]]\nfrom_m = 2.0\n";
        let edited = apply(text, &["traffic.one_way.1.from_m=5".into()]).unwrap();
        let doc: DocumentMut = edited.parse().unwrap();
        let list = doc["traffic"]["one_way"].as_array_of_tables().unwrap();
        assert_eq!(list.get(0).unwrap()["from_m"].as_float(), Some(1.0));
        assert_eq!(list.get(1).unwrap()["from_m"].as_integer(), Some(5));
        let err = apply(text, &["traffic.one_way.2.from_m=5".into()]).unwrap_err();
        assert!(err.message.contains("2 entries: no entry 2"), "{err}");
        let edited = apply(text, &["traffic.one_way.0={from_m=7.0}".into()]).unwrap();
        let doc: DocumentMut = edited.parse().unwrap();
        let list = doc["traffic"]["one_way"].as_array_of_tables().unwrap();
        assert_eq!(list.get(0).unwrap()["from_m"].as_float(), Some(7.0));
        assert_eq!(list.len(), 2);
        let err = apply(text, &["traffic.one_way.from_m=5".into()]).unwrap_err();
        assert!(err.message.contains("by its index"), "{err}");
    }

    #[test]
    fn sets_into_inline_tables_and_new_tables() {
        let text = "[fleet]\nlength = { kind = \"fixed\", lpp_m = 25.0 }\n";
        let edited = apply(
            text,
            &["fleet.length.lpp_m=50".into(), "entry.policy=lanes".into()],
        )
        .unwrap();
        let doc: toml::Table = toml::from_str(&edited).unwrap();
        assert_eq!(doc["fleet"]["length"]["lpp_m"].as_integer(), Some(50));
        assert_eq!(doc["entry"]["policy"].as_str(), Some("lanes"));
    }

    #[test]
    fn malformed_arguments_are_named() {
        let err = apply("", &["nokey".into()]).unwrap_err();
        assert!(err.to_string().contains("--set nokey"), "{err}");
    }
}
