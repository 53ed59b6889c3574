//! What an importer's logger received: the log sink passed as `componentEnvironment`
//! (FMI 2.0) or `instanceEnvironment` (FMI 3.0).

use crate::status::Status;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// One logged message.
#[derive(Debug, Clone)]
pub struct LogEntry {
    /// The instance name the FMU passed (FMI 2.0); empty for FMI 3.0, whose logger has none.
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

/// What the logger of one instance received.
#[derive(Default)]
pub struct LogSink {
    pub entries: Mutex<Vec<LogEntry>>,
    /// Messages with a `%` that is not part of `%%` (a printf-style logger would misread it).
    pub unescaped_percent: AtomicU64,
    pub total: AtomicU64,
    /// Keep at most this many entries (older ones are dropped; counts stay exact).
    pub keep: usize,
}

/// A printf format without arguments as the text it prints (`%%` is one `%`), and whether
/// it holds another `%` (a conversion that would read a missing argument).
pub fn printf_text(raw: &str) -> (String, bool) {
    let mut msg = String::with_capacity(raw.len());
    let mut chars = raw.chars().peekable();
    let mut bad = false;
    while let Some(c) = chars.next() {
        if c == '%' {
            if chars.peek() == Some(&'%') {
                chars.next();
            } else {
                bad = true;
            }
        }
        msg.push(c);
    }
    (msg, bad)
}

impl LogSink {
    pub fn new(keep: usize) -> Box<LogSink> {
        Box::new(LogSink { keep, ..Default::default() })
    }
    /// Record one message (counted; the oldest kept one dropped when `keep` are held).
    pub fn push(&self, entry: LogEntry) {
        self.total.fetch_add(1, Ordering::Relaxed);
        let mut e = match self.entries.lock() {
            Ok(e) => e,
            Err(p) => p.into_inner(),
        };
        if e.len() >= self.keep.max(1) {
            e.remove(0);
        }
        e.push(entry);
    }
    /// Record an FMI 2.0 message: a printf format (`%` escaped as `%%`).
    pub fn push_printf(&self, instance: String, status: Status, category: String, raw: &str) {
        let (message, bad) = printf_text(raw);
        if bad {
            self.unescaped_percent.fetch_add(1, Ordering::Relaxed);
        }
        self.push(LogEntry { instance, status, category, message });
    }
    pub fn take(&self) -> Vec<LogEntry> {
        match self.entries.lock() {
            Ok(mut e) => std::mem::take(&mut *e),
            Err(p) => std::mem::take(&mut *p.into_inner()),
        }
    }
    pub fn clear(&self) {
        let _ = self.take();
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn printf_escapes_and_the_kept_window() {
        assert_eq!(printf_text("50%% done"), ("50% done".to_string(), false));
        assert!(printf_text("50% done").1, "a lone % is a conversion");
        let sink = LogSink::new(2);
        for m in ["a", "b%", "c"] {
            sink.push_printf("i".into(), 0, "logAll".into(), m);
        }
        let kept: Vec<String> = sink.take().into_iter().map(|e| e.message).collect();
        assert_eq!(kept, ["b%", "c"]);
        assert_eq!(sink.total.load(Ordering::Relaxed), 3);
        assert_eq!(sink.unescaped_percent.load(Ordering::Relaxed), 1);
        assert!(sink.take().is_empty());
    }
}
