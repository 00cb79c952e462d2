// meshslice INPUT --stroke STROKE.json [-o OUT.glb | -o DIR/ [--format stl|obj|glb]]
//           [--report REPORT.json] [--tolerance X] [--resolution N] [--repeat N]
//           [--no-draco] [--draco-position-bits N] [--draco-normal-bits N]
//           [--draco-uv-bits N] [--draco-level N] [--recenter]
//
// Cuts a mesh file with the strokes of a stroke file (applied in order, each
// to every piece the earlier ones made) and writes the pieces and a report:
// one .glb with a node per piece (Draco-compressed unless --no-draco), or,
// when -o names a folder (trailing '/' or an existing folder), one file per
// piece, piece_0.stl ... (STL for 3D printing, OBJ, or one-node .glb each).
// glTF input keeps its surface material (and texture) on the pieces. With
// Draco, every cut snaps at the export grid's resolution, so that no triangle
// collapses in the file (the report's collapsed_triangles says if any did).
// --recenter writes each piece around its volume centroid, with the node's
// translation putting it back in place (as the engine spawns pieces).
// Exit codes: 0 cut and written; 1 bad input (nothing written): an unreadable
// mesh or stroke file, an invalid stroke, or a mesh the cutter refuses (not
// closed, inside out); 2 usage; 3 valid input but nothing was cut (the stroke
// misses the mesh or ends inside its silhouette; the report says why; no mesh
// written).

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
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

/// Draco defaults (the issue's): fine enough that pieces fit to ~1/16000 of their size.
constexpr int kDefaultPositionBits = 14;
constexpr int kDefaultNormalBits = 10;
constexpr int kDefaultUvBits = 12;
constexpr int kDefaultDracoLevel = 7;
constexpr int kMaxQuantizationBits = 30;  // Draco's limit
constexpr int kMaxDracoLevel = 10;

enum class PieceFormat { Glb, Stl, Obj };

struct Arguments {
    std::string input;
    std::string strokeFile;
    std::string output;
    std::string report;
    std::optional<double> tolerance;
    int resolution = 0;
    int repeat = 0;
    bool draco = true;
    bool recenter = false;  ///< --recenter: node translation = piece centroid
    int positionBits = kDefaultPositionBits;
    int normalBits = kDefaultNormalBits;
    int uvBits = kDefaultUvBits;
    int dracoLevel = kDefaultDracoLevel;
    std::optional<PieceFormat> format;  ///< set by --format; needs -o DIR/
};

void printUsage(std::FILE* to) {
    std::fprintf(to,
                 "usage: meshslice INPUT --stroke STROKE.json [-o OUT.glb | -o DIR/ [--format stl|obj|glb]]\n"
                 "                 [--report REPORT.json] [--tolerance X] [--resolution N] [--repeat N]\n"
                 "                 [--no-draco] [--draco-position-bits N] [--draco-normal-bits N]\n"
                 "                 [--draco-uv-bits N] [--draco-level N] [--recenter]\n"
                 "  -o DIR/         one file per piece in DIR (piece_0.glb, ...; see --format)\n"
                 "  --format F      file format per piece with -o DIR/: glb (default), stl or obj\n"
                 "  --tolerance X   B-spline fitting tolerance (pixels for screen strokes, world units\n"
                 "                  for world strokes), overriding the stroke file's\n"
                 "  --resolution N  cap grid resolution (N x N samples over the cap's domain; 0 = automatic)\n"
                 "  --repeat N      run each cut N more times after the first and report median times\n"
                 "  --no-draco      write plain glTF accessors instead of Draco-compressed geometry\n"
                 "  --draco-position-bits N  position quantization bits, 1..30 (default 14)\n"
                 "  --draco-normal-bits N    normal quantization bits, 1..30 (default 10)\n"
                 "  --draco-uv-bits N        texture coordinate quantization bits, 1..30 (default 12)\n"
                 "  --draco-level N          Draco compression level, 0 (fast) .. 10 (small) (default 7)\n"
                 "  --recenter      glTF: each piece's mesh around its centroid, the node translated there\n");
}

template <typename T>
bool parseNumber(const std::string& text, T& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

std::optional<PieceFormat> parseFormat(const std::string& name) {
    if (name == "glb") return PieceFormat::Glb;
    if (name == "stl") return PieceFormat::Stl;
    if (name == "obj") return PieceFormat::Obj;
    return std::nullopt;
}

// An integer option in [low, high]; returns the usage error, or an empty string.
std::string parseBoundedInt(const std::string& flag, const std::string& text, int low, int high, int& value) {
    if (!parseNumber(text, value) || value < low || value > high) {
        return flag + " needs an integer in " + std::to_string(low) + ".." + std::to_string(high);
    }
    return {};
}

// The Draco options and --format; returns the usage error, or an empty string.
std::string parseExportOption(const std::string& flag, const std::string& v, Arguments& args) {
    if (flag == "--draco-position-bits") return parseBoundedInt(flag, v, 1, kMaxQuantizationBits, args.positionBits);
    if (flag == "--draco-normal-bits") return parseBoundedInt(flag, v, 1, kMaxQuantizationBits, args.normalBits);
    if (flag == "--draco-uv-bits") return parseBoundedInt(flag, v, 1, kMaxQuantizationBits, args.uvBits);
    if (flag == "--draco-level") return parseBoundedInt(flag, v, 0, kMaxDracoLevel, args.dracoLevel);
    args.format = parseFormat(v);  // --format
    return args.format ? "" : "--format needs stl, obj or glb";
}

bool isExportOption(const std::string& flag) {
    return flag == "--draco-position-bits" || flag == "--draco-normal-bits" || flag == "--draco-uv-bits" ||
           flag == "--draco-level" || flag == "--format";
}

// -o names a folder: a trailing separator, or a folder that exists.
bool outputIsFolder(const std::string& output) {
    if (output.empty()) return false;
    if (output.back() == '/' || output.back() == '\\') return true;
    std::error_code ignored;
    return std::filesystem::is_directory(output, ignored);
}

// Returns the usage error, or an empty string.
std::string parseArguments(int argc, char** argv, Arguments& args) {
    std::vector<std::string> list(argv + 1, argv + argc);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string& a = list[i];
        auto value = [&]() -> std::optional<std::string> {
            if (i + 1 >= list.size()) return std::nullopt;
            return list[++i];
        };
        if (a == "--stroke" || a == "-o" || a == "--output" || a == "--report" || a == "--tolerance" ||
            a == "--resolution" || a == "--repeat") {
            const std::optional<std::string> v = value();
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
        } else if (isExportOption(a)) {
            const std::optional<std::string> v = value();
            if (!v) return a + " needs a value";
            if (std::string problem = parseExportOption(a, *v, args); !problem.empty()) return problem;
        } else if (a == "--no-draco") {
            args.draco = false;
        } else if (a == "--recenter") {
            args.recenter = true;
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
    if (args.format && !outputIsFolder(args.output)) return "--format needs -o DIR/ (one file per piece)";
    if (args.recenter && args.format.value_or(PieceFormat::Glb) != PieceFormat::Glb) {
        return "--recenter needs glTF output (STL and OBJ have no node to carry the translation)";
    }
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

// Statuses that say the input mesh itself cannot be cut (bad input, exit 1),
// as opposed to a stroke that happens to cut nothing (exit 3).
bool isInputProblem(std::optional<CutStatus> status) {
    return status == CutStatus::InvalidMesh || status == CutStatus::EmptyMesh || status == CutStatus::NotClosed ||
           status == CutStatus::InsideOut;
}

// Applies one stroke to every piece; pieces it does not cut stay as they are.
// `firstStatus` keeps the status of the first cut tried (the input mesh's).
// With `quantizeBits` > 0 (a Draco export follows) each cut snaps at the export's
// grid resolution, so that no cut triangle collapses in the file.
Json applyStroke(std::vector<Piece>& pieces, const freecut::Stroke& stroke, const freecut::CutOptions& options,
                 int quantizeBits, int repeat, bool& anyCut, std::optional<CutStatus>& firstStatus) {
    std::vector<Piece> next;
    freecut::CutStats total;
    std::optional<CutResult> firstFailure;
    bool cut = false;
    for (Piece& piece : pieces) {
        freecut::CutOptions pieceOptions = options;
        if (quantizeBits > 0) {
            pieceOptions.snapTolerance =
                freecut::gltf::quantizationSnapTolerance(freecut::boundingBox(piece.mesh), quantizeBits);
        }
        CutResult result = timedCut(piece.mesh, stroke, pieceOptions, repeat);
        if (!firstStatus) firstStatus = result.status;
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

/// The input's own materials (glTF input), kept for the pieces.
struct InputMaterials {
    std::optional<freecut::gltf::MaterialDesc> surface;
    std::optional<freecut::gltf::MaterialDesc> interior;
};

freecut::gltf::WriteOptions exportOptions(const Arguments& args, const InputMaterials& materials) {
    freecut::gltf::WriteOptions options;
    if (materials.surface) options.surface = *materials.surface;
    if (materials.interior) options.interior = *materials.interior;
    options.draco = args.draco;
    options.positionBits = args.positionBits;
    options.normalBits = args.normalBits;
    options.uvBits = args.uvBits;
    options.compressionLevel = args.dracoLevel;
    return options;
}

/// The pieces go into Draco-compressed glTF files.
bool writesDraco(const Arguments& args) {
    if (args.output.empty() || !args.draco) return false;
    return !outputIsFolder(args.output) || args.format.value_or(PieceFormat::Glb) == PieceFormat::Glb;
}

freecut::gltf::ExportNode pieceNode(const std::vector<Piece>& pieces, std::size_t i, bool recenter) {
    freecut::gltf::ExportNode node{"piece_" + std::to_string(i), pieces[i].mesh, {}};
    return recenter ? freecut::gltf::recentered(std::move(node)) : node;
}

// One .glb at `path`; adds its size to `bytes`.
bool writeGlbFile(const std::string& path, const std::vector<freecut::gltf::ExportNode>& nodes,
                  const freecut::gltf::WriteOptions& options, std::size_t& bytes, std::size_t& collapsed) {
    const freecut::gltf::WriteResult written = freecut::gltf::writeGlb(path, nodes, options);
    if (!written.ok) {
        std::fprintf(stderr, "meshslice: %s\n", written.error.c_str());
        return false;
    }
    bytes += written.bytes;
    collapsed += written.collapsedTriangles;
    return true;
}

const char* extensionOf(PieceFormat format) {
    switch (format) {
        case PieceFormat::Stl: return ".stl";
        case PieceFormat::Obj: return ".obj";
        case PieceFormat::Glb: break;
    }
    return ".glb";
}

// One file per piece in the output folder: piece_0.stl, piece_1.stl, ...
bool writePieceFiles(const Arguments& args, const InputMaterials& materials, const std::vector<Piece>& pieces,
                     std::size_t& bytes, std::size_t& collapsed) {
    const PieceFormat format = args.format.value_or(PieceFormat::Glb);
    const std::filesystem::path folder(args.output);
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
        std::fprintf(stderr, "meshslice: cannot create %s: %s\n", args.output.c_str(), error.message().c_str());
        return false;
    }
    const freecut::gltf::WriteOptions options = exportOptions(args, materials);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const freecut::gltf::ExportNode node = pieceNode(pieces, i, args.recenter);
        const std::string path = (folder / (node.name + extensionOf(format))).string();
        if (format == PieceFormat::Glb) {
            if (!writeGlbFile(path, {node}, options, bytes, collapsed)) return false;
            continue;
        }
        std::string message;
        const bool ok = format == PieceFormat::Stl ? freecut::io::writeStl(path, node.mesh, &message)
                                                   : freecut::io::writeObj(path, node.mesh, &message);
        if (!ok) {
            std::fprintf(stderr, "meshslice: %s\n", message.c_str());
            return false;
        }
        bytes += std::filesystem::file_size(path, error);
    }
    return true;
}

bool writePieces(const Arguments& args, const InputMaterials& materials, const std::vector<Piece>& pieces,
                 Json& report) {
    if (args.output.empty()) return true;
    std::size_t bytes = 0;
    std::size_t collapsed = 0;
    if (outputIsFolder(args.output)) {
        if (!writePieceFiles(args, materials, pieces, bytes, collapsed)) return false;
    } else {
        std::vector<freecut::gltf::ExportNode> nodes;
        for (std::size_t i = 0; i < pieces.size(); ++i) nodes.push_back(pieceNode(pieces, i, args.recenter));
        if (!writeGlbFile(args.output, nodes, exportOptions(args, materials), bytes, collapsed)) return false;
    }
    report["output_bytes"] = bytes;
    if (writesDraco(args)) report["collapsed_triangles"] = collapsed;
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
    const InputMaterials materials{std::move(loaded.surfaceMaterial), std::move(loaded.interiorMaterial)};
    const int quantizeBits = writesDraco(args) ? args.positionBits : 0;
    std::vector<Piece> pieces{{std::move(loaded.mesh)}};
    bool anyCut = false;
    Json cuts = Json::array();
    std::optional<CutStatus> firstStatus;
    for (const freecut::Stroke& stroke : strokes.strokes) {
        cuts.push_back(applyStroke(pieces, stroke, options, quantizeBits, args.repeat, anyCut, firstStatus));
    }
    if (!anyCut && isInputProblem(firstStatus)) {
        std::fprintf(stderr, "meshslice: %s: cannot be cut: %s\n", args.input.c_str(),
                     cuts.front().value("reason", "").c_str());
        return kExitBadInput;
    }
    report["status"] = anyCut ? "cut" : cuts.front()["status"];
    report["cuts"] = std::move(cuts);
    report["pieces"] = piecesJson(pieces);
    if (anyCut && !writePieces(args, materials, pieces, report)) return kExitBadInput;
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
