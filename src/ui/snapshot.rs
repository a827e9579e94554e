//! "Save picture" and the JS API's `snapshot()`: the views as the screen shows them (with
//! their labels and overlays), as one PNG. egui's screenshot of the next painted frame
//! (`Context::request_screenshot`, natively and in the browser on both GPU paths) is cut to the
//! rectangle the views take.

use eframe::egui;

/// Why there is no picture of the views.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PictureError {
    #[error("no view is shown now")]
    NoView,
    #[error("the views lie outside the {width}×{height} frame; nothing to save")]
    OutsideFrame { width: usize, height: usize },
    #[error("cannot encode the picture: {0}")]
    Encode(String),
}

/// A picture as it arrives from egui's callback: the PNG, or why there is none.
pub type PictureSlot = std::sync::Arc<std::sync::Mutex<Option<Result<Vec<u8>, PictureError>>>>;

/// The PNG of `screen` (a whole frame, physical pixels) cut to `views` (points, at
/// `pixels_per_point`).
pub fn views_png(
    screen: &egui::ColorImage,
    views: egui::Rect,
    pixels_per_point: f32,
) -> Result<Vec<u8>, PictureError> {
    let [width, height] = screen.size;
    let px = |v: f32, limit: usize| ((v * pixels_per_point).round().max(0.0) as usize).min(limit);
    let (x0, x1) = (px(views.min.x, width), px(views.max.x, width));
    let (y0, y1) = (px(views.min.y, height), px(views.max.y, height));
    if x1 <= x0 || y1 <= y0 {
        return Err(PictureError::OutsideFrame { width, height });
    }
    let mut picture = image::RgbaImage::new((x1 - x0) as u32, (y1 - y0) as u32);
    for y in y0..y1 {
        for x in x0..x1 {
            let c = screen.pixels[y * width + x];
            // The screen is opaque: its alpha is the surface's, not the picture's.
            picture.put_pixel(
                (x - x0) as u32,
                (y - y0) as u32,
                image::Rgba([c.r(), c.g(), c.b(), 255]),
            );
        }
    }
    let mut png = Vec::new();
    picture
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| PictureError::Encode(e.to_string()))?;
    Ok(png)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_picture_is_the_views_rectangle_at_the_screens_pixels() {
        // A 4×2-point screen at 2 pixels a point, the right half blue; the views are there.
        let mut screen = egui::ColorImage::filled([8, 4], egui::Color32::RED);
        for y in 0..4 {
            for x in 4..8 {
                screen.pixels[y * 8 + x] = egui::Color32::BLUE;
            }
        }
        let views = egui::Rect::from_min_max(egui::pos2(2.0, 0.0), egui::pos2(4.0, 2.0));
        let png = views_png(&screen, views, 2.0).unwrap();
        let picture = image::load_from_memory(&png).unwrap().to_rgba8();
        assert_eq!(picture.dimensions(), (4, 4));
        assert!(picture.pixels().all(|p| p.0 == [0, 0, 255, 255]));
        let outside = egui::Rect::from_min_max(egui::pos2(9.0, 0.0), egui::pos2(12.0, 2.0));
        assert!(
            views_png(&screen, outside, 2.0)
                .unwrap_err()
                .to_string()
                .contains("outside the 8×4 frame")
        );
    }
}
