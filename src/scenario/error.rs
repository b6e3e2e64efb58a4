//! Scenario errors: every one names the file, the line and column, and the
//! key (`docs/simulator.md` §6 "Bad input").

use std::ops::Range;

/// A scenario that cannot be run, and where the problem is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ScenarioError {
    /// The file (or `--set`) the problem is in.
    pub source_name: String,
    /// 1-based line; 0 when the problem is in a `--set` value, or in no
    /// line of the file (a key the file does not have).
    pub line: usize,
    /// 1-based column (in characters); 0 with line 0.
    pub column: usize,
    /// Dotted key, e.g. `fairway.width_m`.
    pub key: String,
    /// What is wrong, and what to change.
    pub message: String,
}

impl std::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Self {
            source_name,
            line,
            column,
            key,
            message,
        } = self;
        if *line == 0 {
            write!(f, "{source_name}: `{key}`: {message}")
        } else {
            write!(f, "{source_name}:{line}:{column}: `{key}`: {message}")
        }
    }
}

impl std::error::Error for ScenarioError {}

/// 1-based line and column of byte `offset` in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..text.floor_char_boundary(offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// The dotted key at byte `offset`: the last `[table]` (or
/// `[[array.of.tables]]`) header before it, and the key that starts its
/// line (if any).
pub fn key_at(text: &str, offset: usize) -> String {
    let offset = text.floor_char_boundary(offset.min(text.len()));
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text[line_start..line_end].trim();
    let header = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        // A `[table]` or an `[[array.of.tables]]` entry's header.
        .find(|l| l.starts_with('['))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    if line.starts_with('[') {
        return line
            .trim_matches(|c| c == '[' || c == ']')
            .trim()
            .to_string();
    }
    let key = line
        .split('=')
        .next()
        .map(str::trim)
        .filter(|k| !k.is_empty() && line.contains('='))
        .map(|k| k.trim_matches('"').to_string());
    match (header, key) {
        (Some(h), Some(k)) => format!("{h}.{k}"),
        (None, Some(k)) => k,
        (Some(h), None) => h,
        (None, None) => "(top level)".to_string(),
    }
}

/// Where `key` is written in `text`: the start of the line whose key (by
/// [`key_at`]) is `key`, or the longest written key that holds it (an
/// inline table), if any.
fn key_offset(text: &str, key: &str) -> Option<usize> {
    let mut best: Option<(usize, usize)> = None;
    let mut start = 0;
    for line in text.split_inclusive('\n') {
        let indent = line.len() - line.trim_start().len();
        let written = key_at(text, start + indent);
        let holds = key == written
            || key
                .strip_prefix(written.as_str())
                .is_some_and(|rest| rest.starts_with('.'));
        if holds
            && !line.trim_start().starts_with('#')
            && line.contains('=')
            && best.is_none_or(|(len, _)| written.len() > len)
        {
            best = Some((written.len(), start + indent));
        }
        start += line.len();
    }
    best.map(|(_, offset)| offset)
}

impl ScenarioError {
    /// An error at byte range `span` of `text`, read from `source_name`.
    pub fn at(
        source_name: &str,
        text: &str,
        span: Range<usize>,
        key: Option<&str>,
        message: impl Into<String>,
    ) -> Self {
        let (line, column) = line_column(text, span.start);
        Self {
            source_name: source_name.to_string(),
            line,
            column,
            key: key.map_or_else(|| key_at(text, span.start), str::to_string),
            message: message.into(),
        }
    }

    /// Places an error found in `original` (read from `source_name`) after
    /// the `--set` overrides `sets` were applied to it. An error in a key
    /// an override gave (or under it, or the table it went into) points at
    /// that override; any other at the key's line in the file as written,
    /// which the overrides may have moved in the edited text; a key in
    /// neither, at no line.
    pub fn placed_after_overrides(
        self,
        source_name: &str,
        original: &str,
        sets: &[String],
    ) -> Self {
        let under = |outer: &str, inner: &str| {
            inner == outer
                || inner
                    .strip_prefix(outer)
                    .is_some_and(|rest| rest.starts_with('.'))
        };
        let responsible = sets.iter().rev().find(|set| {
            let key: String = set
                .split_once('=')
                .map_or(set.as_str(), |(k, _)| k)
                .split('.')
                .map(str::trim)
                .collect::<Vec<_>>()
                .join(".");
            under(&key, &self.key) || under(&self.key, &key)
        });
        if let Some(set) = responsible {
            return Self {
                source_name: format!("{source_name}: --set {set}"),
                line: 0,
                column: 0,
                ..self
            };
        }
        let with_sets = format!("{source_name} with --set {}", sets.join(" --set "));
        match key_offset(original, &self.key) {
            Some(offset) => {
                let (line, column) = line_column(original, offset);
                Self {
                    source_name: with_sets,
                    line,
                    column,
                    ..self
                }
            }
            None => Self {
                source_name: with_sets,
                line: 0,
                column: 0,
                ..self
            },
        }
    }

    /// A `toml` parse or type error, placed by its span.
    pub fn from_toml(source_name: &str, text: &str, error: &toml::de::Error) -> Self {
        let span = error.span().unwrap_or(0..0);
        Self::at(source_name, text, span, None, error.message().trim())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_after_overrides_name_the_override_or_the_files_line() {
        let text = "name = \"k\"\n[fairway]\nwidth_m = 250.0\n[time]\ndt_s = 1.0\n";
        let sets = [
            "fairway.length_m=20".to_string(),
            "fleet.length.lpp_m=2".to_string(),
        ];
        let at = |key: &str, line: usize| ScenarioError {
            source_name: "edited".into(),
            line,
            column: 3,
            key: key.into(),
            message: "bad".into(),
        };
        // A key an override gave, and a key under one.
        let e = at("fairway.length_m", 9).placed_after_overrides("k.toml", text, &sets);
        assert_eq!(
            e.to_string(),
            "k.toml: --set fairway.length_m=20: `fairway.length_m`: bad"
        );
        let e = at("fleet.length", 12).placed_after_overrides("k.toml", text, &sets);
        assert_eq!(
            e.to_string(),
            "k.toml: --set fleet.length.lpp_m=2: `fleet.length`: bad"
        );
        // A key of the file: its own line there, not the edited text's.
        let e = at("time.dt_s", 6).placed_after_overrides("k.toml", text, &sets);
        assert_eq!((e.line, e.column), (5, 1));
        assert!(
            e.to_string()
                .starts_with("k.toml with --set fairway.length_m=20 --set ")
        );
        // A key in neither: no line.
        let e = at("measure.gate_x_m", 14).placed_after_overrides("k.toml", text, &sets);
        assert_eq!(e.line, 0);
        assert!(e.to_string().ends_with(": `measure.gate_x_m`: bad"), "{e}");
    }

    #[test]
    fn positions_are_one_based() {
        let text = "a = 1\n[fairway]\nwidth_m = -3\n";
        let offset = text.find("-3").unwrap();
        assert_eq!(line_column(text, offset), (3, 11));
        assert_eq!(key_at(text, offset), "fairway.width_m");
        assert_eq!(key_at(text, 0), "a");
    }
}
