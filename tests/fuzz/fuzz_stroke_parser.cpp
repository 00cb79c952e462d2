// libFuzzer harness for the stroke file parser: the bytes are a stroke file.
// Parsing must never crash, hang or leak; every stroke it accepts goes on to
// buildRuledSurface, which must give Ok or a named status, never crash.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "freecut/cut/ruled_surface.h"
#include "freecut/io/stroke_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const freecut::io::StrokeFileResult parsed = freecut::io::parseStrokeJson(text, "fuzz.json");
    if (!parsed.ok) return 0;
    for (const freecut::Stroke& stroke : parsed.strokes) {
        const freecut::StrokeSurfaceResult surface = freecut::buildRuledSurface(stroke);
        (void)surface;
        // The writer's output of an accepted stroke must read back.
        if (!freecut::io::parseStrokeJson(freecut::io::strokeToJson(stroke), "round-trip.json").ok) __builtin_trap();
    }
    return 0;
}
