//! The wall sequence's marks on the wall line: where its path leaves the clean touch intervals.

use crate::state::AppState;

/// The parts of the x-interval `path` not covered by any of `covered` (sorted or not).
pub fn uncovered(path: [f64; 2], covered: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let (lo, hi) = (path[0].min(path[1]), path[0].max(path[1]));
    let mut cover: Vec<[f64; 2]> = covered.iter().filter(|c| c[1] > lo && c[0] < hi).copied().collect();
    // By left end: an insertion sort (a handful of intervals; the page's wasm keeps no sort for it).
    for i in 1..cover.len() {
        let mut j = i;
        while j > 0 && cover[j - 1][0] > cover[j][0] {
            cover.swap(j - 1, j);
            j -= 1;
        }
    }
    let mut out = Vec::new();
    let mut at = lo;
    for c in cover {
        if c[0] > at {
            out.push([at, c[0].min(hi)]);
        }
        at = at.max(c[1]);
        if at >= hi {
            break;
        }
    }
    if at < hi {
        out.push([at, hi]);
    }
    out.retain(|r| r[1] - r[0] > 1e-9);
    out
}

/// The wall sequence's path along the wall line, when the state shows one: from the x of its
/// first tip (the report's pose for (12, −18)) to its final target (x = 18).
pub fn sequence_path(state: &AppState) -> Option<[f64; 2]> {
    state.sequence()?;
    let first = state.solution()?.trace.first()?.tip;
    Some([first.x.min(state.target()[0]), first.x.max(state.target()[0])])
}

/// Where the shown wall sequence's path on the wall lies outside the clean touch intervals:
/// where the finger must enter the object to put the tip there (empty without a sequence).
pub fn must_enter_of_state(state: &AppState) -> Vec<[f64; 2]> {
    sequence_path(state).map_or_else(Vec::new, |path| uncovered(path, state.clean_touch()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Scene, solid_wall_description};

    /// The wall sequence's path 12 → 18 on y = −18: the clean touch starts at x ≈ 17.68, so the
    /// finger must enter the object from the start of the path to there.
    #[test]
    fn the_wall_sequence_marks_where_the_finger_must_enter_the_object() {
        let mut state = AppState::default();
        assert!(Scene::of_state(&state, false).must_enter.is_empty(), "no sequence, no mark");
        for mode in [crate::state::WallMode::Cartesian, crate::state::WallMode::Waypoints] {
            state.apply(crate::state::Action::RunWallSequence(mode));
            let scene = Scene::of_state(&state, false);
            let start = state.solution().and_then(|s| s.trace.first()).map(|it| it.tip.x).expect("a trace");
            assert!((start - 12.0).abs() < 0.01);
            assert_eq!(scene.must_enter.len(), 1, "{:?}", scene.must_enter);
            assert_eq!(scene.must_enter[0][0], start);
            assert_eq!(scene.must_enter[0][1], state.clean_touch()[0][0]);
            assert!((scene.must_enter[0][1] - 17.68).abs() < 0.01);
            assert!(
                solid_wall_description(&state).contains("the finger must enter the object for x = 12.0 to 17.7 mm")
            );
        }
    }

    #[test]
    fn uncovered_is_the_path_minus_the_intervals() {
        assert_eq!(uncovered([12.0, 18.0], &[[17.5, 75.0]]), vec![[12.0, 17.5]]);
        assert_eq!(uncovered([18.0, 12.0], &[[17.5, 75.0]]), vec![[12.0, 17.5]]);
        assert_eq!(uncovered([12.0, 18.0], &[]), vec![[12.0, 18.0]]);
        assert_eq!(uncovered([12.0, 18.0], &[[0.0, 100.0]]), Vec::<[f64; 2]>::new());
        assert_eq!(
            uncovered([0.0, 10.0], &[[6.0, 7.0], [2.0, 3.0], [2.5, 4.0]]),
            vec![[0.0, 2.0], [4.0, 6.0], [7.0, 10.0]]
        );
        assert_eq!(uncovered([0.0, 10.0], &[[-5.0, 1.0], [9.0, 20.0]]), vec![[1.0, 9.0]]);
    }
}
