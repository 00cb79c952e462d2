// Stroke files: strict JSON reading (see stroke_io.h and shared/formats/stroke.md).
//
// Two passes. A SAX handler builds the document while it knows where it is,
// so syntax errors, duplicate keys and number overflow (1e999) are reported
// with their byte and JSON path; nlohmann's own DOM parser would silently keep
// the last of two equal keys and report overflow without a position. Then the
// document is checked and converted, every error naming its JSON path.

#include <cmath>
#include <exception>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <new>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "freecut/io/stroke_io.h"

namespace freecut::io {
namespace {

using Json = nlohmann::json;

/// Names of the document's top level in JSON paths.
constexpr std::string_view kSingleStrokeRoot = "stroke";
constexpr std::string_view kStrokeArrayRoot = "strokes";
/// Containers nested deeper than this are refused while parsing. A stroke
/// file nests 4 deep (strokes > stroke > camera > eye); the limit keeps
/// hostile input (100,000 '[') from building a deep document and an error
/// path as long as the input, which took minutes under AddressSanitizer.
constexpr std::size_t kMaxNestingDepth = 64;

/// A stroke needs at least two points (stroke.md), a line at least.
constexpr std::size_t kMinStrokePoints = 2;

/// Field of view bounds, exclusive: at 0 or 180 degrees the projection degenerates.
constexpr double kMaxFovDeg = 180.0;

std::string memberPath(std::string_view parent, std::string_view key) {
    std::string path(parent);
    path += '.';
    path += key;
    return path;
}

std::string elementPath(std::string_view parent, std::size_t index) {
    std::string path(parent);
    path += '[';
    path += std::to_string(index);
    path += ']';
    return path;
}

/// nlohmann's messages start with "[json.exception.parse_error.101] ": the
/// class and id mean nothing to a user.
std::string withoutExceptionTag(const char* what) {
    std::string message(what);
    if (!message.empty() && message.front() == '[') {
        if (const std::size_t end = message.find("] "); end != std::string::npos) {
            message.erase(0, end + 2);
        }
    }
    return message;
}

// ---------------------------------------------------------------------------
// Pass 1: strict DOM building.

class StrictDomBuilder {
public:
    explicit StrictDomBuilder(const std::string& name) : name_(name) {}

    Json& document() { return root_; }
    [[nodiscard]] const std::string& error() const { return error_; }

    bool null() { return add(Json(nullptr)); }
    bool boolean(bool value) { return add(Json(value)); }
    bool number_integer(Json::number_integer_t value) { return add(Json(value)); }
    bool number_unsigned(Json::number_unsigned_t value) { return add(Json(value)); }
    bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) { return add(Json(value)); }
    bool string(Json::string_t& value) { return add(Json(std::move(value))); }
    bool binary(Json::binary_t& /*value*/) { return add(Json(nullptr)); }  // JSON text has no binary values

    bool start_object(std::size_t /*elements*/) { return open(Json::object()); }
    bool start_array(std::size_t /*elements*/) { return open(Json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(Json::string_t& key) {
        OpenContainer& object = open_.back();
        if (object.container->contains(key)) {
            error_ = name_ + ": " + memberPath(currentPath(), key) + ": duplicate key";
            return false;
        }
        object.key = key;
        object.readingValue = true;
        return true;
    }

    bool parse_error(std::size_t position, const std::string& token, const Json::exception& ex) {
        constexpr int kNumberOverflowId = 406;  // nlohmann: a number literal outside double's range
        // nlohmann counts the bytes read including the offending one (or the
        // end of input); messages give 0-based offsets, of the whole token
        // for a number.
        const std::size_t offset = position > 0 ? position - 1 : 0;
        const std::string path = currentPath();
        if (ex.id == kNumberOverflowId) {
            const std::size_t start = position >= token.size() ? position - token.size() : 0;
            error_ = name_ + ": " + (path.empty() ? std::string(kSingleStrokeRoot) : path) +
                     ": expected a finite number, got " + token + " (byte " + std::to_string(start) + ")";
        } else {
            error_ = name_ + ": invalid JSON at byte " + std::to_string(offset) + ": " +
                     withoutExceptionTag(ex.what()) + (path.empty() ? "" : " (in " + path + ")");
        }
        return false;
    }

private:
    struct OpenContainer {
        Json* container = nullptr;
        std::string key;            ///< the member being read, for objects
        bool readingValue = false;  ///< between an object's key and the end of its value
    };

    /// Places a value where the parser is and returns where it now lives.
    Json* place(Json value) {
        if (open_.empty()) {
            root_ = std::move(value);
            return &root_;
        }
        OpenContainer& parent = open_.back();
        if (parent.container->is_array()) {
            parent.container->push_back(std::move(value));
            return &parent.container->back();
        }
        Json& slot = (*parent.container)[parent.key];
        slot = std::move(value);
        parent.readingValue = false;  // a container value counts as read by its own level meanwhile
        return &slot;
    }

    bool add(Json value) {
        place(std::move(value));
        return true;
    }

    bool open(Json empty) {
        if (open_.size() >= kMaxNestingDepth) {
            error_ = name_ + ": invalid JSON: nested deeper than " + std::to_string(kMaxNestingDepth) +
                     " levels (a stroke file nests 4)";
            return false;
        }
        open_.push_back({place(std::move(empty)), {}});
        return true;
    }

    bool close() {
        open_.pop_back();
        return true;
    }

    /// The JSON path of the value being parsed (empty before the first container).
    [[nodiscard]] std::string currentPath() const {
        if (open_.empty()) {
            return {};
        }
        std::string path(open_.front().container->is_array() ? kStrokeArrayRoot : kSingleStrokeRoot);
        for (std::size_t level = 0; level < open_.size(); ++level) {
            const OpenContainer& open = open_[level];
            const bool innermost = level + 1 == open_.size();
            if (open.container->is_array()) {
                // Outer arrays already hold the element being parsed; the innermost not yet.
                const std::size_t size = open.container->size();
                path = elementPath(path, innermost ? size : size - 1);
            } else if (!innermost || open.readingValue) {  // an outer object is reading its member
                path = memberPath(path, open.key);
            }
        }
        return path;
    }

    const std::string& name_;
    Json root_;
    std::vector<OpenContainer> open_;
    std::string error_;
};

// ---------------------------------------------------------------------------
// Pass 2: checking and converting.

using KeyList = std::initializer_list<std::string_view>;

const KeyList kScreenKeys = {"camera", "points", "mode", "tolerance_px"};
const KeyList kWorldKeys = {"curve", "direction", "mode", "tolerance", "interpolate"};
const KeyList kCameraKeys = {"eye", "target", "up", "projection", "fov_y_deg", "ortho_height", "viewport"};

bool contains(KeyList keys, std::string_view key) {
    for (const std::string_view k : keys) {
        if (k == key) {
            return true;
        }
    }
    return false;
}

std::string joined(KeyList keys) {
    std::string text;
    for (const std::string_view k : keys) {
        text += text.empty() ? "" : ", ";
        text += k;
    }
    return text;
}

class StrokeReader {
public:
    explicit StrokeReader(const std::string& name) : name_(name) {}

    [[nodiscard]] const std::string& error() const { return error_; }

    bool readDocument(const Json& root, std::vector<Stroke>& strokes) {
        if (root.is_object()) {
            strokes.emplace_back();
            return readStroke(root, std::string(kSingleStrokeRoot), strokes.back());
        }
        if (!root.is_array()) {
            return failFile("expected a stroke object or an array of strokes");
        }
        if (root.empty()) {
            return fail(std::string(kStrokeArrayRoot), "expected at least one stroke");
        }
        strokes.resize(root.size());
        for (std::size_t i = 0; i < root.size(); ++i) {
            const std::string path = elementPath(kStrokeArrayRoot, i);
            if (!root[i].is_object()) {
                return fail(path, "expected a stroke object");
            }
            if (!readStroke(root[i], path, strokes[i])) {
                return false;
            }
        }
        return true;
    }

private:
    bool fail(const std::string& path, std::string_view reason) {
        error_ = name_ + ": " + path + ": " + std::string(reason);
        return false;
    }

    bool failFile(std::string_view reason) {
        error_ = name_ + ": " + std::string(reason);
        return false;
    }

    /// Every key must be in `allowed`; every key in `required` must be there.
    bool checkKeys(const Json& object, const std::string& path, KeyList allowed, KeyList required,
                   std::string_view what) {
        for (const auto& item : object.items()) {
            if (!contains(allowed, item.key())) {
                return fail(memberPath(path, item.key()),
                            "unknown key in " + std::string(what) + " (allowed: " + joined(allowed) + ")");
            }
        }
        for (const std::string_view key : required) {
            if (!object.contains(key)) {
                return fail(memberPath(path, key), "missing required key");
            }
        }
        return true;
    }

    bool readStroke(const Json& object, const std::string& path, Stroke& stroke) {
        const bool screen = object.contains("camera") || object.contains("points");
        const bool world = object.contains("curve") || object.contains("direction");
        if (screen && world) {
            return fail(path, "mixes the screen form (camera, points) with the world form (curve, direction)");
        }
        if (!screen && !world) {
            for (const auto& item : object.items()) {
                if (!contains(kScreenKeys, item.key()) && !contains(kWorldKeys, item.key())) {
                    return fail(memberPath(path, item.key()), "unknown key in a stroke");
                }
            }
            return fail(path, "expected a screen stroke (camera, points) or a world stroke (curve, direction)");
        }
        if (screen) {
            stroke.kind = Stroke::Kind::Screen;
            return readScreenStroke(object, path, stroke.screen);
        }
        stroke.kind = Stroke::Kind::World;
        return readWorldStroke(object, path, stroke.world);
    }

    bool readScreenStroke(const Json& object, const std::string& path, ScreenStroke& stroke) {
        return checkKeys(object, path, kScreenKeys, {"camera", "points"}, "a screen stroke") &&
               readCamera(object["camera"], memberPath(path, "camera"), stroke.camera) &&
               readPoints(object["points"], memberPath(path, "points"), stroke.points) &&
               readOptionalMode(object, path, stroke.mode) &&
               readOptionalTolerance(object, path, "tolerance_px", stroke.tolerancePx);
    }

    bool readWorldStroke(const Json& object, const std::string& path, WorldStroke& stroke) {
        if (!checkKeys(object, path, kWorldKeys, {"curve", "direction"}, "a world stroke") ||
            !readPoints(object["curve"], memberPath(path, "curve"), stroke.curve) ||
            !readVector(object["direction"], memberPath(path, "direction"), stroke.direction) ||
            !readOptionalMode(object, path, stroke.mode) ||
            !readOptionalTolerance(object, path, "tolerance", stroke.tolerance)) {
            return false;
        }
        if (object.contains("interpolate")) {
            const Json& value = object["interpolate"];
            if (!value.is_boolean()) {
                return fail(memberPath(path, "interpolate"), "expected true or false");
            }
            stroke.interpolate = value.get<bool>();
        }
        return true;
    }

    bool readCamera(const Json& object, const std::string& path, Camera& camera) {
        if (!object.is_object()) {
            return fail(path, "expected an object");
        }
        if (!checkKeys(object, path, kCameraKeys, {"eye", "target", "up", "projection", "viewport"}, "a camera") ||
            !readVector(object["eye"], memberPath(path, "eye"), camera.eye) ||
            !readVector(object["target"], memberPath(path, "target"), camera.target) ||
            !readVector(object["up"], memberPath(path, "up"), camera.up) ||
            !readViewport(object["viewport"], memberPath(path, "viewport"), camera.viewport) ||
            !readProjection(object["projection"], memberPath(path, "projection"), camera.projection)) {
            return false;
        }
        const bool perspective = camera.projection == Projection::Perspective;
        const std::string_view used = perspective ? "fov_y_deg" : "ortho_height";
        const std::string_view unused = perspective ? "ortho_height" : "fov_y_deg";
        if (object.contains(unused)) {
            return fail(memberPath(path, unused), std::string("not used by a ") +
                                                       (perspective ? "perspective" : "orthographic") +
                                                       " camera (it needs " + std::string(used) + ")");
        }
        if (!object.contains(used)) {
            return fail(memberPath(path, used), "missing required key");
        }
        const std::string usedPath = memberPath(path, used);
        if (perspective) {
            return readNumber(object[used], usedPath, camera.fovYDeg) &&
                   require(camera.fovYDeg > 0.0 && camera.fovYDeg < kMaxFovDeg, usedPath,
                           "expected a number between 0 and 180 (exclusive)");
        }
        return readNumber(object[used], usedPath, camera.orthoHeight) &&
               require(camera.orthoHeight > 0.0, usedPath, "expected a positive number");
    }

    bool readProjection(const Json& value, const std::string& path, Projection& projection) {
        if (value == "perspective") {
            projection = Projection::Perspective;
            return true;
        }
        if (value == "orthographic") {
            projection = Projection::Orthographic;
            return true;
        }
        return fail(path, "expected \"perspective\" or \"orthographic\"");
    }

    bool readOptionalMode(const Json& object, const std::string& path, StrokeMode& mode) {
        if (!object.contains("mode")) {
            return true;  // freeform, the default
        }
        const Json& value = object["mode"];
        if (value == "freeform") {
            mode = StrokeMode::Freeform;
            return true;
        }
        if (value == "line") {
            mode = StrokeMode::Line;
            return true;
        }
        return fail(memberPath(path, "mode"), "expected \"freeform\" or \"line\"");
    }

    /// tolerance_px may be 0 (fit as closely as the control point cap allows);
    /// a world tolerance must be positive, its absence meaning the default.
    bool readOptionalTolerance(const Json& object, const std::string& path, std::string_view key, double& tolerance) {
        if (!object.contains(key)) {
            return true;
        }
        const std::string keyPath = memberPath(path, key);
        if (!readNumber(object[key], keyPath, tolerance)) {
            return false;
        }
        return key == "tolerance_px" ? require(tolerance >= 0.0, keyPath, "expected a number >= 0")
                                     : require(tolerance > 0.0, keyPath, "expected a positive number");
    }

    bool require(bool condition, const std::string& path, std::string_view reason) {
        return condition || fail(path, reason);
    }

    bool readNumber(const Json& value, const std::string& path, double& number) {
        if (!value.is_number()) {
            return fail(path, "expected a number");
        }
        number = value.get<double>();
        return require(std::isfinite(number), path, "expected a finite number");
    }

    template <int N>
    bool readVector(const Json& value, const std::string& path, glm::vec<N, double>& vector) {
        if (!value.is_array() || value.size() != static_cast<std::size_t>(N)) {
            return fail(path, "expected an array of " + std::to_string(N) + " numbers");
        }
        for (int i = 0; i < N; ++i) {
            const auto index = static_cast<std::size_t>(i);
            if (!readNumber(value[index], elementPath(path, index), vector[i])) {
                return false;
            }
        }
        return true;
    }

    bool readViewport(const Json& value, const std::string& path, glm::dvec2& viewport) {
        if (!readVector(value, path, viewport)) {
            return false;
        }
        return require(viewport.x > 0.0, elementPath(path, 0), "expected a positive width") &&
               require(viewport.y > 0.0, elementPath(path, 1), "expected a positive height");
    }

    template <int N>
    bool readPoints(const Json& value, const std::string& path, std::vector<glm::vec<N, double>>& points) {
        const std::string expected = "expected an array of at least " + std::to_string(kMinStrokePoints) +
                                     " points of " + std::to_string(N) + " numbers";
        if (!value.is_array()) {
            return fail(path, expected);
        }
        if (value.size() < kMinStrokePoints) {
            return fail(path, expected + ", got " + std::to_string(value.size()));
        }
        points.resize(value.size());
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (!readVector(value[i], elementPath(path, i), points[i])) {
                return false;
            }
        }
        return true;
    }

    const std::string& name_;
    std::string error_;
};

// ---------------------------------------------------------------------------
// Writing.

template <int N>
Json vectorJson(const glm::vec<N, double>& vector) {
    Json array = Json::array();
    for (int i = 0; i < N; ++i) {
        array.push_back(vector[i]);
    }
    return array;
}

template <int N>
Json pointsJson(const std::vector<glm::vec<N, double>>& points) {
    Json array = Json::array();
    for (const auto& p : points) {
        array.push_back(vectorJson(p));
    }
    return array;
}

const char* modeName(StrokeMode mode) { return mode == StrokeMode::Line ? "line" : "freeform"; }

Json cameraJson(const Camera& camera) {
    Json json = Json::object();
    json["eye"] = vectorJson(camera.eye);
    json["target"] = vectorJson(camera.target);
    json["up"] = vectorJson(camera.up);
    if (camera.projection == Projection::Perspective) {
        json["projection"] = "perspective";
        json["fov_y_deg"] = camera.fovYDeg;
    } else {
        json["projection"] = "orthographic";
        json["ortho_height"] = camera.orthoHeight;
    }
    json["viewport"] = vectorJson(camera.viewport);
    return json;
}

Json strokeJson(const Stroke& stroke) {
    Json json = Json::object();
    if (stroke.kind == Stroke::Kind::Screen) {
        json["camera"] = cameraJson(stroke.screen.camera);
        json["points"] = pointsJson(stroke.screen.points);
        json["mode"] = modeName(stroke.screen.mode);
        json["tolerance_px"] = stroke.screen.tolerancePx;
        return json;
    }
    json["curve"] = pointsJson(stroke.world.curve);
    json["direction"] = vectorJson(stroke.world.direction);
    json["mode"] = modeName(stroke.world.mode);
    if (stroke.world.tolerance > 0.0) {
        json["tolerance"] = stroke.world.tolerance;
    }
    json["interpolate"] = stroke.world.interpolate;
    return json;
}

/// Pretty-printed, two-space indent; invalid UTF-8 cannot occur (keys are ours).
std::string dump(const Json& json) { return json.dump(2) + "\n"; }

StrokeFileResult parseGuarded(std::string_view text, const std::string& name) {
    StrokeFileResult result;
    StrictDomBuilder builder(name);
    if (!Json::sax_parse(text.begin(), text.end(), &builder)) {
        result.error = builder.error();
        return result;
    }
    StrokeReader reader(name);
    if (!reader.readDocument(builder.document(), result.strokes)) {
        result.strokes.clear();
        result.error = reader.error();
        return result;
    }
    result.ok = true;
    return result;
}

StrokeFileResult failed(std::string error) {
    StrokeFileResult result;
    result.error = std::move(error);
    return result;
}

}  // namespace

StrokeFileResult parseStrokeJson(std::string_view text, const std::string& name) {
    try {
        return parseGuarded(text, name);
    } catch (const std::bad_alloc&) {
        return failed(name + ": out of memory");
    } catch (const std::exception& e) {
        return failed(name + ": " + withoutExceptionTag(e.what()));
    } catch (...) {
        return failed(name + ": unexpected error while reading");
    }
}

StrokeFileResult readStrokeFile(const std::string& path) {
    try {
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            return failed(path + ": cannot open file");
        }
        std::ostringstream contents;
        contents << file.rdbuf();
        if (file.bad()) {
            return failed(path + ": cannot read file");
        }
        return parseStrokeJson(contents.str(), path);
    } catch (const std::bad_alloc&) {
        return failed(path + ": out of memory");
    } catch (...) {
        return failed(path + ": cannot read file");
    }
}

std::string strokeToJson(const Stroke& stroke) { return dump(strokeJson(stroke)); }

std::string strokesToJson(const std::vector<Stroke>& strokes) {
    Json array = Json::array();
    for (const Stroke& stroke : strokes) {
        array.push_back(strokeJson(stroke));
    }
    return dump(array);
}

}  // namespace freecut::io
