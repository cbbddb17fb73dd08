//! One module per subcommand.

pub mod approach;
pub mod bus;
pub mod calibrate;
pub mod camera;
pub mod demo;
pub mod detect;
pub mod dock;
pub mod follow;
pub mod lander;
pub mod localize;
pub mod marker;
pub mod node;
pub mod replay;
pub mod report;
pub mod sim;
pub mod stereo;
pub mod track;

/// Exit status of a command that could not run at all (a missing or unreadable input, an
/// invalid option value), and of a batch command with at least one item that failed (each
/// reported on stdout with its `"error"`). clap's usage errors exit with 2.
pub const EXIT_FAILURE: u8 = 1;

/// `err` and its causes on one line, each said once: `context: cause: cause`. Library errors
/// often quote their source in their own message as well as returning it as the source, so
/// the plain `{err:#}` chain would say "No such file or directory (os error 2)" twice; a cause
/// whose text the line already holds is left out.
pub fn error_text(err: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in err.chain() {
        let text = cause.to_string();
        if text.is_empty() || line.contains(&text) {
            continue;
        }
        if !line.is_empty() {
            line.push_str(": ");
        }
        line.push_str(&text);
    }
    // One line: a cause with line breaks (a parser quoting the input) is folded.
    line.replace('\n', " ")
}

#[cfg(test)]
mod tests {
    use super::error_text;
    use anyhow::Context;

    /// An error that quotes its source and returns it too (as thiserror's `{source}` does).
    #[derive(Debug)]
    struct Quoting {
        source: std::io::Error,
    }

    impl std::fmt::Display for Quoting {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            write!(f, "I/O error on a.png: {}", self.source)
        }
    }

    impl std::error::Error for Quoting {
        fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
            Some(&self.source)
        }
    }

    #[test]
    fn a_cause_quoted_by_its_error_is_said_once() {
        let io = std::io::Error::from(std::io::ErrorKind::NotFound);
        let err = Err::<(), _>(Quoting { source: io })
            .context("reading image a.png")
            .unwrap_err();
        let text = error_text(&err);
        assert_eq!(text.matches("entity not found").count(), 1, "{text}");
        assert!(
            text.starts_with("reading image a.png: I/O error on a.png: "),
            "{text}"
        );
        // The plain chain says it twice: what this function is for.
        assert_eq!(format!("{err:#}").matches("entity not found").count(), 2);
    }
}
