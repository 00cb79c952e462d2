// freecut_demo: slice objects with the mouse (see command_line.h for the flags).
#include <cstdio>
#include <malloc.h>

#include "app.h"
#include "command_line.h"

int main(int argc, char** argv) {
    // A cut allocates its pieces by the megabyte: glibc is told to keep freed
    // blocks in the heap rather than hand them back, so that the next cut
    // does not fault in fresh pages (about 20 ms on a 120k-triangle mesh on
    // the development machine; slicebench does the same).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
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
