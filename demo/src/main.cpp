// freecut_demo: slice objects with the mouse (see command_line.h for the flags).
#include <cstdio>

#include "app.h"
#include "command_line.h"

int main(int argc, char** argv) {
    const freecut::demo::ParseResult parsed = freecut::demo::parseCommandLine(argc, argv);
    if (!parsed.ok) {
        std::fprintf(stderr, "freecut_demo: %s\n%s", parsed.error.c_str(), freecut::demo::usageText());
        return 2;
    }
    if (parsed.args.help) {
        std::fputs(freecut::demo::usageText(), stdout);
        return 0;
    }
    return parsed.args.script.empty() ? freecut::demo::runInteractive(parsed.args)
                                      : freecut::demo::runScripted(parsed.args);
}
