#include "xvfb_display.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace freecut::test {
namespace {

// Xvfb writes its display number once it accepts connections; a loaded
// 2-core machine can take a few seconds to get there.
constexpr int kXvfbStartTimeoutMs = 20000;
// Two servers starting at once (ctest -j) can both probe the same display
// number; the loser exits instead of moving on, so a failed start is retried.
// Retries wait a little longer each time (and differently per process) so
// that two racing test processes stop colliding.
constexpr int kXvfbStartAttempts = 8;
constexpr int kRetryDelayMs = 150;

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

std::string logPath() {
    return "/tmp/freecut-xvfb-" + std::to_string(getpid()) + ".log";
}

// The server's own words, for the failure message.
std::string readLog(const std::string& path) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove(path.c_str());
    return text.size() > 400 ? text.substr(text.size() - 400) : text;
}

[[noreturn]] void execXvfb(int displayFd, const std::string& log) {
    const int devNull = open("/dev/null", O_WRONLY);
    const int logFd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (devNull >= 0) dup2(devNull, STDOUT_FILENO);
    if (logFd >= 0) dup2(logFd, STDERR_FILENO);
    const std::string fd = std::to_string(displayFd);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp", "-noreset",
           static_cast<char*>(nullptr));
    _exit(127);
}

// Reads the display number Xvfb writes on `fd` (digits then a newline).
std::string readDisplayNumber(int fd) {
    std::string number;
    pollfd waiting{fd, POLLIN, 0};
    int ready = 0;
    while ((ready = poll(&waiting, 1, kXvfbStartTimeoutMs)) > 0 || (ready < 0 && errno == EINTR)) {
        if (ready < 0) continue;
        char c = 0;
        if (read(fd, &c, 1) != 1 || c == '\n') break;
        number += c;
    }
    return number;
}

DisplayStatus startXvfb() {
    DisplayStatus status;
    const std::string log = logPath();
    int fds[2];
    if (pipe(fds) != 0) {
        status.message = "pipe() failed";
        return status;
    }
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        execXvfb(fds[1], log);
    }
    close(fds[1]);
    const std::string number = pid > 0 ? readDisplayNumber(fds[0]) : std::string();
    close(fds[0]);
    if (pid > 0) xvfbPid() = pid;
    if (number.empty()) {
        stopXvfb();
        status.message = "DISPLAY is unset and Xvfb could not be started (install the xvfb package): " + readLog(log);
        return status;
    }
    std::remove(log.c_str());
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
    for (int attempt = 0; attempt < kXvfbStartAttempts && !status.ok; ++attempt) {
        if (attempt > 0) usleep(static_cast<useconds_t>(1000 * (attempt * kRetryDelayMs + getpid() % kRetryDelayMs)));
        status = startXvfb();
    }
    if (!status.ok) std::fprintf(stderr, "freecut test display: %s\n", status.message.c_str());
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
