//! Exports a teacher can use: the canvas as a PNG at 2× or 3× with a caption strip, and the
//! iterations of the current run as a video (WebM through the browser's `MediaRecorder` on the
//! picture's `captureStream()`, or an animated GIF where there is none), at the playback speed
//! and the canvas's CSS size,
//! with a progress bar and Cancel.
//!
//! Every picture is drawn afresh from a copy of the state (the same scene → plotters path as
//! the page, at the export's scale), so the page's own state, and the iteration it shows, are
//! never touched. A video paints one iteration per animation frame at most, so the page stays
//! responsive and Cancel works at any time.

use std::cell::RefCell;
use std::rc::Rc;

use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

use super::download::{click_link, download_blob};
use crate::export;
use crate::render::Picture;
use crate::scene::Scene;
use crate::state::{Action, AppState};

/// The scales a picture can be saved at (device px per CSS px of the canvas); the first is the default.
const SCALES: [u32; 2] = [2, 3];

/// The page's finger canvas and its CSS size (as the renderer sizes it).
fn page_canvas_css() -> Result<[f64; 2], String> {
    let canvas = document()
        .query_selector("[data-testid=canvas]")
        .ok()
        .flatten()
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .ok_or("no canvas to save")?;
    Ok([f64::from(canvas.client_width().max(320)), f64::from(canvas.client_height().max(240))])
}

/// The scene a picture shows: the page's, without the hover fan.
fn scene_of(state: &AppState) -> Scene {
    Scene::of_state(state, state.show_workspace())
}

/// The state's picture at `scale`: saved as a PNG; returns its file name, size and caption.
fn save_png(state: &AppState, scale: u32) -> Result<(String, [u32; 2], String), String> {
    let mut picture = Picture::new(page_canvas_css()?, f64::from(scale))?;
    let caption = export::caption(state);
    picture.paint(&scene_of(state), &caption)?;
    let canvas = picture.canvas();
    let url = canvas.to_data_url_with_type("image/png").map_err(|_| "the browser refused to encode the picture")?;
    let name = export::file_name(state, &format!("canvas-{scale}x"), "png");
    click_link(&name, &url)?;
    Ok((name, [canvas.width(), canvas.height()], caption.join("\n")))
}

/// Does the browser record video from a canvas?
fn can_record_video() -> bool {
    let has = |object: &wasm_bindgen::JsValue, name: &str| {
        js_sys::Reflect::get(object, &name.into()).is_ok_and(|v| !v.is_undefined() && !v.is_null())
    };
    has(&window(), "MediaRecorder")
        && js_sys::Reflect::get(&window(), &"HTMLCanvasElement".into())
            .and_then(|c| js_sys::Reflect::get(&c, &"prototype".into()))
            .is_ok_and(|p| has(&p, "captureStream"))
}

/// Where the frames go.
enum Sink {
    /// A `MediaRecorder` on the picture's stream; frames are pushed by `requestFrame`.
    WebM {
        recorder: web_sys::MediaRecorder,
        track: wasm_bindgen::JsValue,
        mime: String,
        /// The recorded data so far, and the handler that collects it (kept alive with the job).
        chunks: Rc<RefCell<js_sys::Array>>,
        on_data: Closure<dyn FnMut(web_sys::BlobEvent)>,
        /// Set by the recorder's `start` event: frames pushed before it are lost (Chromium
        /// takes up to a second to start on a busy machine).
        started: Rc<std::cell::Cell<bool>>,
        on_start: Closure<dyn FnMut()>,
    },
    /// An animated GIF, each frame shown for `delay` hundredths of a second.
    Gif { encoder: gif::Encoder<Vec<u8>>, delay: u16 },
}

/// A video being made: a copy of the state, stepped through its iterations.
struct Job {
    state: AppState,
    picture: Picture,
    /// The next iteration to paint, and the last one.
    next: usize,
    last: usize,
    /// When the iteration on the picture was painted (ms), and how long each one is held.
    painted_at: f64,
    hold_ms: f64,
    sink: Sink,
    name: String,
}

/// The UI's view of a job: progress (painted, total) and the cancel request.
#[derive(Clone, Copy)]
struct Ui {
    progress: RwSignal<Option<(usize, usize)>>,
    cancel: RwSignal<bool>,
    message: WriteSignal<Option<String>>,
}

impl Job {
    /// Paints iteration `next` on the picture.
    fn paint_next(&mut self) -> Result<(), String> {
        self.state.apply(Action::ShowIteration(self.next));
        let caption = export::caption(&self.state);
        self.picture.paint(&scene_of(&self.state), &caption)?;
        self.next += 1;
        Ok(())
    }
}

/// Calls a method of a JS object by name, with no arguments.
fn call0(object: &wasm_bindgen::JsValue, name: &str) -> Result<(), String> {
    js_sys::Reflect::get(object, &name.into())
        .ok()
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
        .and_then(|f| f.call0(object).ok())
        .map(|_| ())
        .ok_or_else(|| format!("the browser refused {name}()"))
}

/// Starts recording `state`'s iterations (the caller checked there are some).
fn start(state: &AppState, ui: Ui) -> Result<(), String> {
    let mut copy = state.clone();
    let last = copy.trace_len().saturating_sub(1);
    // The video plays the iterations at the page's playback rate (it/s, the auto speed included).
    let rate = state.playback_rate();
    let video = can_record_video();
    // At the canvas's CSS size: a GIF is encoded in the page, and Chromium's software WebM
    // encoder records nothing from a canvas of about 1700 × 1000 px (a 2× picture).
    let mut picture = Picture::new(page_canvas_css()?, 1.0)?;
    // One strip height for every frame: the first caption's lines and one more.
    copy.apply(Action::ShowIteration(0));
    let lines = picture.lines_of(&export::caption(&copy))?;
    picture.hold_lines(lines + 1);
    let mut job = Job {
        state: copy,
        picture,
        next: 0,
        last,
        painted_at: 0.0,
        hold_ms: 1000.0 / rate,
        sink: Sink::Gif { encoder: gif::Encoder::new(Vec::new(), 1, 1, &[]).map_err(|e| e.to_string())?, delay: 0 },
        name: String::new(),
    };
    // The first frame fixes the picture's size, which the stream or the GIF keeps.
    job.paint_next()?;
    job.painted_at = js_sys::Date::now();
    let canvas = job.picture.canvas().clone();
    let (w, h) = (canvas.width(), canvas.height());
    if video {
        let stream = canvas
            .capture_stream_with_frame_request_rate(0.0)
            .map_err(|_| "the browser refused to stream the picture")?;
        let track = stream.get_video_tracks().get(0);
        let mime = ["video/webm;codecs=vp8", "video/webm;codecs=vp9", "video/webm"]
            .into_iter()
            .find(|m| web_sys::MediaRecorder::is_type_supported(m))
            .ok_or("the browser records no WebM video")?;
        let options = web_sys::MediaRecorderOptions::new();
        options.set_mime_type(mime);
        let recorder = web_sys::MediaRecorder::new_with_media_stream_and_media_recorder_options(&stream, &options)
            .map_err(|_| "the browser refused to record the picture")?;
        // The recorder may hand over data at any time: it is collected from the start.
        let chunks = Rc::new(RefCell::new(js_sys::Array::new()));
        let kept = chunks.clone();
        let on_data = Closure::<dyn FnMut(web_sys::BlobEvent)>::new(move |ev: web_sys::BlobEvent| {
            if let Some(blob) = ev.data() {
                kept.borrow().push(&blob);
            }
        });
        recorder.set_ondataavailable(Some(on_data.as_ref().unchecked_ref()));
        let started = Rc::new(std::cell::Cell::new(false));
        let flag = started.clone();
        let on_start = Closure::<dyn FnMut()>::new(move || flag.set(true));
        recorder.set_onstart(Some(on_start.as_ref().unchecked_ref()));
        // Data every second, so that a long run is not held in the encoder until the end.
        recorder.start_with_time_slice(1000).map_err(|_| "the browser refused to start recording")?;
        job.name = export::file_name(state, "iterations", "webm");
        job.sink = Sink::WebM { recorder, track, mime: mime.to_string(), chunks, on_data, started, on_start };
    } else {
        let (gw, gh) = (u16::try_from(w), u16::try_from(h));
        let (Ok(gw), Ok(gh)) = (gw, gh) else { return Err(format!("{w} × {h} px is too large for a GIF")) };
        let mut encoder = gif::Encoder::new(Vec::new(), gw, gh, &[]).map_err(|e| e.to_string())?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(|e| e.to_string())?;
        // GIF delays are in hundredths of a second (at least 2: browsers slow down faster ones).
        let delay = (100.0 / rate).round().clamp(2.0, f64::from(u16::MAX)) as u16;
        job.name = export::file_name(state, "iterations", "gif");
        job.sink = Sink::Gif { encoder, delay };
        gif_frame(&mut job)?;
    }
    ui.cancel.set(false);
    ui.progress.set(Some((1, last + 1)));
    let job = Rc::new(RefCell::new(job));
    request_animation_frame(move || step(job, ui));
    Ok(())
}

/// Adds the picture as it is to the GIF.
fn gif_frame(job: &mut Job) -> Result<(), String> {
    let canvas = job.picture.canvas();
    let (w, h) = (canvas.width(), canvas.height());
    let context = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
        .ok_or("no 2D canvas context")?;
    let data = context
        .get_image_data(0.0, 0.0, f64::from(w), f64::from(h))
        .map_err(|_| "the browser refused to read the picture")?;
    let mut pixels = data.data().0;
    let Sink::Gif { encoder, delay } = &mut job.sink else { return Ok(()) };
    let (gw, gh) = (w as u16, h as u16);
    if pixels.len() != usize::from(gw) * usize::from(gh) * 4 {
        return Err("the picture changed size".into());
    }
    let mut frame = gif::Frame::from_rgba_speed(gw, gh, &mut pixels, 10);
    frame.delay = *delay;
    encoder.write_frame(&frame).map_err(|e| e.to_string())
}

/// Stops a recording with no handlers left: what was recorded is dropped, nothing is saved.
fn discard(sink: &Sink) {
    if let Sink::WebM { recorder, track, .. } = sink {
        recorder.set_ondataavailable(None);
        recorder.set_onstart(None);
        recorder.set_onstop(None);
        let _ = recorder.stop();
        let _ = call0(track, "stop");
    }
}

/// One animation frame of a job: paints the next iteration when it is due, or finishes.
fn step(job: Rc<RefCell<Job>>, ui: Ui) {
    if ui.cancel.get_untracked() {
        discard(&job.borrow().sink);
        ui.progress.set(None);
        ui.message.set(Some("animation cancelled: nothing was saved".into()));
        return;
    }
    let result = advance(&mut job.borrow_mut(), ui);
    match result {
        Ok(true) => request_animation_frame(move || step(job, ui)),
        Ok(false) => finish(job, ui),
        Err(e) => {
            discard(&job.borrow().sink);
            ui.progress.set(None);
            ui.message.set(Some(format!("could not make the animation: {e}")));
        }
    }
}

/// Paints what is due; false once the last iteration has been shown for its time.
fn advance(job: &mut Job, ui: Ui) -> Result<bool, String> {
    let now = js_sys::Date::now();
    match &job.sink {
        Sink::WebM { track, started, .. } => {
            // The first iteration's time starts with the recording.
            if !started.get() {
                job.painted_at = now;
                return Ok(true);
            }
            // The picture is pushed at every animation frame, held or new: a busy encoder drops
            // frames, and each iteration must still reach the file (the last one lasts too).
            let track = track.clone();
            if now - job.painted_at >= job.hold_ms {
                if job.next > job.last {
                    call0(&track, "requestFrame")?;
                    return Ok(false);
                }
                job.paint_next()?;
                job.painted_at = now;
            }
            call0(&track, "requestFrame")?;
        }
        Sink::Gif { .. } => {
            if job.next > job.last {
                return Ok(false);
            }
            job.paint_next()?;
            gif_frame(job)?;
        }
    }
    ui.progress.set(Some((job.next, job.last + 1)));
    Ok(true)
}

/// Saves the finished video.
fn finish(job: Rc<RefCell<Job>>, ui: Ui) {
    let Ok(job) = Rc::try_unwrap(job).map(RefCell::into_inner) else { return };
    let frames = job.last + 1;
    let seconds = frames as f64 * job.hold_ms / 1000.0;
    let what = format!("{} ({frames} iterations, {seconds:.1} s)", job.name);
    match job.sink {
        Sink::Gif { encoder, .. } => {
            ui.progress.set(None);
            let saved = encoder.into_inner().map_err(|e| e.to_string()).and_then(|bytes| {
                let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(&bytes[..]));
                let options = web_sys::BlobPropertyBag::new();
                options.set_type("image/gif");
                let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
                    .map_err(|_| "the browser refused to make the file".to_string())?;
                download_blob(&job.name, &blob)
            });
            ui.message.set(Some(match saved {
                Ok(()) => format!("saved {what}"),
                Err(e) => format!("could not save {}: {e}", job.name),
            }));
        }
        Sink::WebM { recorder, mime, chunks, on_data, track, on_start, .. } => {
            let name = job.name.clone();
            let on_stop = Closure::once_into_js(move || {
                drop((on_data, on_start));
                let _ = call0(&track, "stop");
                // A Cancel pressed while the recorder was closing still discards the file.
                if ui.cancel.get_untracked() {
                    ui.message.set(Some("animation cancelled: nothing was saved".into()));
                    ui.progress.set(None);
                    return;
                }
                let options = web_sys::BlobPropertyBag::new();
                options.set_type(&mime);
                let saved = web_sys::Blob::new_with_blob_sequence_and_options(&chunks.borrow(), &options)
                    .map_err(|_| "the browser refused to make the file".to_string())
                    .and_then(|blob| download_blob(&name, &blob));
                ui.progress.set(None);
                ui.message.set(Some(match saved {
                    Ok(()) => format!("saved {what}"),
                    Err(e) => format!("could not save {name}: {e}"),
                }));
            });
            recorder.set_onstop(Some(on_stop.unchecked_ref()));
            if recorder.stop().is_err() {
                ui.progress.set(None);
                ui.message.set(Some(format!("could not save {}: the recorder did not stop", job.name)));
            }
        }
    }
}

/// The picture and animation buttons, the scale menu, and a running video's progress and Cancel.
#[component]
pub fn Exports(state: RwSignal<AppState>, message: WriteSignal<Option<String>>) -> impl IntoView {
    let scale = RwSignal::new(SCALES[0]);
    let saved = RwSignal::new(None::<([u32; 2], String)>);
    let ui = Ui { progress: RwSignal::new(None), cancel: RwSignal::new(false), message };
    let solved =
        Memo::new(move |_| state.with(|s| s.solution().is_some_and(|x| !x.trace.is_empty()) && s.pending().is_none()));
    let video = can_record_video();
    let kind = if video { "WebM" } else { "GIF" };
    let save_picture = move |_| {
        let result = state.with_untracked(|s| save_png(s, scale.get_untracked()));
        message.set(Some(match result {
            Ok((name, [w, h], caption)) => {
                saved.set(Some(([w, h], caption)));
                format!("saved {name} ({w} × {h} px, with its caption)")
            }
            Err(e) => format!("could not save the picture: {e}"),
        }));
    };
    let save_video = move |_| {
        let result = state.with_untracked(|s| start(s, ui));
        if let Err(e) = result {
            message.set(Some(format!("could not make the animation: {e}")));
        }
    };
    view! {
        <div class="share-row exports">
            <label class="export-scale">
                "scale "
                <select
                    data-testid="export-scale"
                    aria-label="scale of the saved picture"
                    on:change=move |ev| {
                        if let Ok(n) = event_target_value(&ev).parse::<u32>()
                            && SCALES.contains(&n)
                        {
                            scale.set(n);
                        }
                    }
                >
                    {SCALES.iter().map(|&n| view! { <option value=n.to_string() selected=n == SCALES[0]>{format!("{n}×")}</option> }).collect_view()}
                </select>
            </label>
            <button
                data-testid="export-png"
                aria-label=move || format!("picture (PNG): save the canvas at {}× with a caption", scale.get())
                data-caption=move || saved.get().map(|(_, c)| c)
                data-size=move || saved.get().map(|([w, h], _)| format!("{w}x{h}"))
                on:click=save_picture
            >
                "picture (PNG)"
            </button>
            <button
                data-testid="export-video"
                data-kind=kind
                aria-label=format!("animation ({kind}): save the iterations of this run as a video, at the playback speed")
                prop:disabled=move || !solved.get() || ui.progress.get().is_some()
                on:click=save_video
            >
                {format!("animation ({kind})")}
            </button>
            <Show when=move || ui.progress.get().is_some()>
                <span class="export-progress" role="status">
                    <progress
                        data-testid="export-progress"
                        max=move || ui.progress.get().map_or(1, |(_, n)| n).to_string()
                        value=move || ui.progress.get().map_or(0, |(k, _)| k).to_string()
                    ></progress>
                    {move || ui.progress.get().map(|(k, n)| format!(" recording frame {k} of {n} "))}
                    <button data-testid="export-cancel" aria-label="cancel the animation" on:click=move |_| ui.cancel.set(true)>
                        "Cancel"
                    </button>
                </span>
            </Show>
        </div>
    }
}
