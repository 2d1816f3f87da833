#include "tests/ui/window_driver.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <X11/Xlib.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace dovetail::test {
namespace {

using Clock = std::chrono::steady_clock;

std::string output(const std::string& command) {
    std::string text;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[256];
        while (fgets(buffer, sizeof buffer, pipe)) text += buffer;
        pclose(pipe);
    }
    return text;
}

pid_t spawn(const std::vector<std::string>& words, const std::string& logFile, int keepOpen = -1) {
    pid_t pid = fork();
    if (pid != 0) return pid;
    if (!logFile.empty()) {
        int log = open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(log, 1);
        dup2(log, 2);
    }
    (void)keepOpen;
    std::vector<char*> argv;
    for (const std::string& word : words) argv.push_back(const_cast<char*>(word.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
}

void stop(pid_t pid) {
    if (pid <= 0) return;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    kill(pid, SIGTERM);
    for (int i = 0; i < 50; ++i) {
        if (waitpid(pid, nullptr, WNOHANG) == pid) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
}

}  // namespace

std::string makeTemporaryFolder(const std::string& stem) {
    std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    return mkdtemp(name.data()) ? std::string(name.data()) : std::string();
}

VirtualDisplay::VirtualDisplay() {
    int pipeEnds[2];
    if (pipe(pipeEnds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
        close(pipeEnds[0]);
        int devNull = open("/dev/null", O_WRONLY);
        dup2(devNull, 1);
        dup2(devNull, 2);
        std::string fd = std::to_string(pipeEnds[1]);
        execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
               static_cast<char*>(nullptr));
        _exit(127);
    }
    close(pipeEnds[1]);
    // Xvfb writes the display number it took once it accepts connections.
    std::string number;
    char c;
    while (read(pipeEnds[0], &c, 1) == 1 && c != '\n') number += c;
    close(pipeEnds[0]);
    if (number.empty()) return;
    name_ = ":" + number;
    setenv("DISPLAY", name_.c_str(), 1);
}

VirtualDisplay::~VirtualDisplay() { stop(pid_); }

ViewerProcess::ViewerProcess(const std::string& scene, const std::string& stateFile, const std::string& screenshot,
                             const std::vector<std::string>& extra)
    : stateFile_(stateFile), logFile_(stateFile + ".log") {
    std::vector<std::string> words = {DOVETAIL_BINARY, "view", scene, "--state-file", stateFile};
    if (!screenshot.empty()) {
        words.push_back("--screenshot");
        words.push_back(screenshot);
    }
    words.insert(words.end(), extra.begin(), extra.end());
    pid_ = spawn(words, logFile_);
    // The window is mapped at once (the scene loads behind it); a viewer that
    // exited (e.g. refused its options) shows none: stop looking.
    for (int i = 0; i < 100 && window_.empty() && running(); ++i) {
        std::string found = output("xdotool search --onlyvisible --pid " + std::to_string(pid_) + " 2>/dev/null");
        if (!found.empty()) window_ = found.substr(0, found.find('\n'));
        else std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    if (window_.empty()) return;
    std::istringstream geometry(output("xdotool getwindowgeometry --shell " + window_));
    for (std::string line; std::getline(geometry, line);) {
        if (line.rfind("X=", 0) == 0) windowX_ = std::stoi(line.substr(2));
        if (line.rfind("Y=", 0) == 0) windowY_ = std::stoi(line.substr(2));
    }
    xdotool("windowfocus --sync " + window_);
}

ViewerProcess::~ViewerProcess() { stop(pid_); }

bool ViewerProcess::xdotool(const std::string& arguments) const {
    return std::system(("xdotool " + arguments + " >/dev/null 2>&1").c_str()) == 0;
}

nlohmann::json ViewerProcess::state(double timeoutSeconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
    const int wanted = statesSeen_ + 1;
    // One press per state: the viewer keeps it (through loading too) and
    // answers once, so every state read reflects all the input sent before it.
    key("F12");
    while (Clock::now() < deadline && running()) {
        std::ifstream in(stateFile_);
        if (in) {
            nlohmann::json state = nlohmann::json::parse(in, nullptr, false);
            if (!state.is_discarded() && state.value("states_written", 0) >= wanted) {
                statesSeen_ = state["states_written"];
                return state;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return {};
}

void ViewerProcess::moveTo(double x, double y) const {
    xdotool("mousemove " + std::to_string(int(std::lround(windowX_ + x))) + " " +
            std::to_string(int(std::lround(windowY_ + y))));
}

void ViewerProcess::drag(double fromX, double fromY, double toX, double toY, const std::string& heldKey) const {
    auto pause = [] { std::this_thread::sleep_for(std::chrono::milliseconds(150)); };
    moveTo(fromX, fromY);
    pause();
    if (!heldKey.empty()) xdotool("keydown " + heldKey);
    xdotool("mousedown 1");
    pause();
    const int steps = 6;
    for (int i = 1; i <= steps; ++i) {
        moveTo(fromX + (toX - fromX) * i / steps, fromY + (toY - fromY) * i / steps);
        pause();
    }
    xdotool("mouseup 1");
    pause();
    if (!heldKey.empty()) xdotool("keyup " + heldKey);
    pause();
}

void ViewerProcess::key(const std::string& keys) const {
    xdotool("key " + keys);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
}

void ViewerProcess::closeButton() const {
    Display* display = XOpenDisplay(nullptr);
    if (!display) return;
    XEvent event{};
    event.xclient.type = ClientMessage;
    event.xclient.window = static_cast<Window>(std::stoul(window_));
    event.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
    event.xclient.format = 32;
    event.xclient.data.l[0] = static_cast<long>(XInternAtom(display, "WM_DELETE_WINDOW", False));
    event.xclient.data.l[1] = CurrentTime;
    XSendEvent(display, event.xclient.window, False, NoEventMask, &event);
    XFlush(display);
    XCloseDisplay(display);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
}

bool ViewerProcess::running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        pid_ = -1;
        return false;
    }
    return true;
}

int ViewerProcess::waitForExit(double timeoutSeconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
    while (Clock::now() < deadline) {
        if (!running()) return exitCode_;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return -1;
}

std::string ViewerProcess::log() const {
    std::ifstream in(logFile_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace dovetail::test
