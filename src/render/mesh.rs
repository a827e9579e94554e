//! Triangle meshes: the aircraft model from `assets/models/monoplane.obj`, a UV sphere, a
//! two-sided square. Flat shading: each triangle carries its own normal.

use glam::Vec3;

/// Position and normal, as the mesh shader reads them.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
}

/// The aircraft model (authored for this project; see the file's header).
pub const MONOPLANE_OBJ: &str = include_str!("../../assets/models/monoplane.obj");

/// A list of triangles with flat normals.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vertex>,
}

/// Why an OBJ file gives no mesh.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ObjError {
    #[error("line {line}: {problem}")]
    Line { line: usize, problem: String },
    #[error("no faces")]
    NoFaces,
}

impl Mesh {
    fn push_triangle(&mut self, a: Vec3, b: Vec3, c: Vec3) {
        let normal = (b - a).cross(c - a).normalize_or_zero();
        for p in [a, b, c] {
            self.vertices.push(Vertex {
                position: p.to_array(),
                normal: normal.to_array(),
            });
        }
    }

    /// The `v` and `f` records of a Wavefront OBJ file (polygons fanned into triangles; texture
    /// and normal indices ignored).
    pub fn from_obj(text: &str) -> Result<Self, ObjError> {
        let at = |number: usize, problem: String| ObjError::Line {
            line: number + 1,
            problem,
        };
        let mut positions = Vec::new();
        let mut mesh = Mesh::default();
        for (number, line) in text.lines().enumerate() {
            let mut words = line.split_whitespace();
            match words.next() {
                Some("v") => {
                    let xyz: Vec<f32> = words
                        .take(3)
                        .map(str::parse)
                        .collect::<Result<_, _>>()
                        .map_err(|e: std::num::ParseFloatError| at(number, e.to_string()))?;
                    if xyz.len() != 3 {
                        return Err(at(number, "a vertex needs three coordinates".into()));
                    }
                    positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
                }
                Some("f") => {
                    let corners: Vec<Vec3> = words
                        .map(|w| {
                            let index: usize =
                                w.split('/').next().unwrap_or("").parse().map_err(
                                    |e: std::num::ParseIntError| at(number, e.to_string()),
                                )?;
                            positions
                                .get(index.wrapping_sub(1))
                                .copied()
                                .ok_or_else(|| at(number, format!("vertex {index} does not exist")))
                        })
                        .collect::<Result<_, _>>()?;
                    for k in 1..corners.len().saturating_sub(1) {
                        mesh.push_triangle(corners[0], corners[k], corners[k + 1]);
                    }
                }
                _ => {}
            }
        }
        if mesh.vertices.is_empty() {
            return Err(ObjError::NoFaces);
        }
        Ok(mesh)
    }

    /// The unit sphere with outward, counter-clockwise faces: `rings` latitude bands of
    /// `segments` quads.
    pub fn uv_sphere(rings: usize, segments: usize) -> Self {
        let point = |i: usize, j: usize| {
            let theta = std::f32::consts::PI * i as f32 / rings as f32;
            let phi = std::f32::consts::TAU * j as f32 / segments as f32;
            Vec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            )
        };
        let mut mesh = Mesh::default();
        for i in 0..rings {
            for j in 0..segments {
                let (a, b, c, d) = (
                    point(i, j),
                    point(i + 1, j),
                    point(i + 1, j + 1),
                    point(i, j + 1),
                );
                for (p, q, r) in [(a, b, c), (a, c, d)] {
                    // Outward and smooth: the normal of a point of the unit sphere is the point.
                    let outward = (q - p).cross(r - p).dot(p + q + r) > 0.0;
                    let (q, r) = if outward { (q, r) } else { (r, q) };
                    for v in [p, q, r] {
                        mesh.vertices.push(Vertex {
                            position: v.to_array(),
                            normal: v.to_array(),
                        });
                    }
                }
            }
        }
        mesh
    }

    /// The square [−1, 1]² at z = 0, both faces.
    pub fn square() -> Self {
        let corners = [
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(-1.0, 1.0, 0.0),
        ];
        let mut mesh = Mesh::default();
        for (a, b, c) in [(0, 1, 2), (0, 2, 3)] {
            mesh.push_triangle(corners[a], corners[b], corners[c]);
            mesh.push_triangle(corners[a], corners[c], corners[b]);
        }
        mesh
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_aircraft_model_loads() {
        let mesh = Mesh::from_obj(MONOPLANE_OBJ).unwrap();
        assert!(mesh.vertices.len() > 600);
        let span = mesh
            .vertices
            .iter()
            .map(|v| v.position[1])
            .fold(0.0_f32, |m, y| m.max(y.abs()));
        assert!((span - 4.0).abs() < 0.05, "half span {span} m");
        assert!(Mesh::from_obj("v 0 0\nf 1 2 3").is_err());
        assert!(Mesh::from_obj("v 0 0 0\nf 1 2 7").is_err());
    }

    #[test]
    fn sphere_faces_point_outward() {
        let s = Mesh::uv_sphere(16, 32);
        for t in s.vertices.chunks(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|v| Vec3::from_array(v.position));
            let n = (b - a).cross(c - a);
            assert!(n.dot(a + b + c) >= -1e-6);
        }
    }
}
