// slicebench [--scene NAME] [--stroke freeform|straight] [--runs N] [--timing-only] [--serial] [--csv FILE] [--sweep FILE]
//
// The paper's Table 2 (milliseconds per stage, candidate faces) and Table 3
// (intersection points and degenerate faces against the same curve
// discretised into 30 and 100 segments), plus Figure 17 (PCI+LLI against the
// general Newton line–surface solve in the intersection stage, both on one
// thread with caps off: the methods are compared, not the threads), on fixed
// scenes: the meshes of ../shared/meshes and the project's assets, each with
// a freeform and a straight stroke from tools/bench/. Medians of N runs after
// one warm-up; a progress line on stderr; Markdown on stdout. Peak memory
// of a cut: heap bytes in use at its peak beyond those before it (the pieces
// it returns included), counted by memory_meter. The last column times the
// mesh's one prepareMesh (welding, split topology, candidates' tree), which
// a cut's total leaves out.
//
// --sweep FILE instead cuts UV spheres of 1k to 1M triangles (the generator
// of assets/sphere-hi.glb) with the sphere-hi freeform stroke and writes the
// medians per size as CSV (plotted by tools/bench/scaling.gnuplot).
//
// --timing-only runs just the warm-up and the timed cuts of Table 2 (no
// peak memory, no baselines), so that a profiler sees the cut alone:
//   valgrind --tool=callgrind slicebench --scene armadillo --stroke freeform --runs 1 --timing-only
//
// The cut builds its caps on a second thread beside the split
// (CutOptions::parallel): a stage's time is its own, so split + caps can
// exceed what they add to the total. --serial cuts on one thread, for the
// comparison; "CPU total" is both threads' CPU time.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "freecut/cut/cut.h"
#include "freecut/cut/repair.h"
#include "freecut/io/mesh_io.h"
#include "freecut/io/stroke_io.h"

#include "assetgen/shapes.h"
#include "memory_meter.h"

namespace {

using freecut::CutOptions;
using freecut::CutResult;
using freecut::StageTimings;

constexpr int kDefaultRuns = 20;
constexpr int kCoarseSegments = 30;
constexpr int kFineSegments = 100;

struct Arguments {
    std::string scene;
    int runs = kDefaultRuns;
    std::string csv;
    std::string sweep;
    std::string stroke;        ///< empty: both kinds
    bool timingOnly = false;
    bool serial = false;  ///< CutOptions::parallel = false
};

struct Spread {
    double median = 0.0, min = 0.0, max = 0.0;
};

Spread spreadOf(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return {n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]), values.front(), values.back()};
}

struct StageSpreads {
    Spread ruledSurface, candidates, intersection, split, caps, merge, total;
    /// The same cuts' CPU time (the process's: the cut's helper thread
    /// included): on a shared machine it leaves out the time other processes
    /// held the cores.
    Spread cpu;
};

double processCpuMilliseconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return 1e3 * double(now.tv_sec) + 1e-6 * double(now.tv_nsec);
}

struct Row {
    std::string scene, stroke, status;
    std::size_t triangles = 0, candidates = 0, points = 0, degenerate = 0, pieces = 0;
    std::size_t meshBytes = 0, peakBytes = 0;
    double prepareMs = 0.0;  ///< prepareMesh, once per mesh (not in the cut's total)
    StageSpreads ms;
    std::size_t points30 = 0, points100 = 0, degenerate30 = 0, degenerate100 = 0;
    double pciIntersectionMs = 0.0;     ///< Figure 17: the intersection stage on one thread, caps off
    double newtonIntersectionMs = 0.0;  ///< the same with the Newton solve
    std::size_t newtonPoints = 0;
};

using freecut::bench::meshBytes;
using freecut::bench::peakCutBytes;

// The surface of the same curve sampled at n + 1 points and joined by lines.
freecut::RuledSurface discretised(const freecut::RuledSurface& surface, int segments) {
    std::vector<glm::dvec3> points;
    for (int i = 0; i <= segments; ++i) points.push_back(freecut::evaluate(surface.curve, double(i) / segments));
    freecut::BSpline polyline = freecut::makeUniformBSpline(points, 1);
    return surface.kind == freecut::SurfaceKind::Cylinder ? freecut::makeCylinder(std::move(polyline), surface.direction)
                                                          : freecut::makeCone(std::move(polyline), surface.apex);
}

StageSpreads timeCuts(const freecut::Mesh& mesh, const freecut::PreparedMesh& prepared, const freecut::Stroke& stroke,
                      const CutOptions& options, int runs) {
    std::vector<double> stages[7], cpu;
    (void)freecut::cutMesh(mesh, prepared, stroke, options);  // warm-up
    for (int r = 0; r < runs; ++r) {
        const double cpuStart = processCpuMilliseconds();
        const StageTimings ms = freecut::cutMesh(mesh, prepared, stroke, options).stats.ms;
        cpu.push_back(processCpuMilliseconds() - cpuStart);
        const double values[7] = {ms.ruledSurface, ms.candidates, ms.intersection, ms.split, ms.caps, ms.merge, ms.total};
        for (int k = 0; k < 7; ++k) stages[k].push_back(values[k]);
    }
    return {spreadOf(stages[0]), spreadOf(stages[1]), spreadOf(stages[2]), spreadOf(stages[3]),
            spreadOf(stages[4]), spreadOf(stages[5]), spreadOf(stages[6]), spreadOf(cpu)};
}

double medianIntersectionMs(const freecut::Mesh& mesh, const freecut::PreparedMesh& prepared,
                            const freecut::RuledSurface& surface, const CutOptions& options, int runs,
                            std::size_t& points) {
    std::vector<double> values;
    for (int r = 0; r < runs; ++r) {
        const CutResult result = freecut::cutMesh(mesh, prepared, surface, options);
        values.push_back(result.stats.ms.intersection);
        points = result.stats.intersectionPoints;
    }
    return spreadOf(values).median;
}

Row benchScene(const std::string& scene, const std::string& strokeName, const freecut::Mesh& mesh,
               const freecut::Stroke& stroke, int runs, bool timingOnly, const CutOptions& options) {
    Row row;
    row.scene = scene;
    row.stroke = strokeName;
    row.triangles = mesh.triangleCount();
    const auto prepareStart = std::chrono::steady_clock::now();
    const freecut::PreparedMesh prepared = freecut::prepareMesh(mesh);
    row.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - prepareStart).count();
    const CutResult first = freecut::cutMesh(mesh, prepared, stroke, options);
    row.status = freecut::toString(first.status);
    row.candidates = first.stats.candidateFaces;
    row.points = first.stats.intersectionPoints;
    row.degenerate = first.stats.degenerateFaces;
    row.pieces = first.pieces.size();
    if (first.status != freecut::CutStatus::Cut) return row;
    row.ms = timeCuts(mesh, prepared, stroke, options, runs);
    if (timingOnly) return row;
    row.meshBytes = meshBytes(mesh);
    row.peakBytes = peakCutBytes(mesh, prepared, stroke, options);

    const freecut::StrokeSurfaceResult surface = freecut::buildRuledSurface(stroke);
    for (int segments : {kCoarseSegments, kFineSegments}) {
        const CutResult polyline = freecut::cutMesh(mesh, prepared, discretised(surface.surface, segments), options);
        (segments == kCoarseSegments ? row.points30 : row.points100) = polyline.stats.intersectionPoints;
        (segments == kCoarseSegments ? row.degenerate30 : row.degenerate100) = polyline.stats.degenerateFaces;
    }
    // The methods are compared, not the threads: both on the cutting thread alone.
    CutOptions pci = options;
    pci.caps = false;
    pci.parallel = false;
    std::size_t pciPoints = 0;
    row.pciIntersectionMs = medianIntersectionMs(mesh, prepared, surface.surface, pci, runs, pciPoints);
    CutOptions newton = pci;
    newton.newtonIntersection = true;
    row.newtonIntersectionMs = medianIntersectionMs(mesh, prepared, surface.surface, newton, std::max(3, runs / 4), row.newtonPoints);
    return row;
}

std::string fixed(double value, int digits = 2) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return buffer;
}

void printTables(const std::vector<Row>& rows, int runs, bool timingOnly) {
    std::printf("## Table 2: milliseconds per stage (median of %d, [min-max] for the total)\n\n", runs);
    std::printf("| scene | stroke | triangles | candidate faces | ruled surface | candidates | intersection | split | caps | merge | total | CPU total | tris/ms | pieces | peak MiB | peak / mesh | prepareMesh ms |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows) {
        if (r.status != "cut") {
            std::printf("| %s | %s | %zu | %zu | %s | | | | | | | | | | | | |\n", r.scene.c_str(), r.stroke.c_str(), r.triangles, r.candidates, r.status.c_str());
            continue;
        }
        const StageSpreads& m = r.ms;
        std::printf("| %s | %s | %zu | %zu | %s | %s | %s | %s | %s | %s | %s [%s-%s] | %s | %s | %zu | %s | %s | %s |\n", r.scene.c_str(),
                    r.stroke.c_str(), r.triangles, r.candidates, fixed(m.ruledSurface.median).c_str(),
                    fixed(m.candidates.median).c_str(), fixed(m.intersection.median).c_str(), fixed(m.split.median).c_str(),
                    fixed(m.caps.median).c_str(), fixed(m.merge.median).c_str(), fixed(m.total.median).c_str(),
                    fixed(m.total.min).c_str(), fixed(m.total.max).c_str(), fixed(m.cpu.median).c_str(),
                    fixed(double(r.triangles) / m.total.median, 0).c_str(), r.pieces,
                    fixed(double(r.peakBytes) / double(1 << 20)).c_str(),
                    fixed(double(r.peakBytes) / double(std::max<std::size_t>(r.meshBytes, 1))).c_str(),
                    fixed(r.prepareMs, 1).c_str());
    }
    if (timingOnly) return;
    std::printf("\n## Table 3: boundary quality on the same curve, and Figure 17: intersection stage, PCI+LLI vs Newton\n\n");
    std::printf("| scene | stroke | points: freecut | 30 segments | 100 segments | degenerate: freecut | 30 seg. | 100 seg. | intersection ms: PCI+LLI | Newton | speed-up | Newton points |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows) {
        if (r.status != "cut") continue;
        std::printf("| %s | %s | %zu | %zu | %zu | %zu | %zu | %zu | %s | %s | %sx | %zu |\n", r.scene.c_str(), r.stroke.c_str(), r.points,
                    r.points30, r.points100, r.degenerate, r.degenerate30, r.degenerate100,
                    fixed(r.pciIntersectionMs, 3).c_str(), fixed(r.newtonIntersectionMs, 3).c_str(),
                    fixed(r.newtonIntersectionMs / std::max(r.pciIntersectionMs, 1e-9), 1).c_str(), r.newtonPoints);
    }
}

bool writeCsv(const std::string& path, const std::vector<Row>& rows) {
    std::ofstream out(path);
    out << "scene,stroke,status,triangles,candidates,points,degenerate,pieces,ruled_surface_ms,candidates_ms,"
           "intersection_ms,split_ms,caps_ms,merge_ms,total_ms,total_min_ms,total_max_ms,points_30,points_100,"
           "degenerate_30,degenerate_100,newton_intersection_ms,mesh_bytes,peak_bytes,cpu_total_ms,prepare_ms,"
           "serial_intersection_ms\n";
    for (const Row& r : rows) {
        const StageSpreads& m = r.ms;
        out << r.scene << ',' << r.stroke << ',' << r.status << ',' << r.triangles << ',' << r.candidates << ',' << r.points << ','
            << r.degenerate << ',' << r.pieces << ',' << m.ruledSurface.median << ',' << m.candidates.median << ','
            << m.intersection.median << ',' << m.split.median << ',' << m.caps.median << ',' << m.merge.median << ','
            << m.total.median << ',' << m.total.min << ',' << m.total.max << ',' << r.points30 << ',' << r.points100 << ','
            << r.degenerate30 << ',' << r.degenerate100 << ',' << r.newtonIntersectionMs << ',' << r.meshBytes << ','
            << r.peakBytes << ',' << m.cpu.median << ',' << r.prepareMs << ',' << r.pciIntersectionMs << '\n';
    }
    return static_cast<bool>(out);
}

int parseArguments(int argc, char** argv, Arguments& args) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--timing-only") {
            args.timingOnly = true;
        } else if (a == "--serial") {
            args.serial = true;
        } else if ((a == "--scene" || a == "--stroke" || a == "--runs" || a == "--csv" || a == "--sweep") && i + 1 < argc) {
            const std::string v = argv[++i];
            if (a == "--scene") args.scene = v;
            if (a == "--stroke") {
                if (v != "freeform" && v != "straight") return 2;
                args.stroke = v;
            }
            if (a == "--csv") args.csv = v;
            if (a == "--sweep") args.sweep = v;
            if (a == "--runs") {
                const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), args.runs);
                if (ec != std::errc() || ptr != v.data() + v.size() || args.runs < 1) return 2;
            }
        } else {
            std::fprintf(stderr,
                         "usage: slicebench [--scene NAME] [--stroke freeform|straight] [--runs N] [--timing-only] [--serial] "
                         "[--csv FILE] [--sweep FILE]\n");
            return 2;
        }
    }
    return 0;
}

// Latitude bands of the sweep's UV spheres (2 * bands longitude slices, so
// 4 * bands^2 triangles): about 1k, 2k, 4k, ... 1M triangles.
constexpr int kSweepBands[] = {16, 23, 32, 45, 64, 91, 128, 181, 256, 362, 512};
constexpr double kSweepRadius = 0.5;  // assets/sphere-hi.glb's radius, which its stroke is drawn for

int runSweep(const std::filesystem::path& root, const Arguments& args) {
    const auto strokes = freecut::io::readStrokeFile((root / "tools/bench/sphere-hi-freeform.json").string());
    if (!strokes.ok) {
        std::fprintf(stderr, "slicebench: %s\n", strokes.error.c_str());
        return 1;
    }
    std::ofstream out(args.sweep);
    CutOptions options;
    options.parallel = !args.serial;
    out << "triangles,candidates,split_ms,caps_ms,merge_ms,total_ms,total_min_ms,total_max_ms,mesh_bytes,peak_bytes,"
           "cpu_total_ms\n";
    for (const int bands : kSweepBands) {
        const freecut::Mesh mesh = freecut::assetgen::makeUvSphere(kSweepRadius, bands, 2 * bands);
        std::fprintf(stderr, "\rslicebench: sweep %zu triangles          ", mesh.triangleCount());
        const freecut::PreparedMesh prepared = freecut::prepareMesh(mesh);
        const freecut::Stroke& stroke = strokes.strokes.front();
        const CutResult first = freecut::cutMesh(mesh, prepared, stroke, options);
        if (first.status != freecut::CutStatus::Cut) {
            std::fprintf(stderr, "\nslicebench: sweep at %zu triangles: %s\n", mesh.triangleCount(), first.message.c_str());
            return 1;
        }
        const StageSpreads ms = timeCuts(mesh, prepared, stroke, options, args.runs);
        out << mesh.triangleCount() << ',' << first.stats.candidateFaces << ',' << ms.split.median << ','
            << ms.caps.median << ',' << ms.merge.median << ',' << ms.total.median << ',' << ms.total.min << ','
            << ms.total.max << ',' << meshBytes(mesh) << ',' << peakCutBytes(mesh, prepared, stroke, options)
            << ',' << ms.cpu.median << '\n';
    }
    std::fprintf(stderr, "\n");
    if (!out) {
        std::fprintf(stderr, "slicebench: cannot write %s\n", args.sweep.c_str());
        return 1;
    }
    return 0;
}

}  // namespace

// The bench times the cut, not the kernel: glibc gives a large freed block
// back to the system (and takes fresh, faulting pages for the next cut) by
// thresholds that adapt to earlier frees, so a sweep of growing meshes paid
// page faults on every cut (sphere 130k: split 23.6 ms against 4.6 ms with
// warm pages). Fixed thresholds keep the warm-up's pages, as a game's
// allocator keeps its heap. The first cut into fresh memory is slower.
void keepFreedMemory() {
    constexpr int kMmapThreshold = 32 << 20;  // glibc's largest: blocks up to 32 MiB come from the heap
    mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
    mallopt(M_TRIM_THRESHOLD, 2 * kMmapThreshold);
}

int main(int argc, char** argv) {
    keepFreedMemory();
    Arguments args;
    if (const int usage = parseArguments(argc, argv, args); usage != 0) return usage;
    const std::filesystem::path root = FREECUT_SOURCE_DIR;
    if (!args.sweep.empty()) return runSweep(root, args);
    std::ifstream scenesFile(root / "tools/bench/scenes.json");
    const nlohmann::json scenes = nlohmann::json::parse(scenesFile, nullptr, false);
    if (scenes.is_discarded()) {
        std::fprintf(stderr, "slicebench: cannot read tools/bench/scenes.json\n");
        return 1;
    }
    CutOptions options;
    options.parallel = !args.serial;
    std::vector<Row> rows;
    std::size_t index = 0;
    for (const auto& [scene, path] : scenes.items()) {
        ++index;
        if (!args.scene.empty() && scene != args.scene) continue;
        freecut::io::LoadResult mesh = freecut::io::readMeshFile((root / path.get<std::string>()).string());
        if (!mesh.ok) {
            std::fprintf(stderr, "slicebench: skipping %s: %s\n", scene.c_str(), mesh.error.c_str());
            continue;
        }
        // A game repairs a mesh's safe defects once, when it loads it (dragon-100k's doubled face).
        (void)freecut::repairAtLoad(mesh.mesh);
        for (const std::string kind : {"freeform", "straight"}) {
            if (!args.stroke.empty() && kind != args.stroke) continue;
            std::fprintf(stderr, "\rslicebench: %zu/%zu %s (%s)          ", index, scenes.size(), scene.c_str(), kind.c_str());
            const auto strokes = freecut::io::readStrokeFile((root / "tools/bench" / (scene + "-" + kind + ".json")).string());
            if (!strokes.ok) {
                std::fprintf(stderr, "\nslicebench: %s\n", strokes.error.c_str());
                return 1;
            }
            rows.push_back(benchScene(scene, kind, mesh.mesh, strokes.strokes.front(), args.runs, args.timingOnly, options));
        }
    }
    std::fprintf(stderr, "\n");
    printTables(rows, args.runs, args.timingOnly);
    if (!args.csv.empty() && !writeCsv(args.csv, rows)) {
        std::fprintf(stderr, "slicebench: cannot write %s\n", args.csv.c_str());
        return 1;
    }
    return 0;
}
