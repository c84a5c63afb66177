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
use super::messages::shortened;
use super::{CameraPose, Primitive, Scene, SceneError};
use crate::light::{PointLight, RectangleLight};
use crate::material::{FresnelModel, Material, MaterialId, TextureId};
use crate::math::Vec3A;
use crate::render::{GlossSettings, RenderSettings, SoftShadowSettings};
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
            "`{name}` must lie in [0, {MAX_PHONG_EXPONENT:e}] or be inf (a perfect ray), got {value}"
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
            "`fov` is the vertical field of view in degrees and must be below 180, got {fov}"
        ));
    }
    if fov < MIN_FOV_DEGREES {
        return Err(format!(
            "`fov` must be at least {MIN_FOV_DEGREES} degrees, got {fov:e}: narrower views \
             lose the pixels' directions to f32 rounding"
        ));
    }
    let forward = look_at - eye;
    if forward == Vec3A::ZERO {
        return Err("`eye` and `look_at` must differ".into());
    }
    if !forward.length_squared().is_normal() {
        // The view direction would normalise to NaN and so would every ray.
        return Err(format!(
            "`eye` and `look_at` are too close: they are {:e} m apart, too little for f32 \
             to compute the direction between them",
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
        fov_degrees: fov,
    })
}

fn render_settings(description: &RenderDescription) -> Check<RenderSettings> {
    let defaults = RenderSettings::default();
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
        ..defaults
    };
    settings.check()?;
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
            let texels = cache
                .load(&scene_dir.join(path))
                .map_err(|e| e.to_string())?;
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
            "`exponent` must lie in [0, {MAX_PHONG_EXPONENT:e}], got {exponent}"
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
        return Ok(RectangleLight {
            rectangle,
            radiance: Vec3A::ZERO,
            normal_intensity: light_strength("intensity", intensity, std::f32::consts::PI)?,
            area: 0.0,
        });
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
    Ok(RectangleLight {
        rectangle,
        radiance,
        normal_intensity,
        area,
    })
}
// ANCHOR_END: build_rectangle_light

/// Builds the scene from a parsed file; `path` and `source` locate errors.
pub fn build(file: SceneFile, path: &Path, source: &str) -> Result<Scene, SceneError> {
    let builder = Builder { path, source };
    let scene_dir = path.parent().unwrap_or(Path::new("."));

    let background = match &file.background {
        Some(spanned) => color("background", Some(*spanned.get_ref()))
            .map_err(|message| builder.error(spanned.span(), message))?,
        None => Vec3A::ZERO,
    };
    let settings = match &file.render {
        Some(render) => builder.table("[render]", render, render_settings)?,
        None => RenderSettings::default(),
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

    let mut spheres = Vec::new();
    for table in &file.spheres {
        spheres.push(builder.table("[[spheres]]", table, |d| {
            let sphere = Sphere::new(point("center", d.center)?, length("radius", d.radius)?);
            Ok(Primitive {
                shape: sphere,
                material: material(&d.material)?,
            })
        })?);
    }
    let mut planes = Vec::new();
    for table in &file.planes {
        planes.push(builder.table("[[planes]]", table, |d| {
            let plane = Plane::new(
                point("point", d.point)?,
                direction("normal", d.normal)?.normalize(),
            );
            Ok(Primitive {
                shape: plane,
                material: material(&d.material)?,
            })
        })?);
    }
    let mut rectangles = Vec::new();
    for table in &file.rectangles {
        rectangles.push(builder.table("[[rectangles]]", table, |d| {
            let (edge_u, edge_v, _, _) = rectangle_edges(d.edge_u, d.edge_v)?;
            let rectangle = Rectangle::new(point("corner", d.corner)?, edge_u, edge_v);
            Ok(Primitive {
                shape: rectangle,
                material: material(&d.material)?,
            })
        })?);
    }
    let mut triangles = Vec::new();
    for table in &file.triangles {
        triangles.push(builder.table("[[triangles]]", table, |d| {
            let [v0, v1, v2] = triangle(d.vertices)?;
            Ok(Primitive {
                shape: Triangle::new(v0, v1, v2),
                material: material(&d.material)?,
            })
        })?);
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

    Ok(Scene {
        settings,
        camera,
        background,
        materials,
        textures,
        spheres,
        planes,
        rectangles,
        triangles,
        point_lights,
        rectangle_lights,
        emitter_material,
        texture_files: cache.files(),
    })
}
