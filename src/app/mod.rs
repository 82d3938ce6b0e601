//! The Leptos page (wasm32 only): mounts the app and wires state to the canvas.
//!
//! For now the page shows the report's run (1): the coupled index finger solved from its
//! initial guess to (12, −18), with the tip path of the iterations.

use leptos::html::Canvas;
use leptos::prelude::*;
use wasm_bindgen::prelude::wasm_bindgen;

use crate::kinematics::Status;
use crate::scene::Scene;
use crate::state::AppState;

/// Entry point called by the wasm-bindgen glue when the module loads.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
    leptos::mount::mount_to_body(App);
}

/// What the page shows of the state: the scene and two readouts.
struct View {
    scene: Scene,
    status: String,
    tip: String,
}

fn view_of(state: &AppState) -> View {
    let q = state.chain.joint_angles(&state.pose);
    let scene = Scene::new(&state.chain, &q, state.wall_y, Some(state.target), state.solution.as_ref());
    let status = match &state.solution {
        Some(s) if s.status == Status::Converged => format!("converged after {} iterations", s.iterations),
        Some(s) => format!("not found after {} iterations", s.iterations),
        None => "no solve yet".to_string(),
    };
    let tip = state.chain.tip(&q);
    View { scene, status, tip: format!("x = {:.3} mm, y = {:.3} mm", tip.x, tip.y) }
}

#[component]
fn App() -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let View { scene, status, tip } = view_of(&AppState::default());
    let (ready, set_ready) = signal(false);
    let (draw_error, set_draw_error) = signal(None::<String>);
    Effect::new(move |_| {
        if let Some(element) = canvas.get() {
            match crate::render::draw(&element, &scene) {
                Ok(()) => set_ready.set(true),
                Err(e) => set_draw_error.set(Some(e)),
            }
        }
    });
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
