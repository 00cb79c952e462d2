#pragma once
// The demo's command line:
//   freecut_demo [--size WxH] [--script FILE.json [--screenshot OUT.png] [--export OUT.glb] [--report OUT.json]]

#include <string>

namespace freecut::demo {

struct DemoArgs {
    int width = 1280;        ///< window client area, pixels
    int height = 720;        ///< window client area, pixels
    std::string script;      ///< headless scripted run when set
    std::string screenshot;  ///< PNG of the last scripted frame (overlay included)
    std::string exportPath;  ///< .glb of every piece entity after the script
    std::string report;      ///< JSON report after the script
    std::string assetsDir;   ///< where the arena's .glb objects are (default: the source tree's assets/)
    bool help = false;
};

struct ParseResult {
    bool ok = false;
    DemoArgs args;
    std::string error;  ///< names the bad argument when !ok
};

/// Parses argv[1..argc). --screenshot, --export and --report need --script.
[[nodiscard]] ParseResult parseCommandLine(int argc, const char* const* argv);

/// The usage text (also printed on --help).
[[nodiscard]] const char* usageText();

}  // namespace freecut::demo
