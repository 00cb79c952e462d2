#include "command_line.h"

#include <charconv>
#include <string_view>

namespace freecut::demo {
namespace {

// Larger windows than this are a typo, not a request (and would not fit the GL's limits).
constexpr int kMaxWindowSide = 8192;

bool parseSize(std::string_view text, int& width, int& height) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return false;
    const auto parse = [](std::string_view part, int& value) {
        const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
        return error == std::errc() && end == part.data() + part.size() && value > 0 && value <= kMaxWindowSide;
    };
    return parse(text.substr(0, x), width) && parse(text.substr(x + 1), height);
}

}  // namespace

const char* usageText() {
    return "usage: freecut_demo [--size WxH] [--assets DIR]\n"
           "       freecut_demo --script FILE.json [--screenshot OUT.png] [--export OUT.glb] [--report OUT.json]"
           " [--size WxH]\n"
           "Interactive: left-drag draws a stroke and release cuts, shift-drag a straight line, right-drag orbits,\n"
           "wheel zooms, Z undoes the last cut, R resets, Space toggles slow motion, T tosses the objects.\n"
           "Headless machines: xvfb-run -a freecut_demo --script FILE.json ...\n";
}

ParseResult parseCommandLine(int argc, const char* const* argv) {
    ParseResult result;
    DemoArgs& args = result.args;
    for (int i = 1; i < argc; ++i) {
        const std::string_view flag = argv[i];
        if (flag == "--help" || flag == "-h") {
            args.help = true;
            continue;
        }
        std::string* target = flag == "--script"       ? &args.script
                              : flag == "--screenshot" ? &args.screenshot
                              : flag == "--export"     ? &args.exportPath
                              : flag == "--report"     ? &args.report
                              : flag == "--assets"     ? &args.assetsDir
                                                       : nullptr;
        if (!target && flag != "--size") {
            result.error = "unknown argument '" + std::string(flag) + "'";
            return result;
        }
        if (i + 1 >= argc) {
            result.error = std::string(flag) + " needs a value";
            return result;
        }
        const std::string_view value = argv[++i];
        if (target) {
            *target = value;
        } else if (!parseSize(value, args.width, args.height)) {
            result.error = "--size wants WxH with positive whole pixels, got '" + std::string(value) + "'";
            return result;
        }
    }
    if (args.script.empty() && (!args.screenshot.empty() || !args.exportPath.empty() || !args.report.empty())) {
        result.error = "--screenshot, --export and --report belong to a --script run";
        return result;
    }
    result.ok = true;
    return result;
}

}  // namespace freecut::demo
