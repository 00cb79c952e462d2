#pragma once
// The Dear ImGui overlay: cut parameters, debug views, the last cut's stats
// (the paper's Tables 2 and 3 per object), the frame-time graph and export.

#include <optional>
#include <string>

#include "export_pieces.h"
#include "frame_times.h"
#include "game.h"

namespace freecut::demo {

struct ExportPanel {
    bool draco = false;     ///< KHR_draco_mesh_compression
    int positionBits = 14;  ///< Draco position quantization, bits
    std::string fileName = "pieces.glb";
    std::optional<ExportOutcome> last;
};

struct OverlayStats {
    std::uint64_t gpuUploads = 0;  ///< render system uploads so far
    std::size_t drawCalls = 0;     ///< last frame
};

/// Builds this frame's panels (between beginImGuiFrame and endImGuiFrame).
void drawOverlay(Game& game, const FrameTimes& times, const OverlayStats& stats, ExportPanel& exportPanel);

}  // namespace freecut::demo
