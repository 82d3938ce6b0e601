//! Pictures of the finger canvas for export: the scene drawn afresh at a chosen scale (2× or
//! 3× the canvas's CSS size, the same scene → plotters path as the page, not an upscale of its
//! bitmap), on canvases of the picture's own, with a caption strip below the drawing.

use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::{context_of, draw};
use crate::scene::Scene;
use crate::view::Layout;

/// The caption's font size and the strip's padding, in CSS px (times the scale on the picture).
const CAPTION_FONT_PX: f64 = 13.0;
const CAPTION_PAD_PX: f64 = 8.0;
/// A caption line's height, in font sizes.
const LINE_HEIGHT: f64 = 1.4;

/// A picture of the scene with its caption: the drawing on one canvas, and the drawing with the
/// strip below it on the canvas that is saved (or recorded, frame by frame).
pub struct Picture {
    drawing: HtmlCanvasElement,
    out: HtmlCanvasElement,
    layout: Layout,
    /// The strip's height in caption lines (wrapped to the width); a video keeps it fixed.
    lines: usize,
}

fn new_canvas() -> Result<HtmlCanvasElement, String> {
    web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.create_element("canvas").ok())
        .and_then(|e| e.dyn_into::<HtmlCanvasElement>().ok())
        .ok_or_else(|| "the page could not make a canvas for the picture".to_string())
}

/// The width of `text` in the context's current font (device px), measured by the canvas
/// (`measureText`, called by name, as the finger canvas does); 0.5 em a character otherwise.
fn measure(context: &CanvasRenderingContext2d, text: &str, size: f64) -> f64 {
    js_sys::Reflect::get(context, &"measureText".into())
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
        .and_then(|f| f.call1(context, &text.into()).ok())
        .and_then(|m| js_sys::Reflect::get(&m, &"width".into()).ok())
        .and_then(|w| w.as_f64())
        .unwrap_or(0.5 * size * text.chars().count() as f64)
}

/// `text` broken at spaces into lines no wider than `width` (a single word wider stays whole).
fn wrap(context: &CanvasRenderingContext2d, text: &str, width: f64, size: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let candidate = if line.is_empty() { word.to_string() } else { format!("{line} {word}") };
        if !line.is_empty() && measure(context, &candidate, size) > width {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    lines.push(line);
    lines
}

impl Picture {
    /// A picture of a canvas of `css` CSS px (width, height) at `scale` device px per CSS px.
    pub fn new(css: [f64; 2], scale: f64) -> Result<Picture, String> {
        let (width, height) = ((css[0] * scale).round(), (css[1] * scale).round());
        let drawing = new_canvas()?;
        drawing.set_width(width as u32);
        drawing.set_height(height as u32);
        let out = new_canvas()?;
        out.set_width(width as u32);
        // Opaque: a video encoder then has no alpha channel to carry (Chromium's WebM does).
        let options = js_sys::Object::new();
        let _ = js_sys::Reflect::set(&options, &"alpha".into(), &false.into());
        let _ = out.get_context_with_context_options("2d", &options);
        Ok(Picture { drawing, out, layout: Layout { width, height, dpr: scale }, lines: 0 })
    }

    /// The canvas that holds the picture (the drawing and its caption strip).
    pub fn canvas(&self) -> &HtmlCanvasElement {
        &self.out
    }

    /// The caption strip's height (device px).
    pub fn strip_height(&self) -> f64 {
        let s = self.layout.dpr;
        (2.0 * CAPTION_PAD_PX * s + self.lines as f64 * LINE_HEIGHT * CAPTION_FONT_PX * s).round()
    }

    /// Keeps the strip at `lines` caption lines at least from now on (a video's frames keep one
    /// size: a longer caption is cut at the last line with "…").
    pub fn hold_lines(&mut self, lines: usize) {
        self.lines = self.lines.max(lines);
    }

    /// How many strip lines `caption` takes at this width.
    pub fn lines_of(&self, caption: &[String]) -> Result<usize, String> {
        Ok(self.wrapped(&context_of(&self.out)?, caption).len())
    }

    fn wrapped(&self, context: &CanvasRenderingContext2d, caption: &[String]) -> Vec<String> {
        let s = self.layout.dpr;
        let size = CAPTION_FONT_PX * s;
        context.set_font(&format!("{size}px sans-serif"));
        let width = self.layout.width - 2.0 * CAPTION_PAD_PX * s;
        caption.iter().flat_map(|line| wrap(context, line, width, size)).collect()
    }

    /// Draws `scene` at the picture's scale and `caption` in the strip below it; the strip grows
    /// to the caption unless [`hold_lines`](Self::hold_lines) fixed it larger.
    /// It is in the page's own colours, on white, whatever the page's look: a file for
    /// handouts and slides, with the caption's black on white below it.
    pub fn paint(&mut self, scene: &Scene, caption: &[String]) -> Result<(), String> {
        draw(&self.drawing, scene, self.layout, &crate::scene::DEFAULT)?;
        let mut lines = self.wrapped(&context_of(&self.out)?, caption);
        let fixed = self.lines > 0;
        if !fixed {
            self.lines = lines.len();
        } else if lines.len() > self.lines {
            lines.truncate(self.lines);
            if let Some(last) = lines.last_mut() {
                last.push_str(" …");
            }
        }
        let total = (self.layout.height + self.strip_height()) as u32;
        if self.out.height() != total {
            self.out.set_height(total);
        }
        // Sizing a canvas resets its context: take it afresh.
        let context = context_of(&self.out)?;
        context
            .draw_image_with_html_canvas_element(&self.drawing, 0.0, 0.0)
            .map_err(|_| "copying the drawing failed")?;
        let s = self.layout.dpr;
        let (w, top) = (self.layout.width, self.layout.height);
        context.set_fill_style_str("#ffffff");
        context.fill_rect(0.0, top, w, self.strip_height());
        context.set_fill_style_str("#b0b0b0");
        context.fill_rect(0.0, top, w, s.max(1.0));
        let size = CAPTION_FONT_PX * s;
        context.set_font(&format!("{size}px sans-serif"));
        context.set_text_baseline("top");
        context.set_text_align("left");
        context.set_fill_style_str("#1a1a1a");
        for (i, line) in lines.iter().enumerate() {
            let y = top + CAPTION_PAD_PX * s + i as f64 * LINE_HEIGHT * size + 0.2 * size;
            context.fill_text(line, CAPTION_PAD_PX * s, y).map_err(|_| "writing the caption failed")?;
        }
        Ok(())
    }
}
