#pragma once
// Stroke files (shared/formats/stroke.md): JSON holding one stroke object or
// an array of them, each in screen form (camera + pixel points) or world form
// (curve + sweep direction). Reading is strict: unknown or duplicate keys,
// wrong types, missing required keys, non-finite or out-of-range numbers and
// fewer than 2 points are errors. Nothing here throws.
//
// Error messages have the form
//   "<name>: <json path>: <reason>"          e.g. "s.json: strokes[1].camera.fov_y_deg: expected a number"
//   "<name>: invalid JSON at byte <n>: ..."  (syntax errors)
// where the path starts with "stroke" for a file holding a single object and
// "strokes[i]" for an array.
//
// What the file checks (a value on its own) and what buildRuledSurface checks
// (how values relate: eye == target, up parallel to the view, all points
// equal) are split so that every file error can name one JSON path.

#include <string>
#include <string_view>
#include <vector>

#include "freecut/cut/stroke.h"

namespace freecut::io {

struct StrokeFileResult {
    bool ok = false;
    std::vector<Stroke> strokes;  ///< in file order; empty unless ok
    std::string error;            ///< when !ok: the file, the JSON path (or byte) and the reason
};

/// Reads a stroke file; the path is used as the name in messages.
[[nodiscard]] StrokeFileResult readStrokeFile(const std::string& path);

/// Parses stroke JSON from memory. `name` is only used in messages.
[[nodiscard]] StrokeFileResult parseStrokeJson(std::string_view text, const std::string& name);

/// One stroke in the file format (a JSON object, pretty-printed), with every
/// number written to round-trip exactly, so that a failing stroke can be saved
/// and replayed bit for bit. Only the camera parameter of its projection is
/// written (fov_y_deg or ortho_height). Limits of the format: a world tolerance
/// <= 0 (the default) is omitted; ScreenStroke::interpolate has no key in the
/// screen form and is not written; non-finite numbers become null (JSON has
/// no NaN), which reading then rejects.
[[nodiscard]] std::string strokeToJson(const Stroke& stroke);

/// Several strokes as a JSON array (the file form for a sequence of cuts).
[[nodiscard]] std::string strokesToJson(const std::vector<Stroke>& strokes);

}  // namespace freecut::io
