// meshinfo MESH [--json]
//
// Loads a mesh (any format freecut::io reads) and prints what the validators
// say of it. With --json the last line of stdout is one JSON object, for
// scripts and tests. Exit status: 0 ok, 1 unreadable input, 2 usage error.

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "freecut/cut/validate.h"
#include "freecut/io/mesh_io.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitUnreadable = 1;
constexpr int kExitUsage = 2;

struct Options {
    std::string path;
    bool json = false;
};

void printUsage(std::FILE* stream) {
    std::fprintf(stream,
                 "usage: meshinfo MESH [--json]\n"
                 "  MESH    .obj .ply .off .stl .gltf or .glb\n"
                 "  --json  end the output with one line of JSON\n");
}

/// Parses the command line; false (after printing why) on a usage error.
bool parseArguments(int argc, char** argv, Options& options, bool& helpOnly) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view argument = argv[i];
        if (argument == "--json") {
            options.json = true;
        } else if (argument == "-h" || argument == "--help") {
            helpOnly = true;
            return true;
        } else if (argument.starts_with("-") && argument.size() > 1) {
            std::fprintf(stderr, "meshinfo: unknown option '%s'\n", argv[i]);
            return false;
        } else if (options.path.empty()) {
            options.path = argument;
        } else {
            std::fprintf(stderr, "meshinfo: more than one mesh given ('%s')\n", argv[i]);
            return false;
        }
    }
    if (options.path.empty()) {
        std::fprintf(stderr, "meshinfo: no mesh given\n");
        return false;
    }
    return true;
}

const char* yesNo(bool value) { return value ? "yes" : "no"; }

void printSummary(const std::string& path, const freecut::Mesh& mesh, const freecut::MeshReport& report,
                  double loadMilliseconds) {
    std::printf("%s\n", path.c_str());
    std::printf("  loaded in        %.1f ms\n", loadMilliseconds);
    std::printf("  triangles        %zu\n", report.triangles);
    std::printf("  vertices         %zu welded and referenced (%zu stored, %zu unreferenced)\n", report.vertices,
                report.storedVertices, report.unreferencedVertices);
    std::printf("  attributes       normals %s, uvs %s, tangents %s, colours %s\n", yesNo(mesh.hasNormals()),
                yesNo(mesh.hasUVs()), yesNo(mesh.hasTangents()), yesNo(mesh.hasColors()));
    std::printf("  edges            %zu (%zu boundary, %zu non-manifold, %zu misoriented)\n", report.edges,
                report.boundaryEdges, report.nonManifoldEdges, report.misorientedEdges);
    std::printf("  closed           %s\n", yesNo(report.closed));
    std::printf("  manifold         %s (%zu non-manifold vertices)\n", yesNo(report.manifold),
                report.nonManifoldVertices);
    std::printf("  oriented         %s\n", yesNo(report.oriented));
    std::printf("  components       %zu\n", report.components);
    std::printf("  euler / genus    %ld / %ld%s\n", report.eulerCharacteristic, report.genus,
                report.closed ? "" : " (genus only meaningful when closed)");
    std::printf("  degenerate tris  %zu\n", report.degenerateTriangles);
    std::printf("  area             %.9g\n", report.area);
    std::printf("  volume           %.9g%s\n", report.volume, report.closed ? "" : " (not closed)");
    if (report.bbox.valid) {
        const auto& lo = report.bbox.min;
        const auto& hi = report.bbox.max;
        std::printf("  bbox             [%.9g, %.9g, %.9g] .. [%.9g, %.9g, %.9g]\n", lo.x, lo.y, lo.z, hi.x, hi.y,
                    hi.z);
    }
    std::printf("  valid solid      %s\n", yesNo(freecut::isValidSolid(report)));
}

nlohmann::json reportJson(const std::string& path, const freecut::MeshReport& report) {
    const auto vector3 = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
    return {
        {"file", path},
        {"vertices", report.vertices},
        {"stored_vertices", report.storedVertices},
        {"unreferenced_vertices", report.unreferencedVertices},
        {"triangles", report.triangles},
        {"edges", report.edges},
        {"boundary_edges", report.boundaryEdges},
        {"non_manifold_edges", report.nonManifoldEdges},
        {"non_manifold_vertices", report.nonManifoldVertices},
        {"misoriented_edges", report.misorientedEdges},
        {"closed", report.closed},
        {"manifold", report.manifold},
        {"oriented", report.oriented},
        {"valid_solid", freecut::isValidSolid(report)},
        {"volume", report.volume},
        {"area", report.area},
        {"euler_characteristic", report.eulerCharacteristic},
        {"genus", report.genus},
        {"components", report.components},
        {"degenerate", report.degenerateTriangles},
        {"bbox", {{"min", vector3(report.bbox.min)}, {"max", vector3(report.bbox.max)}}},
    };
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    bool helpOnly = false;
    if (!parseArguments(argc, argv, options, helpOnly)) {
        printUsage(stderr);
        return kExitUsage;
    }
    if (helpOnly) {
        printUsage(stdout);
        return kExitOk;
    }

    const auto start = std::chrono::steady_clock::now();
    freecut::io::LoadResult loaded = freecut::io::readMeshFile(options.path);
    const std::chrono::duration<double, std::milli> loadTime = std::chrono::steady_clock::now() - start;
    if (!loaded.ok) {
        std::fprintf(stderr, "meshinfo: %s\n", loaded.error.c_str());
        return kExitUnreadable;
    }

    const freecut::MeshReport report = freecut::analyzeMesh(loaded.mesh);
    printSummary(options.path, loaded.mesh, report, loadTime.count());
    if (options.json) {
        std::printf("%s\n", reportJson(options.path, report).dump().c_str());
    }
    return kExitOk;
}
