#pragma once
// A scripted run: {"frames": N, "strokes": [{"frame": F, "points": [[x, y], ...], "mode": "freeform" | "line"}]}.
// Points are window pixels (origin top-left) seen with the demo's default camera.

#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "freecut/cut/stroke.h"

namespace freecut::demo {

struct ScriptStroke {
    int frame = 0;                   ///< applied during this frame (0-based)
    std::vector<glm::dvec2> points;  ///< pixels, origin top-left, y down; at least 2
    StrokeMode mode = StrokeMode::Freeform;
};

struct Script {
    int frames = 0;                     ///< frames to run (> 0)
    std::vector<ScriptStroke> strokes;  ///< in file order
};

struct ScriptResult {
    bool ok = false;
    Script script;
    std::string error;  ///< names the file and what is wrong
};

/// Reads and checks a script file: frames > 0; each stroke's frame in
/// [0, frames), at least 2 finite points, a known mode (default freeform).
[[nodiscard]] ScriptResult readScript(const std::string& path);
/// The same from JSON text; `name` is used in messages.
[[nodiscard]] ScriptResult parseScript(const std::string& text, const std::string& name);

}  // namespace freecut::demo
