// enginebench: the slice system's step per cut (cut + spawn + hull colliders +
// Bullet bodies) on the game assets, as the demo runs it. Medians over runs,
// each on a fresh registry and physics world.
//
//   enginebench [--runs N]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "freecut/engine/camera.h"
#include "freecut/engine/physics.h"
#include "freecut/engine/scene.h"
#include "freecut/engine/slice.h"

namespace {

using namespace freecut::engine;

struct Sample {
    double total = 0.0, prepare = 0.0, cut = 0.0, spawn = 0.0, bodies = 0.0;
    std::size_t pieces = 0, hullPoints = 0, maxHullPoints = 0, hulls = 0;
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

CameraView camera() {
    CameraView view;
    view.eye = {0.4, 1.6, 2.4};
    view.target = {0.0, 1.0, 0.0};
    return view;
}

/// A screen line through the view centre (offset per stroke so recursive strokes do not share a point).
freecut::Stroke line(int k) {
    freecut::Stroke stroke;
    stroke.kind = freecut::Stroke::Kind::Screen;
    stroke.screen.camera = camera();
    stroke.screen.mode = freecut::StrokeMode::Line;
    const double angle = std::numbers::pi * (k + 0.37) / 8.0;
    const glm::dvec2 centre(610.0 + 9.0 * k, 380.0 - 7.0 * k);
    const glm::dvec2 half = 380.0 * glm::dvec2(std::cos(angle), std::sin(angle));
    stroke.screen.points = {centre - half, centre + half};
    return stroke;
}

void add(Sample& sample, const SliceCut& cut) {
    sample.total += cut.totalMs;
    sample.prepare += cut.prepareMs;
    sample.cut += cut.cutMs;
    sample.spawn += cut.spawnMs;
    sample.bodies += cut.bodyMs;
    sample.pieces += cut.pieces.size();
    for (std::size_t n : cut.hullPoints) {
        sample.hullPoints += n;
        sample.maxHullPoints = std::max(sample.maxHullPoints, n);
    }
    for (std::size_t n : cut.hulls) sample.hulls += n;
}

/// `strokes` strokes on a fresh scene; one sample per entity cut.
bool run(const std::string& asset, int strokes, std::vector<Sample>& samples) {
    Registry registry;
    PhysicsWorld physics;
    SpawnDesc desc;
    desc.transform.position = {0.0f, 1.0f, 0.0f};
    const SpawnResult spawned =
        spawnSliceableFile(registry, std::string(FREECUT_SOURCE_DIR) + "/assets/" + asset, desc);
    if (spawned.status != PhysicalMeshStatus::Ok) {
        std::fprintf(stderr, "enginebench: %s\n", spawned.message.c_str());
        return false;
    }
    for (int k = 0; k < strokes; ++k) {
        const SliceReport report = sliceSystem(registry, line(k), {}, nullptr, &physics);
        registry.flush();
        for (const SliceCut& cut : report.cuts) {
            if (!cut.cut) continue;
            Sample sample;
            add(sample, cut);
            samples.push_back(sample);
        }
    }
    return true;
}

void print(const std::string& name, const std::vector<Sample>& samples) {
    auto column = [&](double Sample::*field) {
        std::vector<double> values;
        for (const Sample& s : samples) values.push_back(s.*field);
        return median(values);
    };
    std::size_t pieces = 0, hull = 0, maxHull = 0, hulls = 0;
    for (const Sample& s : samples) {
        pieces += s.pieces;
        hulls += s.hulls;
        hull += s.hullPoints;
        maxHull = std::max(maxHull, s.maxHullPoints);
    }
    const double perPiece = pieces ? 1.0 / double(pieces) : 0.0;
    std::printf("%-22s %6zu %9.2f %9.2f %9.2f %9.2f %9.2f %7.1f %9.1f %6zu\n", name.c_str(), samples.size(),
                column(&Sample::total), column(&Sample::prepare), column(&Sample::cut), column(&Sample::spawn), column(&Sample::bodies),
                double(hulls) * perPiece, double(hull) * perPiece, maxHull);
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 10;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--runs" && i + 1 < argc) {
            runs = std::max(1, std::atoi(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: enginebench [--runs N]\n");
            return 2;
        }
    }
    std::printf(
        "slice system step per entity cut, ms (median over cuts); hulls and hull points per piece (mean; max points of "
        "a piece)\n");
    std::printf("%-22s %6s %9s %9s %9s %9s %9s %7s %9s %6s\n", "scene", "cuts", "total", "prepare", "cut", "spawn", "bodies", "hulls",
                "points", "max");
    struct Scene {
        const char* name;
        const char* asset;
        int strokes;
    };
    for (const Scene scene : {Scene{"box-3k, 1 stroke", "box-3k.glb", 1}, Scene{"knot, 1 stroke", "knot.glb", 1},
                              Scene{"knot, 8 recursive", "knot.glb", 8}}) {
        std::vector<Sample> samples;
        for (int r = 0; r < runs; ++r) {
            if (!run(scene.asset, scene.strokes, samples)) return 1;
        }
        print(scene.name, samples);
    }
    return 0;
}
