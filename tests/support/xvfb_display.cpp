#include "xvfb_display.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

namespace freecut::test {
namespace {

// Xvfb writes its display number once it accepts connections; a loaded
// 2-core machine can take a few seconds to get there.
constexpr int kXvfbStartTimeoutMs = 20000;
// Two servers starting at once (ctest -j) can both probe the same display
// number; the loser exits instead of moving on, so a failed start is retried.
constexpr int kXvfbStartAttempts = 4;

pid_t& xvfbPid() {
    static pid_t pid = 0;
    return pid;
}

void stopXvfb() {
    if (xvfbPid() <= 0) return;
    kill(xvfbPid(), SIGTERM);
    waitpid(xvfbPid(), nullptr, 0);
    xvfbPid() = 0;
}

[[noreturn]] void execXvfb(int displayFd) {
    const int devNull = open("/dev/null", O_WRONLY);
    if (devNull >= 0) {
        dup2(devNull, STDOUT_FILENO);
        dup2(devNull, STDERR_FILENO);
    }
    const std::string fd = std::to_string(displayFd);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp", "-noreset",
           static_cast<char*>(nullptr));
    _exit(127);
}

// Reads the display number Xvfb writes on `fd` (digits then a newline).
std::string readDisplayNumber(int fd) {
    std::string number;
    pollfd waiting{fd, POLLIN, 0};
    while (poll(&waiting, 1, kXvfbStartTimeoutMs) > 0) {
        char c = 0;
        if (read(fd, &c, 1) != 1 || c == '\n') break;
        number += c;
    }
    return number;
}

DisplayStatus startXvfb() {
    DisplayStatus status;
    int fds[2];
    if (pipe(fds) != 0) {
        status.message = "pipe() failed";
        return status;
    }
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        execXvfb(fds[1]);
    }
    close(fds[1]);
    const std::string number = pid > 0 ? readDisplayNumber(fds[0]) : std::string();
    close(fds[0]);
    if (pid > 0) xvfbPid() = pid;
    if (number.empty()) {
        stopXvfb();
        status.message = "DISPLAY is unset and Xvfb could not be started (install the xvfb package)";
        return status;
    }
    std::atexit(stopXvfb);
    status.ok = true;
    status.display = ":" + number;
    setenv("DISPLAY", status.display.c_str(), 1);
    return status;
}

DisplayStatus findDisplay() {
    const char* display = std::getenv("DISPLAY");
    if (display && *display) return {true, display, {}};
    DisplayStatus status;
    for (int attempt = 0; attempt < kXvfbStartAttempts && !status.ok; ++attempt) status = startXvfb();
    return status;
}

}  // namespace

const DisplayStatus& ensureDisplay() {
    static const DisplayStatus status = findDisplay();
    return status;
}

bool runningInCi() {
    const char* ci = std::getenv("CI");
    return ci != nullptr && std::string(ci) == "true";
}

}  // namespace freecut::test
