//! The report's solver (`Chain::solve_report`, the resumable `ReportRun`): the report's three
//! runs reproduced, chunked runs against a re-implementation of its loop, and its diagnoses.

mod diagnosis;
mod resumable;
mod runs;
