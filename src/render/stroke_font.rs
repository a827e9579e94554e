//! A small stroke font, so that offscreen pictures carry their labels (N, Z, A, u, A_n, …)
//! without a text-rendering dependency. Glyphs are polylines on a grid 4 units wide and 6 high
//! (baseline 0, x-height 4); `_` sets the next character as a subscript.

use glam::Vec2;

/// Polylines of one character, or `None` for characters the font does not have.
fn glyph(c: char) -> Option<&'static [&'static [(f32, f32)]]> {
    Some(match c {
        'A' => &[
            &[(0.0, 0.0), (2.0, 6.0), (4.0, 0.0)],
            &[(0.7, 2.0), (3.3, 2.0)],
        ],
        'E' => &[
            &[(4.0, 0.0), (0.0, 0.0), (0.0, 6.0), (4.0, 6.0)],
            &[(0.0, 3.0), (3.0, 3.0)],
        ],
        'N' => &[&[(0.0, 0.0), (0.0, 6.0), (4.0, 0.0), (4.0, 6.0)]],
        'S' => &[&[
            (4.0, 5.2),
            (3.2, 6.0),
            (0.8, 6.0),
            (0.0, 5.2),
            (0.0, 3.8),
            (0.8, 3.0),
            (3.2, 3.0),
            (4.0, 2.2),
            (4.0, 0.8),
            (3.2, 0.0),
            (0.8, 0.0),
            (0.0, 0.8),
        ]],
        'W' => &[&[(0.0, 6.0), (1.0, 0.0), (2.0, 4.0), (3.0, 0.0), (4.0, 6.0)]],
        'Z' => &[&[(0.0, 6.0), (4.0, 6.0), (0.0, 0.0), (4.0, 0.0)]],
        'h' => &[
            &[(0.0, 6.0), (0.0, 0.0)],
            &[(0.0, 2.8), (1.0, 4.0), (3.0, 4.0), (4.0, 3.0), (4.0, 0.0)],
        ],
        'n' => &[
            &[(0.0, 4.0), (0.0, 0.0)],
            &[(0.0, 2.8), (1.0, 4.0), (3.0, 4.0), (4.0, 3.0), (4.0, 0.0)],
        ],
        'o' => &[&[
            (1.0, 0.0),
            (3.0, 0.0),
            (4.0, 1.0),
            (4.0, 3.0),
            (3.0, 4.0),
            (1.0, 4.0),
            (0.0, 3.0),
            (0.0, 1.0),
            (1.0, 0.0),
        ]],
        'r' => &[
            &[(0.0, 4.0), (0.0, 0.0)],
            &[(0.0, 2.6), (1.4, 4.0), (3.2, 4.0)],
        ],
        't' => &[
            &[(1.5, 5.5), (1.5, 0.8), (2.3, 0.0), (3.5, 0.0)],
            &[(0.2, 4.0), (3.2, 4.0)],
        ],
        'u' => &[
            &[(0.0, 4.0), (0.0, 1.0), (1.0, 0.0), (3.0, 0.0), (4.0, 1.2)],
            &[(4.0, 4.0), (4.0, 0.0)],
        ],
        'x' => &[&[(0.0, 4.0), (4.0, 0.0)], &[(0.0, 0.0), (4.0, 4.0)]],
        'y' => &[&[(0.0, 4.0), (2.0, 0.0)], &[(4.0, 4.0), (1.0, -2.0)]],
        'z' => &[&[(0.0, 4.0), (4.0, 4.0), (0.0, 0.0), (4.0, 0.0)]],
        ' ' => &[],
        _ => return None,
    })
}

/// Line segments (pixel offsets from the label's anchor, y down) drawing `text` at `height`
/// pixels for a capital, starting `offset` pixels right of and above the anchor.
pub fn layout(text: &str, height: f32, offset: Vec2) -> Vec<(Vec2, Vec2)> {
    let unit = height / 6.0;
    let mut pen = offset;
    let mut segments = Vec::new();
    let mut subscript = false;
    for c in text.chars() {
        if c == '_' {
            subscript = true;
            continue;
        }
        let (scale, drop) = if subscript {
            (0.7, 0.35 * height)
        } else {
            (1.0, 0.0)
        };
        if let Some(strokes) = glyph(c) {
            for stroke in strokes {
                for w in stroke.windows(2) {
                    let at = |(x, y): (f32, f32)| {
                        pen + Vec2::new(x * unit * scale, -(y * unit * scale) + drop)
                    };
                    segments.push((at(w[0]), at(w[1])));
                }
            }
        }
        pen.x += 5.5 * unit * scale;
        subscript = false;
    }
    segments
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_lay_out_left_to_right() {
        let a = layout("A", 12.0, Vec2::ZERO);
        assert_eq!(a.len(), 3);
        let an = layout("A_n", 12.0, Vec2::ZERO);
        assert!(an.len() > a.len());
        let max_x = an
            .iter()
            .flat_map(|(p, q)| [p.x, q.x])
            .fold(0.0_f32, f32::max);
        assert!(max_x > 8.0 && max_x < 20.0, "{max_x}");
        assert!(layout("?", 12.0, Vec2::ZERO).is_empty());
    }
}
