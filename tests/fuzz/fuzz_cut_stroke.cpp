// libFuzzer harness for the whole cut: a fixed closed mesh (an icosphere, or
// a box with lattice vertices for exact degeneracies) cut by a stroke made
// from the bytes (screen or world form, any mode, points mostly in range and
// sometimes arbitrary doubles: NaN, infinities, huge). The cut must never
// crash or assert, a status other than Cut must come with no pieces, and a
// Cut with at least one. With FREECUT_FUZZ_CUT_INVARIANTS=1 in the
// environment a Cut must also keep the invariants of every cut (each piece
// closed, 2-manifold, oriented, positive volume, volumes summing to the
// input's): off by default (and in CI) while the known failures of
// test_regressions.cpp are open, which this finds within a minute
// (corpus/cut/invariant-piece-not-closed replays one).

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "freecut/cut/cut.h"
#include "primitives.h"

namespace {

using freecut::Mesh;

/// Volumes of the pieces sum to the input's to this fraction (the tests' 1e-9).
constexpr double kVolumeConservationRelative = 1e-9;
constexpr int kMaxStrokePoints = 48;

struct FixedMesh {
    Mesh mesh;
    freecut::PreparedMesh prepared;
    double volume = 0.0;
};

FixedMesh fixedMesh(Mesh mesh) {
    FixedMesh fixed{std::move(mesh), {}, 0.0};
    fixed.prepared = freecut::prepareMesh(fixed.mesh);
    fixed.volume = freecut::signedVolume(fixed.mesh);
    return fixed;
}

// Mostly a value in [lo, hi]; sometimes any double (NaN, inf, huge, denormal).
double coordinate(FuzzedDataProvider& bytes, double lo, double hi) {
    if (bytes.ConsumeIntegralInRange<int>(0, 15) == 0) return bytes.ConsumeFloatingPoint<double>();
    return bytes.ConsumeFloatingPointInRange<double>(lo, hi);
}

freecut::Stroke screenStroke(FuzzedDataProvider& bytes) {
    freecut::Stroke stroke;
    stroke.kind = freecut::Stroke::Kind::Screen;
    freecut::Camera& camera = stroke.screen.camera;
    camera.projection = bytes.ConsumeBool() ? freecut::Projection::Perspective : freecut::Projection::Orthographic;
    camera.eye = {coordinate(bytes, -0.5, 0.5), coordinate(bytes, -0.5, 0.5), coordinate(bytes, 2.0, 6.0)};
    camera.up = {0.0, 1.0, 0.0};
    camera.viewport = {800.0, 600.0};
    camera.orthoHeight = coordinate(bytes, 1.0, 6.0);
    camera.fovYDeg = coordinate(bytes, 20.0, 90.0);
    stroke.screen.mode = bytes.ConsumeBool() ? freecut::StrokeMode::Line : freecut::StrokeMode::Freeform;
    stroke.screen.interpolate = bytes.ConsumeBool();
    stroke.screen.tolerancePx = coordinate(bytes, 0.1, 4.0);
    const int points = bytes.ConsumeIntegralInRange<int>(0, kMaxStrokePoints);
    for (int i = 0; i < points; ++i) {
        stroke.screen.points.push_back({coordinate(bytes, -300.0, 1100.0), coordinate(bytes, -300.0, 900.0)});
    }
    return stroke;
}

freecut::Stroke worldStroke(FuzzedDataProvider& bytes) {
    freecut::Stroke stroke;
    stroke.kind = freecut::Stroke::Kind::World;
    stroke.world.direction = {coordinate(bytes, -0.3, 0.3), coordinate(bytes, -0.3, 0.3), -1.0};
    stroke.world.mode = bytes.ConsumeBool() ? freecut::StrokeMode::Line : freecut::StrokeMode::Freeform;
    stroke.world.interpolate = bytes.ConsumeBool();
    const int points = bytes.ConsumeIntegralInRange<int>(0, kMaxStrokePoints);
    for (int i = 0; i < points; ++i) {
        stroke.world.curve.push_back({coordinate(bytes, -3.0, 3.0), coordinate(bytes, -3.0, 3.0), 3.0});
    }
    return stroke;
}

void fail(const char* what, std::size_t piece) {
    std::fprintf(stderr, "fuzz_cut_stroke: piece %zu: %s\n", piece, what);
    std::abort();
}

void checkPieces(const FixedMesh& input, const freecut::CutResult& result) {
    if (result.status != freecut::CutStatus::Cut) {
        if (!result.pieces.empty()) fail("pieces with a status other than Cut", 0);
        return;
    }
    if (result.pieces.empty()) fail("Cut without pieces", 0);
    static const bool invariants = std::getenv("FREECUT_FUZZ_CUT_INVARIANTS") != nullptr;
    if (!invariants) return;
    double volume = 0.0;
    for (std::size_t p = 0; p < result.pieces.size(); ++p) {
        const freecut::MeshReport report = freecut::analyzeMesh(result.pieces[p].mesh);
        if (!report.closed) fail("not closed", p);
        if (!report.manifold) fail("not 2-manifold", p);
        if (!report.oriented) fail("not oriented", p);
        if (!(report.volume > 0.0)) fail("volume not positive", p);
        volume += report.volume;
    }
    if (std::abs(volume - input.volume) > kVolumeConservationRelative * std::abs(input.volume)) {
        fail("volumes do not sum to the input's", result.pieces.size());
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const FixedMesh sphere = fixedMesh(freecut::test::makeIcosphere(1.0, 2));
    static const FixedMesh box = fixedMesh(freecut::test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 2));
    FuzzedDataProvider bytes(data, size);
    const FixedMesh& input = bytes.ConsumeBool() ? box : sphere;
    const freecut::Stroke stroke = bytes.ConsumeBool() ? worldStroke(bytes) : screenStroke(bytes);
    checkPieces(input, freecut::cutMesh(input.mesh, input.prepared, stroke));
    return 0;
}
