//! A proptest run that counts the cases it skipped, for property tests whose generator can draw
//! inputs the core rejects (a chain that does not build): skipped cases pass, so a generator
//! that drew only those would test nothing unless the count is bounded after the run.

use std::cell::Cell;

use proptest::strategy::Strategy;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// Runs `test` on `cases` cases drawn from `strategy` through proptest's runner (with the
/// regressions file beside `source_file`, as the `proptest!` macro does); `test` says `false`
/// for a case it skipped. Panics with proptest's report on a failure; otherwise returns how
/// many cases ran and how many were skipped.
pub fn run_counting_skips<S: Strategy>(
    source_file: &'static str,
    cases: u32,
    strategy: &S,
    test: impl Fn(S::Value) -> Result<bool, TestCaseError>,
) -> (usize, usize) {
    let mut runner = TestRunner::new(Config { source_file: Some(source_file), ..Config::with_cases(cases) });
    let (ran, skipped) = (Cell::new(0usize), Cell::new(0usize));
    let result = runner.run(strategy, |value| {
        let counter = if test(value)? { &ran } else { &skipped };
        counter.set(counter.get() + 1);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}\n{runner}");
    }
    (ran.get(), skipped.get())
}
