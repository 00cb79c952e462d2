#pragma once
// Runs a built executable from a test, capturing its output and exit code.

#include <string>

namespace freecut::test {

struct RunResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

/// Single-quotes `text` for /bin/sh.
std::string shellQuoted(const std::string& text);

/// Runs `executable` with `arguments` (already quoted) through the shell.
RunResult runCommand(const std::string& executable, const std::string& arguments);

/// The last non-empty line of `text`.
std::string lastLine(const std::string& text);

}  // namespace freecut::test
