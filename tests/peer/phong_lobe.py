"""Chapter 3's rough mirror as a Mitsuba 3 BSDF plugin, for `peer.py`.

Chapter 3 (`chapters/03-rough-reflection/src/lib.rs`) reflects, at a
material with `mirror = k` and `mirror_exponent = n`, the radiance averaged
over the normalised Phong lobe about the mirror direction R,

    p_n(w) = (n + 1) / (2 pi) max(0, w . R)^n,

times k; directions of the lobe below the surface contribute nothing (that
energy is lost, not renormalised). As a BSDF, that is

    f(wi, wo) |cos theta_o| = k p_n(wo)   for wo above the surface,

which is what Mitsuba's `BSDF.eval` returns (the BSDF times the cosine).
Sampling draws wo from p_n itself (cos alpha = u^(1 / (n + 1)) about R), so
the sample weight f |cos| / pdf is k where wo lies above the surface and 0
where it does not. It is one-sided, reflecting on the side of the shading
normal: `translate.py` wraps it in Mitsuba's `twosided`, as our shading
uses the side a ray arrives from.

Written from the formulas above, independently of the Rust code, so that the
comparison checks chapter 3's estimators as well as the translation.
"""

import math


def register(mi, dr):
    """Registers the plugin `phong_lobe` (properties `weight`, an rgb
    colour, and `exponent`, a float) with the current Mitsuba variant."""

    class PhongLobe(mi.BSDF):
        def __init__(self, props):
            mi.BSDF.__init__(self, props)
            self.weight = mi.Color3f(props["weight"])
            self.exponent = float(props["exponent"])
            reflection = mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide
            self.m_components = [reflection]
            self.m_flags = reflection

        def both_above(self, si, wo):
            # Light arrives and leaves on the side of the shading normal.
            return (mi.Frame3f.cos_theta(si.wi) > 0) & (mi.Frame3f.cos_theta(wo) > 0)

        def mirror_axis(self, si):
            # R = 2 (wi . n) n - wi, with n = +z in the local frame.
            return mi.Vector3f(-si.wi.x, -si.wi.y, si.wi.z)

        def lobe_pdf(self, axis, wo):
            cos_alpha = dr.maximum(dr.dot(wo, axis), 0.0)
            n = self.exponent
            return (n + 1.0) / (2.0 * math.pi) * dr.power(cos_alpha, n)

        def sample(self, ctx, si, sample1, sample2, active=True):
            axis = self.mirror_axis(si)
            n = self.exponent
            cos_alpha = dr.power(sample2.x, 1.0 / (n + 1.0))
            sin_alpha = dr.safe_sqrt(1.0 - cos_alpha * cos_alpha)
            sin_phi, cos_phi = dr.sincos(2.0 * math.pi * sample2.y)
            local = mi.Vector3f(sin_alpha * cos_phi, sin_alpha * sin_phi, cos_alpha)
            wo = mi.Frame3f(axis).to_world(local)
            above = self.both_above(si, wo)
            bs = mi.BSDFSample3f()
            bs.wo = wo
            bs.pdf = dr.select(above, self.lobe_pdf(axis, wo), 0.0)
            bs.eta = 1.0
            bs.sampled_type = mi.UInt32(+mi.BSDFFlags.GlossyReflection)
            bs.sampled_component = mi.UInt32(0)
            valid = active & above & (bs.pdf > 0)
            return bs, dr.select(valid, self.weight, mi.Color3f(0.0))

        def eval(self, ctx, si, wo, active=True):
            above = self.both_above(si, wo)
            value = self.weight * self.lobe_pdf(self.mirror_axis(si), wo)
            return dr.select(active & above, value, mi.Color3f(0.0))

        def pdf(self, ctx, si, wo, active=True):
            above = self.both_above(si, wo)
            return dr.select(active & above, self.lobe_pdf(self.mirror_axis(si), wo), 0.0)

        def eval_pdf(self, ctx, si, wo, active=True):
            return self.eval(ctx, si, wo, active), self.pdf(ctx, si, wo, active)

        def traverse(self, callback):
            pass

        def to_string(self):
            return f"PhongLobe[weight={self.weight}, exponent={self.exponent}]"

    mi.register_bsdf("phong_lobe", lambda props: PhongLobe(props))
