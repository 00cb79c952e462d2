#include "overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace freecut::demo {
namespace {

// Objects shown side by side in the stats table; more are summed in the total column only.
constexpr std::size_t kMaxStatColumns = 4;

void cutParameters(Game& game) {
    if (!ImGui::CollapsingHeader("Cut parameters")) return;
    CutSettings& s = game.settings;
    float tolerance = static_cast<float>(s.tolerancePx);
    if (ImGui::SliderFloat("curve tolerance (px)", &tolerance, 0.25f, 8.0f)) s.tolerancePx = tolerance;
    ImGui::SliderInt("cap resolution (0 auto)", &s.capResolution, 0, 128);
    float separation = static_cast<float>(s.separationSpeed);
    if (ImGui::SliderFloat("separating impulse (m/s)", &separation, 0.0f, 3.0f)) s.separationSpeed = separation;
    float density = static_cast<float>(s.density);
    if (ImGui::SliderFloat("density (kg/m3, on reset)", &density, 50.0f, 3000.0f)) s.density = density;
    float slow = static_cast<float>(s.slowMotionFactor);
    if (ImGui::SliderFloat("slow-motion factor", &slow, 0.02f, 1.0f)) s.slowMotionFactor = slow;
    ImGui::Checkbox("edit before cut (drag control points, Enter cuts, Esc drops)", &s.editBeforeCut);
    ImGui::Checkbox("slow motion (Space)", &s.slowMotion);
    ImGui::SameLine();
    ImGui::Checkbox("physics", &s.physics);
}

void debugViews(Game& game) {
    if (!ImGui::CollapsingHeader("Debug views")) return;
    DebugViews& v = game.views;
    ImGui::Checkbox("live preview", &v.preview);
    ImGui::SameLine();
    ImGui::Checkbox("candidate faces", &v.candidates);
    ImGui::Checkbox("cut polylines", &v.cutPolylines);
    ImGui::SameLine();
    ImGui::Checkbox("ruled surface", &v.ruledSurface);
    ImGui::Checkbox("control points", &v.controlPoints);
    ImGui::SameLine();
    ImGui::Checkbox("colliders", &v.colliders);
    ImGui::SameLine();
    ImGui::Checkbox("piece bounds", &v.bounds);
}

struct StatRow {
    const char* name;
    double (*value)(const engine::SliceCut&);
    bool integer;
};

const StatRow kStatRows[] = {
    {"prepare ms (first cut of a piece)", [](const engine::SliceCut& c) { return c.prepareMs; }, false},
    {"ruled surface ms", [](const engine::SliceCut& c) { return c.stats.ms.ruledSurface; }, false},
    {"candidates ms", [](const engine::SliceCut& c) { return c.stats.ms.candidates; }, false},
    {"intersection ms", [](const engine::SliceCut& c) { return c.stats.ms.intersection; }, false},
    {"split ms", [](const engine::SliceCut& c) { return c.stats.ms.split; }, false},
    {"caps ms", [](const engine::SliceCut& c) { return c.stats.ms.caps; }, false},
    {"merge ms", [](const engine::SliceCut& c) { return c.stats.ms.merge; }, false},
    {"cut total ms", [](const engine::SliceCut& c) { return c.stats.ms.total; }, false},
    {"candidate faces", [](const engine::SliceCut& c) { return double(c.stats.candidateFaces); }, true},
    {"intersection points", [](const engine::SliceCut& c) { return double(c.stats.intersectionPoints); }, true},
    {"degenerate faces", [](const engine::SliceCut& c) { return double(c.stats.degenerateFaces); }, true},
    {"pieces", [](const engine::SliceCut& c) { return double(c.pieces.size()); }, true},
    {"spawn + bodies ms", [](const engine::SliceCut& c) { return c.spawnMs + c.bodyMs; }, false},
};

void statCell(double value, bool integer) {
    ImGui::TableNextColumn();
    if (integer) {
        ImGui::Text("%.0f", value);
    } else {
        ImGui::Text("%.2f", value);
    }
}

void lastCutTable(const Game& game) {
    if (!ImGui::CollapsingHeader("Last cut", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (!game.lastCut) {
        ImGui::TextUnformatted("no cut yet: left-drag across an object");
        return;
    }
    const engine::SliceReport& report = game.lastCut->report;
    std::vector<const engine::SliceCut*> cuts;
    for (const engine::SliceCut& cut : report.cuts) {
        if (cut.cut) cuts.push_back(&cut);
    }
    ImGui::Text("slice system %.2f ms: %zu cut, %zu missed, %zu outside bounds", report.totalMs, cuts.size(),
                report.missed, report.outsideBounds);
    if (game.lastCut->frameMs > 0.0) ImGui::Text("frame of the cut: %.2f ms", game.lastCut->frameMs);
    if (cuts.empty()) return;
    const std::size_t shown = std::min(cuts.size(), kMaxStatColumns);
    if (!ImGui::BeginTable("stats", static_cast<int>(shown) + 2,
                           ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
        return;
    }
    ImGui::TableSetupColumn("stage");
    for (std::size_t i = 0; i < shown; ++i) ImGui::TableSetupColumn(("object " + std::to_string(i + 1)).c_str());
    ImGui::TableSetupColumn("total");
    ImGui::TableHeadersRow();
    for (const StatRow& row : kStatRows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row.name);
        double total = 0.0;
        for (std::size_t i = 0; i < cuts.size(); ++i) {
            const double value = row.value(*cuts[i]);
            total += value;
            if (i < shown) statCell(value, row.integer);
        }
        statCell(total, row.integer);
    }
    ImGui::EndTable();
}

void frameGraph(const FrameTimes& times, const OverlayStats& stats) {
    if (!ImGui::CollapsingHeader("Frame time", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const std::vector<float> window = graphWindow(times);
    const float last = window.empty() ? 0.0f : window.back();
    char label[64];
    std::snprintf(label, sizeof label, "%.1f ms", static_cast<double>(last));
    const float highest = window.empty() ? 1.0f : *std::max_element(window.begin(), window.end());
    ImGui::PlotLines("##frames", window.data(), static_cast<int>(window.size()), 0, label, 0.0f, 1.1f * highest,
                     ImVec2(380.0f, 60.0f));
    ImGui::Text("median %.2f ms, max %.2f ms; GPU uploads %llu, draw calls %zu", medianMs(times), maxMs(times),
                static_cast<unsigned long long>(stats.gpuUploads), stats.drawCalls);
}

void exportSection(Game& game, ExportPanel& panel) {
    if (!ImGui::CollapsingHeader("Export")) return;
    ImGui::Checkbox("Draco", &panel.draco);
    ImGui::SameLine();
    ImGui::SliderInt("position bits", &panel.positionBits, 8, 20);
    char name[256];
    std::snprintf(name, sizeof name, "%s", panel.fileName.c_str());
    if (ImGui::InputText("file", name, sizeof name)) panel.fileName = name;
    gltf::WriteOptions options;
    options.draco = panel.draco;
    options.positionBits = panel.positionBits;
    if (ImGui::Button("export all pieces")) panel.last = exportPieces(game.registry, panel.fileName, options);
    ImGui::SameLine();
    const bool selected = game.registry.alive(game.selected);
    if (ImGui::Button(selected ? "export selected" : "export selected (click a piece)") && selected) {
        panel.last = exportEntity(game.registry, game.selected, panel.fileName, options);
    }
    if (!panel.last) return;
    if (panel.last->ok) {
        ImGui::Text("%zu pieces, %zu bytes, %.1f ms", panel.last->pieces, panel.last->bytes, panel.last->ms);
    } else {
        ImGui::TextWrapped("%s", panel.last->error.c_str());
    }
}

}  // namespace

void drawOverlay(Game& game, const FrameTimes& times, const OverlayStats& stats, ExportPanel& exportPanel) {
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(400.0f, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::Begin("freecut", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("entities %zu, pieces %zu, objects cut %zu", game.registry.aliveCount(), pieceCount(game),
                game.entitiesCut);
    ImGui::TextDisabled("LMB stroke, Shift line, RMB orbit, wheel zoom,\nZ undo, R reset, Space slow motion, T toss");
    for (const std::string& warning : game.warnings)
        ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "%s", warning.c_str());
    cutParameters(game);
    debugViews(game);
    lastCutTable(game);
    frameGraph(times, stats);
    exportSection(game, exportPanel);
    const ImVec2 position = ImGui::GetWindowPos();
    const ImVec2 size = ImGui::GetWindowSize();
    game.overlayRect = {position.x, position.y, size.x, size.y};
    ImGui::End();
}

}  // namespace freecut::demo
