//! Standard output through [`say!`] and [`sayln!`]: a closed pipe ends the
//! command quietly.

/// Prints to standard output; a closed pipe ends the command quietly.
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::cli::write_stdout(&format!($($arg)*))?
    };
}

/// [`say!`] with a newline.
macro_rules! sayln {
    () => {
        $crate::cli::write_stdout("\n")?
    };
    ($($arg:tt)*) => {
        $crate::cli::write_stdout(&format!("{}\n", format_args!($($arg)*)))?
    };
}

/// Standard output was closed by its reader: not an error to report.
#[derive(Debug, thiserror::Error)]
#[error("standard output closed")]
pub struct ClosedPipe;

/// Writes `text` to standard output, flushing it; a closed pipe becomes
/// [`ClosedPipe`], which `main` turns into a quiet exit.
pub fn write_stdout(text: &str) -> anyhow::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ClosedPipe.into()),
        other => Ok(other?),
    }
}

/// Prints `value` as pretty JSON.
pub fn print_json<T: serde::Serialize + ?Sized>(value: &T) -> anyhow::Result<()> {
    sayln!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}
