#!/usr/bin/env python3
"""Time to equal error against Mitsuba 3, on the same machine, in one run.

Translates a chapter-2 scene, a chapter-4 scene with a thin lens, or a
chapter-3 scene of rough mirrors into Mitsuba's scene dict (`translate.py`;
the rough mirror is the BSDF plugin `phong_lobe.py`, which Mitsuba's own
chi-square test checks first), renders one converged image with each
renderer and checks that the two agree (the test of the translation), takes
their mean as the reference, then times Mitsuba (its `direct` integrator,
or `path` for rough mirrors) at 16 and 256 spp and our chapter's binary
(`soft-shadows`, `depth-of-field` for a scene with a lens,
`rough-reflection` for rough mirrors) at a ladder of spp in several
configurations, interleaved, for a few seeds.
For each configuration it prints the time ours takes to reach Mitsuba's
16-spp and 256-spp RMSE (log-log interpolation between the two rungs that
bracket it) as a ratio to Mitsuba's time: below 1 is faster. Times are render
time only on both sides: our binary's own summary line, and mi.render after a
warm-up render that compiles Mitsuba's kernels. Each point of the table is
the median RMSE of its seeds and the least of their times: another program
on a shared machine can only add time, and on a busy day one render in a few
took a fifth longer than the rest, which a median of three does not always
leave out. Every run, each seed's time and RMSE, goes to
target/peer/peer-mitsuba-SCENE-runs.csv.

Install once:  tests/peer/install.sh
Run:           python3 tests/peer/peer.py            (writes target/peer/)
For the book:  python3 tests/peer/peer.py --book     (writes book/src/reports/)
Chapter 4:     python3 tests/peer/peer.py --book --scene scenes/thin-lens.toml
Chapter 3:     python3 tests/peer/peer.py --book --scene scenes/rough-mirrors.toml
The table goes to peer-mitsuba-SCENE.md, SCENE the scene file's stem.
"""

import argparse
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import translate  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

#: Per chapter binary, our configurations: a name for the table and the
#: flags it adds.
CONFIGURATIONS = {
    "soft-shadows": [
        ("default (Sobol, adaptive spp; adaptive light)", []),
        ("`--uniform-spp`", ["--uniform-spp"]),
        ("`--sampler stratified --uniform-spp`", ["--sampler", "stratified", "--uniform-spp"]),
        ("`--sampler stratified`", ["--sampler", "stratified"]),
        ("`--light-sampling solid_angle`", ["--light-sampling", "solid_angle"]),
        ("`--light-sampling area`", ["--light-sampling", "area"]),
        ("area, `--uniform-spp`", ["--light-sampling", "area", "--uniform-spp"]),
    ],
    # Chapter 4 adds the lens points' source to chapter 2's choices (its
    # fixed 16-point pattern needs spp a multiple of 16, which 4 is not).
    "depth-of-field": [
        ("default (Sobol, adaptive spp; adaptive light)", []),
        ("`--uniform-spp`", ["--uniform-spp"]),
        ("`--sampler stratified --uniform-spp`", ["--sampler", "stratified", "--uniform-spp"]),
        ("`--sampler stratified`", ["--sampler", "stratified"]),
        ("`--lens-sampler independent`", ["--lens-sampler", "independent"]),
        ("`--light-sampling area`", ["--light-sampling", "area"]),
    ],
    # Chapter 3 on rough mirrors: the sources of the lobe's directions,
    # importance-sampled. Left out: uniform directions, whose error at
    # 1024 spp is still above Mitsuba's 16-spp error (its time to either
    # target is an extrapolation far past the ladder), and the 16-ray
    # splitting, whose ray tree at every rough hit to 6 bounces runs into
    # the per-sample budget.
    "rough-reflection": [
        ("default (Sobol, adaptive spp; importance-sampled lobe)", []),
        ("`--uniform-spp`", ["--uniform-spp"]),
        ("`--sampler stratified --uniform-spp`", ["--sampler", "stratified", "--uniform-spp"]),
        ("`--sampler stratified`", ["--sampler", "stratified"]),
    ],
}
#: Our spp ladders, dense enough that the log-log line between two rungs
#: follows the error curve: perfect squares for the stratified sampler, and
#: powers of two for Sobol (the counts whose points are a complete net).
SQUARE_SPP = [4, 9, 16, 36, 64, 144, 256, 576, 1024]
POWER_OF_TWO_SPP = [4, 8, 16, 32, 64, 128, 256, 512, 1024]
#: The spp at which Mitsuba sets the targets.
TARGET_SPP = [16, 256]


def ladder(flags):
    """The spp ladder of a configuration: squares for the stratified
    sampler, powers of two for Sobol (the default of chapters 2 to 5)."""
    stratified = any(a == "stratified" and b == "--sampler" for b, a in zip(flags, flags[1:]))
    return SQUARE_SPP if stratified else POWER_OF_TWO_SPP


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="scenes/soft-shadows.toml")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument(
        "--seeds", type=int, default=3,
        help="renders per point: the median RMSE and the least time count",
    )
    parser.add_argument(
        "--reference-spp", type=int, default=2304, help="spp of each of the two halves of a converged image"
    )
    parser.add_argument("--width", type=int, help="override the scene's width")
    parser.add_argument("--height", type=int, help="override the scene's height")
    parser.add_argument(
        "--mitsuba-integrator",
        choices=["default", "light-only"],
        default="default",
        help="Mitsuba's `direct` as it ships (one light and one BSDF sample, MIS) "
        "or light samples only, as ours",
    )
    parser.add_argument(
        "--check-only", action="store_true", help="stop after the translation's check"
    )
    parser.add_argument(
        "--path-depth-offset",
        type=int,
        default=0,
        help="add this to the path integrator's depth (a rough-mirror scene): to see the "
        "translation's check fail on a translation one bounce short (-1)",
    )
    parser.add_argument(
        "--binary", help="our chapter's binary for the scene (default: build it with cargo)"
    )
    parser.add_argument("--out", default="target/peer", help="output directory")
    parser.add_argument(
        "--book", action="store_true", help="write the table to book/src/reports/ instead"
    )
    return parser.parse_args()


class Mitsuba:
    """Mitsuba 3 on its LLVM backend, with a given number of threads."""

    def __init__(self, threads, integrator, path_depth_offset=0):
        import drjit
        import mitsuba

        import phong_lobe

        mitsuba.set_variant("llvm_ad_rgb")
        drjit.set_thread_count(threads)
        phong_lobe.register(mitsuba, drjit)
        self.mi, self.dr = mitsuba, drjit
        self.integrator = {"type": "direct"}
        if integrator == "light-only":
            self.integrator.update(emitter_samples=1, bsdf_samples=0)
        self.path_depth_offset = path_depth_offset
        self.loaded = {}

    def translate(self, description, width, height, spp):
        """The scene dict Mitsuba renders `description` from (raises
        `translate.Untranslatable`), with `--path-depth-offset` applied."""
        scene_dict = translate.translate(
            self.mi, description, width, height, spp, 0, self.integrator
        )
        if scene_dict["integrator"]["type"] == "path":
            scene_dict["integrator"]["max_depth"] += self.path_depth_offset
        return scene_dict

    def scene(self, description, width, height, spp):
        key = (width, height, spp)
        if key not in self.loaded:
            self.loaded[key] = self.mi.load_dict(self.translate(description, width, height, spp))
            # A warm-up render compiles and caches the kernels. `eval` only
            # launches it: without the wait, the first timed render also
            # paid for the rest of the warm-up (twice the time at 16 and at
            # 256 spp).
            self.dr.eval(self.mi.render(self.loaded[key], spp=spp, seed=999_999))
            self.dr.sync_thread()
        return self.loaded[key]

    def render(self, description, width, height, spp, seed):
        """The image as a flat drjit array and the render time in seconds."""
        scene = self.scene(description, width, height, spp)
        start = time.perf_counter()
        image = self.mi.render(scene, spp=spp, seed=seed)
        self.dr.eval(image)
        self.dr.sync_thread()
        seconds = time.perf_counter() - start
        return self.dr.ravel(image), seconds

    def read_exr(self, path):
        """A linear EXR as a flat drjit array, in the order of `render`."""
        bitmap = self.mi.Bitmap(path).convert(
            self.mi.Bitmap.PixelFormat.RGB, self.mi.Struct.Type.Float32, False
        )
        return self.dr.ravel(self.mi.TensorXf(bitmap))

    def rmse(self, image, reference):
        """The root mean squared difference over all pixels and channels."""
        return self.dr.sqrt(self.dr.mean(self.dr.square(image - reference)))[0]

    def channel_means(self, image):
        """The mean of each of the interleaved R, G and B channels."""
        dr = self.dr
        means = []
        for channel in range(3):
            indices = dr.arange(self.mi.UInt32, channel, dr.width(image), 3)
            means.append(dr.mean(dr.gather(type(image), image, indices))[0])
        return means


class Ours:
    """Our chapter binary (`soft-shadows` or `depth-of-field`); each render
    writes a linear EXR."""

    SUMMARY = re.compile(r" in ([0-9.]+) s,")

    def __init__(self, binary, scene_path, threads, width, height, out):
        self.binary, self.scene_path, self.threads = binary, scene_path, threads
        self.size = ["--width", str(width), "--height", str(height)]
        self.exr = os.path.join(out, "ours.exr")

    def render(self, mitsuba, flags, spp, seed):
        """The image (read by `mitsuba`) and the render time our binary reports."""
        command = [self.binary, self.scene_path, "-o", self.exr, "--threads", str(self.threads),
                   "--spp", str(spp), "--seed", str(seed), *self.size, *flags]
        output = subprocess.run(command, check=True, capture_output=True, text=True)
        seconds = float(self.SUMMARY.search(output.stderr + output.stdout).group(1))
        return mitsuba.read_exr(self.exr), seconds


def chapter_binary(description):
    """Our binary for a scene: chapter 3's if its materials are rough
    mirrors (the scene is then rough mirrors only, or untranslatable),
    chapter 4's if its camera has a lens (the fields of chapter 4's
    `[camera]`), else chapter 2's."""
    if any(translate.is_rough_mirror(m) for m in description.get("materials", {}).values()):
        return "rough-reflection"
    lens_fields = {"aperture_radius", "focus_distance", "aperture", "screen_lens"}
    return "depth-of-field" if lens_fields & set(description["camera"]) else "soft-shadows"


def check_lobe_plugin(mitsuba, description):
    """Mitsuba's chi-square test of `phong_lobe`'s sampling against its own
    density, at each rough mirror's exponent, for a view near the normal and
    one at 53 degrees: the plugin is written from the formulas, not from our
    code, so the comparison then checks our estimators too. Significance
    level 1%, Mitsuba's default; the density is integrated over each cell
    at 32 x 32 points so that a lobe of exponent 800 is resolved."""
    from mitsuba.chi2 import BSDFAdapter, ChiSquareTest, SphericalDomain

    exponents = sorted({float(m["mirror_exponent"])
                        for m in description.get("materials", {}).values()
                        if translate.is_rough_mirror(m)})
    near_normal = [0.3, 0.2, math.sqrt(1 - 0.3**2 - 0.2**2)]
    for exponent in exponents:
        for wi in (near_normal, [0.8, 0.0, 0.6]):
            sample, pdf = BSDFAdapter(
                "phong_lobe",
                f'<float name="exponent" value="{exponent}"/><rgb name="weight" value="1"/>',
                wi=wi,
            )
            test = ChiSquareTest(domain=SphericalDomain(), sample_func=sample, pdf_func=pdf,
                                 sample_dim=3, res=101, ires=32)
            if not test.run():
                sys.exit(f"phong_lobe fails Mitsuba's chi-square test at exponent {exponent}, "
                         f"wi = {wi}: its sampling does not match its density")
    print(f"phong_lobe passes Mitsuba's chi-square test at exponents "
          f"{', '.join(f'{e:g}' for e in exponents)}", file=sys.stderr)


def machine():
    """The CPU and its widest vector extension, from /proc/cpuinfo: Mitsuba's
    LLVM backend compiles its kernels for the host's vector width (8 floats
    with AVX2, 16 with AVX-512) while our renderer is scalar code for any
    x86-64, so the ratio depends on the machine as well as on its load."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            text = cpuinfo.read()
    except OSError:
        return "CPU unknown."
    fields = {}
    for line in text.splitlines():
        name, _, value = line.partition(":")
        fields.setdefault(name.strip(), value.strip())
    model = fields.get("model name", "unknown")
    flags = fields.get("flags", "").split()
    widest = next((name for name in ("avx512f", "avx2", "avx", "sse4_2") if name in flags), "sse2")
    return f"CPU: {model}, {os.cpu_count()} logical cores, widest vector extension {widest}."


def time_to_reach(points, target):
    """The time at which the log-log line through (time, rmse) points reaches
    `target`, between the two points that bracket it, or from the last two if
    none does (then marked as extrapolated)."""
    points = sorted(points)

    def at(a, b):
        (t0, e0), (t1, e1) = a, b
        slope = (math.log(t1) - math.log(t0)) / (math.log(e1) - math.log(e0))
        return math.exp(math.log(t0) + slope * (math.log(target) - math.log(e0)))

    for a, b in zip(points, points[1:]):
        if a[1] >= target >= b[1]:
            return at(a, b), False
    pair = points[:2] if target > points[0][1] else points[-2:]
    return at(*pair), True


def main():
    args = parse_arguments()
    os.chdir(ROOT)
    out = "book/src/reports" if args.book else args.out
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(out, exist_ok=True)
    description = translate.load(args.scene)
    render_table = description.get("render", {})
    width = args.width or render_table.get("width", 320)
    height = args.height or render_table.get("height", 240)
    mitsuba = Mitsuba(args.threads, args.mitsuba_integrator, args.path_depth_offset)
    # Refuse an untranslatable scene before building or rendering anything.
    try:
        scene_dict = mitsuba.translate(description, width, height, 1)
    except translate.Untranslatable as error:
        sys.exit(f"{args.scene}: Mitsuba cannot render the same model: {error}")
    sensor_type = scene_dict["sensor"]["type"]
    integrator = scene_dict["integrator"]
    if integrator["type"] == "direct":
        integrator_text = f"`direct` integrator ({args.mitsuba_integrator})"
    else:
        integrator_text = (f"`path` integrator to depth {integrator['max_depth']} "
                           "with the `phong_lobe` plugin")
    package = chapter_binary(description)
    if package == "rough-reflection":
        check_lobe_plugin(mitsuba, description)
    configurations = CONFIGURATIONS[package]
    binary = args.binary
    if binary is None:
        subprocess.run(["cargo", "build", "--release", "-q", "-p", package], check=True)
        binary = f"target/release/{package}"
    ours = Ours(binary, args.scene, args.threads, width, height, args.out)
    load_before = os.getloadavg()[0]

    # The translation's test: the two converged images agree. Each is the
    # mean of two independent halves, whose difference measures its noise.
    halves = []
    for seed in (1_000_001, 1_000_002):
        # Stratified and uniform: the plainest of our estimators converges
        # the reference (2304 = 48 x 48).
        ours_half, _ = ours.render(
            mitsuba, ["--sampler", "stratified", "--uniform-spp"], args.reference_spp, seed
        )
        theirs_half, _ = mitsuba.render(description, width, height, args.reference_spp, seed)
        halves.append((ours_half, theirs_half))
    (ours_a, theirs_a), (ours_b, theirs_b) = halves
    ours_converged, theirs_converged = 0.5 * (ours_a + ours_b), 0.5 * (theirs_a + theirs_b)
    reference = 0.5 * (ours_converged + theirs_converged)
    means = (mitsuba.channel_means(ours_converged), mitsuba.channel_means(theirs_converged))
    mean_error = max(abs(a / b - 1) for a, b in zip(*means))
    # E|a - b|² = 4 σ² for the mean (a + b) / 2 of variance σ² per pixel; the
    # two converged images differ by their noises alone, σ_ours² + σ_theirs²,
    # unless the scenes differ.
    noise = (mitsuba.rmse(ours_a, ours_b) ** 2 + mitsuba.rmse(theirs_a, theirs_b) ** 2) / 4
    excess = mitsuba.rmse(ours_converged, theirs_converged) ** 2 / noise
    print(f"converged images: channel means within {100 * mean_error:.4f}%, "
          f"squared difference {excess:.3f} x their noise", file=sys.stderr)
    if mean_error > 0.002 or excess > 1.2:
        sys.exit("the converged images disagree: the translation is wrong")
    if args.check_only:
        return

    # Interleaved: every seed renders every point of both renderers in turn.
    mitsuba_runs = {spp: [] for spp in TARGET_SPP}
    our_runs = {
        (name, spp): [] for name, flags in configurations for spp in ladder(flags)
    }
    every_spp = sorted(set(SQUARE_SPP) | set(POWER_OF_TWO_SPP))
    for seed in range(args.seeds):
        for spp in every_spp:
            if spp in TARGET_SPP:
                image, seconds = mitsuba.render(description, width, height, spp, seed)
                mitsuba_runs[spp].append((seconds, mitsuba.rmse(image, reference)))
            for name, flags in configurations:
                if spp not in ladder(flags):
                    continue
                image, seconds = ours.render(mitsuba, flags, spp, seed)
                our_runs[name, spp].append((seconds, mitsuba.rmse(image, reference)))
            print(f"seed {seed}, {spp} spp done", file=sys.stderr)
    load_after = os.getloadavg()[0]

    def point(runs):
        """A rung's time and error: the least time, which the machine's
        other work disturbed least, and the median RMSE over the seeds."""
        return min(t for t, _ in runs), statistics.median(e for _, e in runs)

    targets = {spp: point(runs) for spp, runs in mitsuba_runs.items()}
    command = "python3 tests/peer/peer.py" + "".join(f" {a}" for a in sys.argv[1:])
    lines = [
        f"Generated by `{command}`. "
        f"Scene `{args.scene}` at {width}x{height}, {args.threads} threads, {args.seeds} seeds"
        " (each point the least time and the median RMSE of its seeds);"
        f" ours `{package}`; Mitsuba 3.9.1 `llvm_ad_rgb`, {integrator_text}, "
        f"`{sensor_type}` sensor, stratified sampler. Load average "
        f"{load_before:.1f} before, {load_after:.1f} after. {machine()}",
        "",
        "| Mitsuba | " + " | ".join(f"{spp} spp" for spp in TARGET_SPP) + " |",
        "| --- | " + " | ".join("---" for _ in TARGET_SPP) + " |",
        "| time (s) | " + " | ".join(f"{targets[s][0]:.3f}" for s in TARGET_SPP) + " |",
        "| RMSE | " + " | ".join(f"{targets[s][1]:.5f}" for s in TARGET_SPP) + " |",
        "",
        "Time to reach Mitsuba's RMSE, as a ratio ours / Mitsuba (below 1 is faster;"
        " * extrapolated beyond our spp ladder). Each is interpolated on a log-log line"
        " between the two rungs that bracket it: our stratified configurations run at"
        f" {', '.join(map(str, SQUARE_SPP))} spp, our Sobol ones at"
        f" {', '.join(map(str, POWER_OF_TWO_SPP))}:",
        "",
        "| ours | " + " | ".join(f"to {spp}-spp RMSE" for spp in TARGET_SPP) + " |",
        "| --- | " + " | ".join("---" for _ in TARGET_SPP) + " |",
    ]
    for name, flags in configurations:
        points = [point(our_runs[name, spp]) for spp in ladder(flags)]
        cells = []
        for spp in TARGET_SPP:
            seconds, extrapolated = time_to_reach(points, targets[spp][1])
            cells.append(f"{seconds / targets[spp][0]:.2f}" + ("*" if extrapolated else ""))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += [
        "",
        f"The translation's check: converged at 2 x {args.reference_spp} spp,"
        f" the two images' channel means differ by at most {100 * mean_error:.3f}%, and their"
        f" mean squared difference is {excess:.2f} times what their noise alone explains"
        " (the reference is their mean).",
    ]
    table = "\n".join(lines) + "\n"
    print(table)
    stem = os.path.splitext(os.path.basename(args.scene))[0]
    path = os.path.join(out, f"peer-mitsuba-{stem}.md")
    write_atomically(path, table)
    print(f"wrote {path}", file=sys.stderr)
    # Every run, for a reader who wants to see the spread the table hides.
    rows = ["renderer,configuration,spp,seed,seconds,rmse"]
    for spp, runs in mitsuba_runs.items():
        rows += [f"mitsuba,,{spp},{seed},{t:.4f},{e:.6f}" for seed, (t, e) in enumerate(runs)]
    for (name, spp), runs in our_runs.items():
        quoted = '"' + name.replace('"', '""') + '"'
        rows += [f"ours,{quoted},{spp},{seed},{t:.4f},{e:.6f}" for seed, (t, e) in enumerate(runs)]
    runs_path = os.path.join(args.out, f"peer-mitsuba-{stem}-runs.csv")
    write_atomically(runs_path, "\n".join(rows) + "\n")
    print(f"wrote {runs_path}", file=sys.stderr)



def write_atomically(path, text):
    """Writes `text` to `path` whole or not at all, as every output of the
    course is written: into a temporary file beside it, renamed over it."""
    folder = os.path.dirname(path) or "."
    handle, temporary = tempfile.mkstemp(dir=folder, prefix=".unfinished-", suffix=".tmp")
    try:
        with os.fdopen(handle, "w") as file:
            file.write(text)
        # mkstemp's file is private (0600); a table is for anyone to read.
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


if __name__ == "__main__":
    main()
