//! How a test that cannot run here says so: never a silent pass.
//!
//! `skip(test, reason)` prints `SKIPPED: test: reason` and returns, so the test ends without
//! asserting anything. Under CI (`CI` set to anything but `false` or `0`) a skip fails the test
//! instead, unless `tests/allowed_skips.txt` lists the test with the reason it may skip there.

/// Ends a test that cannot run on this machine: reports it, or fails under CI unless allowed.
pub fn skip(test: &str, reason: &str) {
    let ci = std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0");
    let allowed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/allowed_skips.txt"
    ))
    .unwrap_or_default()
    .lines()
    .filter(|l| !l.trim_start().starts_with('#'))
    .filter_map(|l| l.split_once(':'))
    .any(|(name, _)| name.trim() == test);
    if ci && !allowed {
        panic!(
            "{test} would be skipped under CI ({reason}); install what it needs or list it in tests/allowed_skips.txt with the reason"
        );
    }
    eprintln!("SKIPPED: {test}: {reason}");
}
