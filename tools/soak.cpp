// soak [--cuts N] [--seconds S] [--first-seed K] [--failures DIR] [--no-shared]
//      [--mesh NAME] [--dump-strokes DIR]
//
// The long property run of issue 9, outside ctest: N (default 1,000,000)
// seeded random cuts, round-robin over the cheaper closed meshes (the
// procedural ones, assets/ and ../shared/meshes), every shape with every view
// (tests/support/random_strokes.h), each checked against every invariant of a
// solid cut (tests/support/cut_invariants.h). Cut k uses mesh k mod M and
// stroke seed K + k, so a failure's mesh and seed replay it exactly; its
// stroke file is written to DIR (default soak-failures/). To replay one
// failure: `--mesh NAME --first-seed SEED --cuts 1` cuts only that mesh
// (cut k then uses seed K + k), and `--dump-strokes DIR` writes every cut's
// stroke file, passed or failed, to DIR. A progress line
// every 10 s on stderr: cuts, cuts/s, failures, resident memory. At the end
// it compares the resident memory after the first full round of meshes with
// the final one: growth beyond kAllowedGrowthBytes is a leak and fails
// (not under AddressSanitizer, whose quarantine grows resident memory; there
// LeakSanitizer does the leak check at exit).
// Exit codes: 0 all invariants held and no growth; 1 failures or growth; 2 usage.

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cut_invariants.h"
#include "freecut/io/mesh_io.h"
#include "primitives.h"
#include "random_strokes.h"

namespace {

using Clock = std::chrono::steady_clock;

/// Resident memory may grow this much over a run (allocator caches, page
/// rounding) before it counts as a leak: 16 MiB, far below what a leak of
/// one piece per cut would make over a long run (kilobytes x millions).
constexpr long kAllowedGrowthBytes = 16L << 20;
constexpr double kProgressSeconds = 10.0;

/// Under AddressSanitizer freed memory waits in a quarantine (hundreds of
/// MiB) before it is reused, so resident memory grows without any leak; the
/// growth check is then left to LeakSanitizer, which reports leaks at exit.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentGrowthIsMeaningful = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kResidentGrowthIsMeaningful = false;
#else
constexpr bool kResidentGrowthIsMeaningful = true;
#endif
#else
constexpr bool kResidentGrowthIsMeaningful = true;
#endif
constexpr int kMaxSavedFailures = 100;

struct Arguments {
    long cuts = 1000000;
    double seconds = 0.0;  ///< 0: no time limit
    std::uint64_t firstSeed = 1;
    std::filesystem::path failures = "soak-failures";
    bool shared = true;
    std::string onlyMesh;              ///< "": every mesh, round-robin
    std::filesystem::path dumpStrokes;  ///< "": write only failures' stroke files
};

struct SoakMesh {
    std::string name;
    freecut::Mesh mesh;
    freecut::test::CutInput input;
};

double mebibytes(long bytes) {
    return static_cast<double>(bytes) / 1048576.0;
}

long residentBytes() {
    long pages = 0, resident = 0;
    std::ifstream statm("/proc/self/statm");
    statm >> pages >> resident;
    return resident * sysconf(_SC_PAGESIZE);
}

template <typename T>
bool parseNumber(const char* text, T& value) {
    const std::string_view view(text);
    const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
    return error == std::errc() && end == view.data() + view.size();
}

bool parseArguments(int argc, char** argv, Arguments& args) {
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        const bool hasValue = i + 1 < argc;
        if (flag == "--cuts" && hasValue && parseNumber(argv[++i], args.cuts) && args.cuts > 0) continue;
        if (flag == "--seconds" && hasValue && parseNumber(argv[++i], args.seconds) && args.seconds >= 0.0) continue;
        if (flag == "--first-seed" && hasValue && parseNumber(argv[++i], args.firstSeed)) continue;
        if (flag == "--failures" && hasValue) {
            args.failures = argv[++i];
            continue;
        }
        if (flag == "--no-shared") {
            args.shared = false;
            continue;
        }
        if (flag == "--mesh" && hasValue) {
            args.onlyMesh = argv[++i];
            continue;
        }
        if (flag == "--dump-strokes" && hasValue) {
            args.dumpStrokes = argv[++i];
            continue;
        }
        return false;
    }
    return true;
}

void addMesh(std::vector<SoakMesh>& meshes, std::string name, freecut::Mesh mesh) {
    meshes.push_back({std::move(name), std::move(mesh), {}});
}

bool addFile(std::vector<SoakMesh>& meshes, const std::filesystem::path& path) {
    freecut::io::LoadResult loaded = freecut::io::readMeshFile(path.string());
    if (!loaded.ok) {
        std::fprintf(stderr, "soak: %s\n", loaded.error.c_str());
        return false;
    }
    addMesh(meshes, path.filename().string(), std::move(loaded.mesh));
    return true;
}

// The meshes of the property test at scale (tests/cut/test_cut_at_scale.cpp).
bool loadMeshes(const Arguments& args, std::vector<SoakMesh>& meshes) {
    using freecut::test::makeBox;
    addMesh(meshes, "box-1", makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1));
    addMesh(meshes, "box-6", makeBox(glm::dvec3(-1.0, -0.5, -2.0), glm::dvec3(1.0, 0.5, 2.0), 6));
    addMesh(meshes, "icosphere-3", freecut::test::makeIcosphere(1.0, 3));
    addMesh(meshes, "uvsphere", freecut::test::makeUVSphere(1.0, 16, 24));
    addMesh(meshes, "torus", freecut::test::makeTorus(2.0, 0.6, 40, 20));
    const std::filesystem::path assets(FREECUT_ASSETS_DIR), shared(FREECUT_SHARED_MESHES);
    for (const char* name : {"crate.glb", "plank.glb", "rock.glb", "capsule.glb"}) {
        if (!addFile(meshes, assets / name)) return false;
    }
    if (args.shared && std::filesystem::is_directory(shared)) {
        for (const char* name : {"bob-small.ply", "xyz-calibration-cube-20mm.stl"}) {
            if (!addFile(meshes, shared / name)) return false;
        }
    }
    if (!args.onlyMesh.empty()) {
        std::erase_if(meshes, [&](const SoakMesh& m) { return m.name != args.onlyMesh; });
        if (meshes.empty()) {
            std::fprintf(stderr, "soak: no mesh named %s\n", args.onlyMesh.c_str());
            return false;
        }
    }
    for (SoakMesh& m : meshes) m.input = freecut::test::cutInput(m.mesh);
    return true;
}

struct Counts {
    long cuts = 0;
    long missed = 0;
    long failures = 0;
};

// One cut: k-th of the run. Returns false on an invariant failure (reported).
bool soakOne(const SoakMesh& m, std::uint64_t seed, const Arguments& args, Counts& counts) {
    const freecut::Stroke stroke = freecut::test::seededStroke(m.input.prepared.bbox, seed);
    const freecut::StrokeSurfaceResult surface = freecut::buildRuledSurface(stroke);
    ++counts.cuts;
    const std::string name = m.name + "-seed-" + std::to_string(seed);
    if (!args.dumpStrokes.empty()) freecut::test::saveStrokeFile(stroke, args.dumpStrokes, name);
    if (surface.status != freecut::StrokeStatus::Ok) return true;
    const freecut::CutResult result = freecut::cutMesh(m.mesh, m.input.prepared, surface.surface);
    if (result.status == freecut::CutStatus::MissesMesh) {
        ++counts.missed;
        return true;
    }
    const std::string failure = freecut::test::solidCutFailure(m.input, surface.surface, result);
    if (failure.empty()) return true;
    ++counts.failures;
    std::filesystem::path file;
    if (counts.failures <= kMaxSavedFailures) {
        file = freecut::test::saveStrokeFile(stroke, args.failures, name);
    }
    std::fprintf(stderr, "soak: FAIL %s seed %llu: %s (stroke file %s)\n", m.name.c_str(),
                 static_cast<unsigned long long>(seed), failure.c_str(), file.string().c_str());
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    Arguments args;
    if (!parseArguments(argc, argv, args)) {
        std::fprintf(stderr, "usage: soak [--cuts N] [--seconds S] [--first-seed K] [--failures DIR] [--no-shared] "
                             "[--mesh NAME] [--dump-strokes DIR]\n");
        return 2;
    }
    std::vector<SoakMesh> meshes;
    if (!loadMeshes(args, meshes)) return 1;
    const Clock::time_point start = Clock::now();
    Clock::time_point lastProgress = start;
    Counts counts;
    long baseline = 0;
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    for (long k = 0; k < args.cuts; ++k) {
        const SoakMesh& m = meshes[static_cast<std::size_t>(k) % meshes.size()];
        soakOne(m, args.firstSeed + static_cast<std::uint64_t>(k), args, counts);
        if (k + 1 == static_cast<long>(meshes.size())) baseline = residentBytes();  // after every mesh was cut once
        if (std::chrono::duration<double>(Clock::now() - lastProgress).count() >= kProgressSeconds) {
            lastProgress = Clock::now();
            std::fprintf(stderr,
                         "soak: %ld cuts, %.0f cuts/s, %ld missed, %ld failures, RSS %.1f MiB (after round 1: %.1f)\n",
                         counts.cuts, static_cast<double>(counts.cuts) / elapsed(), counts.missed, counts.failures,
                         mebibytes(residentBytes()), mebibytes(baseline));
        }
        if (args.seconds > 0.0 && elapsed() >= args.seconds) break;
    }
    const long final = residentBytes();
    if (baseline == 0) baseline = final;
    const long growth = final - baseline;
    std::printf(
        "soak: %ld cuts in %.1f s (%.0f cuts/s) over %zu meshes, seeds %llu..%llu: %ld missed, %ld failures; "
        "RSS %.1f MiB after round 1, %.1f MiB at the end (growth %.1f MiB, allowed %.0f)\n",
        counts.cuts, elapsed(), static_cast<double>(counts.cuts) / elapsed(), meshes.size(),
        static_cast<unsigned long long>(args.firstSeed),
        static_cast<unsigned long long>(args.firstSeed + static_cast<std::uint64_t>(counts.cuts) - 1), counts.missed,
        counts.failures, mebibytes(baseline), mebibytes(final), mebibytes(growth), mebibytes(kAllowedGrowthBytes));
    if (!kResidentGrowthIsMeaningful) {
        std::printf("soak: resident growth not checked under AddressSanitizer (its quarantine keeps freed memory; "
                    "LeakSanitizer checks for leaks at exit)\n");
    }
    const bool grew = kResidentGrowthIsMeaningful && growth > kAllowedGrowthBytes;
    return counts.failures == 0 && !grew ? 0 : 1;
}
