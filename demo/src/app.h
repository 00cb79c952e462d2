#pragma once
// The demo's two ways to run: a window to play in, or a headless script.

#include "command_line.h"

namespace freecut::demo {

/// The interactive game until the window closes. Returns the exit code.
int runInteractive(const DemoArgs& args);
/// The scripted run (--script): fixed step, strokes replayed through the
/// stroke recorder as mouse drags, then screenshot, export and report.
/// Returns 0 on success, 1 for bad input or a failed output.
int runScripted(const DemoArgs& args);

}  // namespace freecut::demo
