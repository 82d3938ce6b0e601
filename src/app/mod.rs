//! The Leptos page (wasm32 only): mounts the app and wires state to the canvas.
//!
//! For now the page shows the report's run (1): the coupled index finger solved from its
//! initial guess to (12, −18), with the tip path of the iterations.

use std::f64::consts::PI;

use leptos::html::Canvas;
use leptos::prelude::*;
use nalgebra::Point2;
use wasm_bindgen::prelude::wasm_bindgen;

use crate::kinematics::{Chain, Finger, Model, ReportOptions, Status, Variables};
use crate::scene::Scene;

/// The report's wall: the object O = {y ≤ −18 mm}.
const REPORT_WALL_Y: f64 = -18.0;

/// Entry point called by the wasm-bindgen glue when the module loads.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
    leptos::mount::mount_to_body(App);
}

/// Run (1) of the report, as data for the page.
struct Demo {
    scene: Scene,
    status: String,
    tip: Point2<f64>,
}

fn report_run_1() -> Result<Demo, String> {
    let chain = Chain::finger(Finger::Index, Model::REPORT_COUPLED).map_err(|e| e.to_string())?;
    let target = Point2::new(12.0, REPORT_WALL_Y);
    let solution = chain
        .solve_report(&Variables::new(-PI / 6.0, 0.0, 0.0), target, &ReportOptions::default())
        .map_err(|e| e.to_string())?;
    let status = match solution.status {
        Status::Converged => format!("converged after {} iterations", solution.iterations),
        Status::IterationLimit => format!("not found after {} iterations", solution.iterations),
        Status::OutOfReach => format!("out of reach; nearest point after {} iterations", solution.iterations),
    };
    let scene = Scene::new(&chain, &solution.q, REPORT_WALL_Y, Some([target.x, target.y]), Some(&solution));
    Ok(Demo { scene, status, tip: solution.tip })
}

#[component]
fn App() -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let demo = report_run_1();
    let (ready, set_ready) = signal(false);
    let (draw_error, set_draw_error) = signal(None::<String>);
    let scene = demo.as_ref().ok().map(|d| d.scene.clone());
    Effect::new(move |_| {
        if let (Some(element), Some(scene)) = (canvas.get(), scene.as_ref()) {
            match crate::render::draw(&element, scene) {
                Ok(()) => set_ready.set(true),
                Err(e) => set_draw_error.set(Some(e)),
            }
        }
    });
    let (status, tip) = match &demo {
        Ok(d) => (d.status.clone(), format!("x = {:.3} mm, y = {:.3} mm", d.tip.x, d.tip.y)),
        Err(e) => (format!("error: {e}"), String::new()),
    };
    view! {
        <main data-testid="app" data-ready=move || ready.get().to_string()>
            <header>
                <h1>"Finger IK"</h1>
                <p class="subtitle">
                    "Index finger, coupled model θD = 2/3·θP — the report's run (1) to the wall point (12, −18) mm"
                </p>
            </header>
            <canvas node_ref=canvas data-testid="chain-canvas" aria-label="The index finger touching the wall"></canvas>
            <dl class="readouts">
                <dt>"Status"</dt>
                <dd data-testid="status">{status}</dd>
                <dt>"Tip"</dt>
                <dd data-testid="tip">{tip}</dd>
            </dl>
            <p class="error" data-testid="draw-error">{move || draw_error.get()}</p>
        </main>
    }
}
