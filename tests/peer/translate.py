"""Our TOML scene format, translated into a Mitsuba 3 scene dict.

Only the part of the format that Mitsuba's `direct` integrator renders with
the same model is translated: spheres, rectangles and planes with diffuse
albedo (Lambert, albedo / pi), rectangle lights of uniform radiance (one-sided,
emitting along edge_u x edge_v) and point lights (intensity, inverse-square
falloff), the pinhole camera with its vertical field of view, and chapter
4's thin lens with a disk aperture (Mitsuba's `thinlens` sensor, see
`sensor`). Anything else (textures, Phong highlights, mirrors and chapter
3's rough lobes, glass, ambient terms, triangles, zero-size lights, a
background colour, the square aperture, the 2005 project's screen lens,
chapter 5's moving shapes and shutter) raises `Untranslatable` naming the field, rather than rendering something
that only looks like the same scene.

An infinite plane becomes a square of side `2 * PLANE_HALF_SIZE` centred
under the camera: so far out that its edge receives no measurable light.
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
#: Phong lobe and chapter 3's rough mirror and refraction (Phong lobes about
#: the mirror direction) would each need a BSDF plugin written for them.
PHONG_LOBES = ("specular", "exponent", "mirror_exponent", "transmission_exponent")


def diffuse(name, material):
    lobes = [field for field in PHONG_LOBES if field in material]
    others = sorted(set(material) - {"albedo"} - set(lobes))
    reasons = []
    if lobes:
        reasons.append(f"{', '.join(lobes)} (Phong lobes; Mitsuba has no plugin for them)")
    if others:
        reasons.append(f"{', '.join(others)} (only `albedo`)")
    if reasons:
        raise Untranslatable(f"material {name!r}: {', '.join(reasons)}")
    # Two-sided, as our shading uses the side the ray arrives from.
    return {
        "type": "twosided",
        "bsdf": {"type": "diffuse", "reflectance": rgb(material.get("albedo", 0.5))},
    }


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


def translate(mi, scene, width, height, spp, seed, integrator):
    """The Mitsuba scene dict for `scene` (a parsed TOML table), rendered at
    `width` x `height` with `spp` samples of Mitsuba's stratified sampler.
    Raises `Untranslatable` naming every field it cannot translate, not only
    the first."""
    refused = [f"`{key}` is not translated" for key in ("background", "textures", "triangles")
               if scene.get(key)]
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
        "integrator": integrator,
        "sensor": attempt(sensor, mi, camera, film, sampler),
    }
    materials = {name: attempt(diffuse, name, m) for name, m in scene.get("materials", {}).items()}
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
