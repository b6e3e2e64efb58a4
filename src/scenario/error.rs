//! Scenario errors: every one names the file, the line and column, and the
//! key (`docs/simulator.md` §6 "Bad input").

use std::ops::Range;

/// A scenario that cannot be run, and where the problem is.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{source_name}:{line}:{column}: `{key}`: {message}")]
pub struct ScenarioError {
    /// The file (or `--set`) the problem is in.
    pub source_name: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column (in characters).
    pub column: usize,
    /// Dotted key, e.g. `fairway.width_m`.
    pub key: String,
    /// What is wrong, and what to change.
    pub message: String,
}

/// 1-based line and column of byte `offset` in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..text.floor_char_boundary(offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// The dotted key at byte `offset`: the last `[table]` header before it,
/// and the key that starts its line (if any).
pub fn key_at(text: &str, offset: usize) -> String {
    let offset = text.floor_char_boundary(offset.min(text.len()));
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text[line_start..line_end].trim();
    let header = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('[') && !l.starts_with("[["))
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
    fn positions_are_one_based() {
        let text = "a = 1\n[fairway]\nwidth_m = -3\n";
        let offset = text.find("-3").unwrap();
        assert_eq!(line_column(text, offset), (3, 11));
        assert_eq!(key_at(text, offset), "fairway.width_m");
        assert_eq!(key_at(text, 0), "a");
    }
}
