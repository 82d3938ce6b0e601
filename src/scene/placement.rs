//! Where every text on the finger canvas goes: the joint letters (their directions away from
//! the links, and their places), the iteration numbers, the ellipse's, the palm's and the fan's
//! labels, the wall's label, the legend, and the solid wall's boxed labels, each in a free spot
//! of the plot.
//!
//! Pure: the canvas measures text, so the widths come in as a [`Measure`], and the renderer
//! only draws at the places given here. Places are in mm (labels drawn on the chart) or in
//! device px (the boxed labels and the legend, drawn on the canvas itself), as each field says.

use crate::view::{ViewBox, Viewport};

use super::{Ellipse, Fan, Scene};

/// How many of the latest iterates get a dot and a number on the canvas.
pub const MARKED_ITERATES: usize = 200;

/// The width (device px) of a text in a sans-serif font of the given size (device px), as the
/// canvas measures it.
pub type Measure<'a> = dyn FnMut(&str, f64) -> f64 + 'a;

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

/// The wall's label, e.g. "wall O: y ≤ −18 mm" (a true minus sign).
pub fn wall_label_text(wall_y: f64) -> String {
    format!("wall O: y ≤ {wall_y} mm").replace('-', "−")
}

/// Where the wall's label goes (its top-left corner, mm): the bottom-left corner of the object,
/// away from the finger and the bars on the wall line; just under the line when the object
/// shows only as a thin band.
pub fn wall_label_at(wall_y: f64, view: &ViewBox, mm_per_css_px: f64) -> [f64; 2] {
    let corner = [view.x_min + 10.0 * mm_per_css_px, view.y_min + 30.0 * mm_per_css_px];
    if corner[1] < wall_y - 6.0 * mm_per_css_px {
        corner
    } else {
        [view.x_min + 0.02 * (view.x_max - view.x_min), wall_y - 0.05 * (view.y_max - view.y_min)]
    }
}

/// One line of the legend of the overlays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendEntry {
    /// The reachable workspace (tip, any pose).
    Reachable,
    /// The clean workspace: no joint inside the wall.
    Clean,
    /// A ghost's joint inside the wall.
    GhostInside,
}

impl LegendEntry {
    /// The line's text.
    pub fn text(self) -> &'static str {
        match self {
            LegendEntry::Reachable => "reachable workspace (tip, any pose)",
            LegendEntry::Clean => "clean workspace: no joint inside the wall",
            LegendEntry::GhostInside => "earlier iteration: joint inside the wall",
        }
    }
}

/// The legend's lines for `scene`, so a student knows what each shading is: none on a plot
/// 360 CSS px wide or less (a phone), where it would cover the finger.
pub fn legend(scene: &Scene, viewport: &Viewport, dpr: f64) -> Vec<LegendEntry> {
    let mut legend = Vec::new();
    if !scene.workspace.is_empty() {
        legend.push(LegendEntry::Reachable);
    }
    if !scene.clean.is_empty() {
        legend.push(LegendEntry::Clean);
    }
    if scene.ghosts.iter().flatten().any(|j| j.depth.is_some()) {
        legend.push(LegendEntry::GhostInside);
    }
    if viewport.width / dpr <= 360.0 {
        legend.clear();
    }
    legend
}

/// Where the legend sits: the plot's top-left corner (device px).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegendBox {
    /// Its white box [left, top, width, height]; zero when the legend is empty.
    pub frame: [f64; 4],
    /// The top-left corner of the first line's swatch.
    pub origin: [f64; 2],
    /// The height of one line.
    pub row: f64,
    /// The font size of its text.
    pub font: f64,
}

impl LegendBox {
    /// The box of the legend `entries` on `viewport`, as wide as its longest line.
    pub fn of(entries: &[LegendEntry], viewport: &Viewport, dpr: f64, measure: &mut Measure) -> LegendBox {
        let (font, row) = (14.0 * dpr, 20.0 * dpr);
        let origin = [viewport.left + 8.0 * dpr, viewport.top + 8.0 * dpr];
        if entries.is_empty() {
            return LegendBox { frame: [0.0; 4], origin, row, font };
        }
        let width = entries.iter().map(|e| measure(e.text(), font)).fold(0.0, f64::max) + 40.0 * dpr;
        let frame = [origin[0] - 4.0 * dpr, origin[1] - 4.0 * dpr, width, entries.len() as f64 * row + 6.0 * dpr];
        LegendBox { frame, origin, row, font }
    }
}

/// Free spots for labels on the plot: rectangles [left, top, width, height] and line segments
/// already there (device px).
#[derive(Debug, Clone, PartialEq)]
pub struct Placer {
    plot: [f64; 4],
    taken: Vec<[f64; 4]>,
    segments: Vec<[[f64; 2]; 2]>,
}

impl Placer {
    /// An empty plot: the plot rectangle of `viewport`.
    pub fn new(viewport: &Viewport) -> Placer {
        Placer {
            plot: [viewport.left, viewport.top, viewport.width, viewport.height],
            taken: Vec::new(),
            segments: Vec::new(),
        }
    }

    /// Marks a rectangle as taken (an empty one is ignored).
    pub fn take(&mut self, rect: [f64; 4]) {
        if rect[2] > 0.0 && rect[3] > 0.0 {
            self.taken.push(rect);
        }
    }

    /// Marks a line segment (a link) as drawn: no label may cross it.
    pub fn avoid(&mut self, segment: [[f64; 2]; 2]) {
        self.segments.push(segment);
    }

    /// Whether `rect` (with a 4 px margin) lies in the plot and clear of everything taken.
    pub fn free(&self, rect: &[f64; 4]) -> bool {
        let [x, y, w, h] = *rect;
        let [px, py, pw, ph] = self.plot;
        if x < px + 2.0 || y < py + 2.0 || x + w > px + pw - 2.0 || y + h > py + ph - 2.0 {
            return false;
        }
        let m = 4.0;
        let grown = ViewBox { x_min: x - m, x_max: x + w + m, y_min: y - m, y_max: y + h + m };
        let overlaps =
            |r: &[f64; 4]| r[0] < x + w + m && x - m < r[0] + r[2] && r[1] < y + h + m && y - m < r[1] + r[3];
        !self.taken.iter().any(overlaps) && !self.segments.iter().any(|[a, b]| grown.clip_segment(*a, *b).is_some())
    }

    /// The first free candidate, else the first that lies in the plot, else None.
    pub fn first_free(&self, candidates: &[[f64; 4]]) -> Option<[f64; 4]> {
        candidates.iter().find(|r| self.free(r)).copied().or_else(|| {
            let [px, py, pw, ph] = self.plot;
            candidates
                .iter()
                .find(|r| r[0] >= px && r[1] >= py && r[0] + r[2] <= px + pw && r[1] + r[3] <= py + ph)
                .copied()
        })
    }
}

/// What a boxed label marks, which gives its colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoxedMark {
    /// A joint inside the wall, or the stretch where the finger must enter the object.
    Inside,
    /// Where the tip touches the wall with no joint inside.
    Clean,
    /// Where the tip touches the wall at all.
    Touch,
}

/// A label on a white box (the solid wall's), at a free spot (device px).
#[derive(Debug, Clone, PartialEq)]
pub struct BoxedLabel {
    /// The text.
    pub text: String,
    /// The text's top-left corner.
    pub at: [f64; 2],
    /// The text's width.
    pub width: f64,
    /// The font size.
    pub size: f64,
    /// What it marks.
    pub mark: BoxedMark,
}

/// Every label of the finger canvas but the wall's and the legend (drawn with the static layer).
#[derive(Debug, Clone, PartialEq)]
pub struct CanvasLabels {
    /// The numbers of the latest iterates of the tip path that do not overprint an earlier one:
    /// (pass, the text's anchor in mm).
    pub numbers: Vec<(usize, [f64; 2])>,
    /// The centre of each joint's letter (mm), one per joint, palm first.
    pub joints: Vec<[f64; 2]>,
    /// The top-left corner of "manipulability ellipse" (mm), where there is room.
    pub ellipse: Option<[f64; 2]>,
    /// The palm's label (mm), when its spot is in view.
    pub palm: Option<[f64; 2]>,
    /// The solid wall's labels, in drawing order.
    pub boxed: Vec<BoxedLabel>,
    /// The fan's label (mm), when its point is in view.
    pub fan: Option<[f64; 2]>,
}

/// The labels' font sizes in CSS px: a joint's letter, a joint's "inside" warning, the bars'
/// labels and the wall's label.
const JOINT_LETTER_PX: f64 = 20.0;
const INSIDE_LABEL_PX: f64 = 18.0;
const MARK_LABEL_PX: f64 = 14.0;
const WALL_LABEL_PX: f64 = 15.0;

impl CanvasLabels {
    /// Places the labels of `scene` on `viewport` (a canvas of `dpr` device px per CSS px), clear
    /// of the legend's `legend_frame` (device px; zero without one).
    pub fn place(scene: &Scene, viewport: &Viewport, dpr: f64, legend_frame: [f64; 4], measure: &mut Measure) -> Self {
        let view = viewport.view;
        let mm_per_css_px = viewport.mm_per_css_px(dpr);
        let joints = joint_letters(scene, &view, mm_per_css_px);
        let roomy = viewport.width / dpr > 480.0;
        let ellipse =
            scene.ellipse.as_ref().and_then(|e| ellipse_label(e, &joints, &view, mm_per_css_px)).filter(|_| roomy);
        let palm = Some(palm_label(scene)).filter(|p| view.contains(*p));
        let boxed = boxed_labels(scene, viewport, dpr, &joints, legend_frame, measure);
        let fan = scene.fan.as_ref().filter(|f| view.contains(f.at)).map(|f| fan_label(f, &view));
        CanvasLabels { numbers: iteration_numbers(&scene.tip_path, &view), joints, ellipse, palm, boxed, fan }
    }
}

/// A label's distance from its mark on the chart, in mm: 1.2 % of the view's width.
fn offset(view: &ViewBox) -> f64 {
    0.012 * (view.x_max - view.x_min)
}

/// The numbers of the latest [`MARKED_ITERATES`] points of the tip path, like the report's
/// figure 15, skipping those that would overprint an earlier one (a run that cycles revisits
/// the same points) and those out of view.
fn iteration_numbers(tip_path: &[[f64; 2]], view: &ViewBox) -> Vec<(usize, [f64; 2])> {
    let offset = offset(view);
    let marked = tip_path.len().saturating_sub(MARKED_ITERATES);
    let mut labelled: Vec<[f64; 2]> = Vec::new();
    let mut numbers = Vec::new();
    for (i, &p) in tip_path.iter().enumerate().skip(marked) {
        let far = labelled.iter().all(|q| (p[0] - q[0]).hypot(p[1] - q[1]) > 2.5 * offset);
        let at = [p[0] + offset, p[1] + offset];
        if far && view.contains(at) {
            numbers.push((i, at));
            labelled.push(p);
        }
    }
    numbers
}

/// How far the manipulability ellipse reaches from the tip (mm): its longer semi-axis.
fn ellipse_reach(scene: &Scene) -> f64 {
    scene.ellipse.as_ref().map_or(0.0, |e| e.semi_axes.iter().map(|a| a[0].hypot(a[1])).fold(0.0, f64::max))
}

/// Where the joint letters go: centred 16 CSS px out from each joint along its label's
/// direction (clear of its 6 px dot for a 20 px letter, away from the links); the tip's also
/// beyond the target it touches and the manipulability ellipse around it, unless that takes it
/// out of view (zoomed in far).
fn joint_letters(scene: &Scene, view: &ViewBox, mm_per_css_px: f64) -> Vec<[f64; 2]> {
    let ellipse_reach = ellipse_reach(scene);
    let tip_index = scene.joints.len().saturating_sub(1);
    scene
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let near = 16.0 * mm_per_css_px;
            let at = |gap: f64| [j.at[0] + gap * j.outward[0], j.at[1] + gap * j.outward[1]];
            let beyond = at(near + ellipse_reach);
            if i == tip_index && view.contains(beyond) { beyond } else { at(near) }
        })
        .collect()
}

/// Where "manipulability ellipse" goes (its top-left corner, mm): below the ellipse, else below
/// and to its left, else above it, wherever it is in view and no joint's letter is.
fn ellipse_label(e: &Ellipse, letters: &[[f64; 2]], view: &ViewBox, mm_per_css_px: f64) -> Option<[f64; 2]> {
    let offset = offset(view);
    // The text's size (about 135 × 14 px) and a joint letter's half size (10 px), in mm.
    let (w, h, half) = (135.0 * mm_per_css_px, 14.0 * mm_per_css_px, 10.0 * mm_per_css_px);
    let reach = e.semi_axes.iter().map(|a| a[0].hypot(a[1])).fold(0.0, f64::max);
    let (cx, cy) = (e.centre[0], e.centre[1]);
    let candidates = [
        [cx - 6.0 * offset, cy - reach - 2.0 * offset],
        [cx - reach - w, cy - reach - 2.0 * offset],
        [cx - 6.0 * offset, cy + reach + 2.0 * offset + h],
    ];
    let clear_of_letters = |at: &[f64; 2]| {
        letters.iter().all(|t| {
            let inside_x = t[0] > at[0] - half && t[0] < at[0] + w + half;
            let inside_y = t[1] > at[1] - h - half && t[1] < at[1] + half;
            !(inside_x && inside_y)
        })
    };
    candidates
        .into_iter()
        .find(|at| view.contains(*at) && view.contains([at[0] + w, at[1] - h]) && clear_of_letters(at))
}

/// The palm's label (mm), at the palm's top-left end (see [`Scene::palm_length`]).
fn palm_label(scene: &Scene) -> [f64; 2] {
    let palm = scene.palm_length();
    [-0.95 * palm, 0.14 * palm]
}

/// The fan's label (its anchor, mm): on the tip's side of the point, away from the phalanges
/// drawn, kept in view.
fn fan_label(fan: &Fan, view: &ViewBox) -> [f64; 2] {
    let offset = offset(view);
    let mid = fan.ranges.iter().map(|r| 0.5 * (r[0] + r[1])).sum::<f64>() / fan.ranges.len().max(1) as f64;
    let (cx, cy) = (mid.cos(), mid.sin());
    let text_width = 0.95 * offset * fan.label.chars().count() as f64;
    let x = fan.at[0] + 2.5 * offset * cx - if cx < 0.0 { text_width } else { 0.0 };
    let y = fan.at[1] + 2.5 * offset * cy + if cy > 0.0 { 2.0 * offset } else { 0.0 };
    [x.clamp(view.x_min, view.x_max), y.clamp(view.y_min, view.y_max)]
}

/// The solid wall's labels, each in a free spot: clear of the finger's links, the joint
/// letters, the target, the legend, the wall's label and each other.
fn boxed_labels(
    scene: &Scene,
    viewport: &Viewport,
    dpr: f64,
    letters: &[[f64; 2]],
    legend_frame: [f64; 4],
    measure: &mut Measure,
) -> Vec<BoxedLabel> {
    let view = viewport.view;
    let pixel = |p: [f64; 2]| viewport.to_pixel(p);
    let mut placer = Placer::new(viewport);
    for pair in scene.joints.windows(2) {
        placer.avoid([pixel(pair[0].at), pixel(pair[1].at)]);
    }
    let half_letter = JOINT_LETTER_PX / 2.0 * dpr;
    let around = |[x, y]: [f64; 2]| [x - half_letter, y - half_letter, 2.0 * half_letter, 2.0 * half_letter];
    for (j, at) in scene.joints.iter().zip(letters) {
        if j.depth.is_none() {
            placer.take(around(pixel(*at)));
        }
    }
    if let Some(t) = scene.target {
        placer.take(around(pixel(t)));
    }
    placer.take(legend_frame);
    let wall_label = wall_label_at(scene.wall_y, &view, viewport.mm_per_css_px(dpr));
    if view.contains(wall_label) {
        let [x, y] = pixel(wall_label);
        let size = WALL_LABEL_PX * dpr;
        placer.take([x, y, measure(&wall_label_text(scene.wall_y), size), 17.0 * dpr]);
    }
    let mut boxed = Vec::new();
    // A joint inside the wall says so in crimson, "D 6.1 mm inside": its letter where the plain
    // letter would be and the rest running on away from the joint.
    let size = INSIDE_LABEL_PX * dpr;
    for j in &scene.joints {
        let Some(text) = j.inside_label() else { continue };
        let (w, h, letter) = (measure(&text, size), 1.15 * size, 0.6 * size);
        let [jx, jy] = pixel(j.at);
        // First along the label's own direction, 30 px out (clear of the joint's 13 px ring), the
        // letter nearest the joint; then below, right of, left of and above the joint.
        let (ox, oy) = (j.outward[0], -j.outward[1]);
        let (cx, cy) = (jx + 30.0 * dpr * ox, jy + 30.0 * dpr * oy);
        let r = 18.0 * dpr;
        let candidates = [
            [cx - letter / 2.0 - (w - letter) * (0.5 - 0.5 * ox), cy - h / 2.0, w, h],
            [jx - w / 2.0, jy + r, w, h],
            [jx + r, jy - h / 2.0, w, h],
            [jx - r - w, jy - h / 2.0, w, h],
            [jx - w / 2.0, jy - r - h, w, h],
        ];
        if view.contains(j.at)
            && let Some(spot) = placer.first_free(&candidates)
        {
            boxed.push(BoxedLabel { text, at: [spot[0], spot[1]], width: w, size, mark: BoxedMark::Inside });
            placer.take(spot);
        }
    }
    // The bars' and the bracket's labels: beside their mark's ends or along it, above the line
    // (the clean bar, the bracket) or under the plain bar.
    let line_px = pixel([0.0, scene.wall_y])[1];
    let line_shown = line_px > viewport.top && line_px < viewport.top + viewport.height;
    let visible = |t: &[f64; 2]| -> Option<[f64; 2]> {
        let (a, b) = (
            pixel([t[0], scene.wall_y])[0].max(viewport.left),
            pixel([t[1], scene.wall_y])[0].min(viewport.left + viewport.width),
        );
        (a < b && line_shown).then_some([a, b])
    };
    let small = MARK_LABEL_PX * dpr;
    let h = 1.15 * small;
    let above = [line_px - 8.0 * dpr - h, line_px - 34.0 * dpr - h, line_px - 60.0 * dpr - h];
    let under = [line_px + 17.0 * dpr, line_px + 43.0 * dpr, line_px + 69.0 * dpr];
    // (text, the mark's visible span in px, the rows to try, what it marks, whether left of the mark first)
    type Mark<'a> = (&'a str, Option<[f64; 2]>, [f64; 3], BoxedMark, bool);
    let marks: [Mark; 3] = [
        ("finger must enter the object", scene.must_enter.iter().find_map(visible), above, BoxedMark::Inside, true),
        (
            "touches with no joint inside",
            scene.clean_touch.iter().rev().find_map(visible),
            above,
            BoxedMark::Clean,
            false,
        ),
        ("tip touches the wall", scene.touch.iter().rev().find_map(visible), under, BoxedMark::Touch, false),
    ];
    for (text, span, rows, mark, left_first) in marks {
        let Some([a, b]) = span else { continue };
        let w = measure(text, small);
        let gap = 10.0 * dpr;
        let mut xs = if left_first { vec![a - gap - w, b + gap] } else { vec![b + gap, a - gap - w] };
        xs.extend([b - gap - w, a + gap, 0.5 * (a + b - w)]);
        let candidates: Vec<[f64; 4]> = rows.iter().flat_map(|&y| xs.iter().map(move |&x| [x, y, w, h])).collect();
        if let Some(spot) = placer.first_free(&candidates) {
            boxed.push(BoxedLabel { text: text.to_string(), at: [spot[0], spot[1]], width: w, size: small, mark });
            placer.take(spot);
        }
    }
    boxed
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Finger, Model};
    use crate::scene::Scene;
    use crate::state::{Action, AppState, WallMode};
    use crate::view::Layout;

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

    /// A stand-in for the canvas's `measureText`: about 0.55 em a character.
    fn measure(text: &str, size: f64) -> f64 {
        0.5 * size * text.chars().count() as f64
    }

    /// A desktop canvas (800 × 550 CSS px at 2 device px per CSS px) and the phone's of the e2e
    /// layout test (a 390 × 844 window at 3: 368 × 386 CSS px).
    const LAYOUTS: [Layout; 2] =
        [Layout { width: 1600.0, height: 1100.0, dpr: 2.0 }, Layout { width: 1104.0, height: 1158.0, dpr: 3.0 }];

    /// The scenes whose labels e2e tests have caught overlapping: the report's run (1), whose D
    /// ends inside the wall (a boxed warning, both wall bars), and the wall sequence (the
    /// bracket where the finger must enter the object), with the workspace overlay on.
    fn scenes() -> Vec<(&'static str, AppState)> {
        let run = AppState::default();
        let mut sequence = AppState::default();
        sequence.apply(Action::RunWallSequence(WallMode::Cartesian));
        sequence.apply(Action::ShowIteration(usize::MAX));
        vec![("run (1)", run), ("wall sequence", sequence)]
    }

    fn place(scene: &Scene, layout: &Layout) -> (Viewport, CanvasLabels, LegendBox) {
        let viewport = layout.viewport(&scene.view);
        let entries = legend(scene, &viewport, layout.dpr);
        let legend_box = LegendBox::of(&entries, &viewport, layout.dpr, &mut measure);
        let labels = CanvasLabels::place(scene, &viewport, layout.dpr, legend_box.frame, &mut measure);
        (viewport, labels, legend_box)
    }

    fn overlap(a: &[f64; 4], b: &[f64; 4]) -> bool {
        a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3]
    }

    /// The ink of a joint's letter centred at `at` (mm): a capital of the 20 px font, about 14
    /// CSS px square (device px). The placer keeps labels off the whole 20 px square where it
    /// can; where no spot is free it may take one that grazes the square, never the letter.
    fn letter_box(viewport: &Viewport, at: [f64; 2], dpr: f64) -> [f64; 4] {
        let [x, y] = viewport.to_pixel(at);
        [x - 7.0 * dpr, y - 7.0 * dpr, 14.0 * dpr, 14.0 * dpr]
    }

    /// The finger's links on the canvas (device px).
    fn links_px(scene: &Scene, viewport: &Viewport) -> Vec<[[f64; 2]; 2]> {
        scene.joints.windows(2).map(|pair| [viewport.to_pixel(pair[0].at), viewport.to_pixel(pair[1].at)]).collect()
    }

    /// The distance from `p` to the segment a–b.
    fn distance_to_segment(p: [f64; 2], [a, b]: [[f64; 2]; 2]) -> f64 {
        let (d, e) = ([b[0] - a[0], b[1] - a[1]], [p[0] - a[0], p[1] - a[1]]);
        let t = ((e[0] * d[0] + e[1] * d[1]) / (d[0] * d[0] + d[1] * d[1]).max(1e-300)).clamp(0.0, 1.0);
        (e[0] - t * d[0]).hypot(e[1] - t * d[1])
    }

    #[test]
    fn the_boxed_labels_lie_in_the_plot_clear_of_each_other_the_links_the_letters_and_the_legend() {
        for (what, state) in scenes() {
            let scene = Scene::of_state(&state, true);
            for layout in LAYOUTS {
                let dpr = layout.dpr;
                let (viewport, labels, legend_box) = place(&scene, &layout);
                let texts: Vec<&str> = labels.boxed.iter().map(|l| l.text.as_str()).collect();
                assert!(texts.contains(&"tip touches the wall"), "{what}: {texts:?}");
                if what == "run (1)" {
                    assert!(texts.contains(&"D 6.1 mm inside"), "{what}: {texts:?}");
                } else {
                    assert!(texts.contains(&"finger must enter the object"), "{what}: {texts:?}");
                    assert!(texts.contains(&"touches with no joint inside"), "{what}: {texts:?}");
                }
                let rects: Vec<[f64; 4]> =
                    labels.boxed.iter().map(|l| [l.at[0], l.at[1], l.width, 1.15 * l.size]).collect();
                let plot = [viewport.left, viewport.top, viewport.width, viewport.height];
                let links = links_px(&scene, &viewport);
                for (i, r) in rects.iter().enumerate() {
                    let label = &texts[i];
                    assert!(
                        r[0] >= plot[0]
                            && r[1] >= plot[1]
                            && r[0] + r[2] <= plot[0] + plot[2]
                            && r[1] + r[3] <= plot[1] + plot[3],
                        "{what} at {dpr}: {label} {r:?} leaves the plot {plot:?}"
                    );
                    for (k, other) in rects.iter().enumerate().skip(i + 1) {
                        assert!(!overlap(r, other), "{what} at {dpr}: {label} overlaps {}", texts[k]);
                    }
                    // On a phone the wall sequence's labels find no free spot beside the bars (each is
                    // half the plot wide): the placer then takes the first spot in the plot, which
                    // may cross the finger. Everywhere else they keep clear of it.
                    if what == "wall sequence" && dpr == 3.0 {
                        continue;
                    }
                    let bounds = ViewBox { x_min: r[0], x_max: r[0] + r[2], y_min: r[1], y_max: r[1] + r[3] };
                    for link in &links {
                        assert!(bounds.clip_segment(link[0], link[1]).is_none(), "{what} at {dpr}: {label} on a link");
                    }
                    for (j, at) in scene.joints.iter().zip(&labels.joints).filter(|(j, _)| j.depth.is_none()) {
                        assert!(
                            !overlap(r, &letter_box(&viewport, *at, dpr)),
                            "{what} at {dpr}: {label} on {}",
                            j.label
                        );
                    }
                    assert!(!overlap(r, &legend_box.frame), "{what} at {dpr}: {label} on the legend");
                }
            }
        }
    }

    #[test]
    fn the_joint_letters_sit_16_px_out_clear_of_the_links_and_the_tips_beyond_the_ellipse() {
        for (what, state) in scenes() {
            let scene = Scene::of_state(&state, false);
            for layout in LAYOUTS {
                let dpr = layout.dpr;
                let (viewport, labels, _) = place(&scene, &layout);
                assert_eq!(labels.joints.len(), scene.joints.len());
                let links = links_px(&scene, &viewport);
                for (j, at) in scene.joints.iter().zip(&labels.joints) {
                    let (p, c) = (viewport.to_pixel(j.at), viewport.to_pixel(*at));
                    // At least 16 CSS px from its own dot (the letters once sat on their dots on a phone).
                    assert!((p[0] - c[0]).hypot(p[1] - c[1]) >= 16.0 * dpr - 1e-6, "{what}: {} on its dot", j.label);
                    for link in &links {
                        let d = distance_to_segment(c, *link) / dpr;
                        assert!(d > 10.0, "{what} at {dpr}: {}'s letter {d:.1} CSS px from a link", j.label);
                    }
                }
                // The tip's letter is beyond the ellipse around it (it overprinted the target and
                // the ellipse), and the ellipse's own label, where there is room, clear of every letter.
                let e = scene.ellipse.as_ref().expect("the state shows the ellipse");
                let reach = e.semi_axes.iter().map(|a| a[0].hypot(a[1])).fold(0.0, f64::max);
                let tip = labels.joints.last().expect("a tip");
                assert!((tip[0] - e.centre[0]).hypot(tip[1] - e.centre[1]) > reach, "{what}: E inside the ellipse");
                if viewport.width / dpr > 480.0 {
                    let at = labels.ellipse.expect("room for the ellipse's label");
                    let [x, y] = viewport.to_pixel(at);
                    let text = [x, y - 14.0 * dpr, 135.0 * dpr, 14.0 * dpr];
                    assert!(viewport.view.contains(at), "{what}: the ellipse's label out of view");
                    for letter in &labels.joints {
                        assert!(
                            !overlap(&text, &letter_box(&viewport, *letter, dpr)),
                            "{what}: the ellipse's label on a letter"
                        );
                    }
                } else {
                    assert_eq!(labels.ellipse, None, "{what}: no room on a phone");
                }
            }
        }
    }

    #[test]
    fn zoomed_in_far_the_tips_letter_stays_beside_the_tip_in_view() {
        let mut state = AppState::default();
        let tip = state.chain().tip(&state.chain().joint_angles(&state.pose()));
        state.apply(Action::ZoomAt { centre: [tip.x, tip.y], factor: 500.0 });
        let scene = Scene::of_state(&state, false);
        let (viewport, labels, _) = place(&scene, &LAYOUTS[0]);
        let e = labels.joints.last().expect("a tip");
        assert!(viewport.view.contains(*e), "E at {e:?} out of {:?}", viewport.view);
    }

    #[test]
    fn the_wall_label_sits_in_the_objects_corner_clear_of_the_letters_or_under_a_thin_band() {
        let state = AppState::default();
        let scene = Scene::of_state(&state, false);
        for layout in LAYOUTS {
            let dpr = layout.dpr;
            let viewport = layout.viewport(&scene.view);
            let view = viewport.view;
            let mm = viewport.mm_per_css_px(dpr);
            let at = wall_label_at(scene.wall_y, &view, mm);
            assert!(view.contains(at) && at[1] < scene.wall_y, "{at:?}: in view, inside the object");
            assert!(at[0] - view.x_min < 0.1 * (view.x_max - view.x_min), "{at:?}: at the left");
            // On a phone it once ran under the D label.
            let [x, y] = viewport.to_pixel(at);
            let text = [x, y, measure(&wall_label_text(scene.wall_y), 15.0 * dpr), 17.0 * dpr];
            let (_, labels, _) = place(&scene, &layout);
            for (j, letter) in scene.joints.iter().zip(&labels.joints) {
                assert!(
                    !overlap(&text, &letter_box(&viewport, *letter, dpr)),
                    "at {dpr}: the wall label on {}",
                    j.label
                );
            }
            for b in &labels.boxed {
                assert!(!overlap(&text, &[b.at[0], b.at[1], b.width, 1.15 * b.size]), "on {}", b.text);
            }
        }
        assert_eq!(wall_label_text(-18.0), "wall O: y ≤ −18 mm");
        // A view that shows the object only as a band too thin for the corner (3 mm at 0.1 mm
        // per CSS px): the label just under the wall line, in view.
        let band = ViewBox { x_min: -20.0, x_max: 80.0, y_min: -21.0, y_max: 19.0 };
        let at = wall_label_at(-18.0, &band, 0.1);
        assert!(band.contains(at) && at[1] < -18.0, "{at:?}");
    }

    #[test]
    fn the_legend_names_the_overlays_shown_except_on_a_phone() {
        let state = AppState::default();
        let scene = Scene::of_state(&state, true);
        let desktop = LAYOUTS[0].viewport(&scene.view);
        let entries = legend(&scene, &desktop, 2.0);
        assert_eq!(entries, [LegendEntry::Reachable, LegendEntry::Clean, LegendEntry::GhostInside]);
        let placed = LegendBox::of(&entries, &desktop, 2.0, &mut measure);
        let widest = measure(LegendEntry::Clean.text(), 28.0);
        assert_eq!(placed.frame[2], widest + 80.0);
        assert!(placed.frame[0] >= desktop.left && placed.frame[1] >= desktop.top);
        assert!(legend(&Scene::of_state(&state, false), &desktop, 2.0).len() == 2, "no workspace overlay");
        let phone = LAYOUTS[1].viewport(&scene.view);
        assert!(legend(&scene, &phone, 3.0).is_empty());
        assert_eq!(LegendBox::of(&[], &phone, 3.0, &mut measure).frame, [0.0; 4]);
    }

    #[test]
    fn the_iteration_numbers_never_overprint_and_the_fan_label_stays_in_view() {
        let mut state = AppState::default();
        let scene = Scene::of_state(&state, false);
        let (viewport, labels, _) = place(&scene, &LAYOUTS[0]);
        let offset = 0.012 * (viewport.view.x_max - viewport.view.x_min);
        assert!(labels.numbers.len() >= 2, "{:?}", labels.numbers);
        assert_eq!(labels.numbers[0].0, 0, "the start is numbered");
        for (i, (_, a)) in labels.numbers.iter().enumerate() {
            assert!(viewport.view.contains(*a));
            for (_, b) in &labels.numbers[i + 1..] {
                assert!((a[0] - b[0]).hypot(a[1] - b[1]) > 2.5 * offset, "{a:?} and {b:?} overprint");
            }
        }
        // A cycling run revisits its points: each point is numbered once.
        let cycling: Vec<[f64; 2]> = (0..50).map(|i| [10.0 + f64::from(i % 2), -10.0]).collect();
        assert_eq!(iteration_numbers(&cycling, &viewport.view).len(), 1);
        // The fan's label, at points near each edge of the view, stays in it.
        state.apply(Action::SelectModel(crate::state::ModelKind::Free));
        let view = viewport.view;
        for p in [[view.x_max - 0.5, -20.0], [view.x_min + 30.0, 30.0], [40.0, -30.0]] {
            let Some(fan) = Fan::at(state.chain(), p) else { continue };
            let at = fan_label(&fan, &view);
            assert!(view.contains(at), "{p:?}: {at:?}");
        }
    }
}
