//! Opening a scene file the user picked: all or nothing. A file that is not a scene, or that
//! has a field which cannot be read, is refused as a whole, so the scene on the page is kept
//! (a link, by contrast, is read field by field: [`SharedScene::from_query`]).

use crate::state::{Notice, SharedScene};

use super::decode::{decode, too_long};
use super::json::parse_flat_object;
use super::{KEYS, MAX_SHARED_LEN};

/// The `format` a scene file saved by the page carries.
pub const SCENE_FORMAT: &str = "finger-ik-scene/1";

/// The endings of the field-by-field reading that say what was used instead: not so for a file
/// refused as a whole.
const FALLBACKS: [&str; 3] = ["; the default is used", "; it is ignored", "; the default scene is used"];

fn problem(input: &str, message: String) -> Notice {
    Notice { input: input.into(), message, refused: true }
}

impl SharedScene {
    /// Reads a scene file to open it: the scene when every field reads and the whole scene
    /// passes [`SharedScene::check`]; else every problem found, each naming the field, the rule
    /// and a hint, and nothing of the file is to be used.
    ///
    /// ```
    /// use finger_ik::state::SharedScene;
    /// let scene = SharedScene::default();
    /// assert_eq!(SharedScene::open_file(&scene.to_json()), Ok(scene));
    /// let problems = SharedScene::open_file("{\"finger\":\"ring\",\"tol\":-1}").unwrap_err();
    /// assert_eq!(problems.len(), 1);
    /// assert!(problems[0].message.starts_with("tol \"-1\": "), "{problems:?}");
    /// ```
    pub fn open_file(json: &str) -> Result<SharedScene, Vec<Notice>> {
        let hint =
            "a scene file is one JSON object like {\"finger\":\"index\",\"tol\":0.01}, as \"scene (JSON)\" saves it";
        if json.len() > MAX_SHARED_LEN {
            return Err(without_fallback(vec![too_long("scene file", json.len())]));
        }
        let pairs = parse_flat_object(json)
            .map_err(|rule| vec![problem("scene file", format!("scene file: not a JSON object: {rule} ({hint})"))])?;
        let mut notices = Vec::new();
        let mut fields = Vec::new();
        for (key, value) in pairs {
            if key != "format" {
                fields.push((key, value));
            } else if value != SCENE_FORMAT {
                notices.push(problem(
                    "scene file field format",
                    format!("format {value:?}: not a Finger IK scene (this page reads {SCENE_FORMAT:?} files)"),
                ));
            }
        }
        if !fields.iter().any(|(key, _)| KEYS.contains(&key.as_str())) {
            notices.push(problem(
                "scene file",
                format!("scene file: has none of a scene's fields ({hint}; the fields are {})", KEYS.join(", ")),
            ));
        }
        let scene = decode(fields, "scene file", &mut notices);
        if notices.is_empty()
            && let Err(rule) = scene.check()
        {
            notices.push(problem(
                "scene file",
                format!("scene file: its fields do not make a scene: {rule} (save the scene again from the page)"),
            ));
        }
        if notices.is_empty() { Ok(scene) } else { Err(without_fallback(notices)) }
    }
}

fn without_fallback(mut notices: Vec<Notice>) -> Vec<Notice> {
    for n in &mut notices {
        for ending in FALLBACKS {
            if let Some(kept) = n.message.strip_suffix(ending) {
                n.message = kept.to_string();
            }
        }
    }
    notices
}
