#include "script.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace freecut::demo {
namespace {

using nlohmann::json;

ScriptResult failure(const std::string& name, const std::string& why) {
    ScriptResult result;
    result.error = name + ": " + why;
    return result;
}

bool readPoints(const json& points, std::vector<glm::dvec2>& out) {
    if (!points.is_array()) return false;
    for (const json& point : points) {
        if (!point.is_array() || point.size() != 2 || !point[0].is_number() || !point[1].is_number()) return false;
        const glm::dvec2 p(point[0].get<double>(), point[1].get<double>());
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
        out.push_back(p);
    }
    return out.size() >= 2;
}

bool readMode(const json& stroke, StrokeMode& mode) {
    if (!stroke.contains("mode")) return true;
    const json& value = stroke["mode"];
    if (value == "freeform") {
        mode = StrokeMode::Freeform;
    } else if (value == "line") {
        mode = StrokeMode::Line;
    } else {
        return false;
    }
    return true;
}

}  // namespace

ScriptResult parseScript(const std::string& text, const std::string& name) {
    const json document = json::parse(text, nullptr, false);
    if (document.is_discarded() || !document.is_object()) return failure(name, "not a JSON object");
    if (!document.contains("frames") || !document["frames"].is_number_integer() || document["frames"].get<int>() <= 0) {
        return failure(name, "\"frames\" must be a positive integer");
    }
    ScriptResult result;
    result.script.frames = document["frames"].get<int>();
    const json strokes = document.value("strokes", json::array());
    if (!strokes.is_array()) return failure(name, "\"strokes\" must be an array");
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        const json& entry = strokes[i];
        const std::string which = "stroke " + std::to_string(i);
        ScriptStroke stroke;
        if (!entry.is_object() || !entry.contains("frame") || !entry["frame"].is_number_integer()) {
            return failure(name, which + " needs an integer \"frame\"");
        }
        stroke.frame = entry["frame"].get<int>();
        if (stroke.frame < 0 || stroke.frame >= result.script.frames) {
            return failure(name, which + ": \"frame\" must be in [0, frames)");
        }
        if (!entry.contains("points") || !readPoints(entry["points"], stroke.points)) {
            return failure(name, which + ": \"points\" must be at least 2 finite [x, y] pairs");
        }
        if (!readMode(entry, stroke.mode)) return failure(name, which + ": \"mode\" is \"freeform\" or \"line\"");
        result.script.strokes.push_back(std::move(stroke));
    }
    result.ok = true;
    return result;
}

ScriptResult readScript(const std::string& path) {
    std::ifstream in(path);
    if (!in) return failure(path, "cannot open the file");
    std::stringstream text;
    text << in.rdbuf();
    return parseScript(text.str(), path);
}

}  // namespace freecut::demo
