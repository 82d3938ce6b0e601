//! `finger`: the command-line face of the kinematics core, for preparing lessons and scripts.
//!
//! Angles are radians, or degrees with a `deg` suffix; lengths are mm. `--json` prints one
//! JSON object; bad input exits with status 2 and a message naming the input, rule and hint.
//! One module per subcommand; `common` holds the shared argument types.

#[cfg(not(target_arch = "wasm32"))]
mod common;
#[cfg(not(target_arch = "wasm32"))]
mod fk;
#[cfg(not(target_arch = "wasm32"))]
mod ik;
#[cfg(not(target_arch = "wasm32"))]
mod orient;
#[cfg(not(target_arch = "wasm32"))]
mod report;
#[cfg(not(target_arch = "wasm32"))]
mod slide;
#[cfg(not(target_arch = "wasm32"))]
mod statics;
#[cfg(not(target_arch = "wasm32"))]
mod targets;
#[cfg(not(target_arch = "wasm32"))]
mod wall;
#[cfg(not(target_arch = "wasm32"))]
mod workspace;

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use std::io::Write;

    use clap::{Parser, Subcommand};
    use serde_json::json;

    #[derive(Parser)]
    #[command(name = "finger", version, about = "Finger IK: kinematics of human fingers from the command line")]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// Forward kinematics: joint positions and tip for given joint angles.
        Fk(fk::FkArgs),
        /// Inverse kinematics: joint angles that put the tip on a target.
        Ik(ik::IkArgs),
        /// Every numeric claim of the report next to the exact value and a verdict.
        Report(report::ReportArgs),
        /// The fingertip along a wall: the report's waypoints (with their departure) or true sliding.
        Slide(slide::SlideArgs),
        /// Fingertip on the wall y = h: touch intervals, the report's cases and claims.
        Wall(wall::WallArgs),
        /// The exact reachable workspace: extremes with their poses, area and boundary.
        Workspace(workspace::WorkspaceArgs),
        /// The distal-phalanx angles with which the tip reaches a point.
        Orient(orient::OrientArgs),
        /// Joint torques τ = Jᵀ·F of a fingertip force, and the strongest press into the wall.
        Statics(statics::StaticsArgs),
    }

    let cli = Cli::parse();
    let (json_wanted, result) = match &cli.command {
        Command::Fk(a) => (a.chain.json, fk::run(a)),
        Command::Ik(a) => (a.chain.json, ik::run(a)),
        Command::Report(a) => (a.json, report::run(a)),
        Command::Slide(a) => (a.chain.json, slide::run(a)),
        Command::Wall(a) => (a.chain.json, wall::run(a)),
        Command::Workspace(a) => (a.chain.json, workspace::run(a)),
        Command::Orient(a) => (a.chain.json, orient::run(a)),
        Command::Statics(a) => (a.chain.json, statics::run(a)),
    };
    match result {
        Ok((value, text)) => {
            // A closed pipe (`finger wall | head`) is not an error worth a panic: ignore it.
            let out = if json_wanted { value.to_string() } else { text };
            let _ = writeln!(std::io::stdout(), "{out}");
            std::process::ExitCode::SUCCESS
        }
        Err(message) => {
            if json_wanted {
                let _ = writeln!(std::io::stdout(), "{}", json!({ "error": message }));
            }
            eprintln!("error: {message}");
            std::process::ExitCode::from(2)
        }
    }
}
