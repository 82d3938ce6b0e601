//! What to draw, as plain data.
//!
//! Pure: the page builds a [`Scene`] from the kinematics and hands it to the renderer, so what
//! is drawn is tested natively; only `render` knows plotters.

use nalgebra::{Point2, Vector2};

use crate::analysis::orientation::reachable_orientations;
use crate::analysis::solid::penetrations;
use crate::analysis::workspace::Region;
use crate::kinematics::{Chain, JointAngles, Solution, Variables, joint_names};
use crate::state::AppState;
use crate::view::ViewBox;

/// A labelled point of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// "M", "P", "D" or "E" (the thumb: "M", "I", "E").
    pub label: &'static str,
    /// Position in mm.
    pub at: [f64; 2],
    /// The unit direction its label goes in, away from the phalanges that meet here (see
    /// [`label_directions`]), so that no label sits on a link, on the tip's target or on the palm.
    pub outward: [f64; 2],
    /// How far the joint lies inside the wall (mm below the wall line), when it does: the
    /// canvas draws it in the warning colour with this depth beside it.
    pub depth: Option<f64>,
}

impl Joint {
    /// The canvas's warning beside a joint inside the wall, e.g. "D 6.1 mm inside"; None when
    /// the joint is not inside.
    pub fn inside_label(&self) -> Option<String> {
        self.depth.map(|d| format!("{} {} mm inside", self.label, depth_text(d, 1)))
    }
}

/// A depth (mm) with `decimals` decimals, but never rounded down to zero: a joint a few
/// microns inside reads "0.004", not "0.0" (at most 4 significant figures of a tiny depth).
pub fn depth_text(depth: f64, decimals: usize) -> String {
    let unit = 10f64.powi(-(decimals as i32));
    if depth >= 0.5 * unit || depth.is_nan() || depth <= 0.0 {
        format!("{depth:.decimals$}")
    } else {
        // Enough decimals for two significant figures, at most 12.
        let d = ((-depth.log10()).ceil() as usize + 1).clamp(decimals, 12);
        format!("{depth:.d$}")
    }
}

/// One joint of a pose inside the wall: its label and depth (mm), for the readout and the
/// description.
#[derive(Debug, Clone, PartialEq)]
pub struct Inside {
    /// "P", "D" or "E" (the thumb: "I" or "E").
    pub joint: &'static str,
    /// Depth below the wall line (mm, > 0).
    pub depth: f64,
}

/// The joints of the pose the state shows that lie inside the wall, palm first.
pub fn inside_wall(state: &AppState) -> Vec<Inside> {
    let q = state.chain.joint_angles(&state.pose);
    penetrations(&state.chain, &q, state.wall_y)
        .into_iter()
        .map(|p| Inside { joint: p.joint, depth: p.depth })
        .collect()
}

/// The `inside-wall` readout: each joint of the shown pose inside the wall with its depth,
/// e.g. "D 6.094 mm"; empty when the pose is clean.
pub fn inside_wall_readout(state: &AppState) -> String {
    inside_wall(state)
        .iter()
        .map(|i| format!("{} {} mm", i.joint, depth_text(i.depth, 3)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What the canvas shows of the solid wall, in words for screen readers (appended to the
/// state's scene description): the joints of the shown pose inside the wall ("D is 6.1 mm
/// inside the wall"), the clean touch intervals, the clean workspace overlay and, for the wall
/// sequence, the stretch of its path where the finger must enter the object.
pub fn solid_wall_description(state: &AppState) -> String {
    let inside = inside_wall(state);
    let mut out = String::new();
    if inside.is_empty() {
        out.push_str("No joint is inside the wall.");
    } else {
        let parts: Vec<String> =
            inside.iter().map(|i| format!("{} is {} mm inside the wall", i.joint, depth_text(i.depth, 1))).collect();
        out.push_str(&format!("Warning: {}.", join_words(&parts)));
    }
    let spans = |intervals: &[[f64; 2]]| {
        join_words(
            &intervals
                .iter()
                .map(|t| format!("x = {:.1} to {:.1} mm", t[0], t[1]).replace('-', "−"))
                .collect::<Vec<_>>(),
        )
    };
    if state.clean_touch.is_empty() {
        out.push_str(" With no joint inside the wall the tip cannot touch it.");
    } else {
        out.push_str(&format!(
            " With no joint inside the wall the tip can touch it for {}.",
            spans(&state.clean_touch)
        ));
    }
    if state.show_clean {
        out.push_str(" The clean workspace, where the tip can go with no joint inside the wall, is shown hatched.");
    }
    let must_enter = must_enter_of_state(state);
    if !must_enter.is_empty() {
        out.push_str(&format!(
            " On the wall sequence's path the finger must enter the object for {}.",
            spans(&must_enter)
        ));
    }
    out
}

/// "a", "a and b", "a, b and c".
fn join_words(parts: &[String]) -> String {
    match parts {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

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
    state.sequence?;
    let first = state.solution.as_ref()?.trace.first()?.tip;
    Some([first.x.min(state.target[0]), first.x.max(state.target[0])])
}

/// Where the shown wall sequence's path on the wall lies outside the clean touch intervals:
/// where the finger must enter the object to put the tip there (empty without a sequence).
pub fn must_enter_of_state(state: &AppState) -> Vec<[f64; 2]> {
    sequence_path(state).map_or_else(Vec::new, |path| uncovered(path, &state.clean_touch))
}

/// Everything the canvas shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The finger, palm (M) first, tip (E) last.
    pub joints: Vec<Joint>,
    /// Earlier iterations' poses (joints palm first, each with its depth inside the wall, if
    /// any), drawn faded.
    pub ghosts: Vec<Vec<Joint>>,
    /// The wall edge y = h; the object is y ≤ h (mm).
    pub wall_y: f64,
    /// The IK target, if any (mm).
    pub target: Option<[f64; 2]>,
    /// The fingertip at each iteration up to the one shown, numbered from 0 (mm).
    pub tip_path: Vec<[f64; 2]>,
    /// The reachable workspace's boundary loops, when the overlay is on (mm).
    pub workspace: Vec<Vec<[f64; 2]>>,
    /// The x-intervals of the wall line the tip can touch, whatever the other joints do (mm).
    pub touch: Vec<[f64; 2]>,
    /// The x-intervals of the wall line the tip can touch with no joint inside the wall (mm).
    pub clean_touch: Vec<[f64; 2]>,
    /// The clean workspace's boundary loops, when its overlay is on (mm; outer loops
    /// counter-clockwise, holes clockwise, so a nonzero fill leaves the holes open).
    pub clean: Vec<Vec<[f64; 2]>>,
    /// The stretches of the wall sequence's path on the wall outside `clean_touch`: where the
    /// finger must enter the object (x-intervals, mm; empty without a sequence).
    pub must_enter: Vec<[f64; 2]>,
    /// The region of the plane shown.
    pub view: ViewBox,
    /// The manipulability ellipse at the tip, when the state asks for it.
    pub ellipse: Option<Ellipse>,
    /// The orientations of the distal phalanx at a hovered point of the workspace, if any.
    pub fan: Option<Fan>,
}

/// The directions of the distal phalanx with which the tip reaches one point, as a fan of
/// segments ending at that point.
#[derive(Debug, Clone, PartialEq)]
pub struct Fan {
    /// The point (mm).
    pub at: [f64; 2],
    /// The reachable distal angles φ: intervals, degenerate [φ, φ] for isolated poses (rad).
    pub ranges: Vec<[f64; 2]>,
    /// Distal phalanges, DIP (or IP) joint first and the tip at `at` last (mm).
    pub segments: Vec<[[f64; 2]; 2]>,
    /// The text drawn beside the point, e.g. "φ ∈ [−80°, −20°]".
    pub label: String,
}

/// The largest gap between two drawn directions of a fan (rad): 3°.
const FAN_STEP: f64 = std::f64::consts::PI / 60.0;

impl Fan {
    /// The fan at `p` for `chain`, or `None` when the tip cannot reach `p` (or `p` is not finite).
    pub fn at(chain: &Chain, p: [f64; 2]) -> Option<Fan> {
        let o = reachable_orientations(chain, Point2::new(p[0], p[1])).ok()?;
        if o.ranges.is_empty() {
            return None;
        }
        let l3 = chain.lengths().last().copied()?;
        let mut segments = Vec::new();
        for &[a, b] in &o.ranges {
            let n = ((b - a) / FAN_STEP).ceil().clamp(0.0, 120.0) as usize;
            for i in 0..=n {
                let phi = if n == 0 { a } else { a + (b - a) * i as f64 / n as f64 };
                segments.push([[p[0] - l3 * phi.cos(), p[1] - l3 * phi.sin()], p]);
            }
        }
        let deg = |v: f64| format!("{:.0}°", v.to_degrees()).replace('-', "−");
        let label = if o.ranges.iter().all(|r| r[0] == r[1]) {
            format!("φ = {}", o.ranges.iter().map(|r| deg(r[0])).collect::<Vec<_>>().join(", "))
        } else {
            let parts: Vec<String> = o
                .ranges
                .iter()
                .map(|r| if r[0] == r[1] { deg(r[0]) } else { format!("[{}, {}]", deg(r[0]), deg(r[1])) })
                .collect();
            format!("φ ∈ {}", parts.join(" ∪ "))
        };
        Some(Fan { at: p, ranges: o.ranges, segments, label })
    }
}

/// How many decimals the axis labels need for ticks `step` mm apart (steps are 1, 2 or 5 × 10ᵏ):
/// none for steps of 1 mm or more, k for a step of 10⁻ᵏ … 9·10⁻ᵏ; at most 9.
pub fn label_decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    // A little slack so 0.001 (stored as 0.00099999…) still counts as 10⁻³.
    (-(step.log10() + 1e-9)).ceil().clamp(0.0, 9.0) as usize
}

/// One axis label: `value` with `decimals` decimals, "0" rather than "-0", a true minus sign.
pub fn tick_label(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    let zero = text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.');
    if zero { text.trim_start_matches('-').to_string() } else { text.replace('-', "−") }
}

/// How many earlier poses are drawn as ghosts at most (the report's figures 9–14 show six).
pub const MAX_GHOSTS: usize = 8;

/// The joints of pose `q`, labelled, each with its depth inside the wall y = `wall_y` (the
/// core's [`penetrations`], so the canvas flags exactly what the solid wall counts as inside).
fn labelled(chain: &Chain, q: &JointAngles, wall_y: f64) -> Vec<Joint> {
    let labels: &[&str] = if chain.joint_count() == 2 { &["M", "I", "E"] } else { &["M", "P", "D", "E"] };
    debug_assert_eq!(joint_names(chain.joint_count()).len() + 1, labels.len());
    let points: Vec<[f64; 2]> = chain.pose(q).points.iter().map(|p| [p.x, p.y]).collect();
    let outward = label_directions(&points);
    let inside = penetrations(chain, q, wall_y);
    points
        .iter()
        .zip(labels)
        .zip(outward)
        .map(|((&at, &label), outward)| {
            let depth = inside.iter().find(|p| p.joint == label).map(|p| p.depth);
            Joint { label, at, outward, depth }
        })
        .collect()
}

/// Unit vector from `from` towards `to`; `None` when they coincide.
fn unit(from: [f64; 2], to: [f64; 2]) -> Option<[f64; 2]> {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let n = dx.hypot(dy);
    (n > 1e-12 && n.is_finite()).then(|| [dx / n, dy / n])
}

/// Where each joint's label goes, for the chain's points M … E: at a joint, along the bisector of
/// the outer angle between the two phalanges that meet there (the palm, along −x, counts as the
/// link before M); at the tip E, straight on along the distal phalanx, beyond the fingertip and
/// whatever target it touches. Where the two links are in line, the label goes to their left
/// (the dorsal side of a straight finger).
pub fn label_directions(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let up = [0.0, 1.0];
    (0..points.len())
        .map(|i| {
            let back = if i == 0 { Some([-1.0, 0.0]) } else { unit(points[i], points[i - 1]) };
            let Some(ahead) = points.get(i + 1).and_then(|&next| unit(points[i], next)) else {
                // The tip: on along the last link.
                return back.map_or(up, |b| [-b[0], -b[1]]);
            };
            let Some(back) = back else { return [-ahead[1], ahead[0]] };
            // The outer bisector points away from the sum of the two link directions; when the
            // links are in line (a zero sum), to the left of the link ahead.
            let sum = [back[0] + ahead[0], back[1] + ahead[1]];
            unit(sum, [0.0, 0.0]).unwrap_or([-ahead[1], ahead[0]])
        })
        .collect()
}

impl Scene {
    /// The finger at `q`, with the wall, the target and the tip path of `solution`.
    pub fn new(
        chain: &Chain,
        q: &JointAngles,
        wall_y: f64,
        target: Option<[f64; 2]>,
        solution: Option<&Solution>,
    ) -> Scene {
        let shown = solution.map_or(0, |s| s.trace.len().saturating_sub(1));
        Scene::at_iteration(chain, q, wall_y, target, solution, shown)
    }

    /// Like [`new`](Self::new), showing the solve up to iteration `shown`: the tip path so far
    /// and the poses of the iterations before it as ghosts.
    pub fn at_iteration(
        chain: &Chain,
        q: &JointAngles,
        wall_y: f64,
        target: Option<[f64; 2]>,
        solution: Option<&Solution>,
        shown: usize,
    ) -> Scene {
        let trace = solution.map_or(&[][..], |s| &s.trace[..(shown + 1).min(s.trace.len())]);
        let tip_path = trace.iter().map(|it| [it.tip.x, it.tip.y]).collect();
        let earlier = &trace[..trace.len().saturating_sub(1)];
        let ghosts = earlier[earlier.len().saturating_sub(MAX_GHOSTS)..]
            .iter()
            .map(|it| labelled(chain, &it.q, wall_y))
            .collect();
        // Show the whole reach of the finger around M, and the wall below it.
        let view = ViewBox::fit_reach(chain);
        Scene {
            joints: labelled(chain, q, wall_y),
            ghosts,
            wall_y,
            target,
            tip_path,
            workspace: Vec::new(),
            touch: Vec::new(),
            clean_touch: Vec::new(),
            clean: Vec::new(),
            must_enter: Vec::new(),
            view,
            ellipse: None,
            fan: None,
        }
    }

    /// The scene of an application state (the workspace overlay when `overlay` is set; the
    /// clean workspace when the state shows it, traced now if it was not yet).
    pub fn of_state(state: &AppState, overlay: bool) -> Scene {
        let clean = state.show_clean.then(|| state.clean.region());
        Scene::of_state_with_clean(state, overlay, clean)
    }

    /// Like [`of_state`](Self::of_state), with the clean workspace's region given (or None,
    /// not drawn): the page traces it off the drawing path, so a limit change never waits for it.
    pub fn of_state_with_clean(state: &AppState, overlay: bool, clean: Option<&Region>) -> Scene {
        let q = state.chain.joint_angles(&state.pose);
        let mut scene = Scene::at_iteration(
            &state.chain,
            &q,
            state.wall_y,
            Some(state.target),
            state.solution.as_ref(),
            state.shown,
        );
        if overlay {
            scene.workspace.clone_from(&state.workspace);
        }
        scene.touch.clone_from(&state.touch);
        scene.clean_touch.clone_from(&state.clean_touch);
        if let Some(region) = clean.filter(|_| state.show_clean) {
            scene.clean = region.loops.iter().map(|l| l.points.iter().map(|p| [p.x, p.y]).collect()).collect();
        }
        scene.must_enter = must_enter_of_state(state);
        scene.ellipse = Some(Ellipse::at(&state.chain, &state.pose, ELLIPSE_SCALE_RAD));
        scene.view = state.view;
        scene
    }
}

/// One row of the iteration table: the pass, the joint angles, the tip and its distance to the target.
#[derive(Debug, Clone, PartialEq)]
pub struct IterationRow {
    /// The pass number, 0 for the start pose.
    pub pass: usize,
    /// The joint angles q = (θM, θP, θD) at this pass (rad; θD derived in the coupled model).
    pub q: JointAngles,
    /// The fingertip (mm).
    pub tip: [f64; 2],
    /// |target − tip| (mm).
    pub error: f64,
}

/// The rows of the iteration table that are rendered: a window around the iteration shown,
/// so that a trace of 10 000 iterations does not put 10 000 rows in the page.
#[derive(Debug, Clone, PartialEq)]
pub struct TableWindow {
    /// The rows `first..=last` of the trace (empty without a solve).
    pub rows: Vec<IterationRow>,
    /// The first pass in `rows`.
    pub first: usize,
    /// The last pass in `rows`.
    pub last: usize,
    /// The number of passes in the whole trace.
    pub total: usize,
    /// The pass shown on the canvas (its row is highlighted).
    pub shown: usize,
}

/// How many rows the table renders on each side of the iteration shown.
pub const TABLE_HALF_WINDOW: usize = 30;

impl TableWindow {
    /// The rows within `half` passes of the iteration shown (the window is shifted, not cut,
    /// near either end of the trace so that it keeps `2·half + 1` rows when the trace has them).
    pub fn of_state(state: &AppState, half: usize) -> TableWindow {
        let Some(solution) = state.solution.as_ref().filter(|s| !s.trace.is_empty()) else {
            return TableWindow { rows: Vec::new(), first: 0, last: 0, total: 0, shown: 0 };
        };
        let total = solution.trace.len();
        let shown = state.shown.min(total - 1);
        let width = (2 * half + 1).min(total);
        let first = shown.saturating_sub(half).min(total - width);
        let last = first + width - 1;
        let rows = solution.trace[first..=last]
            .iter()
            .enumerate()
            .map(|(i, it)| IterationRow { pass: first + i, q: it.q, tip: [it.tip.x, it.tip.y], error: it.error.norm() })
            .collect();
        TableWindow { rows, first, last, total, shown }
    }
}

/// The smallest error drawn on the log axis (mm): an exact hit (error 0) is drawn at this floor,
/// since log 0 does not exist.
pub const ERROR_FLOOR_MM: f64 = 1e-12;

/// The data of the error-vs-iteration plot (log y axis).
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorPlot {
    /// (pass, |error| in mm), the error clamped below at [`ERROR_FLOOR_MM`].
    pub points: Vec<[f64; 2]>,
    /// How many errors were below the floor and drawn at it.
    pub clamped: usize,
    /// The pass shown (the marker), if there is a trace.
    pub shown: Option<usize>,
    /// The solver's tolerance (mm), drawn as a horizontal line.
    pub tolerance: f64,
    /// The y range of the axis (mm): both positive, decades around the data and the tolerance.
    pub y_range: [f64; 2],
    /// The x range of the axis (passes).
    pub x_range: [f64; 2],
}

impl ErrorPlot {
    /// The plot of the current trace's errors.
    pub fn of_state(state: &AppState) -> ErrorPlot {
        let tolerance = state.options.tolerance;
        let errors: Vec<f64> =
            state.solution.as_ref().map(|s| s.trace.iter().map(|it| it.error.norm()).collect()).unwrap_or_default();
        let clamped = errors.iter().filter(|e| e.is_nan() || **e < ERROR_FLOOR_MM).count();
        let points: Vec<[f64; 2]> = errors
            .iter()
            .enumerate()
            .map(|(i, e)| [i as f64, if *e >= ERROR_FLOOR_MM { *e } else { ERROR_FLOOR_MM }])
            .collect();
        let (lo, hi) = points
            .iter()
            .map(|p| p[1])
            .chain([tolerance.max(ERROR_FLOOR_MM)])
            .fold((f64::INFINITY, 0.0_f64), |(lo, hi), e| (lo.min(e), hi.max(e)));
        // Whole decades, with at least one decade of room.
        let y_min = 10f64.powf(lo.log10().floor());
        let y_max = 10f64.powf(hi.log10().ceil()).max(y_min * 10.0);
        let last = points.len().saturating_sub(1) as f64;
        ErrorPlot {
            shown: (!points.is_empty()).then(|| state.shown.min(points.len() - 1)),
            points,
            clamped,
            tolerance,
            y_range: [y_min, y_max],
            x_range: [0.0, last.max(1.0)],
        }
    }

    /// How many labels the iteration axis asks for: at most 8, and no more than there are whole
    /// passes in its range, so that the ticks fall on whole passes (a short run of 2 passes got
    /// ticks at 0, 0.5, 1, 1.5, 2, printed "0 0 1 2 2").
    pub fn iteration_labels(&self) -> usize {
        let passes = (self.x_range[1] - self.x_range[0]).round();
        if passes.is_finite() && passes >= 1.0 { (passes as usize + 1).min(8) } else { 2 }
    }
}

/// The label of an iteration-axis tick: the pass number, or nothing between whole passes.
pub fn iteration_tick_label(value: f64) -> String {
    if (value - value.round()).abs() < 1e-9 { format!("{value:.0}") } else { String::new() }
}

/// How many x-buckets a long error trace is reduced to for drawing (about one per pixel column).
pub const ERROR_PLOT_BUCKETS: usize = 1000;

impl ErrorPlot {
    /// The points to draw as a line: all of them when there are at most `2·buckets`, otherwise
    /// the smallest and largest error of each of `buckets` runs of passes (in pass order), so the
    /// drawn envelope is the same as the full line's at screen resolution.
    pub fn decimated(&self, buckets: usize) -> Vec<[f64; 2]> {
        let buckets = buckets.max(1);
        if self.points.len() <= 2 * buckets {
            return self.points.clone();
        }
        let run = self.points.len().div_ceil(buckets);
        let mut out = Vec::with_capacity(2 * buckets + 2);
        out.extend(self.points.first().copied());
        for chunk in self.points.chunks(run) {
            let by_error = |a: &&[f64; 2], b: &&[f64; 2]| a[1].total_cmp(&b[1]);
            if let (Some(lo), Some(hi)) = (chunk.iter().min_by(by_error), chunk.iter().max_by(by_error)) {
                let (a, b) = if lo[0] <= hi[0] { (lo, hi) } else { (hi, lo) };
                for p in [a, b] {
                    if out.last().is_none_or(|end| end[0] < p[0]) {
                        out.push(*p);
                    }
                }
            }
        }
        if let Some(&last) = self.points.last()
            && out.last() != Some(&last)
        {
            out.push(last);
        }
        out
    }
}

/// The Jacobian at a pose and what it says about how the tip can move.
#[derive(Debug, Clone, PartialEq)]
pub struct JacobianPanel {
    /// J = ∂tip/∂u, 2 rows × `dof` columns (mm per rad, shown as mm).
    pub rows: [Vec<f64>; 2],
    /// det J (mm²) for the models with two variables (coupled fingers, the thumb).
    pub det: Option<f64>,
    /// Yoshikawa's manipulability w = √det(J Jᵀ) = σ₁σ₂ (mm²).
    pub manipulability: f64,
    /// The singular values σ₁ ≥ σ₂ ≥ 0 (mm).
    pub singular_values: [f64; 2],
    /// The left singular vectors (unit, in the plane), matching `singular_values`.
    pub directions: [[f64; 2]; 2],
    /// Whether σ₂/σ₁ is below [`NEAR_SINGULAR_RATIO`] (or J vanishes).
    pub near_singular: bool,
}

/// Below this ratio σ_min/σ_max the pose counts as near a singular pose.
pub const NEAR_SINGULAR_RATIO: f64 = 0.05;

impl JacobianPanel {
    /// The panel of the model's variables `u` on `chain`.
    pub fn at(chain: &Chain, u: &Variables) -> JacobianPanel {
        let dof = chain.dof();
        let j = chain.jacobian(u);
        let rows = [(0..dof).map(|c| j[(0, c)]).collect(), (0..dof).map(|c| j[(1, c)]).collect()];
        let det = (dof == 2).then(|| j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)]);
        let m = chain.manipulability(u);
        let s = m.singular_values;
        let near_singular = s[1] < NEAR_SINGULAR_RATIO * s[0] || s[0] == 0.0 || s[1].is_nan();
        JacobianPanel { rows, det, manipulability: m.w(), singular_values: s, directions: m.directions, near_singular }
    }
}

/// The joint-space radius of the manipulability ellipse drawn (rad): the ellipse is the set of
/// tip displacements J·Δu for ‖Δu‖ ≤ this.
pub const ELLIPSE_SCALE_RAD: f64 = 0.2;

/// The manipulability ellipse at the tip: where the tip goes for joint changes ‖Δu‖ ≤ `scale`.
#[derive(Debug, Clone, PartialEq)]
pub struct Ellipse {
    /// The centre: the fingertip (mm).
    pub centre: [f64; 2],
    /// The two semi-axes as vectors σᵢ·scale·uᵢ (mm), the longer first.
    pub semi_axes: [[f64; 2]; 2],
    /// The joint-space radius (rad).
    pub scale: f64,
}

impl Ellipse {
    /// The ellipse at the pose `u` of `chain`, for joint changes up to `scale` rad.
    pub fn at(chain: &Chain, u: &Variables, scale: f64) -> Ellipse {
        let tip = chain.tip(&chain.joint_angles(u));
        Ellipse { centre: [tip.x, tip.y], semi_axes: chain.manipulability(u).semi_axes(scale), scale }
    }

    /// `n` points around the ellipse (mm), closed (the first repeated at the end).
    pub fn outline(&self, n: usize) -> Vec<[f64; 2]> {
        let n = n.max(3);
        let (a, b) = (Vector2::from(self.semi_axes[0]), Vector2::from(self.semi_axes[1]));
        (0..=n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let p = a * t.cos() + b * t.sin();
                [self.centre[0] + p.x, self.centre[1] + p.y]
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};

    #[test]
    fn ghosts_and_the_tip_path_follow_the_iteration_shown() {
        let state = AppState::default();
        let solution = state.solution.as_ref().expect("solved");
        let q = state.chain.joint_angles(&solution.trace[3].variables);
        let scene = Scene::at_iteration(&state.chain, &q, -18.0, None, Some(solution), 3);
        assert_eq!(scene.tip_path.len(), 4, "iterations 0..=3");
        assert_eq!(scene.ghosts.len(), 3, "the poses before the one shown");
        assert_eq!(scene.ghosts[0].len(), 4, "M, P, D, E");
        let tip0 = solution.trace[0].tip;
        assert_eq!(scene.ghosts[0][3].at, [tip0.x, tip0.y]);
        let overlay = Scene::of_state(&state, true);
        assert!(!overlay.workspace.is_empty() && !overlay.touch.is_empty());
        assert!(Scene::of_state(&state, false).workspace.is_empty());
    }

    /// The joints of a pose by forward kinematics written out here (not the crate's): M, then
    /// each joint after the links along their absolute angles.
    fn joints_by_hand(lengths: &[f64], q: &[f64]) -> Vec<[f64; 2]> {
        let (mut phi, mut p) = (0.0, [0.0, 0.0]);
        let mut out = vec![p];
        for (l, a) in lengths.iter().zip(q) {
            phi += a;
            p = [p[0] + l * phi.cos(), p[1] + l * phi.sin()];
            out.push(p);
        }
        out
    }

    /// Checks every joint's flag against the hand-computed pose: a depth h − y exactly when y < h.
    fn assert_flags(joints: &[Joint], lengths: &[f64], q: &[f64], h: f64, what: &str) {
        let by_hand = joints_by_hand(lengths, q);
        assert_eq!(joints.len(), by_hand.len());
        for (j, p) in joints.iter().zip(&by_hand) {
            match j.depth {
                Some(d) => {
                    assert!(p[1] < h, "{what}: {} at y = {} is flagged but not inside", j.label, p[1]);
                    assert!((d - (h - p[1])).abs() < 1e-9, "{what}: {} depth {d} vs {}", j.label, h - p[1]);
                }
                None => assert!(p[1] >= h - 1e-9, "{what}: {} at y = {} is inside but not flagged", j.label, p[1]),
            }
        }
    }

    /// The report's run (1) ends with D about 6 mm inside the wall y = −18: the scene flags D
    /// (and no other joint) with its depth h − y_D, y_D = L1 sin θM + L2 sin(θM + θP), and
    /// every ghost's joints likewise; a pose held above the wall has no flag at all.
    #[test]
    fn a_joint_inside_the_wall_is_flagged_with_its_depth_and_a_clean_pose_has_none() {
        let state = AppState::default();
        let solution = state.solution.as_ref().expect("solved");
        let last = solution.trace.last().expect("a trace");
        let lengths = state.chain.lengths();
        let (tm, tp) = (last.q[0], last.q[1]);
        let h = state.wall_y;
        let y_d = lengths[0] * tm.sin() + lengths[1] * (tm + tp).sin();
        assert!((h - y_d - 6.1).abs() < 0.1, "the report's D is about 6 mm inside: {}", h - y_d);
        let scene = Scene::of_state(&state, false);
        let flagged: Vec<(&str, f64)> = scene.joints.iter().filter_map(|j| j.depth.map(|d| (j.label, d))).collect();
        assert_eq!(flagged.len(), 1, "{flagged:?}");
        assert_eq!(flagged[0].0, "D");
        assert!((flagged[0].1 - (h - y_d)).abs() < 1e-9, "{} vs {}", flagged[0].1, h - y_d);
        assert_eq!(scene.joints[2].inside_label().as_deref(), Some("D 6.1 mm inside"));
        assert_eq!(scene.joints[1].inside_label(), None);
        assert_flags(&scene.joints, lengths, last.q.as_slice(), h, "pose shown");
        // The ghosts: every earlier iteration, flagged joint by joint.
        assert_eq!(scene.ghosts.len(), solution.trace.len() - 1);
        for (i, (ghost, it)) in scene.ghosts.iter().zip(&solution.trace).enumerate() {
            assert_flags(ghost, lengths, it.q.as_slice(), h, &format!("ghost {i}"));
        }
        assert!(scene.ghosts.iter().flatten().any(|j| j.depth.is_some()), "some earlier iterate is inside too");
        // Stepping back to iteration 0 (the straight finger at −30°): the shown pose is the start's.
        let mut start = state.clone();
        start.apply(crate::state::Action::ShowIteration(0));
        let scene0 = Scene::of_state(&start, false);
        assert_flags(&scene0.joints, lengths, solution.trace[0].q.as_slice(), h, "iteration 0");
        // A pose held above the wall, on every finger: nothing is flagged.
        for finger in Finger::ALL {
            let chain = crate::kinematics::Chain::finger(finger, Model::Free).expect("catalogue");
            let q = crate::kinematics::JointAngles::new(0.2, -0.3, -0.2);
            let clean = Scene::new(&chain, &q, -18.0, None, None);
            assert!(clean.joints.iter().all(|j| j.depth.is_none() && j.inside_label().is_none()), "{finger:?}");
        }
        // The readout and the words for screen readers say the same.
        assert_eq!(inside_wall_readout(&state), format!("D {:.3} mm", h - y_d));
        assert!(
            solid_wall_description(&state).starts_with("Warning: D is 6.1 mm inside the wall."),
            "{}",
            solid_wall_description(&state)
        );
        let mut lifted = state.clone();
        lifted.apply(crate::state::Action::SetTarget([40.0, 10.0]));
        if inside_wall(&lifted).is_empty() {
            assert_eq!(inside_wall_readout(&lifted), "");
            assert!(solid_wall_description(&lifted).starts_with("No joint is inside the wall."));
        }
    }

    /// The wall bar is two bars: where the tip touches the wall at all (coupled index:
    /// [7.81, 75.89]) and where it touches with no joint inside ([17.68, 75.89], the lesson's).
    #[test]
    fn the_two_wall_bars_carry_the_plain_and_the_clean_touch_intervals() {
        let state = AppState::default();
        let scene = Scene::of_state(&state, false);
        assert_eq!(scene.touch, state.touch);
        assert_eq!(scene.clean_touch, state.clean_touch);
        let near = |got: &[[f64; 2]], want: [f64; 2]| {
            got.len() == 1 && (got[0][0] - want[0]).abs() < 0.01 && (got[0][1] - want[1]).abs() < 0.01
        };
        assert!(near(&scene.touch, [7.81, 75.89]), "{:?}", scene.touch);
        assert!(near(&scene.clean_touch, [17.68, 75.89]), "{:?}", scene.clean_touch);
        assert!(
            solid_wall_description(&state)
                .contains("With no joint inside the wall the tip can touch it for x = 17.7 to 75.9 mm.")
        );
    }

    /// The clean workspace overlay: the traced region's loops, all on or above the wall line,
    /// drawn only when the state shows it.
    #[test]
    fn the_clean_overlay_is_the_clean_region_above_the_wall() {
        let mut state = AppState::default();
        let scene = Scene::of_state(&state, false);
        let region = state.clean.region();
        assert_eq!(scene.clean.len(), region.loops.len());
        assert!(!scene.clean.is_empty());
        for (drawn, traced) in scene.clean.iter().zip(&region.loops) {
            assert_eq!(drawn.len(), traced.points.len());
            assert!(drawn.iter().all(|p| p[1] >= state.wall_y - 1e-6), "a clean tip is never inside the wall");
        }
        // Its lowest points are the clean touch interval on the wall line.
        let on_wall: Vec<f64> =
            scene.clean.iter().flatten().filter(|p| (p[1] - state.wall_y).abs() < 1e-6).map(|p| p[0]).collect();
        let (lo, hi) = on_wall.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(*x), h.max(*x)));
        assert!((lo - state.clean_touch[0][0]).abs() < 0.3 && (hi - state.clean_touch[0][1]).abs() < 0.3, "{lo} {hi}");
        // The points www/e2e/wall-drawing.test.js samples: one in the clean workspace, one the
        // tip reaches only inside the wall. (Above the wall, the coupled index reaches only a
        // sliver with a joint inside, around (14, −16).)
        let at = |x: f64, y: f64| nalgebra::Point2::new(x, y);
        assert!(state.clean.contains(at(65.0, 10.0)));
        assert!(state.clean.reachable(at(20.0, -50.0)) && !state.clean.contains(at(20.0, -50.0)));
        assert!(state.clean.reachable(at(14.0, -16.0)) && !state.clean.contains(at(14.0, -16.0)));
        state.apply(crate::state::Action::ShowClean(false));
        assert!(Scene::of_state(&state, false).clean.is_empty());
        assert!(Scene::of_state_with_clean(&AppState::default(), false, None).clean.is_empty());
    }

    /// The wall sequence's path 12 → 18 on y = −18: the clean touch starts at x ≈ 17.68, so the
    /// finger must enter the object from the start of the path to there.
    #[test]
    fn the_wall_sequence_marks_where_the_finger_must_enter_the_object() {
        let mut state = AppState::default();
        assert!(Scene::of_state(&state, false).must_enter.is_empty(), "no sequence, no mark");
        for mode in [crate::state::WallMode::Cartesian, crate::state::WallMode::Waypoints] {
            state.apply(crate::state::Action::RunWallSequence(mode));
            let scene = Scene::of_state(&state, false);
            let start = state.solution.as_ref().and_then(|s| s.trace.first()).map(|it| it.tip.x).expect("a trace");
            assert!((start - 12.0).abs() < 0.01);
            assert_eq!(scene.must_enter.len(), 1, "{:?}", scene.must_enter);
            assert_eq!(scene.must_enter[0][0], start);
            assert_eq!(scene.must_enter[0][1], state.clean_touch[0][0]);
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

    #[test]
    fn depths_are_never_rounded_to_zero() {
        assert_eq!(depth_text(6.094, 1), "6.1");
        assert_eq!(depth_text(0.04, 1), "0.040");
        assert_eq!(depth_text(0.004_2, 1), "0.0042");
        assert_eq!(depth_text(6.0944, 3), "6.094");
        assert_eq!(depth_text(0.000_2, 3), "0.00020");
    }

    #[test]
    fn the_iteration_axis_labels_whole_passes_only() {
        let plot = |last: f64| ErrorPlot {
            points: vec![],
            clamped: 0,
            shown: None,
            tolerance: 0.01,
            y_range: [1e-3, 1.0],
            x_range: [0.0, last],
        };
        // A tick step of at least one pass: at most passes + 1 labels on [0, passes].
        for (last, want) in [(1.0, 2), (2.0, 3), (5.0, 6), (7.0, 8), (9.0, 8), (10_000.0, 8)] {
            assert_eq!(plot(last).iteration_labels(), want, "{last} passes");
        }
        assert_eq!(iteration_tick_label(2.0), "2");
        assert_eq!(iteration_tick_label(10_000.0), "10000");
        assert_eq!(iteration_tick_label(0.5), "");
        assert_eq!(iteration_tick_label(1.5), "");
    }

    #[test]
    fn the_scene_labels_every_joint_and_ends_at_the_tip() {
        for finger in Finger::ALL {
            let chain = crate::kinematics::Chain::finger(finger, Model::Free).expect("catalogue");
            let q = crate::kinematics::JointAngles::new(-0.3, -0.4, -0.2);
            let scene = Scene::new(&chain, &q, -18.0, None, None);
            assert_eq!(scene.joints.len(), chain.joint_count() + 1);
            assert_eq!(scene.joints.first().map(|j| j.label), Some("M"));
            assert_eq!(scene.joints.last().map(|j| j.label), Some("E"));
            let tip = chain.tip(&chain.joint_angles(&q));
            assert_eq!(scene.joints.last().map(|j| j.at), Some([tip.x, tip.y]));
        }
    }

    fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
        a[0] * b[0] + a[1] * b[1]
    }

    /// The labels point away from the links: at a bent joint the direction makes an obtuse angle
    /// with both links (equal angles: the bisector), at the tip it continues the last link.
    #[test]
    fn labels_point_away_from_the_links_that_meet_at_their_joint() {
        let mut rng = crate::kinematics::SplitMix64::new(5);
        for finger in Finger::ALL {
            let chain = crate::kinematics::Chain::finger(finger, Model::Free).expect("catalogue");
            for _ in 0..200 {
                let q = crate::kinematics::JointAngles::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-2.0, 0.0),
                    rng.uniform(-2.0, 0.0),
                );
                let scene = Scene::new(&chain, &q, -18.0, None, None);
                let at: Vec<[f64; 2]> = scene.joints.iter().map(|j| j.at).collect();
                for (i, joint) in scene.joints.iter().enumerate() {
                    let d = joint.outward;
                    assert!((d[0].hypot(d[1]) - 1.0).abs() < 1e-12, "unit length");
                    let link = |a: [f64; 2], b: [f64; 2]| {
                        let n = (b[0] - a[0]).hypot(b[1] - a[1]);
                        [(b[0] - a[0]) / n, (b[1] - a[1]) / n]
                    };
                    let back = if i == 0 { [-1.0, 0.0] } else { link(joint.at, at[i - 1]) };
                    if i + 1 == at.len() {
                        assert!(dot(d, back) < -1.0 + 1e-12, "the tip's label continues the distal phalanx");
                        continue;
                    }
                    let ahead = link(joint.at, at[i + 1]);
                    let (cb, ca) = (dot(d, back), dot(d, ahead));
                    assert!(cb <= 1e-12 && ca <= 1e-12, "{finger:?} {i}: away from both links ({cb}, {ca})");
                    assert!((cb - ca).abs() < 1e-9, "the bisector: equal angles with both links");
                }
            }
        }
        // A straight finger: every label to the left of the links (up), the tip's straight on.
        let points = [[0.0, 0.0], [40.0, 0.0], [65.0, 0.0], [85.0, 0.0]];
        assert_eq!(label_directions(&points), vec![[0.0, 1.0], [0.0, 1.0], [0.0, 1.0], [1.0, 0.0]]);
    }

    /// The tip by forward kinematics, written out independently of the crate: the sum of the
    /// links along their absolute angles.
    fn fk(lengths: &[f64], q: &[f64]) -> [f64; 2] {
        let (mut phi, mut p) = (0.0, [0.0, 0.0]);
        for (l, a) in lengths.iter().zip(q) {
            phi += a;
            p = [p[0] + l * phi.cos(), p[1] + l * phi.sin()];
        }
        p
    }

    /// J by central differences of [`fk`] in the model's variables (coupled: θD = k·θP).
    fn jacobian_by_differences(lengths: &[f64], k: Option<f64>, u: &[f64]) -> Vec<[f64; 2]> {
        let q_of = |u: &[f64]| -> Vec<f64> {
            match k {
                Some(k) => vec![u[0], u[1], k * u[1]],
                None => u.to_vec(),
            }
        };
        let h = 1e-6;
        (0..u.len())
            .map(|c| {
                let (mut up, mut dn) = (u.to_vec(), u.to_vec());
                up[c] += h;
                dn[c] -= h;
                let (a, b) = (fk(lengths, &q_of(&up)), fk(lengths, &q_of(&dn)));
                [(a[0] - b[0]) / (2.0 * h), (a[1] - b[1]) / (2.0 * h)]
            })
            .collect()
    }

    fn long_trace_state(n: usize) -> AppState {
        let mut state = AppState::default();
        if let Some(s) = state.solution.as_mut() {
            let first = s.trace[0];
            s.trace = (0..n)
                .map(|i| {
                    let mut it = first;
                    it.q[0] = i as f64 * 1e-4;
                    it
                })
                .collect();
        }
        state
    }

    #[test]
    fn the_table_shows_the_report_run_and_its_error_is_the_distance_to_the_target() {
        let state = AppState::default();
        let table = TableWindow::of_state(&state, TABLE_HALF_WINDOW);
        // The report's run (1): converged at pass 5 with the tip at (11.995, −17.998).
        assert_eq!((table.first, table.last, table.total, table.shown), (0, 5, 6, 5));
        let row = &table.rows[5];
        assert_eq!(row.pass, 5);
        assert!((row.tip[0] - 11.995).abs() < 5e-4 && (row.tip[1] + 17.998).abs() < 5e-4, "{:?}", row.tip);
        for row in &table.rows {
            let tip = fk(state.chain.lengths(), row.q.as_slice());
            assert!((tip[0] - row.tip[0]).abs() < 1e-9 && (tip[1] - row.tip[1]).abs() < 1e-9);
            let d = ((state.target[0] - tip[0]).powi(2) + (state.target[1] - tip[1]).powi(2)).sqrt();
            assert!((row.error - d).abs() < 1e-9, "pass {}: {} vs {d}", row.pass, row.error);
        }
        // The start pose of run (1) is the straight finger at θM = −30°.
        assert!((table.rows[0].q[0] + 30f64.to_radians()).abs() < 1e-12 && table.rows[0].q[1] == 0.0);
    }

    #[test]
    fn a_long_trace_renders_a_window_around_the_shown_iteration() {
        let mut state = long_trace_state(10_000);
        for (shown, first, last) in [(5000, 4970, 5030), (0, 0, 60), (9999, 9939, 9999), (12, 0, 60)] {
            state.shown = shown;
            let t = TableWindow::of_state(&state, TABLE_HALF_WINDOW);
            assert_eq!((t.first, t.last, t.total, t.rows.len()), (first, last, 10_000, 61), "shown {shown}");
            let row = &t.rows[shown - first];
            assert_eq!(row.pass, shown);
            assert!((row.q[0] - shown as f64 * 1e-4).abs() < 1e-12, "the row of the shown pass is that pass");
        }
        state.solution = None;
        assert!(TableWindow::of_state(&state, TABLE_HALF_WINDOW).rows.is_empty());
    }

    #[test]
    fn the_error_plot_is_the_trace_on_whole_decades_and_exact_hits_sit_on_the_floor() {
        let mut state = AppState { shown: 2, ..AppState::default() };
        let plot = ErrorPlot::of_state(&state);
        let trace = &state.solution.as_ref().expect("solved").trace;
        assert_eq!(plot.points.len(), trace.len());
        assert_eq!(plot.shown, Some(2));
        assert_eq!(plot.clamped, 0);
        assert_eq!(plot.tolerance, 0.01);
        for (p, it) in plot.points.iter().zip(trace) {
            assert_eq!(p[1], it.error.norm());
            assert!(plot.y_range[0] <= p[1] && p[1] <= plot.y_range[1]);
        }
        assert!(plot.y_range[0] <= 0.01 && 0.01 <= plot.y_range[1]);
        for bound in plot.y_range {
            let decade = bound.log10();
            assert!((decade - decade.round()).abs() < 1e-9, "{bound} is a power of ten");
        }
        // An exact hit: error 0 is drawn at the floor and counted, the axis stays finite.
        if let Some(s) = state.solution.as_mut() {
            s.trace[3].error = Vector2::zeros();
        }
        let plot = ErrorPlot::of_state(&state);
        assert_eq!(plot.clamped, 1);
        assert_eq!(plot.points[3][1], ERROR_FLOOR_MM);
        assert!(plot.y_range[0] > 0.0 && plot.y_range[0] <= ERROR_FLOOR_MM && plot.y_range[1].is_finite());
        state.solution = None;
        let empty = ErrorPlot::of_state(&state);
        assert!(empty.points.is_empty() && empty.shown.is_none() && empty.y_range[0] > 0.0);
    }

    #[test]
    fn a_long_error_trace_is_drawn_from_each_buckets_extremes() {
        let mut state = long_trace_state(10_000);
        if let Some(s) = state.solution.as_mut() {
            for (i, it) in s.trace.iter_mut().enumerate() {
                // A back-and-forth: 1 mm on even passes, 0.01 mm on odd ones, one spike of 50 mm.
                let e = if i == 7777 {
                    50.0
                } else if i % 2 == 0 {
                    1.0
                } else {
                    0.01
                };
                it.error = Vector2::new(e, 0.0);
            }
        }
        let plot = ErrorPlot::of_state(&state);
        let line = plot.decimated(ERROR_PLOT_BUCKETS);
        assert!(line.len() <= 2 * ERROR_PLOT_BUCKETS + 2, "{} points", line.len());
        assert!(line.windows(2).all(|w| w[0][0] < w[1][0]), "in pass order");
        assert!(line.contains(&[7777.0, 50.0]), "the spike survives");
        assert_eq!(line.first(), plot.points.first());
        assert_eq!(line.last(), plot.points.last());
        let (lo, hi) = line.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), p| (l.min(p[1]), h.max(p[1])));
        assert_eq!((lo, hi), (0.01, 50.0));
        // Short traces are drawn as they are.
        let short = ErrorPlot::of_state(&AppState::default());
        assert_eq!(short.decimated(ERROR_PLOT_BUCKETS), short.points);
    }

    #[test]
    fn det_j_of_the_coupled_finger_equals_the_finite_difference_of_fk() {
        let state = AppState::default();
        let k = 2.0 / 3.0;
        for u in [[-0.3, -0.5], [0.4, -1.2], [-0.9, -0.05], [0.1, -2.0]] {
            let v = Variables::new(u[0], u[1], 0.0);
            let panel = JacobianPanel::at(&state.chain, &v);
            let j = jacobian_by_differences(state.chain.lengths(), Some(k), &u);
            let det = j[0][0] * j[1][1] - j[1][0] * j[0][1];
            let got = panel.det.expect("two variables");
            assert!((got - det).abs() < 1e-5 * det.abs().max(1.0), "{got} vs {det}");
            assert!((panel.manipulability - det.abs()).abs() < 1e-5 * det.abs().max(1.0));
            for (c, column) in j.iter().enumerate() {
                assert!((panel.rows[0][c] - column[0]).abs() < 1e-5 && (panel.rows[1][c] - column[1]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn the_singular_values_are_those_of_j_jt_and_the_ellipse_has_them_as_axes() {
        let chain = Chain::finger(Finger::Middle, Model::Free).expect("catalogue");
        for u in [Variables::new(-0.3, -0.5, -0.7), Variables::new(0.5, -1.5, -0.2), Variables::new(0.0, -0.1, -0.1)] {
            let panel = JacobianPanel::at(&chain, &u);
            assert_eq!(panel.det, None, "three variables: no determinant");
            let j = jacobian_by_differences(chain.lengths(), None, u.as_slice());
            // A = J Jᵀ (2×2), its eigenvalues in closed form.
            let a = j.iter().fold([0.0; 3], |m, c| [m[0] + c[0] * c[0], m[1] + c[0] * c[1], m[2] + c[1] * c[1]]);
            let (tr, det) = (a[0] + a[2], a[0] * a[2] - a[1] * a[1]);
            let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
            let (l1, l2) = (tr / 2.0 + disc, tr / 2.0 - disc);
            let [s1, s2] = panel.singular_values;
            assert!((s1 * s1 - l1).abs() < 1e-4 * l1 && (s2 * s2 - l2).abs() < 1e-4 * l1, "{s1} {s2} vs {l1} {l2}");
            assert!((panel.manipulability - det.max(0.0).sqrt()).abs() < 1e-4 * l1);
            for (i, d) in panel.directions.iter().enumerate() {
                // A·uᵢ = σᵢ²·uᵢ.
                let au = [a[0] * d[0] + a[1] * d[1], a[1] * d[0] + a[2] * d[1]];
                let s2 = panel.singular_values[i].powi(2);
                assert!((au[0] - s2 * d[0]).abs() < 1e-4 * l1 && (au[1] - s2 * d[1]).abs() < 1e-4 * l1);
            }
            let e = Ellipse::at(&chain, &u, ELLIPSE_SCALE_RAD);
            let len = |v: [f64; 2]| v[0].hypot(v[1]);
            assert!((len(e.semi_axes[0]) - s1 * ELLIPSE_SCALE_RAD).abs() < 1e-9);
            assert!((len(e.semi_axes[1]) - s2 * ELLIPSE_SCALE_RAD).abs() < 1e-9);
            let dot = e.semi_axes[0][0] * e.semi_axes[1][0] + e.semi_axes[0][1] * e.semi_axes[1][1];
            assert!(dot.abs() < 1e-9 * s1 * s1, "perpendicular axes");
            let tip = fk(chain.lengths(), u.as_slice());
            assert!((e.centre[0] - tip[0]).abs() < 1e-9 && (e.centre[1] - tip[1]).abs() < 1e-9);
            // Every outline point is the tip plus J·Δu for a Δu of norm `scale`: inside the bound.
            for p in e.outline(48) {
                assert!(((p[0] - tip[0]).hypot(p[1] - tip[1])) <= s1 * ELLIPSE_SCALE_RAD * (1.0 + 1e-9));
            }
        }
    }

    #[test]
    fn the_straight_finger_is_singular_and_its_ellipse_is_a_segment() {
        let state = AppState::default();
        let trace = &state.solution.as_ref().expect("solved").trace;
        let start = JacobianPanel::at(&state.chain, &trace[0].variables);
        assert!(start.near_singular, "{:?}", start.singular_values);
        assert!(start.det.expect("coupled").abs() < 1e-9);
        let end = JacobianPanel::at(&state.chain, &trace[trace.len() - 1].variables);
        assert!(!end.near_singular, "{:?}", end.singular_values);
        let e = Ellipse::at(&state.chain, &trace[0].variables, ELLIPSE_SCALE_RAD);
        let outline = e.outline(40);
        assert_eq!(outline.first(), outline.last(), "closed");
        // All points on the line through the tip along the first axis: a segment.
        let a = e.semi_axes[0];
        for p in &outline {
            let (dx, dy) = (p[0] - e.centre[0], p[1] - e.centre[1]);
            assert!((dx * a[1] - dy * a[0]).abs() < 1e-9 * a[0].hypot(a[1]).max(1.0));
        }
        // The tip moves perpendicular to the straight finger: the segment is perpendicular to M→E.
        let tip = state.chain.tip(&trace[0].q);
        assert!((a[0] * tip.x + a[1] * tip.y).abs() < 1e-9 * a[0].hypot(a[1]) * tip.coords.norm());
        assert!(Scene::of_state(&state, false).ellipse.is_some());
    }

    #[test]
    fn label_decimals_follow_the_tick_spacing() {
        for (step, decimals) in [
            (20.0, 0),
            (10.0, 0),
            (5.0, 0),
            (1.0, 0),
            (0.5, 1),
            (0.2, 1),
            (0.1, 1),
            (0.05, 2),
            (0.01, 2),
            (0.005, 3),
            (0.002, 3),
            (0.001, 3),
            (1e-4, 4),
        ] {
            assert_eq!(label_decimals(step), decimals, "step {step}");
            // Neighbouring ticks at that spacing print differently (the labels stay distinct).
            let a = tick_label(12.0, decimals);
            let b = tick_label(12.0 + step, decimals);
            assert_ne!(a, b, "step {step}");
            // And the printed value is the tick to better than a tenth of the spacing.
            let parsed: f64 = b.replace('−', "-").parse().expect("a number");
            assert!((parsed - (12.0 + step)).abs() < 0.1 * step, "{b} for {}", 12.0 + step);
        }
        assert_eq!(label_decimals(f64::NAN), 0);
        assert_eq!(label_decimals(0.0), 0);
        assert_eq!(tick_label(12.005, 3), "12.005");
        assert_eq!(tick_label(-18.0, 3), "−18.000");
        assert_eq!(tick_label(-1e-17, 3), "0.000");
        assert_eq!(tick_label(-0.2, 0), "0");
    }

    #[test]
    fn the_view_is_the_states_and_zooming_keeps_picking_exact() {
        let mut state = AppState::default();
        state.apply(crate::state::Action::ZoomAt { centre: [15.0, -18.0], factor: 5000.0 });
        let scene = Scene::of_state(&state, false);
        assert_eq!(scene.view, state.view);
        let vp = crate::view::Layout { width: 1760.0, height: 1210.0, dpr: 2.0 }.viewport(&scene.view);
        assert!(vp.view.x_max - vp.view.x_min < 0.1, "{:?}", vp.view);
        // At this zoom one device pixel is well under a micron, and picking is still exact.
        for p in [[15.0, -18.0], [15.004, -18.003], [14.999, -17.9995]] {
            let back = vp.to_world(vp.to_pixel(p));
            assert!((back[0] - p[0]).abs() < 1e-11 && (back[1] - p[1]).abs() < 1e-11, "{p:?} → {back:?}");
        }
        let px = vp.to_pixel([15.001, -18.0])[0] - vp.to_pixel([15.0, -18.0])[0];
        assert!(px > 10.0, "0.001 mm is {px} px");
    }

    #[test]
    fn a_fan_ends_at_its_point_with_the_distal_length_inside_the_ranges() {
        for (finger, model) in [
            (Finger::Index, Model::Free),
            (Finger::Index, Model::REPORT_COUPLED),
            (Finger::Thumb, Model::Free),
            (Finger::Little, Model::Free),
        ] {
            let chain = crate::kinematics::Chain::finger(finger, model).expect("catalogue");
            let l3 = chain.lengths().last().copied().expect("links");
            // A point the finger reaches: the tip of one of its own poses, whose φ must be in the fan.
            let q = chain.joint_angles(&chain.clamp(&crate::kinematics::Variables::new(-0.4, -0.7, -0.5)));
            let pose = chain.pose(&q);
            let tip = chain.tip(&q);
            let p = [tip.x, tip.y];
            let fan = Fan::at(&chain, p).expect("a reachable point has a fan");
            assert!(!fan.segments.is_empty());
            let inside = |phi: f64| {
                fan.ranges.iter().any(|r| {
                    (0..3).any(|k| {
                        let f = phi + (k as f64 - 1.0) * std::f64::consts::TAU;
                        f >= r[0] - 1e-7 && f <= r[1] + 1e-7
                    })
                })
            };
            assert!(inside(pose.tip_angle), "{finger:?} {model:?}: φ = {} not in {:?}", pose.tip_angle, fan.ranges);
            for [d, e] in &fan.segments {
                assert_eq!(*e, p);
                let (dx, dy) = (e[0] - d[0], e[1] - d[1]);
                assert!(((dx * dx + dy * dy).sqrt() - l3).abs() < 1e-9);
                assert!(inside(dy.atan2(dx)), "{finger:?}: segment angle {} outside {:?}", dy.atan2(dx), fan.ranges);
            }
            let expect = if fan.ranges.iter().all(|r| r[0] == r[1]) { "φ = " } else { "φ ∈ [" };
            assert!(fan.label.starts_with(expect) && fan.label.trim_end_matches(']').ends_with('°'), "{}", fan.label);
            // Far outside the reach, and at a non-finite point, there is no fan.
            assert_eq!(Fan::at(&chain, [2.0 * chain.total_length(), 0.0]), None);
            assert_eq!(Fan::at(&chain, [f64::NAN, 0.0]), None);
        }
    }
}
