//! Scenes: what is in the world and how rays find it (chapter 1).
//!
//! A scene is read from a TOML file ([`description`]), checked and built
//! ([`build`]) into flat arrays of primitives, one per shape kind. Scenes in
//! this course hold tens of objects, for which a tight loop over each array,
//! without dynamic dispatch, beats an acceleration structure; a scene with
//! hundreds of shapes or more walks a bounding volume hierarchy instead
//! ([`accelerated`], the "Acceleration" appendix).

mod accelerated;
pub mod build;
mod checks;
pub mod description;
mod error;
mod features;
mod habits;
mod layout;
mod locate;
mod messages;
pub mod motion;
#[cfg(test)]
mod short_path_tests;
#[cfg(test)]
mod tests;
mod values;

pub use crate::printable::MAX_ECHOED_CHARS;
pub use accelerated::Acceleration;
pub use error::SceneError;
pub use features::SceneFeature;
pub use motion::{AnyShape, Moving, Shutter};

use crate::camera::Camera;
use crate::input_file::PIPE_WRITER_WAIT;
use crate::light::{PointLight, RectangleLight};
use crate::material::{Material, MaterialId};
use crate::math::{Vec2, Vec3A};
use crate::ray::Ray;
use crate::render::RenderSettings;
use crate::sampling::SamplerKind;
use crate::shapes::{
    Plane, RayHit, Rectangle, Shape, ShearedRay, Sphere, SurfaceGeometry, Triangle,
};
use crate::texture::Texture;
use std::path::{Path, PathBuf};

/// The largest scene file read, in bytes.
pub const MAX_SCENE_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// A shape with its material.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive<S> {
    /// The geometry.
    pub shape: S,
    /// What it is made of.
    pub material: MaterialId,
}

/// Where the camera is and where it looks; the image size, known only once
/// the command line is read, completes it into a [`Camera`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraPose {
    /// Centre of projection.
    pub eye: Vec3A,
    /// Point at the image centre.
    pub look_at: Vec3A,
    /// Roughly up.
    pub up: Vec3A,
    /// The interval the shutter is open (chapter 5).
    pub shutter: Shutter,
    /// Vertical field of view in degrees.
    pub fov_degrees: f32,
    /// The lens (chapter 4); none for a pinhole.
    pub lens: Option<crate::camera::Lens>,
}

/// A hit on a scene surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceHit {
    /// Ray parameter of the hit.
    pub t: f32,
    /// Geometry at the hit point.
    pub geometry: SurfaceGeometry,
    /// Texture coordinates, computed only when the material has a texture
    /// (its only user) and zero otherwise.
    pub uv: Vec2,
    /// The surface's material.
    pub material: MaterialId,
    /// Radiance the surface itself emits back along the ray: a rectangle
    /// light's radiance seen from its front (chapter 2), zero otherwise.
    pub emitted: Vec3A,
}

/// Everything a tracer needs to know about the world.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Defaults from the file's `[render]` table.
    pub settings: RenderSettings,
    /// The `[render]` table's `adaptive_spp`, if it names one: a chapter
    /// binary's default ([`crate::render::SamplingDefaults`]) gives way to it.
    pub adaptive_spp: Option<bool>,
    /// The camera's placement.
    pub camera: CameraPose,
    /// Radiance of rays that escape.
    pub background: Vec3A,
    /// Materials, indexed by [`MaterialId`].
    pub materials: Vec<Material>,
    /// Textures, indexed by [`crate::material::TextureId`].
    pub textures: Vec<Texture>,
    /// Spheres.
    pub spheres: Vec<Primitive<Sphere>>,
    /// Infinite planes.
    pub planes: Vec<Primitive<Plane>>,
    /// Rectangles.
    pub rectangles: Vec<Primitive<Rectangle>>,
    /// Triangles.
    pub triangles: Vec<Primitive<Triangle>>,
    /// Shapes with a velocity (chapter 5), of any kind, tested after the
    /// static ones, each in its own frame at the ray's time.
    pub moving: Vec<Primitive<Moving>>,
    /// Point lights.
    pub point_lights: Vec<PointLight>,
    /// Rectangular area lights (chapter 2). Camera and mirror rays see
    /// them; shadow rays pass through them (see [`Scene::occluded`]).
    pub rectangle_lights: Vec<RectangleLight>,
    /// The material of a light's surface: black, so that a ray that hits a
    /// light sees only its emission.
    pub emitter_material: MaterialId,
    /// The image files the textures were read from, so that a render can
    /// refuse to overwrite them.
    pub texture_files: Vec<PathBuf>,
    /// The hierarchy over the bounded shapes, for scenes with many
    /// ([`Scene::set_acceleration`]).
    bvh: Option<accelerated::SceneBvh>,
    /// True if the scene holds spheres and planes alone, no other kind of
    /// shape and no light to hit, and no hierarchy: chapter 1's scenes
    /// ([`Scene::set_acceleration`]). Their rays take loops over those two
    /// kinds only. The loops over the other kinds would cost little while
    /// empty, but their code, and the calls it makes, would be compiled
    /// into every ray's path; leaving it out lets the Whitted recursion
    /// run on the code for the two kinds its scenes use.
    only_spheres_and_planes: bool,
}

/// What a debug build says when a scene's lists changed after
/// [`Scene::set_acceleration`] looked at them.
const KINDS_OUT_OF_DATE: &str = "the scene's shape lists changed since Scene::set_acceleration \
                                 looked at them: call it again after changing them";

/// The closest so far in a scene of spheres and planes alone.
#[derive(Clone, Copy)]
enum SphereOrPlane {
    Sphere(usize),
    Plane(usize),
}

/// Which primitive is closest so far; the surface is computed only for the
/// final winner. The order of the variants is the order in which the loops
/// test the kinds, which settles ties in the hierarchy the same way.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Closest {
    Sphere(usize),
    Plane(usize),
    Rectangle(usize),
    Triangle(usize),
    Moving(usize),
    Light(usize),
}

fn nearest<S: Shape, Tag>(
    primitives: &[Primitive<S>],
    ray: &Ray,
    best: &mut Option<(RayHit, Tag)>,
    t_max: &mut f32,
    tag: fn(usize) -> Tag,
) {
    for (index, primitive) in primitives.iter().enumerate() {
        if let Some(hit) = primitive.shape.intersect(ray, *t_max) {
            *t_max = hit.t;
            *best = Some((hit, tag(index)));
        }
    }
}

fn any_hit<S: Shape>(primitives: &[Primitive<S>], ray: &Ray, t_max: f32) -> bool {
    primitives
        .iter()
        .any(|primitive| primitive.shape.intersect(ray, t_max).is_some())
}

impl Scene {
    /// Reads, checks and builds the scene in the TOML file at `path`; a
    /// scene that names no sampler gets the stratified one (the scene
    /// format's default).
    pub fn load(path: &Path) -> Result<Self, SceneError> {
        Self::load_with_sampler(path, RenderSettings::default().sampler)
    }

    /// [`Scene::load`], where a scene that names no sampler gets
    /// `default_sampler`: a chapter binary's own default
    /// ([`crate::render::SamplingDefaults`]), so that its checks (a perfect
    /// square spp for a stratified sampler) point into the file.
    pub fn load_with_sampler(
        path: &Path,
        default_sampler: SamplerKind,
    ) -> Result<Self, SceneError> {
        Self::parse_with_sampler(&Self::read_source(path)?, path, default_sampler)
    }

    /// The text of the scene file at `path`, read with every check of
    /// [`Scene::load`] (its size, UTF-8, a pipe nothing writes to), for a
    /// caller that keeps the text to place later messages in it.
    pub fn read_source(path: &Path) -> Result<String, SceneError> {
        let file = crate::input_file::open_for_reading(path).map_err(|e| unreadable(path, &e))?;
        let pipe = crate::input_file::is_pipe(&file);
        if pipe {
            // A writer may start a moment after the render (`input_file`).
            crate::input_file::wait_for_a_writer(&file, PIPE_WRITER_WAIT)
                .map_err(|e| unreadable(path, &e))?;
        }
        let source = read_bounded(file, MAX_SCENE_FILE_BYTES, path)?;
        if source.is_empty() && pipe {
            // A named pipe that nothing opened for writing in time reads as
            // empty; "missing field `camera`" would not say why.
            return Err(SceneError::whole_file(
                path,
                format!(
                    "cannot read the scene file: it is a pipe, and nothing wrote to it within \
                     {} s (start the program writing to it before, or with, the render)",
                    PIPE_WRITER_WAIT.as_secs()
                ),
            ));
        }
        Ok(source)
    }

    /// Parses and builds a scene from TOML text; `path` names it in errors
    /// and anchors relative texture paths.
    pub fn parse(source: &str, path: &Path) -> Result<Self, SceneError> {
        Self::parse_with_sampler(source, path, RenderSettings::default().sampler)
    }

    /// [`Scene::parse`] with the sampler of a scene that names none.
    pub fn parse_with_sampler(
        source: &str,
        path: &Path,
        default_sampler: SamplerKind,
    ) -> Result<Self, SceneError> {
        // A byte-order mark is not TOML; dropped, it no longer shifts the
        // columns of line 1 by one.
        let source = source.strip_prefix('\u{feff}').unwrap_or(source);
        if let Some((offset, message)) = messages::forbidden_character(source) {
            return Err(SceneError::at(
                path,
                source,
                Some(offset..offset + 1),
                message,
            ));
        }
        let file: description::SceneFile = toml::from_str(source).map_err(|e| {
            // A table written as an array of tables (or the reverse) is
            // named as such; serde's message would be about a field.
            if let Some((span, message)) = layout::misplaced_table(source) {
                return SceneError::at(path, source, Some(span), message);
            }
            let message = messages::rewrite(e.message().trim_end(), source, e.span());
            SceneError::at(path, source, e.span(), message)
        })?;
        // A number written non-zero that TOML read as 0 (`1e-400`).
        if let Some((span, message)) = values::vanishing_number(source) {
            return Err(SceneError::at(path, source, Some(span), message));
        }
        build::build(file, path, source, default_sampler)
    }

    /// The camera for an image of `width × height` pixels.
    pub fn camera(&self, width: u32, height: u32) -> Camera {
        let pose = &self.camera;
        Camera::look_at(
            pose.eye,
            pose.look_at,
            pose.up,
            pose.fov_degrees,
            width,
            height,
        )
    }

    // ANCHOR: scene_intersect
    /// The closest surface along `ray`, if any.
    pub fn intersect(&self, ray: &Ray) -> Option<SurfaceHit> {
        debug_assert!(self.kinds_are_up_to_date(), "{KINDS_OUT_OF_DATE}");
        if self.only_spheres_and_planes {
            return self.nearest_sphere_or_plane(ray);
        }
        self.nearest_of_any_kind(ray)
    }

    /// [`Scene::intersect`] in a scene that holds more than spheres and
    /// planes, or a hierarchy.
    fn nearest_of_any_kind(&self, ray: &Ray) -> Option<SurfaceHit> {
        let mut best = None;
        let mut t_max = f32::INFINITY;
        if let Some(bvh) = &self.bvh {
            self.nearest_accelerated(bvh, ray, &mut best, &mut t_max);
        } else {
            nearest(&self.spheres, ray, &mut best, &mut t_max, Closest::Sphere);
            nearest(&self.planes, ray, &mut best, &mut t_max, Closest::Plane);
            nearest(
                &self.rectangles,
                ray,
                &mut best,
                &mut t_max,
                Closest::Rectangle,
            );
            if !self.triangles.is_empty() {
                let sheared = ShearedRay::new(ray);
                for (index, primitive) in self.triangles.iter().enumerate() {
                    if let Some(hit) = primitive.shape.intersect_sheared(&sheared, t_max) {
                        t_max = hit.t;
                        best = Some((hit, Closest::Triangle(index)));
                    }
                }
            }
        }
        // Chapter 5: the moving shapes, if any, each at the ray's time.
        for (index, primitive) in self.moving.iter().enumerate() {
            if let Some(hit) = primitive.shape.intersect(ray, t_max) {
                t_max = hit.t;
                best = Some((hit, Closest::Moving(index)));
            }
        }
        // Lights take part only if the scene has some (a zero-size light
        // has no area and is never hit).
        for (index, light) in self.rectangle_lights.iter().enumerate() {
            if let Some(hit) = light.rectangle.intersect(ray, t_max) {
                t_max = hit.t;
                best = Some((hit, Closest::Light(index)));
            }
        }
        let (hit, closest) = best?;
        match closest {
            Closest::Light(i) => {
                let light = &self.rectangle_lights[i];
                return Some(SurfaceHit {
                    t: hit.t,
                    geometry: light.rectangle.surface(ray, hit),
                    uv: Vec2::ZERO,
                    material: self.emitter_material,
                    emitted: light.emitted_towards(-ray.direction),
                });
            }
            Closest::Sphere(i) => self.surface_hit(&self.spheres[i], ray, hit),
            Closest::Plane(i) => self.surface_hit(&self.planes[i], ray, hit),
            Closest::Rectangle(i) => self.surface_hit(&self.rectangles[i], ray, hit),
            Closest::Triangle(i) => self.surface_hit(&self.triangles[i], ray, hit),
            Closest::Moving(i) => {
                let primitive = &self.moving[i];
                let textured = self.material(primitive.material).albedo_texture.is_some();
                let (geometry, uv) = primitive.shape.surface(ray, hit, textured);
                SurfaceHit {
                    t: hit.t,
                    geometry,
                    uv,
                    material: primitive.material,
                    emitted: Vec3A::ZERO,
                }
            }
        }
        .into()
    }

    /// [`Scene::intersect`] in a scene of spheres and planes alone: the same
    /// loops over them, in the same order, and nothing else, down to the
    /// tag of the closest, which can name only those two kinds.
    fn nearest_sphere_or_plane(&self, ray: &Ray) -> Option<SurfaceHit> {
        let mut best = None;
        let mut t_max = f32::INFINITY;
        nearest(
            &self.spheres,
            ray,
            &mut best,
            &mut t_max,
            SphereOrPlane::Sphere,
        );
        nearest(
            &self.planes,
            ray,
            &mut best,
            &mut t_max,
            SphereOrPlane::Plane,
        );
        let (hit, closest) = best?;
        Some(match closest {
            SphereOrPlane::Sphere(i) => self.surface_hit(&self.spheres[i], ray, hit),
            SphereOrPlane::Plane(i) => self.surface_hit(&self.planes[i], ray, hit),
        })
    }

    fn surface_hit<S: Shape>(
        &self,
        primitive: &Primitive<S>,
        ray: &Ray,
        hit: RayHit,
    ) -> SurfaceHit {
        let geometry = primitive.shape.surface(ray, hit);
        let textured = self.material(primitive.material).albedo_texture.is_some();
        let uv = if textured {
            primitive.shape.uv(&geometry, hit)
        } else {
            Vec2::ZERO
        };
        SurfaceHit {
            t: hit.t,
            geometry,
            uv,
            material: primitive.material,
            emitted: Vec3A::ZERO,
        }
    }

    /// True if anything blocks `ray` before `t_max`: the shadow-ray query,
    /// which may stop at the first hit found. Rectangle lights are not
    /// occluders: a shadow ray aimed at one light passes through any other,
    /// as if lights were thin emitting films with nothing behind them. (So
    /// a light must not be flush with an occluding surface, or its shadow
    /// rays may end on that surface.)
    pub fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        debug_assert!(self.kinds_are_up_to_date(), "{KINDS_OUT_OF_DATE}");
        if self.only_spheres_and_planes {
            return any_hit(&self.spheres, ray, t_max) || any_hit(&self.planes, ray, t_max);
        }
        self.occluded_by_any_kind(ray, t_max)
    }

    /// [`Scene::occluded`] in a scene that holds more than spheres and
    /// planes, or a hierarchy.
    fn occluded_by_any_kind(&self, ray: &Ray, t_max: f32) -> bool {
        if let Some(bvh) = &self.bvh {
            return self.occluded_accelerated(bvh, ray, t_max);
        }
        any_hit(&self.spheres, ray, t_max)
            || any_hit(&self.planes, ray, t_max)
            || any_hit(&self.rectangles, ray, t_max)
            || (!self.triangles.is_empty() && {
                let sheared = ShearedRay::new(ray);
                self.triangles
                    .iter()
                    .any(|p| p.shape.intersect_sheared(&sheared, t_max).is_some())
            })
            || self
                .moving
                .iter()
                .any(|p| p.shape.intersect(ray, t_max).is_some())
    }
    // ANCHOR_END: scene_intersect

    /// The material of a hit.
    pub fn material(&self, id: MaterialId) -> &Material {
        &self.materials[id.0 as usize]
    }
}

/// The scene file at `path` could not be opened or read.
fn unreadable(path: &Path, error: &std::io::Error) -> SceneError {
    // `-` means standard input to many programs; here it is a file name.
    if path == Path::new("-") && error.kind() == std::io::ErrorKind::NotFound {
        return SceneError::whole_file(
            path,
            "cannot read the scene file: there is no file named `-` (to read the scene from \
             standard input, name /dev/stdin)"
                .to_string(),
        );
    }
    SceneError::whole_file(
        path,
        format!(
            "cannot read the scene file: {}",
            crate::os_errors::problem(error)
        ),
    )
}

/// Reads all of `reader` as UTF-8 text, refusing more than `limit` bytes;
/// `path` names it in errors. The limit bounds the read itself:
/// `metadata()` reports 0 bytes for a pipe, `/dev/stdin` or `/dev/zero`, so
/// checking the size first would let such a read grow until memory runs
/// out.
pub fn read_bounded(
    reader: impl std::io::Read,
    limit: u64,
    path: &Path,
) -> Result<String, SceneError> {
    use std::io::Read;
    let mut bytes = Vec::new();
    reader
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| unreadable(path, &e))?;
    if bytes.len() as u64 > limit {
        return Err(SceneError::whole_file(
            path,
            format!(
                "the file is larger than {limit} bytes: scene files are limited to {limit} bytes"
            ),
        ));
    }
    String::from_utf8(bytes).map_err(|e| SceneError::not_utf8(path, e.as_bytes(), e.utf8_error()))
}
