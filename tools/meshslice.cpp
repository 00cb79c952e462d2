// meshslice INPUT --stroke STROKE.json [-o OUT.glb] [--report REPORT.json]
//           [--tolerance X] [--resolution N] [--repeat N] [--no-draco]
//
// Cuts a mesh file with the strokes of a stroke file (applied in order, each
// to every piece the earlier ones made) and writes the pieces and a report.
// Exit codes: 0 cut and written; 1 bad input (nothing written); 2 usage;
// 3 valid input but nothing was cut (the report says why; no mesh written).

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "freecut/cut/cut.h"
#include "freecut/gltf/gltf.h"
#include "freecut/io/mesh_io.h"
#include "freecut/io/stroke_io.h"

namespace {

using freecut::CutResult;
using freecut::CutStatus;
using Json = nlohmann::ordered_json;

constexpr int kExitCut = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNothingCut = 3;

struct Arguments {
    std::string input;
    std::string strokeFile;
    std::string output;
    std::string report;
    std::optional<double> tolerance;
    int resolution = 0;
    int repeat = 0;
    bool draco = true;
};

void printUsage(std::FILE* to) {
    std::fprintf(to,
                 "usage: meshslice INPUT --stroke STROKE.json [-o OUT.glb] [--report REPORT.json]\n"
                 "                 [--tolerance X] [--resolution N] [--repeat N] [--no-draco]\n"
                 "  --tolerance X   B-spline fitting tolerance (pixels for screen strokes, world units\n"
                 "                  for world strokes), overriding the stroke file's\n"
                 "  --resolution N  cap grid resolution (N x N samples over the cap's domain; 0 = automatic)\n"
                 "  --repeat N      run each cut N more times after the first and report median times\n"
                 "  --no-draco      write plain glTF accessors instead of Draco-compressed geometry\n");
}

template <typename T>
bool parseNumber(const std::string& text, T& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

// Returns the usage error, or an empty string.
std::string parseArguments(int argc, char** argv, Arguments& args) {
    std::vector<std::string> list(argv + 1, argv + argc);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string& a = list[i];
        auto value = [&](const char* flag) -> std::optional<std::string> {
            if (i + 1 >= list.size()) return std::nullopt;
            (void)flag;
            return list[++i];
        };
        if (a == "--stroke" || a == "-o" || a == "--output" || a == "--report" || a == "--tolerance" ||
            a == "--resolution" || a == "--repeat") {
            const std::optional<std::string> v = value(a.c_str());
            if (!v) return a + " needs a value";
            if (a == "--stroke") args.strokeFile = *v;
            if (a == "-o" || a == "--output") args.output = *v;
            if (a == "--report") args.report = *v;
            double number = 0.0;
            if (a == "--tolerance") {
                if (!parseNumber(*v, number) || !(number >= 0.0)) return "--tolerance needs a number >= 0";
                args.tolerance = number;
            }
            if (a == "--resolution" && (!parseNumber(*v, args.resolution) || args.resolution < 0)) {
                return "--resolution needs an integer >= 0";
            }
            if (a == "--repeat" && (!parseNumber(*v, args.repeat) || args.repeat < 0)) {
                return "--repeat needs an integer >= 0";
            }
        } else if (a == "--no-draco") {
            args.draco = false;
        } else if (!a.empty() && a[0] == '-') {
            return "unknown option " + a;
        } else if (args.input.empty()) {
            args.input = a;
        } else {
            return "more than one input mesh (" + args.input + ", " + a + ")";
        }
    }
    if (args.input.empty()) return "no input mesh";
    if (args.strokeFile.empty()) return "no --stroke file";
    return {};
}

void applyTolerance(freecut::Stroke& stroke, double tolerance) {
    if (stroke.kind == freecut::Stroke::Kind::Screen) {
        stroke.screen.tolerancePx = tolerance;
    } else {
        stroke.world.tolerance = tolerance;
    }
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// One cut of one piece, repeated for timing; the first result is kept. The
// mesh is prepared once, as a game does when it loads the mesh.
CutResult timedCut(const freecut::Mesh& mesh, const freecut::Stroke& stroke, const freecut::CutOptions& options,
                   int repeat) {
    const freecut::PreparedMesh prepared = freecut::prepareMesh(mesh);
    CutResult first = freecut::cutMesh(mesh, prepared, stroke, options);
    if (repeat <= 0) return first;
    std::vector<std::vector<double>> samples(7);
    for (int r = 0; r < repeat; ++r) {
        const CutResult again = freecut::cutMesh(mesh, prepared, stroke, options);
        const freecut::StageTimings& ms = again.stats.ms;
        const double values[7] = {ms.ruledSurface, ms.candidates, ms.intersection, ms.split, ms.caps, ms.merge, ms.total};
        for (int k = 0; k < 7; ++k) samples[k].push_back(values[k]);
    }
    freecut::StageTimings& ms = first.stats.ms;
    double* targets[7] = {&ms.ruledSurface, &ms.candidates, &ms.intersection, &ms.split, &ms.caps, &ms.merge, &ms.total};
    for (int k = 0; k < 7; ++k) *targets[k] = median(samples[k]);
    return first;
}

Json timingsJson(const freecut::StageTimings& ms) {
    return Json{{"ruled_surface", ms.ruledSurface}, {"candidates", ms.candidates}, {"intersection", ms.intersection},
                {"split", ms.split},  {"caps", ms.caps},   {"merge", ms.merge},
                {"total", ms.total}};
}

void addTimings(freecut::StageTimings& into, const freecut::StageTimings& ms) {
    into.ruledSurface += ms.ruledSurface;
    into.candidates += ms.candidates;
    into.intersection += ms.intersection;
    into.split += ms.split;
    into.caps += ms.caps;
    into.merge += ms.merge;
    into.total += ms.total;
}

struct Piece {
    freecut::Mesh mesh;
};

// Cap triangles of a piece: every triangle in the Interior slot (caps of all cuts so far).
std::size_t capTriangleCount(const freecut::Mesh& mesh) {
    std::size_t count = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) count += mesh.material(t) == freecut::MaterialSlot::Interior;
    return count;
}

// Applies one stroke to every piece; pieces it does not cut stay as they are.
Json applyStroke(std::vector<Piece>& pieces, const freecut::Stroke& stroke, const freecut::CutOptions& options,
                 int repeat, bool& anyCut) {
    std::vector<Piece> next;
    freecut::CutStats total;
    std::optional<CutResult> firstFailure;
    bool cut = false;
    for (Piece& piece : pieces) {
        CutResult result = timedCut(piece.mesh, stroke, options, repeat);
        total.candidateFaces += result.stats.candidateFaces;
        total.intersectionPoints += result.stats.intersectionPoints;
        total.degenerateFaces += result.stats.degenerateFaces;
        addTimings(total.ms, result.stats.ms);
        if (result.status != CutStatus::Cut) {
            if (!firstFailure) firstFailure = result;
            next.push_back(std::move(piece));
            continue;
        }
        cut = true;
        for (freecut::Piece& made : result.pieces) next.push_back({std::move(made.mesh)});
    }
    pieces = std::move(next);
    anyCut = anyCut || cut;
    Json entry;
    entry["status"] = cut ? "cut" : freecut::toString(firstFailure->status);
    if (!cut) entry["reason"] = firstFailure->message;
    entry["pieces"] = pieces.size();
    entry["candidate_faces"] = total.candidateFaces;
    entry["intersection_points"] = total.intersectionPoints;
    entry["degenerate_faces"] = total.degenerateFaces;
    entry["ms"] = timingsJson(total.ms);
    return entry;
}

Json piecesJson(const std::vector<Piece>& pieces) {
    Json list = Json::array();
    for (const Piece& piece : pieces) {
        const freecut::MeshReport report = freecut::analyzeMesh(piece.mesh);
        list.push_back(Json{{"triangles", report.triangles},
                            {"cap_triangles", capTriangleCount(piece.mesh)},
                            {"vertices", report.vertices},
                            {"volume", report.volume},
                            {"closed", report.closed}});
    }
    return list;
}

bool writeReport(const std::string& path, const Json& report) {
    if (path.empty()) return true;
    std::ofstream out(path);
    out << report.dump(2) << '\n';
    return static_cast<bool>(out);
}

bool writePieces(const Arguments& args, const std::vector<Piece>& pieces, Json& report) {
    if (args.output.empty()) return true;
    std::vector<freecut::gltf::ExportNode> nodes;
    for (std::size_t i = 0; i < pieces.size(); ++i) nodes.push_back({"piece_" + std::to_string(i), pieces[i].mesh, {}});
    freecut::gltf::WriteOptions options;
    // Draco encoding lands with the export issue; until then every file is
    // plain glTF and --no-draco (already accepted) changes nothing.
    options.draco = false;
    const freecut::gltf::WriteResult written = freecut::gltf::writeGlb(args.output, nodes, options);
    if (!written.ok) {
        std::fprintf(stderr, "meshslice: %s\n", written.error.c_str());
        return false;
    }
    report["output_bytes"] = written.bytes;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Arguments args;
    if (const std::string problem = parseArguments(argc, argv, args); !problem.empty()) {
        std::fprintf(stderr, "meshslice: %s\n", problem.c_str());
        printUsage(stderr);
        return kExitUsage;
    }
    freecut::io::LoadResult loaded = freecut::io::readMeshFile(args.input);
    if (!loaded.ok) {
        std::fprintf(stderr, "meshslice: %s\n", loaded.error.c_str());
        return kExitBadInput;
    }
    freecut::io::StrokeFileResult strokes = freecut::io::readStrokeFile(args.strokeFile);
    if (!strokes.ok) {
        std::fprintf(stderr, "meshslice: %s\n", strokes.error.c_str());
        return kExitBadInput;
    }
    for (freecut::Stroke& stroke : strokes.strokes) {
        if (args.tolerance) applyTolerance(stroke, *args.tolerance);
        const freecut::StrokeSurfaceResult surface = freecut::buildRuledSurface(stroke);
        if (surface.status != freecut::StrokeStatus::Ok) {
            std::fprintf(stderr, "meshslice: %s: invalid stroke: %s\n", args.strokeFile.c_str(),
                         freecut::toString(surface.status));
            return kExitBadInput;
        }
    }

    const freecut::MeshReport inputReport = freecut::analyzeMesh(loaded.mesh);
    Json report;
    report["input"] = Json{{"file", args.input},
                           {"vertices", inputReport.vertices},
                           {"triangles", inputReport.triangles},
                           {"volume", inputReport.volume},
                           {"closed", inputReport.closed}};
    freecut::CutOptions options;
    options.capResolution = args.resolution;
    std::vector<Piece> pieces{{std::move(loaded.mesh)}};
    bool anyCut = false;
    Json cuts = Json::array();
    for (const freecut::Stroke& stroke : strokes.strokes) cuts.push_back(applyStroke(pieces, stroke, options, args.repeat, anyCut));
    report["status"] = anyCut ? "cut" : cuts.front()["status"];
    report["cuts"] = std::move(cuts);
    report["pieces"] = piecesJson(pieces);
    if (anyCut && !writePieces(args, pieces, report)) return kExitBadInput;
    if (!writeReport(args.report, report)) {
        std::fprintf(stderr, "meshslice: cannot write the report %s\n", args.report.c_str());
        return kExitBadInput;
    }
    if (!anyCut) {
        std::fprintf(stderr, "meshslice: nothing was cut: %s\n", report["cuts"].front().value("reason", "").c_str());
        return kExitNothingCut;
    }
    std::printf("%s\n", report.dump().c_str());
    return kExitCut;
}
