"""Our TOML scene format, translated into a Mitsuba 3 scene dict.

Only the part of the format that Mitsuba renders with the same model is
translated, in one of two kinds of scene:

- Direct light (chapters 2 and 4), for Mitsuba's `direct` integrator:
  spheres, rectangles and planes with diffuse albedo (Lambert, albedo / pi),
  rectangle lights of uniform radiance (one-sided, emitting along
  edge_u x edge_v) and point lights (intensity, inverse-square falloff), the
  pinhole camera with its vertical field of view, and chapter 4's thin lens
  with a disk aperture (Mitsuba's `thinlens` sensor, see `sensor`).
- Rough mirrors (chapter 3), for Mitsuba's `path` integrator: the same
  shapes, lights and cameras, with materials that are a rough mirror and
  nothing else (`mirror` with a finite `mirror_exponent`, as the plugin
  `phong_lobe.py`), and the background colour as a constant emitter. Our
  recursion traces a rough mirror's lobe to `max_depth` bounces and sees the
  background where a ray leaves the scene, which is a path tracer's sum
  over paths of at most `max_depth + 1` segments when no surface has a
  diffuse part. With one, the two differ: our diffuse surfaces take direct
  light only, a path tracer's take all of it. So a scene mixing the two
  kinds is refused.

Anything else (textures, Phong highlights, perfect mirrors, glass and rough
refraction, ambient terms, triangles, zero-size lights, the square
aperture, the 2005 project's screen lens, chapter 5's moving shapes and
shutter) raises `Untranslatable` naming the field, rather than rendering
something that only looks like the same scene.

An infinite plane becomes a square of side `2 * PLANE_HALF_SIZE` centred
under the camera: so far out that its edge receives no measurable light.
Its edge is seen, though, where a bright background meets it at the
horizon (a ray from 1.6 m above it passes the edge within 1.6e-4 rad of
the horizon, and sees the background there instead of the plane), so a
plane in a scene with a background is refused: such a scene gives its
floor as a rectangle, the same shape in both renderers.
"""

import math
import tomllib

#: Half the side of the square that stands in for an infinite plane, in metres.
PLANE_HALF_SIZE = 1.0e4


class Untranslatable(ValueError):
    """A scene uses a feature that the translation does not cover."""


def rgb(colour):
    """A colour of the scene format (a number or [r, g, b]) as Mitsuba's rgb."""
    values = [float(colour)] * 3 if isinstance(colour, (int, float)) else [float(c) for c in colour]
    return {"type": "rgb", "value": values}


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(a, s):
    return [x * s for x in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    length = math.sqrt(sum(x * x for x in a))
    return scale(a, 1.0 / length)


def rectangle_transform(mi, corner, edge_u, edge_v):
    """Mitsuba's rectangle is [-1, 1]^2 at z = 0 with normal +z: map its x and y
    to half the edges, its z to edge_u x edge_v (the emitting side), and its
    centre to the rectangle's centre."""
    centre = add(corner, scale(add(edge_u, edge_v), 0.5))
    normal = normalize(cross(edge_u, edge_v))
    half_u, half_v = scale(edge_u, 0.5), scale(edge_v, 0.5)
    rows = [[half_u[i], half_v[i], normal[i], centre[i]] for i in range(3)] + [[0, 0, 0, 1]]
    return mi.ScalarTransform4f(rows)


#: Fields of a material that are lobes Mitsuba has no plugin for here: the
#: Phong highlight and chapter 3's rough refraction would each need a BSDF
#: plugin of their own.
PHONG_LOBES = ("specular", "exponent", "transmission_exponent")


def is_rough_mirror(material):
    """A material that reflects only through chapter 3's rough mirror lobe."""
    return "mirror_exponent" in material and math.isfinite(float(material["mirror_exponent"]))


def diffuse(name, material):
    lobes = [field for field in PHONG_LOBES + ("mirror_exponent",) if field in material]
    others = sorted(set(material) - {"albedo"} - set(lobes))
    reasons = []
    if lobes:
        reasons.append(f"{', '.join(lobes)} (Phong lobes; Mitsuba has no plugin for them here)")
    if others:
        reasons.append(f"{', '.join(others)} (only `albedo`)")
    if reasons:
        raise Untranslatable(f"material {name!r}: {', '.join(reasons)}")
    # Two-sided, as our shading uses the side the ray arrives from. A
    # material names only the lobes it has: no `albedo` is black.
    return {
        "type": "twosided",
        "bsdf": {"type": "diffuse", "reflectance": rgb(material.get("albedo", 0.0))},
    }


def rough_mirror(name, material):
    """Chapter 3's rough mirror as the `phong_lobe` plugin, two-sided."""
    others = sorted(set(material) - {"mirror", "mirror_exponent", "albedo"})
    albedo = material.get("albedo", 0.0)
    if others or any(float(c) != 0.0 for c in rgb(albedo)["value"]):
        fields = others + (["albedo"] if "albedo" in material else [])
        raise Untranslatable(
            f"material {name!r}: {', '.join(fields)} beside a rough mirror "
            "(only `mirror` and `mirror_exponent`: a path tracer would give a diffuse "
            "part the indirect light our recursion does not trace)"
        )
    return {
        "type": "twosided",
        "bsdf": {
            "type": "phong_lobe",
            "weight": rgb(material.get("mirror", 0.0)),
            "exponent": float(material["mirror_exponent"]),
        },
    }


def integrator(scene, direct):
    """Mitsuba's integrator for `scene`: `direct` (as given) for a scene of
    diffuse materials, the path tracer to our `max_depth` bounces for one
    of rough mirrors (see the module's docs). Raises `Untranslatable` for a
    scene with both."""
    materials = scene.get("materials", {})
    rough = sorted(name for name, material in materials.items() if is_rough_mirror(material))
    if not rough:
        return direct
    plain = sorted(set(materials) - set(rough))
    if plain:
        raise Untranslatable(
            f"materials {', '.join(map(repr, plain))} beside the rough mirrors "
            f"{', '.join(map(repr, rough))}: a scene is translated with diffuse materials only "
            "(Mitsuba's `direct`) or with rough mirrors only (its `path`)"
        )
    max_depth = int(scene.get("render", {}).get("max_depth", 5))
    # Russian roulette from the depth Mitsuba ships with (5), as it ships:
    # unbiased, and part of what its time buys.
    return {"type": "path", "max_depth": max_depth + 1, "hide_emitters": False}


def load(path):
    with open(path, "rb") as file:
        return tomllib.load(file)


def sensor(mi, camera, film, sampler):
    """Our camera as Mitsuba's `perspective` sensor, or `thinlens` for a thin
    lens with a disk aperture.

    Mitsuba's `thinlens` (src/sensors/thinlens.cpp) takes `aperture_radius`
    and `focus_distance` with our meanings: it samples the aperture disk
    with the concentric map, in the lens plane through the eye, and aims at
    `near_p * (focus_distance / near_p.z)`, the point where the pinhole ray
    meets the plane z = focus_distance in camera space. So its focus
    distance is along the view axis, as ours is (a plane of focus, not a
    sphere). It differs only in starting rays at its near clip (1 cm along
    the ray), which no scene here has anything in front of. A zero radius
    is a pinhole for us and a warning for it, so it gets `perspective`.
    """
    if "screen_lens" in camera:
        raise Untranslatable(
            "`camera.screen_lens` (the 2005 project's screen lens, whose rays start on "
            "the image plane) has no Mitsuba sensor"
        )
    if camera.get("aperture", "disk") != "disk":
        raise Untranslatable(
            f"`camera.aperture = {camera['aperture']!r}`: "
            "Mitsuba's thinlens has a disk aperture only"
        )
    eye, look_at = camera["eye"], camera["look_at"]
    result = {
        "type": "perspective",
        "fov": float(camera["fov"]),
        "fov_axis": "y",
        "to_world": mi.ScalarTransform4f().look_at(
            origin=eye, target=look_at, up=camera.get("up", [0, 1, 0])
        ),
        "film": film,
        "sampler": sampler,
    }
    if camera.get("aperture_radius", 0.0) > 0.0:
        # Our default focus distance: from the eye to look_at.
        look_at_distance = math.sqrt(sum(x * x for x in sub(look_at, eye)))
        result.update(
            type="thinlens",
            aperture_radius=float(camera["aperture_radius"]),
            focus_distance=float(camera.get("focus_distance", look_at_distance)),
        )
    return result


def translate(mi, scene, width, height, spp, seed, direct):
    """The Mitsuba scene dict for `scene` (a parsed TOML table), rendered at
    `width` x `height` with `spp` samples of Mitsuba's stratified sampler,
    with the integrator `direct` for a scene of diffuse materials.
    Raises `Untranslatable` naming every field it cannot translate, not only
    the first."""
    rough = any(is_rough_mirror(m) for m in scene.get("materials", {}).values())
    # The background lights nothing in a scene of diffuse materials (they
    # take light from the lights alone), and is seen in rough mirrors.
    untranslated = ("textures", "triangles") + (() if rough else ("background",))
    refused = [f"`{key}` is not translated" for key in untranslated if scene.get(key)]
    if rough and scene.get("point_lights"):
        # Our rough mirrors see a light only by tracing a ray into it, and a
        # ray never hits a point; a path tracer's light samples reach it.
        refused.append("`point_lights` beside rough mirrors: our recursion never sees a point "
                       "light in a rough mirror, Mitsuba's light samples do")
    if rough and "background" in scene and scene.get("planes"):
        refused.append("`planes` with a `background`: Mitsuba's stand-in square for an infinite "
                       "plane shows its edge against the background at the horizon (give the "
                       "floor as a rectangle)")
    # Mitsuba 3.9.1 has no moving shapes: its sensors' shutter_open and
    # shutter_close give each ray a time, but no shape, emitter or BSDF
    # plugin reads it (mitsuba3 issue #1343; it has no AnimatedTransform).
    # A moving shape would be rendered standing still at its t = 0 place.
    moving = [f"{kind}[{index}]" for kind in ("spheres", "rectangles", "triangles", "planes")
              for index, shape in enumerate(scene.get(kind, [])) if "velocity" in shape]
    if moving:
        refused.append(f"`velocity` on {', '.join(moving)}: Mitsuba 3.9.1's shapes do not move "
                       "(its shutter times reach no shape plugin)")
    if "shutter" in scene.get("camera", {}):
        refused.append("`camera.shutter`: Mitsuba 3.9.1 renders no motion blur")

    def attempt(make, *arguments):
        """`make(*arguments)`, or None with its refusal noted."""
        try:
            return make(*arguments)
        except Untranslatable as error:
            refused.append(str(error))

    camera = scene["camera"]
    film = {
        "type": "hdrfilm",
        "width": width,
        "height": height,
        "pixel_format": "rgb",
        # Our film averages the samples in each pixel: a box filter.
        "rfilter": {"type": "box"},
    }
    sampler = {"type": "stratified", "sample_count": spp, "seed": seed}
    result = {
        "type": "scene",
        "integrator": attempt(integrator, scene, direct),
        "sensor": attempt(sensor, mi, camera, film, sampler),
    }
    materials = {
        name: attempt(rough_mirror if is_rough_mirror(m) else diffuse, name, m)
        for name, m in scene.get("materials", {}).items()
    }
    if rough and "background" in scene:
        result["background"] = {"type": "constant", "radiance": rgb(scene["background"])}
    for index, sphere in enumerate(scene.get("spheres", [])):
        result[f"sphere_{index}"] = {
            "type": "sphere",
            "center": sphere["center"],
            "radius": float(sphere["radius"]),
            "bsdf": materials[sphere["material"]],
        }
    for index, rectangle in enumerate(scene.get("rectangles", [])):
        result[f"rectangle_{index}"] = {
            "type": "rectangle",
            "to_world": rectangle_transform(
                mi, rectangle["corner"], rectangle["edge_u"], rectangle["edge_v"]
            ),
            "bsdf": materials[rectangle["material"]],
        }
    for index, plane in enumerate(scene.get("planes", [])):
        normal = normalize(plane["normal"])
        # Two edges perpendicular to the normal, with edge_u x edge_v = normal.
        helper = [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0]
        edge_u = scale(normalize(cross(helper, normal)), 2 * PLANE_HALF_SIZE)
        edge_v = scale(normalize(cross(normal, edge_u)), 2 * PLANE_HALF_SIZE)
        # The point of the plane nearest the camera, as the square's centre.
        eye = camera["eye"]
        distance = sum(n * (e - p) for n, e, p in zip(normal, eye, plane["point"]))
        centre = sub(eye, scale(normal, distance))
        corner = sub(centre, scale(add(edge_u, edge_v), 0.5))
        result[f"plane_{index}"] = {
            "type": "rectangle",
            "to_world": rectangle_transform(mi, corner, edge_u, edge_v),
            "bsdf": materials[plane["material"]],
        }
    for index, light in enumerate(scene.get("rectangle_lights", [])):
        if "radiance" not in light or "intensity" in light or "normal" in light:
            refused.append("a rectangle light is translated only when given by `radiance`")
            continue
        result[f"rectangle_light_{index}"] = {
            "type": "rectangle",
            "to_world": rectangle_transform(mi, light["corner"], light["edge_u"], light["edge_v"]),
            # Black on its own: a light reflects nothing.
            "bsdf": {"type": "diffuse", "reflectance": rgb(0.0)},
            "emitter": {"type": "area", "radiance": rgb(light["radiance"])},
        }
    for index, light in enumerate(scene.get("point_lights", [])):
        result[f"point_light_{index}"] = {
            "type": "point",
            "position": light["position"],
            "intensity": rgb(light["intensity"]),
        }
    if refused:
        raise Untranslatable("; ".join(refused))
    return result
