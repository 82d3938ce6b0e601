//! The only module that knows plotters-canvas: turns a [`Scene`] into drawing calls.
//!
//! It returns the [`Viewport`] it drew with, so that pointer events map back to millimetres.

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

use crate::scene::{
    ERROR_FLOOR_MM, ERROR_PLOT_BUCKETS, ErrorPlot, Scene, iteration_tick_label, label_decimals, tick_label,
};
use crate::view::{Layout, ViewBox, Viewport};

/// Okabe–Ito colours (distinguishable with colour-blindness): proximal, intermediate, distal.
const LINK_COLOURS: [RGBColor; 3] = [RGBColor(0, 114, 178), RGBColor(213, 94, 0), RGBColor(0, 158, 115)];
const WALL: RGBColor = RGBColor(120, 120, 120);
/// Where the tip touches the wall at all (a joint may be inside): a plum no other mark uses.
/// The four solid-wall colours were chosen to stay at least ΔE 18 (CIELAB) from every other
/// colour of the canvas for normal, protan, deutan and tritan vision (`www/e2e/wall-drawing.test.js`).
pub const TOUCH: RGBColor = RGBColor(105, 0, 90);
/// Where the tip touches the wall with no joint inside, and the clean workspace it bounds: a violet.
pub const CLEAN: RGBColor = RGBColor(105, 0, 255);
/// A joint inside the wall (its dot, ring and depth), and the stretch of the wall sequence's
/// path where the finger must enter the object: the one warning colour, a crimson.
pub const INSIDE: RGBColor = RGBColor(195, 0, 60);
const TARGET: RGBColor = RGBColor(204, 121, 167);
const PATH: RGBColor = RGBColor(230, 159, 0);
const REACH: RGBColor = RGBColor(86, 180, 233);
/// How many of the latest iterates get a dot and a number on the canvas.
const MARKED_ITERATES: usize = 200;
/// The manipulability ellipse at the tip.
pub const ELLIPSE: RGBColor = RGBColor(150, 110, 20);
/// The error-vs-iteration line (e2e tests look for this colour).
pub const ERROR_LINE: RGBColor = RGBColor(0, 114, 178);
/// The marker of the iteration shown on the error plot (e2e tests look for this colour).
pub const ERROR_MARKER: RGBColor = RGBColor(213, 94, 0);
/// The orientation fan at a hovered point (a purple no other element uses).
pub const FAN: RGBColor = RGBColor(117, 63, 176);

/// The finger chart: millimetres on both axes, drawn on the canvas.
type Chart<'a> = ChartContext<'a, CanvasBackend, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Sizes the canvas backing store to its CSS box times the device pixel ratio (sharp on
/// high-DPI screens) and returns the layout to draw with.
pub fn fit_canvas(canvas: &HtmlCanvasElement) -> Layout {
    let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).unwrap_or(1.0).max(1.0);
    let css_w = f64::from(canvas.client_width().max(320));
    let css_h = f64::from(canvas.client_height().max(240));
    let (w, h) = ((css_w * dpr).round(), (css_h * dpr).round());
    if f64::from(canvas.width()) != w || f64::from(canvas.height()) != h {
        canvas.set_width(w as u32);
        canvas.set_height(h as u32);
    }
    Layout { width: w, height: h, dpr }
}

/// The whole canvas as a plotters drawing area, cleared to white.
fn blank_area(canvas: &HtmlCanvasElement) -> Result<DrawingArea<CanvasBackend, plotters::coord::Shift>, String> {
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2D canvas context")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    Ok(root)
}

/// A CSS colour of an RGB colour with an alpha.
fn css(colour: RGBColor, alpha: f64) -> String {
    format!("rgba({},{},{},{alpha})", colour.0, colour.1, colour.2)
}

/// The width (device px) of `text` in a sans-serif font of `size` px, measured by the canvas
/// (`measureText`, called by name: plotters-canvas measures no text); about 0.5 em a character
/// if the browser does not answer.
fn text_width(context: &web_sys::CanvasRenderingContext2d, text: &str, size: f64) -> f64 {
    let bits = size.to_bits();
    if let Some(w) = WIDTHS.with(|m| m.borrow().iter().find(|(t, b, _)| *b == bits && t == text).map(|e| e.2)) {
        return w;
    }
    context.set_font(&format!("{size}px sans-serif"));
    let measured = js_sys::Reflect::get(context, &"measureText".into())
        .ok()
        .and_then(|f| wasm_bindgen::JsCast::dyn_into::<js_sys::Function>(f).ok())
        .and_then(|f| f.call1(context, &text.into()).ok())
        .and_then(|m| js_sys::Reflect::get(&m, &"width".into()).ok())
        .and_then(|w| w.as_f64());
    let width = measured.unwrap_or(0.5 * size * text.chars().count() as f64);
    WIDTHS.with(|m| m.borrow_mut().push((text.to_string(), bits, width)));
    width
}

/// Draws a label with a white box behind it (so it reads on the wall's shading and over the
/// overlays on a projector), the text's top-left corner at `at` (device px), `width` wide.
fn boxed_text(
    context: &web_sys::CanvasRenderingContext2d,
    text: &str,
    at: [f64; 2],
    width: f64,
    size: f64,
    colour: RGBColor,
) {
    let (h, pad) = (1.15 * size, 0.2 * size);
    context.set_fill_style_str(&css(WHITE, 0.85));
    context.fill_rect(at[0] - pad, at[1] - pad, width + 2.0 * pad, h + 2.0 * pad);
    context.set_fill_style_str(&css(colour, 1.0));
    context.set_font(&format!("{size}px sans-serif"));
    context.set_text_baseline("top");
    context.set_text_align("left");
    let _ = context.fill_text(text, at[0], at[1] + 0.08 * size);
}

/// Free spots for labels on the plot: rectangles [left, top, width, height] and line segments
/// already there (device px).
struct Placer {
    plot: [f64; 4],
    taken: Vec<[f64; 4]>,
    segments: Vec<[[f64; 2]; 2]>,
}

impl Placer {
    fn new(viewport: &Viewport) -> Placer {
        Placer {
            plot: [viewport.left, viewport.top, viewport.width, viewport.height],
            taken: Vec::new(),
            segments: Vec::new(),
        }
    }

    fn take(&mut self, rect: [f64; 4]) {
        if rect[2] > 0.0 && rect[3] > 0.0 {
            self.taken.push(rect);
        }
    }

    /// Whether `rect` (with a 4 px margin) lies in the plot and clear of everything taken.
    fn free(&self, rect: &[f64; 4]) -> bool {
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
    fn first_free(&self, candidates: &[[f64; 4]]) -> Option<[f64; 4]> {
        candidates.iter().find(|r| self.free(r)).copied().or_else(|| {
            let [px, py, pw, ph] = self.plot;
            candidates
                .iter()
                .find(|r| r[0] >= px && r[1] >= py && r[0] + r[2] <= px + pw && r[1] + r[3] <= py + ph)
                .copied()
        })
    }
}

/// The legend's lines, by kind: 0 the reachable workspace, 1 the clean workspace, 2 a ghost's
/// joint inside the wall.
const LEGEND: [&str; 3] = [
    "reachable workspace (tip, any pose)",
    "clean workspace: no joint inside the wall",
    "earlier iteration: joint inside the wall",
];

/// What the static layer was drawn for.
#[derive(PartialEq)]
struct StaticKey {
    workspace: Vec<Vec<[f64; 2]>>,
    clean: Vec<Vec<[f64; 2]>>,
    touch: Vec<[f64; 2]>,
    clean_touch: Vec<[f64; 2]>,
    wall_y: f64,
    legend: Vec<u8>,
    viewport: Viewport,
    size: (f64, f64),
}

impl StaticKey {
    fn of(scene: &Scene, legend: &[u8], viewport: &Viewport, layout: Layout) -> StaticKey {
        StaticKey {
            workspace: scene.workspace.clone(),
            clean: scene.clean.clone(),
            touch: scene.touch.clone(),
            clean_touch: scene.clean_touch.clone(),
            wall_y: scene.wall_y,
            legend: legend.to_vec(),
            viewport: *viewport,
            size: (layout.width, layout.height),
        }
    }

    fn fits(&self, scene: &Scene, legend: &[u8], viewport: &Viewport, layout: Layout) -> bool {
        self.size == (layout.width, layout.height)
            && self.viewport == *viewport
            && self.wall_y == scene.wall_y
            && self.legend == legend
            && self.touch == scene.touch
            && self.clean_touch == scene.clean_touch
            && self.workspace == scene.workspace
            && self.clean == scene.clean
    }
}

/// What a drag of the target leaves as it is (see [`paint_static`]), drawn once per view,
/// overlays and wall on a canvas of its own, which each frame copies whole: the grid and its
/// labels, the two workspaces (the clean one's clip and dashed outline), the bars and the
/// legend cost each redraw of a drag about 2 ms when drawn afresh.
struct StaticLayer {
    key: StaticKey,
    canvas: HtmlCanvasElement,
    legend_box: [f64; 4],
}

thread_local! {
    static LAYER: std::cell::RefCell<Option<StaticLayer>> = const { std::cell::RefCell::new(None) };
    /// Text widths measured so far, by text and font size (device px).
    static WIDTHS: std::cell::RefCell<Vec<(String, u64, f64)>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Copies the static layer onto `context` (the whole canvas), redrawing it first if the scene's
/// static parts or the view changed; returns the legend's box (device px; zero without one).
fn draw_static(
    context: &web_sys::CanvasRenderingContext2d,
    scene: &Scene,
    legend: &[u8],
    viewport: &Viewport,
    layout: Layout,
) -> Result<[f64; 4], String> {
    LAYER.with(|cell| {
        let mut layer = cell.borrow_mut();
        if !layer.as_ref().is_some_and(|l| l.key.fits(scene, legend, viewport, layout)) {
            let canvas = match layer.take() {
                Some(old) => old.canvas,
                None => web_sys::window()
                    .and_then(|w| w.document())
                    .and_then(|d| d.create_element("canvas").ok())
                    .and_then(|e| wasm_bindgen::JsCast::dyn_into::<HtmlCanvasElement>(e).ok())
                    .ok_or("no canvas for the static layer")?,
            };
            // Named, so that tests recording the canvas's text find this one too.
            let _ = canvas.set_attribute("data-layer", "static");
            canvas.set_width(layout.width as u32);
            canvas.set_height(layout.height as u32);
            let legend_box = paint_static(&canvas, scene, legend, layout)?;
            *layer = Some(StaticLayer { key: StaticKey::of(scene, legend, viewport, layout), canvas, legend_box });
        }
        let Some(l) = layer.as_ref() else { return Ok([0.0; 4]) };
        context.set_global_composite_operation("copy").map_err(|_| "copying the static layer failed".to_string())?;
        let copied = context.draw_image_with_html_canvas_element(&l.canvas, 0.0, 0.0);
        let _ = context.set_global_composite_operation("source-over");
        copied.map_err(|_| "copying the static layer failed".to_string())?;
        Ok(l.legend_box)
    })
}

/// Where the wall's label goes (its top-left corner, mm): the bottom-left corner of the object,
/// away from the finger and the bars on the wall line; just under the line when the object
/// shows only as a thin band.
fn wall_label_at(scene: &Scene, view: &ViewBox, mm_per_css_px: f64) -> [f64; 2] {
    let corner = [view.x_min + 10.0 * mm_per_css_px, view.y_min + 30.0 * mm_per_css_px];
    if corner[1] < scene.wall_y - 6.0 * mm_per_css_px {
        corner
    } else {
        [view.x_min + 0.02 * (view.x_max - view.x_min), scene.wall_y - 0.05 * (view.y_max - view.y_min)]
    }
}

/// Draws what a drag of the target leaves as it is onto `target` (the whole canvas): the axes
/// and grid, the reachable and the clean workspace, the wall with its bars and label, and the
/// legend; returns the legend's box (device px; zero without one).
fn paint_static(target: &HtmlCanvasElement, scene: &Scene, legend: &[u8], layout: Layout) -> Result<[f64; 4], String> {
    let viewport = layout.viewport(&scene.view);
    let view = viewport.view;
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    // Text has a size in pixels whatever the zoom: millimetres per CSS pixel turn it into the plot's units.
    let mm_per_css_px = (view.x_max - view.x_min) / (viewport.width / dpr).max(1.0);

    let root = blank_area(target)?;
    let label_font = ("sans-serif", 15.0 * dpr).into_font();
    let mut chart = ChartBuilder::on(&root)
        .margin(layout.margin() as u32)
        .margin_right(layout.margin_right() as u32)
        .x_label_area_size(layout.x_label_area() as u32)
        .y_label_area_size(layout.y_label_area() as u32)
        .build_cartesian_2d(view.x_min..view.x_max, view.y_min..view.y_max)
        .map_err(err)?;
    // As many labels as fit (about one per 90 CSS px across, 45 px up), with as many decimals as
    // the spacing plotters chooses for that many needs: 12.000, 12.005 … at a 0.05 mm wide view.
    let x_labels = ((viewport.width / dpr / 90.0) as usize).clamp(3, 12);
    let y_labels = ((viewport.height / dpr / 45.0) as usize).clamp(3, 12);
    let step = |a: f64, b: f64, n: usize| {
        let ticks = RangedCoordf64::from(a..b).key_points(n);
        ticks.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min)
    };
    let x_decimals = label_decimals(step(view.x_min, view.x_max, x_labels));
    let y_decimals = label_decimals(step(view.y_min, view.y_max, y_labels));
    chart
        .configure_mesh()
        .x_desc("x (mm)")
        .y_desc("y (mm)")
        .x_labels(x_labels)
        .y_labels(y_labels)
        .x_label_formatter(&|v| tick_label(*v, x_decimals))
        .y_label_formatter(&|v| tick_label(*v, y_decimals))
        .label_style(label_font.clone())
        .axis_desc_style(label_font)
        .max_light_lines(1)
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()
        .map_err(err)?;

    let context = context_of(target)?;
    clip_to_plot(&context, &viewport);

    // Plotters pins points outside the plot onto its edge, so everything is clipped to the view
    // in millimetres first: lines to the parts inside, marks and labels kept only when inside.
    let runs = |pts: &[[f64; 2]]| clipped_runs(&view, pts);
    let inside = |p: [f64; 2]| view.contains(p);
    let outlined = |chart: &mut Chart, outline: &[[f64; 2]], colour: RGBColor, fill: f64, width: f64| {
        draw_outlined(chart, &view, outline, colour.mix(fill), colour.stroke_width(px(width)))
    };

    // The reachable workspace of the tip (overlay).
    for boundary in &scene.workspace {
        outlined(&mut chart, boundary, REACH, 0.12, 1.5)?;
    }

    // The wall O = {y ≤ h}: shaded below its edge line; the part the tip can touch in green.
    if scene.wall_y >= view.y_min {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(view.x_min, view.y_min), (view.x_max, scene.wall_y.min(view.y_max))],
                WALL.mix(0.25).filled(),
            )))
            .map_err(err)?;
    }
    if (view.y_min..=view.y_max).contains(&scene.wall_y) {
        chart
            .draw_series(LineSeries::new(
                [(view.x_min, scene.wall_y), (view.x_max, scene.wall_y)],
                WALL.stroke_width(px(2.0)),
            ))
            .map_err(err)?;
    }
    // The two wall bars, each bracketed by end ticks (so they differ from the wall line by shape,
    // not only colour) and labelled: where the tip touches the wall at all, a thinner plum bar
    // just inside the object; where it touches with no joint inside, a thick violet bar on the line.
    let below = |css_px: f64| scene.wall_y - css_px * mm_per_css_px;
    let plain_y = below(9.0);
    for t in &scene.touch {
        for run in runs(&[[t[0], plain_y], [t[1], plain_y]]) {
            chart.draw_series(LineSeries::new(run, TOUCH.stroke_width(px(4.0)))).map_err(err)?;
        }
        for x in *t {
            for run in runs(&[[x, below(-6.0)], [x, below(15.0)]]) {
                chart.draw_series(LineSeries::new(run, TOUCH.stroke_width(px(3.0)))).map_err(err)?;
            }
        }
    }
    for t in &scene.clean_touch {
        for run in runs(&[[t[0], scene.wall_y], [t[1], scene.wall_y]]) {
            chart.draw_series(LineSeries::new(run, CLEAN.stroke_width(px(6.0)))).map_err(err)?;
        }
        for x in *t {
            for run in runs(&[[x, below(-11.0)], [x, below(11.0)]]) {
                chart.draw_series(LineSeries::new(run, CLEAN.stroke_width(px(3.0)))).map_err(err)?;
            }
        }
    }
    let wall_font = ("sans-serif", 15.0 * dpr).into_font().color(&RGBColor(70, 70, 70));
    // The wall's label in the bottom-left corner of the object, away from the finger and the
    // touch bar on the wall line; just under the line when the object shows only as a thin band.
    let wall_label = wall_label_at(scene, &view, mm_per_css_px);
    if inside(wall_label) {
        chart
            .draw_series(std::iter::once(Text::new(
                format!("wall O: y ≤ {} mm", scene.wall_y).replace('-', "−"),
                (wall_label[0], wall_label[1]),
                wall_font,
            )))
            .map_err(err)?;
    }

    // The clean workspace (overlay) and the legend of the overlays.
    if !scene.clean.is_empty() {
        paint_clean(&context, &scene.clean, &viewport, dpr);
    }
    let legend_box = paint_legend(&context, legend, &viewport, dpr);
    root.present().map_err(err)?;
    context.restore();
    Ok(legend_box)
}

/// The legend's lines of kinds `legend` (see [`LEGEND`]) in the plot's top-left corner, each
/// with its swatch; returns its box (device px; zero when empty).
fn paint_legend(context: &web_sys::CanvasRenderingContext2d, legend: &[u8], viewport: &Viewport, dpr: f64) -> [f64; 4] {
    if legend.is_empty() {
        return [0.0; 4];
    }
    let small = 14.0 * dpr;
    let row = 20.0 * dpr;
    let (lx, ly) = (viewport.left + 8.0 * dpr, viewport.top + 8.0 * dpr);
    let text = |kind: u8| LEGEND[usize::from(kind).min(LEGEND.len() - 1)];
    let width = legend.iter().map(|&k| text_width(context, text(k), small)).fold(0.0, f64::max) + 40.0 * dpr;
    let legend_box = [lx - 4.0 * dpr, ly - 4.0 * dpr, width, legend.len() as f64 * row + 6.0 * dpr];
    context.set_fill_style_str(&css(WHITE, 0.85));
    context.fill_rect(legend_box[0], legend_box[1], legend_box[2], legend_box[3]);
    for (i, &kind) in legend.iter().enumerate() {
        let (sx, sy, sw, sh) = (lx, ly + i as f64 * row + 3.0 * dpr, 24.0 * dpr, 12.0 * dpr);
        match kind {
            0 => {
                context.set_fill_style_str(&css(REACH, 0.25));
                context.fill_rect(sx, sy, sw, sh);
                context.set_stroke_style_str(&css(REACH, 1.0));
                context.set_line_width(1.5 * dpr);
                context.stroke_rect(sx, sy, sw, sh);
            }
            1 => {
                context.set_fill_style_str(&css(CLEAN, 0.08));
                context.fill_rect(sx, sy, sw, sh);
                context.begin_path();
                for k in 0..4 {
                    let x = sx + (k as f64 + 0.5) * sw / 4.0;
                    context.move_to(x, sy + sh);
                    context.line_to((x + sh).min(sx + sw), sy + sh - ((sx + sw) - x).min(sh));
                }
                context.set_stroke_style_str(&css(CLEAN, 0.6));
                context.set_line_width(dpr);
                context.stroke();
                let _ = context.set_line_dash(&js_sys::Array::of2(&(5.0 * dpr).into(), &(3.0 * dpr).into()));
                context.set_stroke_style_str(&css(CLEAN, 0.9));
                context.set_line_width(2.0 * dpr);
                context.stroke_rect(sx, sy, sw, sh);
                let _ = context.set_line_dash(&js_sys::Array::new());
            }
            _ => {
                context.begin_path();
                let _ = context.arc(sx + sw / 2.0, sy + sh / 2.0, 5.0 * dpr, 0.0, std::f64::consts::TAU);
                context.set_stroke_style_str(&css(INSIDE, 0.75));
                context.set_line_width(2.0 * dpr);
                context.stroke();
            }
        }
        context.set_fill_style_str(&css(RGBColor(40, 40, 40), 1.0));
        context.set_font(&format!("{small}px sans-serif"));
        context.set_text_baseline("middle");
        context.set_text_align("left");
        let _ = context.fill_text(text(kind), sx + sw + 8.0 * dpr, sy + sh / 2.0);
    }
    legend_box
}

/// The 2D context of a canvas.
/// The parts of the polyline `pts` (mm) inside `view`, as runs of plot points: plotters pins
/// points outside the plot onto its edge, so lines are cut to the view first.
fn clipped_runs(view: &ViewBox, pts: &[[f64; 2]]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    for w in pts.windows(2) {
        if let Some([a, b]) = view.clip_segment(w[0], w[1]) {
            match out.last_mut() {
                Some(run) if run.last() == Some(&(a[0], a[1])) => run.push((b[0], b[1])),
                _ => out.push(vec![(a[0], a[1]), (b[0], b[1])]),
            }
        }
    }
    out
}

/// A closed outline in mm: its translucent `fill` and its `edge`, both cut to the view.
fn draw_outlined(
    chart: &mut Chart,
    view: &ViewBox,
    outline: &[[f64; 2]],
    fill: RGBAColor,
    edge: ShapeStyle,
) -> Result<(), String> {
    let pts: Vec<(f64, f64)> = view.clip_polygon(outline).iter().map(|p| (p[0], p[1])).collect();
    if pts.len() >= 3 {
        chart.draw_series(std::iter::once(Polygon::new(pts, fill.filled()))).map_err(|e| e.to_string())?;
    }
    let mut closed = outline.to_vec();
    if let Some(&first) = closed.first() {
        closed.push(first);
    }
    for run in clipped_runs(view, &closed) {
        chart.draw_series(LineSeries::new(run, edge)).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Clips what is drawn next to the plot rectangle, until the matching `context.restore()`: zoomed
/// in, most of the scene lies outside the plot, and nothing may cover the axes' labels.
fn clip_to_plot(context: &web_sys::CanvasRenderingContext2d, viewport: &Viewport) {
    context.save();
    context.begin_path();
    context.rect(viewport.left, viewport.top, viewport.width, viewport.height);
    context.clip();
}

fn context_of(canvas: &HtmlCanvasElement) -> Result<web_sys::CanvasRenderingContext2d, String> {
    canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| wasm_bindgen::JsCast::dyn_into::<web_sys::CanvasRenderingContext2d>(c).ok())
        .ok_or_else(|| "no 2D canvas context".to_string())
}

/// The clean workspace: hatched inside, a dashed outline, on the plot rectangle of `viewport`.
/// One path of all its loops, so that the holes (clockwise) stay open under a nonzero fill.
fn paint_clean(
    context: &web_sys::CanvasRenderingContext2d,
    loops: &[Vec<[f64; 2]>],
    viewport: &Viewport,
    dpr: f64,
) -> Option<[f64; 4]> {
    let view = viewport.view;
    let (w, h) = (view.x_max - view.x_min, view.y_max - view.y_min);
    // Far-off vertices are cut to a box around the view: zoomed in, they would be millions of pixels away.
    let around = ViewBox { x_min: view.x_min - w, x_max: view.x_max + w, y_min: view.y_min - h, y_max: view.y_max + h };
    context.save();
    context.begin_path();
    context.rect(viewport.left, viewport.top, viewport.width, viewport.height);
    context.clip();
    context.begin_path();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for outline in loops {
        let cut = around.clip_polygon(outline);
        for (i, p) in cut.iter().enumerate() {
            let [x, y] = viewport.to_pixel(*p);
            (lo, hi) = ([lo[0].min(x), lo[1].min(y)], [hi[0].max(x), hi[1].max(y)]);
            if i == 0 { context.move_to(x, y) } else { context.line_to(x, y) }
        }
        context.close_path();
    }
    context.set_fill_style_str(&css(CLEAN, 0.06));
    context.fill();
    context.set_stroke_style_str(&css(CLEAN, 0.9));
    context.set_line_width(2.0 * dpr);
    let dash = js_sys::Array::of2(&(8.0 * dpr).into(), &(5.0 * dpr).into());
    let _ = context.set_line_dash(&dash);
    context.stroke();
    let _ = context.set_line_dash(&js_sys::Array::new());
    // The hatching: lines at 45° every 9 CSS px, clipped to the region.
    context.clip();
    context.begin_path();
    let (x0, y0, side) = (viewport.left, viewport.top, viewport.width + viewport.height);
    let gap = 9.0 * dpr;
    let mut d = 0.0;
    while d < side {
        context.move_to(x0 + d, y0);
        context.line_to(x0 + d - viewport.height, y0 + viewport.height);
        d += gap;
    }
    context.set_stroke_style_str(&css(CLEAN, 0.32));
    context.set_line_width(dpr);
    context.stroke();
    context.restore();
    // The drawn part: the region's box with its outline's width, cut to the plot.
    let m = 2.0 * dpr;
    let (x0, y0) = ((lo[0] - m).max(viewport.left), (lo[1] - m).max(viewport.top));
    let (x1, y1) = ((hi[0] + m).min(viewport.left + viewport.width), (hi[1] + m).min(viewport.top + viewport.height));
    (x1 > x0 && y1 > y0).then_some([x0, y0, x1 - x0, y1 - y0])
}

/// Draws the scene on a canvas already sized to `layout` (see [`fit_canvas`]) and returns the
/// world ↔ pixel mapping used.
pub fn draw(canvas: &HtmlCanvasElement, scene: &Scene, layout: Layout) -> Result<Viewport, String> {
    let viewport = layout.viewport(&scene.view);
    let view = viewport.view;
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    // Text has a size in pixels whatever the zoom: millimetres per CSS pixel turn it into the plot's units.
    let mm_per_css_px = (view.x_max - view.x_min) / (viewport.width / dpr).max(1.0);

    // The legend of the overlays (top left of the plot), so a student knows what each shading is.
    let mut legend: Vec<u8> = Vec::new();
    if !scene.workspace.is_empty() {
        legend.push(0);
    }
    if !scene.clean.is_empty() {
        legend.push(1);
    }
    if scene.ghosts.iter().flatten().any(|j| j.depth.is_some()) {
        legend.push(2);
    }
    if viewport.width / dpr <= 360.0 {
        legend.clear();
    }
    // What a drag leaves as it is comes from the static layer, copied whole (white included);
    // the chart here only maps millimetres to pixels for the rest.
    let context = context_of(canvas)?;
    let legend_box = draw_static(&context, scene, &legend, &viewport, layout)?;
    let backend = CanvasBackend::with_canvas_object(canvas.clone()).ok_or("no 2D canvas context")?;
    let root = backend.into_drawing_area();
    let mut chart = ChartBuilder::on(&root)
        .margin(layout.margin() as u32)
        .margin_right(layout.margin_right() as u32)
        .x_label_area_size(layout.x_label_area() as u32)
        .y_label_area_size(layout.y_label_area() as u32)
        .build_cartesian_2d(view.x_min..view.x_max, view.y_min..view.y_max)
        .map_err(err)?;

    clip_to_plot(&context, &viewport);

    // Plotters pins points outside the plot onto its edge, so everything is clipped to the view
    // in millimetres first: lines to the parts inside, marks and labels kept only when inside.
    let runs = |pts: &[[f64; 2]]| clipped_runs(&view, pts);
    let inside = |p: [f64; 2]| view.contains(p);
    let outlined = |chart: &mut Chart, outline: &[[f64; 2]], colour: RGBColor, fill: f64, width: f64| {
        draw_outlined(chart, &view, outline, colour.mix(fill), colour.stroke_width(px(width)))
    };
    // Where the static layer put the wall's label (the labels below keep clear of it).
    let wall_label = wall_label_at(scene, &view, mm_per_css_px);
    let small = 14.0 * dpr;

    // Ghost poses of earlier iterations, as in the report's figures 9–14.
    // A ghost's joint inside the wall gets a lighter mark than the pose shown: a crimson ring.
    for ghost in &scene.ghosts {
        let points: Vec<[f64; 2]> = ghost.iter().map(|j| j.at).collect();
        for run in runs(&points) {
            chart
                .draw_series(LineSeries::new(run, RGBColor(120, 130, 150).mix(0.35).stroke_width(px(3.0))))
                .map_err(err)?;
        }
    }
    let ghost_inside: Vec<[f64; 2]> =
        scene.ghosts.iter().flatten().filter(|j| j.depth.is_some()).map(|j| j.at).collect();
    chart
        .draw_series(
            ghost_inside
                .iter()
                .filter(|p| inside(**p))
                .map(|p| Circle::new((p[0], p[1]), px(5.0), INSIDE.mix(0.75).stroke_width(px(2.0)))),
        )
        .map_err(err)?;

    // The tip path of the iterations, numbered as in the report's figure 15.
    // Long runs (10 000 passes) would cost a segment, a dot and a label each (stroking thousands
    // of overlapping segments takes Chromium ~0.2 s): draw and mark only the latest ones.
    let marked = scene.tip_path.len().saturating_sub(MARKED_ITERATES);
    let recent = &scene.tip_path[marked..];
    for run in runs(recent) {
        chart.draw_series(LineSeries::new(run, PATH.stroke_width(px(2.0)))).map_err(err)?;
    }
    chart
        .draw_series(recent.iter().filter(|p| inside(**p)).map(|p| Circle::new((p[0], p[1]), px(3.5), PATH.filled())))
        .map_err(err)?;
    let number_font = ("sans-serif", 13.0 * dpr).into_font().color(&RGBColor(150, 90, 0));
    let offset = 0.012 * (view.x_max - view.x_min);
    let mut labelled: Vec<[f64; 2]> = Vec::new();
    for (i, &p) in scene.tip_path.iter().enumerate().skip(marked) {
        // Like the report's figure 15, skip labels that would overprint an earlier one (a run
        // that cycles revisits the same points).
        let far = labelled.iter().all(|q| (p[0] - q[0]).hypot(p[1] - q[1]) > 2.5 * offset);
        let at = [p[0] + offset, p[1] + offset];
        if far && inside(at) {
            chart
                .draw_series(std::iter::once(Text::new(i.to_string(), (at[0], at[1]), number_font.clone())))
                .map_err(err)?;
            labelled.push(p);
        }
    }

    // Where the joint labels go (drawn last, over the finger): centred a little way out from
    // each joint, away from the links; the tip's beyond the target it touches and the
    // manipulability ellipse around it.
    let ellipse_reach =
        scene.ellipse.as_ref().map_or(0.0, |e| e.semi_axes.iter().map(|a| a[0].hypot(a[1])).fold(0.0, f64::max));
    let tip_index = scene.joints.len().saturating_sub(1);
    let label_at: Vec<[f64; 2]> = scene
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            // 16 px from the joint's centre: clear of its 6 px dot for a 20 px letter. The tip's
            // also clear of the ellipse, unless that takes it out of view (zoomed in far).
            let near = 16.0 * mm_per_css_px;
            let at = |gap: f64| [j.at[0] + gap * j.outward[0], j.at[1] + gap * j.outward[1]];
            let beyond = at(near + ellipse_reach);
            if i == tip_index && inside(beyond) { beyond } else { at(near) }
        })
        .collect();

    // The manipulability ellipse: where the tip goes for small joint changes, at the tip.
    // Its label only where there is room (the Jacobian panel explains it on small screens too):
    // below the ellipse, else below and to its left, else above it, wherever no joint's label is.
    if let Some(e) = &scene.ellipse {
        outlined(&mut chart, &e.outline(72), ELLIPSE, 0.10, 2.0)?;
        // The text's size (about 135 × 14 px) and a joint label's half size (10 px), in mm.
        let (w, h, half) = (135.0 * mm_per_css_px, 14.0 * mm_per_css_px, 10.0 * mm_per_css_px);
        let reach = ellipse_reach;
        let (cx, cy) = (e.centre[0], e.centre[1]);
        // Top-left corners (the text's anchor).
        let candidates = [
            [cx - 6.0 * offset, cy - reach - 2.0 * offset],
            [cx - reach - w, cy - reach - 2.0 * offset],
            [cx - 6.0 * offset, cy + reach + 2.0 * offset + h],
        ];
        let clear_of_labels = |at: &[f64; 2]| {
            label_at.iter().all(|t| {
                let inside_x = t[0] > at[0] - half && t[0] < at[0] + w + half;
                let inside_y = t[1] > at[1] - h - half && t[1] < at[1] + half;
                !(inside_x && inside_y)
            })
        };
        let roomy = viewport.width / dpr > 480.0;
        let spot =
            candidates.into_iter().find(|at| inside(*at) && inside([at[0] + w, at[1] - h]) && clear_of_labels(at));
        let tip_font = ("sans-serif", 13.0 * dpr).into_font().color(&ELLIPSE);
        chart
            .draw_series(
                spot.filter(|_| roomy)
                    .map(|at| Text::new("manipulability ellipse".to_string(), (at[0], at[1]), tip_font)),
            )
            .map_err(err)?;
    }

    // The palm behind the MCP joint: the metacarpal the proximal phalanx hinges on (a hint, not
    // part of the model: M is fixed).
    // Sized by the proximal phalanx (M to the next joint), so it does not change with the pose.
    let palm = 0.6 * scene.joints.get(1).map_or(40.0, |p| p.at[0].hypot(p.at[1]));
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(-palm, 0.18 * palm), (0.0, -0.18 * palm)],
            RGBColor(222, 205, 190).filled(),
        )))
        .map_err(err)?;
    let palm_font = ("sans-serif", 13.0 * dpr).into_font().color(&RGBColor(120, 95, 75));
    // Plotters pins a point outside the plot to its edge: the label only when its spot is in view.
    let palm_label = [-0.95 * palm, 0.14 * palm];
    if inside(palm_label) {
        chart
            .draw_series(std::iter::once(Text::new("palm", (palm_label[0], palm_label[1]), palm_font)))
            .map_err(err)?;
    }

    // The finger: one coloured segment per phalanx, joints as dots, labelled M, P, D, E.
    for (i, pair) in scene.joints.windows(2).enumerate() {
        let colour = LINK_COLOURS[i % LINK_COLOURS.len()];
        for run in runs(&[pair[0].at, pair[1].at]) {
            chart.draw_series(LineSeries::new(run, colour.stroke_width(px(7.0)))).map_err(err)?;
        }
    }
    // Joints as black dots; a joint inside the wall as a larger crimson dot in a crimson ring.
    chart
        .draw_series(scene.joints.iter().filter(|j| inside(j.at)).map(|j| {
            Circle::new(
                (j.at[0], j.at[1]),
                px(if j.depth.is_some() { 8.0 } else { 6.0 }),
                if j.depth.is_some() { INSIDE.filled() } else { BLACK.filled() },
            )
        }))
        .map_err(err)?;
    chart
        .draw_series(
            scene
                .joints
                .iter()
                .filter(|j| j.depth.is_some() && inside(j.at))
                .map(|j| Circle::new((j.at[0], j.at[1]), px(13.0), INSIDE.stroke_width(px(2.5)))),
        )
        .map_err(err)?;
    // The target on top of the finger, so that a tip on it shows the cross over its dot.
    if let Some(t) = scene.target.filter(|t| inside(*t)) {
        chart
            .draw_series(std::iter::once(Cross::new((t[0], t[1]), px(9.0), TARGET.stroke_width(px(3.0)))))
            .map_err(err)?;
    }
    // The joint labels, centred where `label_at` put them. A joint inside the wall says so in
    // crimson on a white box, "D 6.1 mm inside", its letter where the plain label would be and
    // the rest running on away from the joint.
    let joint_font = ("sans-serif", 20.0 * dpr).into_font().color(&BLACK).pos(Pos::new(HPos::Center, VPos::Center));
    chart
        .draw_series(
            scene
                .joints
                .iter()
                .zip(&label_at)
                .filter(|(j, at)| j.depth.is_none() && inside(**at))
                .map(|(j, at)| Text::new(j.label.to_string(), (at[0], at[1]), joint_font.clone())),
        )
        .map_err(err)?;

    // The stretch of the wall sequence's path where the finger must enter the object: a dashed
    // crimson bracket just above the wall line, over the tip's path along it.
    let below = |css_px: f64| scene.wall_y - css_px * mm_per_css_px;
    let bracket_y = below(-8.0);
    for m in &scene.must_enter {
        for run in runs(&[[m[0], bracket_y], [m[1], bracket_y]]) {
            chart
                .draw_series(DashedLineSeries::new(run, px(7.0), px(3.0), INSIDE.stroke_width(px(5.0))))
                .map_err(err)?;
        }
        for x in *m {
            for run in runs(&[[x, scene.wall_y], [x, below(-15.0)]]) {
                chart.draw_series(LineSeries::new(run, INSIDE.stroke_width(px(3.0)))).map_err(err)?;
            }
        }
    }

    // The solid wall's labels, on white boxes over everything, each in a free spot: clear of the
    // finger's links, the joint labels, the target, the legend, the wall's label and each other.
    let mut placer = Placer::new(&viewport);
    let pixel = |p: [f64; 2]| viewport.to_pixel(p);
    for pair in scene.joints.windows(2) {
        placer.segments.push([pixel(pair[0].at), pixel(pair[1].at)]);
    }
    for (j, at) in scene.joints.iter().zip(&label_at) {
        if j.depth.is_none() {
            let [x, y] = pixel(*at);
            placer.take([x - 10.0 * dpr, y - 10.0 * dpr, 20.0 * dpr, 20.0 * dpr]);
        }
    }
    if let Some(t) = scene.target {
        let [x, y] = pixel(t);
        placer.take([x - 10.0 * dpr, y - 10.0 * dpr, 20.0 * dpr, 20.0 * dpr]);
    }
    placer.take(legend_box);
    if inside(wall_label) {
        let [x, y] = pixel(wall_label);
        let text = format!("wall O: y ≤ {} mm", scene.wall_y).replace('-', "−");
        placer.take([x, y, text_width(&context, &text, 15.0 * dpr), 17.0 * dpr]);
    }
    // A joint inside the wall says so in crimson, "D 6.1 mm inside": its letter where the plain
    // label would be and the rest running on away from the joint.
    let size = 18.0 * dpr;
    for j in &scene.joints {
        let Some(text) = j.inside_label() else { continue };
        let (w, h, letter) = (text_width(&context, &text, size), 1.15 * size, 0.6 * size);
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
            boxed_text(&context, &text, [spot[0], spot[1]], w, size, INSIDE);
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
    let h = 1.15 * small;
    let above = [line_px - 8.0 * dpr - h, line_px - 34.0 * dpr - h, line_px - 60.0 * dpr - h];
    let under = [line_px + 17.0 * dpr, line_px + 43.0 * dpr, line_px + 69.0 * dpr];
    // (text, the mark's visible span in px, the rows to try, colour, whether left of the mark first)
    type Mark<'a> = (&'a str, Option<[f64; 2]>, [f64; 3], RGBColor, bool);
    let marks: [Mark; 3] = [
        ("finger must enter the object", scene.must_enter.iter().find_map(visible), above, INSIDE, true),
        ("touches with no joint inside", scene.clean_touch.iter().rev().find_map(visible), above, CLEAN, false),
        ("tip touches the wall", scene.touch.iter().rev().find_map(visible), under, TOUCH, false),
    ];
    for (text, span, rows, colour, left_first) in marks {
        let Some([a, b]) = span else { continue };
        let w = text_width(&context, text, small);
        let gap = 10.0 * dpr;
        let mut xs = if left_first { vec![a - gap - w, b + gap] } else { vec![b + gap, a - gap - w] };
        xs.extend([b - gap - w, a + gap, 0.5 * (a + b - w)]);
        let candidates: Vec<[f64; 4]> = rows.iter().flat_map(|&y| xs.iter().map(move |&x| [x, y, w, h])).collect();
        if let Some(spot) = placer.first_free(&candidates) {
            boxed_text(&context, text, [spot[0], spot[1]], w, small, colour);
            placer.take(spot);
        }
    }

    // The orientations of the distal phalanx with which the tip reaches the hovered point.
    if let Some(fan) = &scene.fan {
        for [d, e] in &fan.segments {
            for run in runs(&[*d, *e]) {
                chart.draw_series(LineSeries::new(run, FAN.mix(0.45).stroke_width(px(3.0)))).map_err(err)?;
            }
        }
        if inside(fan.at) {
            chart
                .draw_series(std::iter::once(Circle::new((fan.at[0], fan.at[1]), px(4.0), FAN.filled())))
                .map_err(err)?;
            let fan_font = ("sans-serif", 16.0 * dpr).into_font().color(&FAN);
            // The label goes on the tip's side of the point, away from the phalanges drawn.
            let mid = fan.ranges.iter().map(|r| 0.5 * (r[0] + r[1])).sum::<f64>() / fan.ranges.len().max(1) as f64;
            let (cx, cy) = (mid.cos(), mid.sin());
            let text_width = 0.95 * offset * fan.label.chars().count() as f64;
            let x = fan.at[0] + 2.5 * offset * cx - if cx < 0.0 { text_width } else { 0.0 };
            let y = fan.at[1] + 2.5 * offset * cy + if cy > 0.0 { 2.0 * offset } else { 0.0 };
            let at = [x.clamp(view.x_min, view.x_max), y.clamp(view.y_min, view.y_max)];
            chart.draw_series(std::iter::once(Text::new(fan.label.clone(), (at[0], at[1]), fan_font))).map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    context.restore();
    Ok(viewport)
}

/// Draws the error-vs-iteration plot (log y axis) with the tolerance line and the marker of the
/// iteration shown; returns the plot rectangle in device px (left, top, width, height).
pub fn draw_error_plot(canvas: &HtmlCanvasElement, plot: &ErrorPlot) -> Result<[f64; 4], String> {
    let layout = fit_canvas(canvas);
    let dpr = layout.dpr;
    let px = |v: f64| (v * dpr).round() as u32;
    let err = |e: DrawingAreaErrorKind<_>| e.to_string();
    let root = blank_area(canvas)?;
    let font = ("sans-serif", 13.0 * dpr).into_font();
    if plot.points.is_empty() {
        // No solve (forward-kinematics mode): say so instead of drawing empty axes.
        let note = ("sans-serif", 15.0 * dpr).into_font().color(&RGBColor(74, 82, 99));
        root.draw(&Text::new("no solve yet: drag the target", (px(16.0) as i32, px(16.0) as i32), note))
            .map_err(err)?;
        return Ok([0.0, 0.0, layout.width, layout.height]);
    }
    let [x0, x1] = plot.x_range;
    let [y0, y1] = plot.y_range;
    let mut chart = ChartBuilder::on(&root)
        .margin(px(10.0))
        .margin_right(px(18.0))
        .x_label_area_size(px(40.0))
        .y_label_area_size(px(64.0))
        .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .y_desc("|error| (mm), log scale")
        .x_labels(plot.iteration_labels())
        .x_label_formatter(&|v| iteration_tick_label(*v))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .max_light_lines(2)
        .label_style(font.clone())
        .axis_desc_style(font.clone())
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()
        .map_err(err)?;
    let tol_colour = RGBColor(90, 90, 90);
    chart
        .draw_series(DashedLineSeries::new(
            [(x0, plot.tolerance), (x1, plot.tolerance)],
            px(6.0),
            px(4.0),
            tol_colour.stroke_width(px(1.0)),
        ))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(Text::new(
            format!("tolerance {} mm", plot.tolerance),
            (x0 + 0.45 * (x1 - x0), plot.tolerance * 2.8),
            font.clone().color(&tol_colour),
        )))
        .map_err(err)?;
    let pts: Vec<(f64, f64)> = plot.points.iter().map(|p| (p[0], p[1])).collect();
    let line: Vec<(f64, f64)> = plot.decimated(ERROR_PLOT_BUCKETS).iter().map(|p| (p[0], p[1])).collect();
    chart.draw_series(LineSeries::new(line, ERROR_LINE.stroke_width(px(2.0)))).map_err(err)?;
    if pts.len() <= 200 {
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, px(3.0), ERROR_LINE.filled()))).map_err(err)?;
    }
    if let Some(&p) = plot.shown.and_then(|i| pts.get(i)) {
        chart.draw_series(std::iter::once(Circle::new(p, px(7.0), ERROR_MARKER.filled()))).map_err(err)?;
    }
    if plot.clamped > 0 {
        chart
            .draw_series(std::iter::once(Text::new(
                format!("{} exact hit(s) drawn at {ERROR_FLOOR_MM:.0e} mm", plot.clamped),
                (x0 + 0.02 * (x1 - x0), y0 * 3.0),
                font.color(&tol_colour),
            )))
            .map_err(err)?;
    }
    let area = chart.plotting_area().get_pixel_range();
    root.present().map_err(err)?;
    Ok([
        f64::from(area.0.start),
        f64::from(area.1.start),
        f64::from(area.0.end - area.0.start),
        f64::from(area.1.end - area.1.start),
    ])
}
