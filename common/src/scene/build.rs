//! Checking a scene description and building the [`Scene`] (chapter 1).
//!
//! Every value is checked before anything is built: numbers must be finite,
//! sizes positive, vectors non-zero, names must refer to something, and
//! texture files must load. Errors carry the span of the field they are
//! about (found by `locate.rs`), or else of its table, which [`SceneError`]
//! turns into a line and column.

use super::checks::*;
use super::description::*;
use super::locate;
use super::messages::number;
use super::motion::{AnyShape, Shutter, place};
use super::{CameraPose, Primitive, Scene, SceneError};
use crate::camera::{Lens, ScreenLens, ThinLens};
use crate::light::{PointLight, RectangleLight};
use crate::material::{FresnelModel, Material, MaterialId, TextureId};
use crate::math::Vec3A;
use crate::printable::shortened;
use crate::render::{GlossSettings, MotionSettings, RenderSettings, SoftShadowSettings};
use crate::sampling::{SamplerKind, SamplerOverrides};
use crate::shapes::{Plane, Rectangle, Sphere, Triangle};
use crate::texture::{Checker, ImageTexture, Texture, TextureCache};
use std::collections::HashMap;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// The largest Phong exponent accepted; beyond it the lobe is a mirror.
pub const MAX_PHONG_EXPONENT: f32 = 1e7;

struct Builder<'a> {
    path: &'a Path,
    source: &'a str,
}

impl Builder<'_> {
    fn error(&self, span: Range<usize>, message: String) -> SceneError {
        SceneError::at(self.path, self.source, Some(span), message)
    }

    /// Runs `check` on a spanned table, placing any error at the field the
    /// message names, or else at the table.
    fn table<D, T>(
        &self,
        what: &str,
        table: &Spanned<D>,
        check: impl FnOnce(&D) -> Check<T>,
    ) -> Result<T, SceneError> {
        check(table.get_ref()).map_err(|message| {
            let span = locate::field_in_message(&message)
                .and_then(|field| locate::field_span(self.source, table.span(), field))
                .unwrap_or(table.span());
            self.error(span, format!("{what}: {message}"))
        })
    }
}

/// A roughness exponent (chapter 3): absent or `inf` for the perfect ray,
/// else a number in `[0, MAX_PHONG_EXPONENT]`.
fn roughness_exponent(name: &str, value: Option<f32>) -> Check<f32> {
    match value {
        None => Ok(f32::INFINITY),
        Some(value) if value == f32::INFINITY || (0.0..=MAX_PHONG_EXPONENT).contains(&value) => {
            Ok(value)
        }
        Some(value) => Err(format!(
            "`{name}` must lie in [0, {MAX_PHONG_EXPONENT:e}] or be inf (a perfect ray), got {}",
            number(value)
        )),
    }
}

fn camera(description: &CameraDescription) -> Check<CameraPose> {
    let eye = point("eye", description.eye)?;
    let look_at = point("look_at", description.look_at)?;
    let up = direction("up", description.up)?;
    let fov = positive("fov", description.fov)?;
    if fov >= 180.0 {
        return Err(format!(
            "`fov` is the vertical field of view in degrees and must be below 180, got {}",
            number(fov)
        ));
    }
    if fov < MIN_FOV_DEGREES {
        return Err(format!(
            "`fov` must be at least {MIN_FOV_DEGREES} degrees, got {fov:e}: narrower views \
             lose the pixels' directions to f32 rounding"
        ));
    }
    // Both checks are on the 32-bit floats the numbers were read into:
    // points written apart may round to one float, or to two whose
    // difference f32 cannot normalise.
    let forward = look_at - eye;
    if forward == Vec3A::ZERO {
        return Err(format!(
            "`eye` and `look_at` must differ, but as 32-bit floats, which scene numbers are, \
             both are {:?} (numbers closer than about one part in 10⁷ round to the same \
             float): move `look_at` further from `eye`",
            eye.to_array()
        ));
    }
    if !forward.length_squared().is_normal() {
        // The view direction would normalise to NaN and so would every ray.
        return Err(format!(
            "`eye` and `look_at` are too close: as 32-bit floats they are {:e} m apart, too \
             little for f32 to compute the direction between them: move `look_at` further \
             from `eye`",
            forward.abs().max_element()
        ));
    }
    if forward.normalize().cross(up.normalize()).length() < 1e-6 {
        return Err("`up` must not be parallel to the view direction".into());
    }
    Ok(CameraPose {
        eye,
        look_at,
        up,
        shutter: shutter(description.shutter)?,
        fov_degrees: fov,
        lens: lens(description, forward.length())?,
    })
}

// ANCHOR: build_motion
/// The largest magnitude of a shutter instant accepted: far from zero an
/// `f32` instant is too coarse to tell a shutter's instants apart.
pub const MAX_SHUTTER_TIME: f32 = 1e6;

/// Chapter 5's shutter: finite instants, `open <= close` (equal for an
/// instant), default `[0, 1]`.
fn shutter(interval: Option<Interval>) -> Check<Shutter> {
    let Some(Interval([open, close])) = interval else {
        return Ok(Shutter::default());
    };
    for value in [open, close] {
        if !value.is_finite() || value.abs() > MAX_SHUTTER_TIME {
            return Err(format!(
                "`shutter` = [open, close] takes finite instants within \
                 ±{MAX_SHUTTER_TIME:e}, got [{open}, {close}]"
            ));
        }
    }
    if close < open {
        return Err(format!(
            "`shutter` = [open, close] must not close before it opens, got [{open}, {close}]"
        ));
    }
    Ok(Shutter { open, close })
}

/// Chapter 5's velocity of a shape (zero if absent): finite, and moving
/// the shape no further than [`MAX_COORDINATE`] at any instant of the
/// shutter.
fn velocity(value: Option<Vector>, shutter: &Shutter) -> Check<Vec3A> {
    let Some(value) = value else {
        return Ok(Vec3A::ZERO);
    };
    let velocity = point("velocity", value)?;
    let longest = shutter.open.abs().max(shutter.close.abs());
    let reach = velocity.abs().max_element() * longest;
    if reach > MAX_COORDINATE {
        return Err(format!(
            "`velocity` moves the shape {reach:e} m during the shutter [{}, {}], beyond \
             {MAX_COORDINATE:e} m, the largest coordinate accepted",
            shutter.open, shutter.close
        ));
    }
    Ok(velocity)
}
// ANCHOR_END: build_motion

/// The largest screen-space lens accepted, in pixels (chapter 4).
const MAX_SCREEN_LENS_PIXELS: f32 = 1e6;

/// The lens of `[camera]` (chapter 4), if it has one; `look_at_distance`
/// is the default focus distance.
fn lens(description: &CameraDescription, look_at_distance: f32) -> Check<Option<Lens>> {
    let thin = description.aperture_radius.is_some()
        || description.focus_distance.is_some()
        || description.aperture.is_some();
    match (&description.screen_lens, thin) {
        (Some(_), true) => Err(
            "a camera has one lens: set `screen_lens` (the 2005 project's) \
             or the thin lens's `aperture_radius`, `focus_distance` and `aperture`, not both"
                .into(),
        ),
        (Some(screen), false) => {
            let size = finite("screen_lens.size", screen.size)?;
            if !(0.0..=MAX_SCREEN_LENS_PIXELS).contains(&size) {
                return Err(format!(
                    "`screen_lens.size` is the lens's side in pixels and must lie in \
                     [0, {MAX_SCREEN_LENS_PIXELS:e}], got {}",
                    number(size)
                ));
            }
            Ok(Some(Lens::Screen(ScreenLens {
                size_pixels: size,
                focal_distance: length("screen_lens.focal_distance", screen.focal_distance)?,
            })))
        }
        (None, false) => Ok(None),
        (None, true) => {
            let aperture_radius = match description.aperture_radius {
                // (The pattern matches -0 too.)
                None | Some(0.0) => 0.0,
                Some(radius) if radius < 0.0 => {
                    return Err(format!(
                        "`aperture_radius` must be positive, or 0 for a pinhole, got {}",
                        number(radius)
                    ));
                }
                Some(radius) => length("aperture_radius", radius)?,
            };
            let focus_distance = match description.focus_distance {
                None => look_at_distance,
                Some(distance) => length("focus_distance", distance)?,
            };
            Ok(Some(Lens::Thin(ThinLens {
                aperture: description.aperture.unwrap_or_default(),
                aperture_radius,
                focus_distance,
            })))
        }
    }
}

/// The `[render]` table's settings, each field `defaults`' where the table
/// leaves it out.
fn render_settings(
    description: &RenderDescription,
    defaults: &RenderSettings,
) -> Check<RenderSettings> {
    let settings = RenderSettings {
        width: description.width.unwrap_or(defaults.width),
        height: description.height.unwrap_or(defaults.height),
        spp: description.spp.unwrap_or(defaults.spp),
        sampler: description.sampler.unwrap_or(defaults.sampler),
        max_depth: description.max_depth.unwrap_or(defaults.max_depth),
        seed: description.seed.unwrap_or(defaults.seed),
        soft_shadows: SoftShadowSettings {
            light_sampling: description.light_sampling,
            shadow_rays: description.shadow_rays,
            shadow_jitter: description.shadow_jitter,
        },
        gloss: GlossSettings {
            estimator: description.gloss_estimator,
            rays: description.gloss_rays,
        },
        motion: MotionSettings {
            time_samples: description.time_samples,
            time_scheme: description.time_scheme,
        },
        adaptive_spp: description.adaptive_spp.unwrap_or(defaults.adaptive_spp),
        sampler_overrides: SamplerOverrides {
            lens: description.lens_sampler,
            ..defaults.sampler_overrides
        },
        lens_samples: description.lens_samples,
    };
    settings.check()?;
    settings.motion.check(settings.spp)?;
    Ok(settings)
}

fn texture(
    description: &TextureDescription,
    scene_dir: &Path,
    cache: &mut TextureCache,
) -> Check<Texture> {
    Ok(match description {
        TextureDescription::Checker {
            even,
            odd,
            frequency: f,
        } => Texture::Checker(Checker {
            // Textures give albedo, so their colours are reflectances.
            even: reflectance("even", Some(*even))?,
            odd: reflectance("odd", Some(*odd))?,
            frequency: frequency(*f)?,
        }),
        TextureDescription::Image { path, frequency: f } => {
            let frequency = frequency(*f)?;
            if path.trim().is_empty() {
                return Err("`path` is empty; name a PNG file, relative to the scene file".into());
            }
            // TOML can write one (`"\u0000"`), no file name can hold one, and
            // the operating system's refusal would not say where it is.
            if path.contains('\0') {
                return Err(
                    "`path` holds a NUL character (\\u0000), which no file name can hold".into(),
                );
            }
            // Named first, `path` is what the message points at (its line
            // and column), not the table's header.
            let texels = cache
                .load(&scene_dir.join(path))
                .map_err(|e| format!("`path`: {e}"))?;
            Texture::Image(ImageTexture::new(texels, frequency))
        }
    })
}

fn material(
    description: &MaterialDescription,
    textures: &HashMap<&str, TextureId>,
) -> Check<Material> {
    let defaults = Material::default();
    let fresnel = if description.fresnel.unwrap_or(false) {
        if description.mirror.is_some() {
            return Err("`mirror` cannot be set with `fresnel = true`: the Fresnel term sets the mirror weight".into());
        }
        FresnelModel::Dielectric
    } else {
        FresnelModel::Constant
    };
    let exponent = finite(
        "exponent",
        description.exponent.unwrap_or(defaults.exponent),
    )?;
    if !(0.0..=MAX_PHONG_EXPONENT).contains(&exponent) {
        return Err(format!(
            "`exponent` must lie in [0, {MAX_PHONG_EXPONENT:e}], got {}",
            number(exponent)
        ));
    }
    Ok(Material {
        albedo: reflectance("albedo", description.albedo)?,
        albedo_texture: match &description.albedo_texture {
            Some(name) => Some(lookup("texture", textures, name)?),
            None => None,
        },
        specular: reflectance("specular", description.specular)?,
        exponent,
        mirror: reflectance("mirror", description.mirror)?,
        transmission: reflectance("transmission", description.transmission)?,
        mirror_exponent: roughness_exponent("mirror_exponent", description.mirror_exponent)?,
        transmission_exponent: roughness_exponent(
            "transmission_exponent",
            description.transmission_exponent,
        )?,
        ior: ior(description.ior.unwrap_or(defaults.ior))?,
        fresnel,
        ambient: color("ambient", description.ambient)?,
    })
}

// ANCHOR: build_rectangle_light
/// A rectangle light: perpendicular non-zero edges and exactly one of
/// `radiance` and `intensity`, or a zero-size light (both edges zero) with
/// `intensity` and `normal`.
fn rectangle_light(description: &RectangleLightDescription) -> Check<RectangleLight> {
    let corner = point("corner", description.corner)?;
    let edge_u = point("edge_u", description.edge_u)?;
    let edge_v = point("edge_v", description.edge_v)?;
    let given = |name, value| color(name, Some(value));
    match (description.radiance, description.intensity) {
        (Some(_), Some(_)) => return Err("give `radiance` or `intensity`, not both".into()),
        (None, None) => {
            return Err(
                "give its `radiance` (W/(m² sr)) or its `intensity` along the normal (W/sr)".into(),
            );
        }
        _ => {}
    }
    if edge_u == Vec3A::ZERO && edge_v == Vec3A::ZERO {
        // The zero-size limit at constant normal intensity (see RectangleLight).
        let Some(normal) = description.normal else {
            return Err(
                "a zero-size light (both edges zero) needs a `normal` for its emitting side".into(),
            );
        };
        let Some(intensity) = description.intensity else {
            return Err("a zero-size light emits no `radiance`; give its `intensity` (W/sr) along the normal".into());
        };
        let normal = direction("normal", normal)?.normalize();
        let rectangle = Rectangle {
            corner,
            edge_u,
            edge_v,
            normal,
        };
        return Ok(RectangleLight::new(
            rectangle,
            Vec3A::ZERO,
            light_strength("intensity", intensity, std::f32::consts::PI)?,
            0.0,
        ));
    }
    if description.normal.is_some() {
        return Err("`normal` is only for a zero-size light; otherwise `edge_u × edge_v` sets the emitting side".into());
    }
    let (edge_u, edge_v, normal, area) = rectangle_edges(description.edge_u, description.edge_v)
        .map_err(|message| {
            if message.contains("area") {
                format!("{message}, or zero-size")
            } else {
                message
            }
        })?;
    let rectangle = Rectangle {
        corner,
        edge_u,
        edge_v,
        normal,
    };
    let (radiance, normal_intensity) = match (description.radiance, description.intensity) {
        (Some(radiance), _) => {
            let radiance = given("radiance", radiance)?;
            (radiance, radiance * area)
        }
        (_, Some(intensity)) => {
            let intensity = given("intensity", intensity)?;
            (intensity / area, intensity)
        }
        (None, None) => unreachable!("checked above"),
    };
    // Its power is π L A = π I.
    if !(radiance.is_finite() && (normal_intensity * std::f32::consts::PI).is_finite()) {
        return Err("its radiance times its area overflows f32".into());
    }
    Ok(RectangleLight::new(
        rectangle,
        radiance,
        normal_intensity,
        area,
    ))
}
// ANCHOR_END: build_rectangle_light

/// Builds the scene from a parsed file; `path` and `source` locate errors.
pub fn build(
    file: SceneFile,
    path: &Path,
    source: &str,
    default_sampler: SamplerKind,
) -> Result<Scene, SceneError> {
    let builder = Builder { path, source };
    let scene_dir = path.parent().unwrap_or(Path::new("."));

    let background = match &file.background {
        Some(spanned) => color("background", Some(*spanned.get_ref()))
            .map_err(|message| builder.error(spanned.span(), message))?,
        None => Vec3A::ZERO,
    };
    let defaults = RenderSettings {
        sampler: default_sampler,
        ..RenderSettings::default()
    };
    let settings = match &file.render {
        Some(render) => builder.table("[render]", render, |render| {
            render_settings(render, &defaults)
        })?,
        None => defaults,
    };
    let camera = builder.table("[camera]", &file.camera, camera)?;

    let mut texture_ids = HashMap::new();
    let mut textures = Vec::new();
    // Several textures naming one file share one decoded copy of it.
    let mut cache = TextureCache::default();
    for (name, description) in &file.textures {
        let what = format!("[textures.{}]", shortened(name));
        let built = builder.table(&what, description, |d| texture(d, scene_dir, &mut cache))?;
        texture_ids.insert(name.as_str(), TextureId(textures.len() as u32));
        textures.push(built);
    }

    let mut material_ids = HashMap::new();
    let mut materials = Vec::new();
    for (name, description) in &file.materials {
        let what = format!("[materials.{}]", shortened(name));
        let built = builder.table(&what, description, |d| material(d, &texture_ids))?;
        material_ids.insert(name.as_str(), MaterialId(materials.len() as u32));
        materials.push(built);
    }
    let material = |name: &str| lookup("material", &material_ids, name);

    // Shapes with a velocity go to `moving` (chapter 5), the rest to
    // their kind's array.
    let shutter = camera.shutter;
    let mut moving = Vec::new();
    let mut spheres = Vec::new();
    for table in &file.spheres {
        let (primitive, velocity) = builder.table("[[spheres]]", table, |d| {
            let sphere = Sphere::new(point("center", d.center)?, length("radius", d.radius)?);
            let primitive = Primitive {
                shape: sphere,
                material: material(&d.material)?,
            };
            Ok((primitive, velocity(d.velocity, &shutter)?))
        })?;
        place(
            primitive,
            velocity,
            &mut spheres,
            &mut moving,
            AnyShape::Sphere,
        );
    }
    let mut planes = Vec::new();
    for table in &file.planes {
        let (primitive, velocity) = builder.table("[[planes]]", table, |d| {
            let plane = Plane::new(
                point("point", d.point)?,
                direction("normal", d.normal)?.normalize(),
            );
            let primitive = Primitive {
                shape: plane,
                material: material(&d.material)?,
            };
            Ok((primitive, velocity(d.velocity, &shutter)?))
        })?;
        place(
            primitive,
            velocity,
            &mut planes,
            &mut moving,
            AnyShape::Plane,
        );
    }
    let mut rectangles = Vec::new();
    for table in &file.rectangles {
        let (primitive, velocity) = builder.table("[[rectangles]]", table, |d| {
            let (edge_u, edge_v, _, _) = rectangle_edges(d.edge_u, d.edge_v)?;
            let rectangle = Rectangle::new(point("corner", d.corner)?, edge_u, edge_v);
            let primitive = Primitive {
                shape: rectangle,
                material: material(&d.material)?,
            };
            Ok((primitive, velocity(d.velocity, &shutter)?))
        })?;
        place(
            primitive,
            velocity,
            &mut rectangles,
            &mut moving,
            AnyShape::Rectangle,
        );
    }
    let mut triangles = Vec::new();
    for table in &file.triangles {
        let (primitive, velocity) = builder.table("[[triangles]]", table, |d| {
            let [v0, v1, v2] = triangle(d.vertices)?;
            let primitive = Primitive {
                shape: Triangle::new(v0, v1, v2),
                material: material(&d.material)?,
            };
            Ok((primitive, velocity(d.velocity, &shutter)?))
        })?;
        place(
            primitive,
            velocity,
            &mut triangles,
            &mut moving,
            AnyShape::Triangle,
        );
    }
    let mut point_lights = Vec::new();
    for table in &file.point_lights {
        point_lights.push(builder.table("[[point_lights]]", table, |d| {
            Ok(PointLight {
                position: point("position", d.position)?,
                intensity: light_strength("intensity", d.intensity, 4.0 * std::f32::consts::PI)?,
            })
        })?);
    }

    let mut rectangle_lights = Vec::new();
    for table in &file.rectangle_lights {
        rectangle_lights.push(builder.table("[[rectangle_lights]]", table, rectangle_light)?);
    }
    // Lights are black apart from their emission: they reflect nothing.
    let emitter_material = MaterialId(materials.len() as u32);
    materials.push(Material::default());

    let mut scene = Scene {
        settings,
        adaptive_spp: file.render.as_ref().and_then(|r| r.get_ref().adaptive_spp),
        camera,
        background,
        materials,
        textures,
        spheres,
        planes,
        rectangles,
        triangles,
        moving,
        point_lights,
        rectangle_lights,
        emitter_material,
        texture_files: cache.files(),
        // Both chosen from the shape lists by `set_acceleration` below.
        bvh: None,
        only_spheres_and_planes: false,
    };
    scene.set_acceleration(super::Acceleration::Auto);
    Ok(scene)
}
