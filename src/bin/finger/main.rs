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
mod workspace;

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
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
        /// The exact reachable workspace: extremes with their poses, area and boundary.
        Workspace(workspace::WorkspaceArgs),
        /// The distal-phalanx angles with which the tip reaches a point.
        Orient(orient::OrientArgs),
    }

    let cli = Cli::parse();
    let (json_wanted, result) = match &cli.command {
        Command::Fk(a) => (a.chain.json, fk::run(a)),
        Command::Ik(a) => (a.chain.json, ik::run(a)),
        Command::Workspace(a) => (a.chain.json, workspace::run(a)),
        Command::Orient(a) => (a.chain.json, orient::run(a)),
    };
    match result {
        Ok((value, text)) => {
            if json_wanted {
                println!("{value}");
            } else {
                println!("{text}");
            }
            std::process::ExitCode::SUCCESS
        }
        Err(message) => {
            if json_wanted {
                println!("{}", json!({ "error": message }));
            }
            eprintln!("error: {message}");
            std::process::ExitCode::from(2)
        }
    }
}
