//! The app's own lessons, `assets/lessons/*.json`, built into the program.

use super::lesson::Lesson;

/// The app's own lessons (assets/lessons/), in the order the Lessons panel offers them: each
/// one's id (its file's name, what the `lesson=` option names) and its JSON.
pub const BUILTIN_LESSONS: [(&str, &str); 3] = [
    (
        "sphere-and-symbol",
        include_str!("../../../assets/lessons/sphere-and-symbol.json"),
    ),
    (
        "vertical-breaks-euler",
        include_str!("../../../assets/lessons/vertical-breaks-euler.json"),
    ),
    (
        "hammerhead-switching",
        include_str!("../../../assets/lessons/hammerhead-switching.json"),
    ),
];

/// [`BUILTIN_LESSONS`], read.
pub fn builtin_lessons() -> Vec<Lesson> {
    BUILTIN_LESSONS
        .iter()
        .map(|(_, text)| Lesson::parse(text).0)
        .collect()
}

/// Where the built-in lesson `id` is in [`BUILTIN_LESSONS`].
pub fn builtin_lesson_index(id: &str) -> Option<usize> {
    BUILTIN_LESSONS.iter().position(|(name, _)| *name == id)
}
