//! The scene as plain, shareable data: a URL query string (a link that reproduces the scene)
//! and a flat JSON object (a file to export and import again).
//!
//! Pure (no DOM): compiled natively and for wasm, so both codecs are tested natively. A
//! [`SharedScene`] holds everything that makes the scene: the finger, its model and ratio, its
//! joint limits, the wall height, the target, the solver and its options, the start pose,
//! the iteration shown, the view and whether the wall is solid (`solid=1` / `solid=0`). [`AppState::shared`] takes it from a state, and
//! [`Action::LoadShared`](crate::state::Action::LoadShared) applies it through the same checks
//! the controls use.
//!
//! Numbers are written by Rust's shortest round-trip formatting (`{}` on `f64`), so reading a
//! link gives back every number bit for bit. Reading never fails as a whole: each field that is
//! malformed or hostile (not a number, NaN, 1e999, a reversed limit, an unknown finger) is
//! reported as a [`Notice`] naming the field, the rule and a hint, and only that field falls
//! back to its default. Unknown keys are ignored with a notice, a repeated key keeps its first
//! value, and input longer than [`MAX_SHARED_LEN`] is not read at all. What comes back is plain
//! data: strings are never interpreted as HTML, and notices quote the input shortened and
//! escaped.

use std::fmt::Write as _;

use crate::analysis::solid::check_wall_line;
use crate::kinematics::{
    ChainSpec, Finger, JointLimit, Model, REPORT_COUPLING, REPORT_MAX_ITERATIONS, REPORT_START, REPORT_TOLERANCE,
    REPORT_WALL_Y, ReportOptions, joint_names,
};
use crate::state::{AppState, MAX_VIEW_REACHES, MIN_VIEW_MM, ModelKind, Notice, SolverChoice, StartPose, WallMode};
use crate::syntax::{parse_list, parse_number};
use crate::view::ViewBox;

/// The longest link or scene file read, in bytes (a full scene takes about 400).
pub const MAX_SHARED_LEN: usize = 8 * 1024;

/// At most this many characters of a rejected value are quoted in its notice.
const QUOTE_MAX: usize = 40;

/// Everything that makes a scene, as plain data.
#[derive(Debug, Clone, PartialEq)]
pub struct SharedScene {
    /// The finger of the catalogue (its phalanx lengths come with it).
    pub finger: Finger,
    /// The joint model.
    pub model: ModelKind,
    /// The coupling ratio k of θD = k·θP (kept also when the model is free).
    pub coupling: f64,
    /// One limit per joint, palm first (rad).
    pub limits: Vec<JointLimit>,
    /// The wall line y = h (mm).
    pub wall_y: f64,
    /// Whether the wall is solid (targets stop on it, the robust solver and the closed form
    /// keep every joint out of the object).
    pub solid_wall: bool,
    /// The IK target (mm).
    pub target: [f64; 2],
    /// The solver.
    pub solver: SolverChoice,
    /// The solver's tolerance (mm) and iteration cap.
    pub options: ReportOptions,
    /// Where solves start.
    pub start: StartPose,
    /// The pose the scene's solve starts from (with [`StartPose::Current`], and the closed
    /// form's reference pose), or the pose shown when nothing is solved (rad, model variables).
    pub pose: [f64; 3],
    /// Whether the scene is forward kinematics only: the pose is shown and nothing is solved.
    pub posed: bool,
    /// The scene is the report's wall sequence in this mode (it then fixes the chain, wall and target).
    pub sequence: Option<WallMode>,
    /// The iteration of the trace shown (clamped to the trace); `None` for the run's final
    /// pose, as a solve leaves it.
    pub shown: Option<usize>,
    /// The region of the plane shown (mm).
    pub view: ViewBox,
}

impl Default for SharedScene {
    /// The scene of [`AppState::default`]: the report's run (1), its last iteration shown.
    fn default() -> Self {
        AppState::default().shared()
    }
}

/// The default of every field, without solving anything (what a bad field falls back to).
fn defaults() -> SharedScene {
    let finger = Finger::Index;
    SharedScene {
        finger,
        model: ModelKind::Coupled,
        coupling: REPORT_COUPLING,
        limits: finger.default_limits(),
        wall_y: REPORT_WALL_Y,
        solid_wall: true,
        target: [12.0, REPORT_WALL_Y],
        solver: SolverChoice::Report,
        options: ReportOptions { tolerance: REPORT_TOLERANCE, max_iterations: REPORT_MAX_ITERATIONS },
        start: StartPose::ReportGuess,
        pose: [REPORT_START.x, REPORT_START.y, REPORT_START.z],
        posed: false,
        sequence: None,
        shown: None,
        view: ViewBox::fit_reach(&crate::kinematics::Chain::report_index()),
    }
}

impl AppState {
    /// The scene of this state, to share as a link or a file.
    pub fn shared(&self) -> SharedScene {
        let posed = self.solution.is_none() && self.pending.is_none() && self.headline.is_none();
        let from = if posed { self.pose } else { self.solved_from };
        // As a solve leaves it: the last iteration shown, posed at the run's final variables
        // (which differ from the last iterate's when the run ended in a cycle).
        let at_end = self.solution.as_ref().is_none_or(|s| self.shown + 1 >= s.trace.len() && self.pose == s.variables);
        SharedScene {
            finger: self.finger,
            model: self.model,
            coupling: self.coupling,
            limits: self.limits.clone(),
            wall_y: self.wall_y,
            solid_wall: self.solid_wall,
            target: self.target,
            solver: self.solver,
            options: self.options,
            start: self.start,
            pose: [from.x, from.y, from.z],
            posed,
            sequence: self.sequence,
            shown: (!at_end).then_some(self.shown),
            view: self.view,
        }
    }
}

fn model_name(m: ModelKind) -> &'static str {
    match m {
        ModelKind::Free => "free",
        ModelKind::Coupled => "coupled",
    }
}

fn start_name(s: StartPose) -> &'static str {
    match s {
        StartPose::Current => "current",
        StartPose::ReportGuess => "report",
    }
}

/// The keys of a link and of a scene file, in the order they are written.
const KEYS: [&str; 16] = [
    "finger", "model", "k", "lim", "wall", "solid", "target", "solver", "tol", "iter", "start", "pose", "fk", "seq",
    "shown", "view",
];

/// Joins numbers with commas in shortest round-trip form.
fn numbers(values: &[f64]) -> String {
    let mut out = String::new();
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        let _ = write!(out, "{v}");
    }
    out
}

impl SharedScene {
    /// The scene's fields as (key, value) text, in [`KEYS`] order; `None` for an absent one.
    fn fields(&self) -> Vec<(&'static str, Option<String>)> {
        let limits: Vec<f64> = self.limits.iter().flat_map(|l| [l.min, l.max]).collect();
        let v = &self.view;
        vec![
            ("finger", Some(self.finger.name().to_string())),
            ("model", Some(model_name(self.model).to_string())),
            ("k", Some(numbers(&[self.coupling]))),
            ("lim", Some(numbers(&limits))),
            ("wall", Some(numbers(&[self.wall_y]))),
            ("solid", Some(if self.solid_wall { "1" } else { "0" }.to_string())),
            ("target", Some(numbers(&self.target))),
            ("solver", Some(self.solver.name().to_string())),
            ("tol", Some(numbers(&[self.options.tolerance]))),
            ("iter", Some(self.options.max_iterations.to_string())),
            ("start", Some(start_name(self.start).to_string())),
            ("pose", Some(numbers(&self.pose))),
            ("fk", self.posed.then(|| "1".to_string())),
            ("seq", self.sequence.map(|m| m.name().to_string())),
            ("shown", self.shown.map(|n| n.to_string())),
            ("view", Some(numbers(&[v.x_min, v.x_max, v.y_min, v.y_max]))),
        ]
    }

    /// The scene as a URL query string without the `?`, e.g.
    /// `finger=index&model=coupled&k=0.6666666666666666&…`; every number in shortest
    /// round-trip form, so [`from_query`](Self::from_query) gives this very scene back.
    pub fn to_query(&self) -> String {
        let mut out = String::new();
        for (key, value) in self.fields() {
            if let Some(value) = value {
                if !out.is_empty() {
                    out.push('&');
                }
                out.push_str(key);
                out.push('=');
                percent_encode(&value, &mut out);
            }
        }
        out
    }

    /// The scene as a flat JSON object (numbers and lists of numbers as JSON numbers).
    pub fn to_json(&self) -> String {
        let mut out = String::from("{\"format\":\"finger-ik-scene/1\"");
        for (key, value) in self.fields() {
            let _ = write!(out, ",\"{key}\":");
            match (key, value) {
                (_, None) if key == "fk" => out.push_str("false"),
                (_, None) => out.push_str("null"),
                ("fk", Some(_)) => out.push_str("true"),
                ("solid", Some(flag)) => out.push_str(if flag == "1" { "true" } else { "false" }),
                ("finger" | "model" | "solver" | "start" | "seq", Some(text)) => json_string(&text, &mut out),
                ("lim" | "target" | "pose" | "view", Some(text)) => {
                    let _ = write!(out, "[{text}]");
                }
                (_, Some(text)) => out.push_str(&text),
            }
        }
        out.push('}');
        out
    }

    /// Reads a query string (with or without its leading `?`). Never fails: every bad field is
    /// a notice and takes its default; unknown keys are noted and ignored.
    ///
    /// ```
    /// use finger_ik::share::SharedScene;
    /// let (scene, notices) = SharedScene::from_query("?finger=ring&tol=NaN&colour=red");
    /// assert_eq!(scene.finger.name(), "ring");
    /// assert_eq!(scene.options.tolerance, 0.01);
    /// assert_eq!(notices.len(), 2);
    /// assert!(notices.iter().any(|n| n.message.starts_with("tol \"NaN\": ")), "{notices:?}");
    /// assert!(notices.iter().any(|n| n.message.starts_with("\"colour\": not a scene field")), "{notices:?}");
    /// ```
    pub fn from_query(query: &str) -> (SharedScene, Vec<Notice>) {
        let mut notices = Vec::new();
        if query.len() > MAX_SHARED_LEN {
            notices.push(too_long("link", query.len()));
            return (defaults(), notices);
        }
        let query = query.strip_prefix('?').unwrap_or(query);
        let mut pairs = Vec::new();
        for part in query.split('&').filter(|p| !p.is_empty()) {
            let (key, value) = part.split_once('=').unwrap_or((part, ""));
            pairs.push((percent_decode(key), percent_decode(value)));
        }
        let scene = decode(pairs, "link", &mut notices);
        (scene, notices)
    }

    /// Reads a scene file written by [`to_json`](Self::to_json): one flat JSON object. Never
    /// fails: input that is not such an object gives the defaults and one notice; inside it
    /// every bad field is a notice and takes its default.
    pub fn from_json(json: &str) -> (SharedScene, Vec<Notice>) {
        let mut notices = Vec::new();
        if json.len() > MAX_SHARED_LEN {
            notices.push(too_long("scene file", json.len()));
            return (defaults(), notices);
        }
        match parse_flat_object(json) {
            Ok(pairs) => {
                let pairs = pairs.into_iter().filter(|(k, _)| k != "format").collect();
                let scene = decode(pairs, "scene file", &mut notices);
                (scene, notices)
            }
            Err(problem) => {
                notices.push(Notice {
                    refused: true,
                    input: "scene file".into(),
                    message: format!(
                        "scene file: {problem} (a scene file is one JSON object like {{\"finger\":\"index\",\"tol\":0.01}}); \
                         the default scene is used"
                    ),
                });
                (defaults(), notices)
            }
        }
    }
}

fn too_long(what: &str, len: usize) -> Notice {
    Notice {
        refused: true,
        input: what.into(),
        message: format!(
            "{what}: {len} bytes is more than the {MAX_SHARED_LEN} a scene can take (copy the link again from the page); \
             the default scene is used"
        ),
    }
}

/// The input quoted for a notice: escaped, and shortened to [`QUOTE_MAX`] characters.
fn quote(value: &str) -> String {
    let short: String = value.chars().take(QUOTE_MAX).collect();
    let ellipsis = if value.chars().nth(QUOTE_MAX).is_some() { "…" } else { "" };
    format!("{:?}{ellipsis}", short)
}

/// Collects the notice for a bad field: `key "value": rule (hint); the default is used`.
fn bad(notices: &mut Vec<Notice>, source: &str, key: &str, value: &str, rule: &str, hint: &str) {
    notices.push(Notice {
        refused: true,
        input: format!("{source} field {key}"),
        message: format!("{key} {}: {rule} ({hint}); the default is used", quote(value)),
    });
}

fn number(notices: &mut Vec<Notice>, source: &str, key: &str, value: &str, hint: &str) -> Option<f64> {
    match parse_number(value, key) {
        Ok(v) => Some(v),
        Err(e) => {
            bad(notices, source, key, value, &e.rule, hint);
            None
        }
    }
}

fn list(notices: &mut Vec<Notice>, source: &str, key: &str, value: &str, count: usize, hint: &str) -> Option<Vec<f64>> {
    match parse_list(value, key, parse_number) {
        Ok(v) if v.len() == count => Some(v),
        Ok(v) => {
            bad(notices, source, key, value, &format!("needs {count} comma-separated numbers, got {}", v.len()), hint);
            None
        }
        Err(e) => {
            bad(notices, source, key, value, &e.rule, hint);
            None
        }
    }
}

/// Reads the fields one by one; each bad one is noted and keeps its default.
fn decode(pairs: Vec<(String, String)>, source: &str, notices: &mut Vec<Notice>) -> SharedScene {
    let mut scene = defaults();
    let mut seen: Vec<String> = Vec::new();
    let mut values: Vec<(&'static str, String)> = Vec::new();
    for (key, value) in pairs {
        if seen.contains(&key) {
            notices.push(Notice {
                refused: true,
                input: format!("{source} field {}", quote(&key)),
                message: format!("{} given again: each field is read once (the first value is kept)", quote(&key)),
            });
            continue;
        }
        seen.push(key.clone());
        match KEYS.iter().find(|k| **k == key) {
            Some(&k) => values.push((k, value)),
            None => notices.push(Notice {
                refused: true,
                input: format!("{source} field {}", quote(&key)),
                message: format!(
                    "{}: not a scene field (the fields are {}); it is ignored",
                    quote(&key),
                    KEYS.join(", ")
                ),
            }),
        }
    }
    let get = |k: &str| values.iter().find(|(key, _)| *key == k).map(|(_, v)| v.as_str());
    if let Some(v) = get("finger") {
        match Finger::from_name(v) {
            Some(f) => {
                scene.finger = f;
                scene.limits = f.default_limits();
            }
            None => bad(notices, source, "finger", v, "is not a finger", "one of index, middle, ring, little, thumb"),
        }
    }
    if let Some(v) = get("model") {
        match v {
            "free" => scene.model = ModelKind::Free,
            "coupled" if scene.finger == Finger::Thumb => {
                bad(
                    notices,
                    source,
                    "model",
                    v,
                    "the thumb has no DIP joint to couple",
                    "the thumb uses the free model",
                );
            }
            "coupled" => scene.model = ModelKind::Coupled,
            _ => bad(notices, source, "model", v, "is not a joint model", "free or coupled"),
        }
    }
    if scene.finger == Finger::Thumb {
        scene.model = ModelKind::Free;
    }
    if let Some(v) = get("k")
        && let Some(k) = number(notices, source, "k", v, "the report's ratio is 0.6666666666666666")
    {
        scene.coupling = k;
    }
    if let Some(v) = get("lim") {
        let n = scene.finger.joint_count();
        let names = joint_names(n).iter().map(|j| format!("{j} min,max")).collect::<Vec<_>>().join(", ");
        let hint = format!("{names} in radians");
        if let Some(values) = list(notices, source, "lim", v, 2 * n, &hint) {
            let limits: Vec<JointLimit> = values.chunks(2).map(|p| JointLimit { min: p[0], max: p[1] }).collect();
            let spec = ChainSpec {
                lengths: scene.finger.phalanx_lengths().to_vec(),
                limits: limits.clone(),
                model: Model::Free,
            };
            match spec.build() {
                Ok(_) => scene.limits = limits,
                Err(e) => bad(notices, source, "lim", v, &e.to_string(), &hint),
            }
        }
    }
    // The ratio and the limits together: a coupling no θP can satisfy falls back to the report's k.
    if scene.model == ModelKind::Coupled {
        let spec = ChainSpec {
            lengths: scene.finger.phalanx_lengths().to_vec(),
            limits: scene.limits.clone(),
            model: Model::Coupled { ratio: scene.coupling },
        };
        if let Err(e) = spec.build() {
            bad(
                notices,
                source,
                "k",
                &scene.coupling.to_string(),
                &e.to_string(),
                "the report's ratio is 0.6666666666666666",
            );
            scene.coupling = REPORT_COUPLING;
            let report = ChainSpec { model: Model::REPORT_COUPLED, ..spec };
            if report.build().is_err() {
                scene.limits = scene.finger.default_limits();
            }
        }
    }
    if let Some(v) = get("wall")
        && let Some(h) = number(notices, source, "wall", v, "the report's wall is -18")
    {
        match check_wall_line(h) {
            Ok(()) => scene.wall_y = h,
            Err(e) => bad(notices, source, "wall", v, &e.to_string(), "a height below 0 mm, e.g. -18"),
        }
    }
    if let Some(v) = get("solid") {
        match v {
            "1" | "true" => scene.solid_wall = true,
            "0" | "false" => scene.solid_wall = false,
            _ => bad(
                notices,
                source,
                "solid",
                v,
                "is not a yes or no",
                "1 for a solid wall, 0 to let the finger pass through it",
            ),
        }
    }
    if let Some(v) = get("target")
        && let Some(t) = list(notices, source, "target", v, 2, "x,y in mm, e.g. 12,-18")
    {
        scene.target = [t[0], t[1]];
    }
    if let Some(v) = get("solver") {
        match SolverChoice::from_name(v) {
            Some(SolverChoice::Closed) if scene.model == ModelKind::Free && scene.finger != Finger::Thumb => {
                bad(notices, source, "solver", v, crate::state::CLOSED_NEEDS_TIP_ANGLE, "report or robust");
            }
            Some(s) => scene.solver = s,
            None => bad(notices, source, "solver", v, "is not a solver", "report, robust or closed"),
        }
    }
    if let Some(v) = get("tol")
        && let Some(t) = number(notices, source, "tol", v, "in mm above 0; the report uses 0.01")
    {
        if t > 0.0 {
            scene.options.tolerance = t;
        } else {
            bad(notices, source, "tol", v, "must be a distance above 0 mm", "the report uses 0.01");
        }
    }
    if let Some(v) = get("iter") {
        match v.trim().parse::<u64>() {
            Ok(n) if n >= 1 => scene.options.max_iterations = n,
            _ => {
                bad(notices, source, "iter", v, "must be a whole number of iterations from 1", "the report uses 10000")
            }
        }
    }
    if let Some(v) = get("start") {
        match v {
            "current" => scene.start = StartPose::Current,
            "report" => scene.start = StartPose::ReportGuess,
            _ => bad(notices, source, "start", v, "is not a start pose", "current or report"),
        }
    }
    if let Some(v) = get("pose")
        && let Some(p) = list(notices, source, "pose", v, 3, "three angles in radians, e.g. -0.5236,0,0")
    {
        scene.pose = [p[0], p[1], p[2]];
    }
    if let Some(v) = get("fk") {
        match v {
            "1" | "true" => scene.posed = true,
            "0" | "false" => scene.posed = false,
            _ => bad(notices, source, "fk", v, "is not a yes or no", "1 or 0"),
        }
    }
    if let Some(v) = get("seq") {
        match WallMode::from_name(v) {
            Some(m) => scene.sequence = Some(m),
            None if v.is_empty() || v == "null" => scene.sequence = None,
            None => bad(notices, source, "seq", v, "is not a wall-sequence mode", "waypoints or cartesian"),
        }
    }
    if let Some(v) = get("shown") {
        match v.trim().parse::<usize>() {
            Ok(n) => scene.shown = Some(n),
            Err(_) if v.is_empty() => scene.shown = None,
            Err(_) => bad(notices, source, "shown", v, "must be a whole iteration number from 0", "e.g. 5"),
        }
    }
    let reach = scene.finger.phalanx_lengths().iter().sum::<f64>();
    scene.view = ViewBox::fit_reach(
        &ChainSpec::finger(scene.finger, Model::Free)
            .build()
            .unwrap_or_else(|_| crate::kinematics::Chain::report_index()),
    );
    if let Some(v) = get("view") {
        let hint = "x_min,x_max,y_min,y_max in mm";
        if let Some(b) = list(notices, source, "view", v, 4, hint) {
            let (w, h) = (b[1] - b[0], b[3] - b[2]);
            let widest = MAX_VIEW_REACHES * reach * 1.25;
            if w.is_finite() && h.is_finite() && w.min(h) >= MIN_VIEW_MM * 0.5 && w.max(h) <= widest {
                scene.view = ViewBox { x_min: b[0], x_max: b[1], y_min: b[2], y_max: b[3] };
            } else {
                let rule =
                    format!("each side must be from {} mm to {widest:.0} mm long, min before max", MIN_VIEW_MM * 0.5);
                bad(notices, source, "view", v, &rule, hint);
            }
        }
    }
    scene
}

/// Writes `text` percent-encoded for a query value: letters, digits and `-._~,` stay.
fn percent_encode(text: &str, out: &mut String) {
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~,".contains(&b) {
            out.push(char::from(b));
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
}

/// Reads percent-encoding (`%2C` → `,`, `+` → space); a broken escape is kept as it is, and
/// bytes that do not form UTF-8 become U+FFFD.
fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while let Some(&b) = bytes.get(i) {
        let hex = |j: usize| bytes.get(j).and_then(|c| char::from(*c).to_digit(16));
        match (b, hex(i + 1), hex(i + 2)) {
            (b'%', Some(hi), Some(lo)) => {
                out.push((hi * 16 + lo) as u8);
                i += 3;
            }
            (b'+', _, _) => {
                out.push(b' ');
                i += 1;
            }
            _ => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Writes a JSON string literal.
fn json_string(text: &str, out: &mut String) {
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if u32::from(c) < 0x20 || c == '<' || c == '>' || c == '&' => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

/// A strict reader of one flat JSON object whose values are strings, numbers, booleans, null
/// or arrays of numbers. Each value comes back as the text the query string would carry:
/// numbers as written, arrays comma-joined, `true`/`false` as `1`/`0`, null as empty.
fn parse_flat_object(text: &str) -> Result<Vec<(String, String)>, String> {
    let mut r = Reader { s: text.as_bytes(), i: 0 };
    r.space();
    r.expect(b'{')?;
    let mut pairs = Vec::new();
    r.space();
    if r.peek() == Some(b'}') {
        r.i += 1;
    } else {
        loop {
            r.space();
            let key = r.string()?;
            r.space();
            r.expect(b':')?;
            r.space();
            let value = r.value()?;
            pairs.push((key, value));
            r.space();
            match r.next() {
                Some(b',') => continue,
                Some(b'}') => break,
                _ => return Err(format!("expected , or }} at byte {}", r.i.saturating_sub(1))),
            }
        }
    }
    r.space();
    if r.i < r.s.len() {
        return Err(format!("text after the object at byte {}", r.i));
    }
    Ok(pairs)
}

struct Reader<'a> {
    s: &'a [u8],
    i: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn next(&mut self) -> Option<u8> {
        let b = self.peek();
        self.i += 1;
        b
    }

    fn space(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.i += 1;
        }
    }

    fn expect(&mut self, want: u8) -> Result<(), String> {
        match self.next() {
            Some(b) if b == want => Ok(()),
            _ => Err(format!("expected '{}' at byte {}", char::from(want), self.i.saturating_sub(1))),
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out = String::new();
        loop {
            let start = self.i;
            // Copy a run of plain bytes at once (it is valid UTF-8: it came from a &str and
            // stops only at ASCII bytes).
            while let Some(b) = self.peek() {
                if b == b'"' || b == b'\\' || b < 0x20 {
                    break;
                }
                self.i += 1;
            }
            out.push_str(&String::from_utf8_lossy(self.s.get(start..self.i).unwrap_or_default()));
            match self.next() {
                Some(b'"') => return Ok(out),
                Some(b'\\') => {
                    let c = match self.next() {
                        Some(b'"') => '"',
                        Some(b'\\') => '\\',
                        Some(b'/') => '/',
                        Some(b'n') => '\n',
                        Some(b't') => '\t',
                        Some(b'r') => '\r',
                        Some(b'b') => '\u{8}',
                        Some(b'f') => '\u{c}',
                        Some(b'u') => {
                            let hex = self.s.get(self.i..self.i + 4).and_then(|h| std::str::from_utf8(h).ok());
                            let code = hex.and_then(|h| u32::from_str_radix(h, 16).ok());
                            self.i += 4;
                            code.and_then(char::from_u32).unwrap_or('\u{fffd}')
                        }
                        _ => return Err(format!("bad escape in a string at byte {}", self.i.saturating_sub(1))),
                    };
                    out.push(c);
                }
                _ => return Err(format!("unterminated string at byte {start}")),
            }
        }
    }

    fn number(&mut self) -> Result<String, String> {
        let start = self.i;
        while matches!(self.peek(), Some(b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')) {
            self.i += 1;
        }
        match std::str::from_utf8(self.s.get(start..self.i).unwrap_or_default()) {
            Ok(t) if !t.is_empty() => Ok(t.to_string()),
            _ => Err(format!("expected a value at byte {start}")),
        }
    }

    fn word(&mut self, word: &str) -> bool {
        let end = self.i + word.len();
        if self.s.get(self.i..end) == Some(word.as_bytes()) {
            self.i = end;
            true
        } else {
            false
        }
    }

    fn value(&mut self) -> Result<String, String> {
        match self.peek() {
            Some(b'"') => self.string(),
            Some(b'[') => {
                self.i += 1;
                let mut items = Vec::new();
                self.space();
                if self.peek() == Some(b']') {
                    self.i += 1;
                    return Ok(String::new());
                }
                loop {
                    self.space();
                    items.push(self.number()?);
                    self.space();
                    match self.next() {
                        Some(b',') => continue,
                        Some(b']') => return Ok(items.join(",")),
                        _ => return Err(format!("expected , or ] at byte {}", self.i.saturating_sub(1))),
                    }
                }
            }
            _ if self.word("true") => Ok("1".into()),
            _ if self.word("false") => Ok("0".into()),
            _ if self.word("null") => Ok(String::new()),
            _ => self.number(),
        }
    }
}
