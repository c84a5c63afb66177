//! Which chapter a scene needs (chapters 1 to 5).
//!
//! A chapter's binary renders every effect of its own and earlier
//! chapters. Given a scene with a later chapter's effect, it must say so
//! and name the chapter rather than render it wrong (the course's design,
//! "Crates"); [`Scene::features`] lists the effects a scene uses, and the
//! shared command line ([`crate::cli`]) refuses a scene whose
//! [`Scene::required_chapter`] is beyond the binary's chapter.

use super::{Scene, SceneError, locate};
use std::fmt;
use std::path::Path;

/// An effect a scene uses that chapter 1 cannot render.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SceneFeature {
    /// `[[rectangle_lights]]`: soft shadows.
    RectangleLights,
    /// A finite `mirror_exponent` or `transmission_exponent`: rough
    /// reflection or refraction.
    RoughReflection,
    /// A lens with a non-zero aperture in `[camera]`: depth of field.
    DepthOfField,
    /// A shape with a non-zero `velocity`: motion blur.
    Motion,
}

impl SceneFeature {
    /// The chapter that introduces the effect.
    pub fn chapter(self) -> u32 {
        match self {
            SceneFeature::RectangleLights => 2,
            SceneFeature::RoughReflection => 3,
            SceneFeature::DepthOfField => 4,
            SceneFeature::Motion => 5,
        }
    }

    /// The binary (and package) of that chapter.
    pub fn binary(self) -> &'static str {
        match self {
            SceneFeature::RectangleLights => "soft-shadows",
            SceneFeature::RoughReflection => "rough-reflection",
            SceneFeature::DepthOfField => "depth-of-field",
            SceneFeature::Motion => "motion-blur",
        }
    }
}

impl SceneFeature {
    /// `message` about this feature in the scene file at `path`, whose
    /// text is `source`: placed at the first key that asks for the feature
    /// (a finite `mirror_exponent`, a `velocity`, ...), or at the whole
    /// file if none is found.
    pub fn error_at_first_use(
        self,
        path: &Path,
        source: &str,
        message: impl Into<String>,
    ) -> SceneError {
        match locate::feature_span(source, self) {
            Some(span) => SceneError::at(path, source, Some(span), message),
            None => SceneError::whole_file(path, message),
        }
    }
}

impl fmt::Display for SceneFeature {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SceneFeature::RectangleLights => "rectangle lights ([[rectangle_lights]])",
            SceneFeature::RoughReflection => {
                "rough reflection or refraction (a finite `mirror_exponent` or `transmission_exponent`)"
            }
            SceneFeature::DepthOfField => {
                "depth of field (a lens in [camera]: `aperture_radius` or `screen_lens`)"
            }
            SceneFeature::Motion => "motion blur (a shape with a non-zero `velocity`)",
        })
    }
}

impl Scene {
    /// The effects beyond chapter 1 that the scene uses, in chapter order.
    pub fn features(&self) -> Vec<SceneFeature> {
        let mut features = Vec::new();
        if !self.rectangle_lights.is_empty() {
            features.push(SceneFeature::RectangleLights);
        }
        if self.used_materials().any(|material| material.is_rough()) {
            features.push(SceneFeature::RoughReflection);
        }
        if self.camera.lens.is_some_and(|lens| !lens.is_pinhole()) {
            features.push(SceneFeature::DepthOfField);
        }
        if !self.moving.is_empty() {
            features.push(SceneFeature::Motion);
        }
        features
    }

    /// The materials some shape is made of. A material no shape uses is
    /// never rendered, so it asks for no chapter: a scene cut down from a
    /// later chapter's, its rough spheres deleted, renders in chapter 1
    /// even if their material is still defined.
    fn used_materials(&self) -> impl Iterator<Item = &crate::material::Material> {
        let ids = (self.spheres.iter().map(|shape| shape.material))
            .chain(self.planes.iter().map(|shape| shape.material))
            .chain(self.rectangles.iter().map(|shape| shape.material))
            .chain(self.triangles.iter().map(|shape| shape.material))
            .chain(self.moving.iter().map(|shape| shape.material));
        ids.map(|id| self.material(id))
    }

    /// The first feature a chapter-`chapter` renderer cannot render, if any.
    pub fn feature_beyond(&self, chapter: u32) -> Option<SceneFeature> {
        self.features()
            .into_iter()
            .find(|feature| feature.chapter() > chapter)
    }

    /// The first chapter whose binary renders every effect of the scene.
    pub fn required_chapter(&self) -> u32 {
        self.features()
            .iter()
            .map(|feature| feature.chapter())
            .max()
            .unwrap_or(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn scene_with(material: &str) -> Result<Scene, crate::scene::SceneError> {
        let source = format!(
            "[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 40\n\
             [materials.m]\n{material}\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n"
        );
        Scene::parse(&source, Path::new("rough.toml"))
    }

    #[test]
    fn a_finite_roughness_exponent_needs_chapter_3() {
        for perfect in ["mirror = 1", "mirror = 1\nmirror_exponent = inf"] {
            let scene = scene_with(perfect).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(scene.required_chapter(), 1, "{perfect}");
            assert!(!scene.materials[0].is_rough());
        }
        for rough in [
            "mirror = 1\nmirror_exponent = 0",
            "transmission = 1\ntransmission_exponent = 1e7",
        ] {
            let scene = scene_with(rough).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(scene.required_chapter(), 3, "{rough}");
            let feature = scene.feature_beyond(2).expect("beyond chapter 2");
            assert_eq!(feature, SceneFeature::RoughReflection);
            assert_eq!(feature.binary(), "rough-reflection");
            assert!(feature.to_string().contains("mirror_exponent"));
        }
    }

    /// A rough material that no shape uses asks for no chapter, and the
    /// message about one that is used points at the used one's exponent,
    /// not at an unused material's earlier in the file.
    #[test]
    fn only_a_used_rough_material_needs_chapter_3() {
        let source = |material: &str| {
            format!(
                "[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 40\n\
                 [materials.spare]\nmirror = 1\nmirror_exponent = 50\n\
                 [materials.plain]\nalbedo = 0.5\n\
                 [materials.rough]\nmirror = 1\ntransmission_exponent = 80\n\
                 [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"{material}\"\n"
            )
        };
        let unused = Scene::parse(&source("plain"), Path::new("m.toml")).unwrap();
        assert_eq!(unused.required_chapter(), 1);
        let text = source("rough");
        let used = Scene::parse(&text, Path::new("m.toml")).unwrap();
        assert_eq!(used.required_chapter(), 3);
        let span = locate::feature_span(&text, SceneFeature::RoughReflection)
            .expect("the used material's exponent");
        assert_eq!(&text[span], "transmission_exponent");
    }

    #[test]
    fn a_velocity_needs_chapter_5_and_a_zero_one_does_not() {
        let source = |velocity: &str| {
            format!(
                "[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 40\n\
                 [materials.m]\nalbedo = 0.5\n\
                 [[triangles]]\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n\
                 material = \"m\"\n{velocity}\n"
            )
        };
        let at_rest = Scene::parse(&source("velocity = [0, 0, 0]"), Path::new("m.toml")).unwrap();
        assert_eq!(at_rest.required_chapter(), 1);
        assert_eq!(at_rest.triangles.len(), 1);
        let moving = Scene::parse(&source("velocity = [0, 0, 1e-3]"), Path::new("m.toml")).unwrap();
        assert_eq!(moving.required_chapter(), 5);
        assert!(moving.triangles.is_empty());
        let feature = moving.feature_beyond(4).expect("beyond chapter 4");
        assert_eq!(feature, SceneFeature::Motion);
        assert_eq!(feature.binary(), "motion-blur");
        assert!(feature.to_string().contains("velocity"));
    }

    #[test]
    fn negative_or_nan_roughness_exponents_are_refused_at_their_field() {
        for (field, value) in [
            ("mirror_exponent", "-1"),
            ("mirror_exponent", "nan"),
            ("transmission_exponent", "-inf"),
            ("transmission_exponent", "2e7"),
        ] {
            let error = scene_with(&format!("{field} = {value}")).expect_err(value);
            assert_eq!(error.location, Some((6, 1)), "{error}");
            assert!(
                error.message.contains(field) && error.message.contains("or be inf"),
                "{error}"
            );
        }
    }
}
