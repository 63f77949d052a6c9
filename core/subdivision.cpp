#include "subdivision.h"

#include <array>

#include "decoupled.h"
#include "screw.h"

namespace motionlab {

namespace {

struct SchemeName {
    Scheme scheme;
    std::string_view name;
};
constexpr std::array<SchemeName, 5> kSchemeNames{{
    {Scheme::Polyscrew, "polyscrew"},
    {Scheme::FourPoint, "fourpoint"},
    {Scheme::Jarek, "jarek"},
    {Scheme::BSpline, "bspline"},
    {Scheme::JSpline, "jspline"},
}};

using Blend = Pose (*)(const Pose& a, double t, const Pose& b);

Pose decoupledBlend(const Pose& a, double t, const Pose& b) {
    return interpolateDecoupled(a, b, t);
}

Blend blendFor(Interpolation interpolation) {
    return interpolation == Interpolation::Screw ? screwBlend : decoupledBlend;
}

}  // namespace

std::string_view schemeName(Scheme scheme) {
    for (const SchemeName& entry : kSchemeNames)
        if (entry.scheme == scheme) return entry.name;
    return kSchemeNames[0].name;
}

std::optional<Scheme> schemeFromName(std::string_view name) {
    for (const SchemeName& entry : kSchemeNames)
        if (entry.name == name) return entry.scheme;
    return std::nullopt;
}

double tweakParameter(const SubdivisionSettings& settings) {
    switch (settings.scheme) {
        case Scheme::FourPoint:
            return kFourPointS;
        case Scheme::Jarek:
            return kJarekS;
        case Scheme::BSpline:
            return kBSplineS;
        case Scheme::JSpline:
            return settings.s;
        case Scheme::Polyscrew:
            break;
    }
    return kFourPointS;
}

void subdivideOnce(std::span<const Pose> v, bool closed, double s, Interpolation interpolation,
                   std::vector<Pose>& out) {
    const std::size_t n = v.size();
    if (n < 2) {
        out.assign(v.begin(), v.end());
        return;
    }
    const Blend S = blendFor(interpolation);
    const std::size_t edges = closed ? n : n - 1;
    const std::size_t count = closed ? 2 * n : 2 * n - 1;
    out.resize(count);

    // Neighbours of the ends of an open motion: the end screws extrapolated one step back.
    Pose before, after;
    if (!closed) {
        before = S(v[0], -1.0, v[1]);
        after = S(v[n - 1], -1.0, v[n - 2]);
    }
    // v[i] for i in [-1, n + 1], wrapping (closed) or through the phantoms (open).
    const auto at = [&](std::ptrdiff_t i) -> const Pose& {
        if (closed)
            return v[static_cast<std::size_t>((i + static_cast<std::ptrdiff_t>(n)) %
                                              static_cast<std::ptrdiff_t>(n))];
        if (i < 0) return before;
        if (i >= static_cast<std::ptrdiff_t>(n)) return after;
        return v[static_cast<std::size_t>(i)];
    };

    // Split: M_ij = S(V_i, 1/2, V_j), kept in the edge slots until the edge poses replace them.
    for (std::size_t e = 0; e < edges; ++e) {
        out[2 * e + 1] = S(v[e], 0.5, at(static_cast<std::ptrdiff_t>(e) + 1));
    }
    // Vertices: V_j' = S(V_j, s/2, S(M_ij, 1/2, M_jk)); the ends of an open motion stay.
    for (std::size_t j = 0; j < n; ++j) {
        if (s == 0.0 || (!closed && (j == 0 || j == n - 1))) {
            out[2 * j] = v[j];
            continue;
        }
        const Pose& previousMid = out[(2 * j + count - 1) % count];
        const Pose& nextMid = out[2 * j + 1];
        out[2 * j] = S(v[j], 0.5 * s, S(previousMid, 0.5, nextMid));
    }
    // Edges: F_ij = S(S(V_h, 1/2, V_k), 9/8, M_ij) and E_ij = S(F_ij, s, M_ij). For s = 1
    // (B-spline) E_ij = M_ij, already in place.
    if (s == 1.0) return;
    for (std::size_t e = 0; e < edges; ++e) {
        const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(e);
        Pose& mid = out[2 * e + 1];
        const Pose f = S(S(at(i - 1), 0.5, at(i + 2)), 1.125, mid);
        mid = s == 0.0 ? f : S(f, s, mid);
    }
}

std::size_t refinedPoseCount(std::size_t keyPoses, bool closed,
                             const SubdivisionSettings& settings) {
    if (keyPoses < 2 || settings.scheme == Scheme::Polyscrew) return keyPoses;
    const std::size_t scale = std::size_t{1} << settings.levels;
    return closed ? keyPoses * scale : (keyPoses - 1) * scale + 1;
}

void subdivide(std::span<const Pose> keyPoses, bool closed, const SubdivisionSettings& settings,
               Interpolation interpolation, std::vector<Pose>& out,
               SubdivisionWorkspace& workspace) {
    const int levels = settings.scheme == Scheme::Polyscrew ? 0 : settings.levels;
    if (levels <= 0 || keyPoses.size() < 2) {
        out.assign(keyPoses.begin(), keyPoses.end());
        return;
    }
    if (!closed && keyPoses.size() == 2) {
        // Every J_s rule keeps two points on their line; for two poses the refined poses are the
        // one screw (or lerp + slerp) between them, evenly sampled. The general rules would
        // average phantom poses three steps apart, which wraps past a half-turn as soon as the
        // two key poses differ by more than pi/3.
        const std::size_t count = refinedPoseCount(2, false, settings);
        out.resize(count);
        const Blend S = blendFor(interpolation);
        for (std::size_t i = 0; i < count; ++i) {
            out[i] = S(keyPoses[0], static_cast<double>(i) / static_cast<double>(count - 1),
                       keyPoses[1]);
        }
        return;
    }
    const double s = tweakParameter(settings);
    // Alternate between out and the scratch buffer so that the last level lands in out.
    std::vector<Pose>* target = levels % 2 == 1 ? &out : &workspace.scratch;
    std::vector<Pose>* other = levels % 2 == 1 ? &workspace.scratch : &out;
    subdivideOnce(keyPoses, closed, s, interpolation, *target);
    for (int level = 1; level < levels; ++level) {
        std::swap(target, other);
        subdivideOnce(*other, closed, s, interpolation, *target);
    }
}

}  // namespace motionlab
