//! Writing to standard output without panicking when the reader goes away (`kick … | head`).

use std::io::{ErrorKind, Write};

/// Writes `text` to standard output. A closed pipe ends the output quietly (Ok); other write
/// errors are returned.
///
/// # Errors
/// Any I/O error except a broken pipe.
pub fn stdout(text: &str) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        r => r,
    }
}

/// Writes `text` and a newline to standard output (see [`stdout`]).
///
/// # Errors
/// Any I/O error except a broken pipe.
pub fn line(text: &str) -> std::io::Result<()> {
    stdout(&format!("{text}\n"))
}
