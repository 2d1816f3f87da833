#include "app/plot_script.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/command_line.h"

extern char** environ;

namespace dovetail {

namespace fs = std::filesystem;

namespace {

// The program's exit status, or -1 when it could not be started. Output goes
// to /dev/null when `quiet`.
int runProgram(const std::vector<std::string>& arguments, bool quiet) {
    std::vector<char*> argv;
    for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (quiet) {
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    }
    pid_t child = 0;
    int started = posix_spawnp(&child, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (started != 0) return -1;
    int status = 0;
    if (waitpid(child, &status, 0) != child) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string findScript(const std::string& scriptName) {
    std::error_code error;
    fs::path executable = fs::read_symlink("/proc/self/exe", error);
    if (!error && fs::exists(executable.parent_path() / scriptName))
        return (executable.parent_path() / scriptName).string();
    fs::path source = fs::path(DOVETAIL_SOURCE_DIR) / "bench" / scriptName;
    if (fs::exists(source)) return source.string();
    throw UsageError("--plot: bench/" + scriptName + " is neither next to the executable nor in its source tree (" +
                     source.string() + ")");
}

}  // namespace

PlotScript findPlotScript(const std::string& scriptName) {
    PlotScript plot;
    plot.script = findScript(scriptName);
    std::vector<std::string> candidates = {"python3", "/usr/bin/python3"};
    if (const char* chosen = std::getenv("DOVETAIL_PYTHON")) candidates = {chosen};
    for (const std::string& python : candidates)
        if (runProgram({python, "-c", "import matplotlib"}, true) == 0) {
            plot.python = python;
            return plot;
        }
    std::string tried;
    for (const std::string& python : candidates) tried += (tried.empty() ? "" : ", ") + python;
    throw UsageError("--plot: needs python3 with matplotlib (Debian: python3-matplotlib); none of " + tried +
                     " imports it");
}

void runPlotScript(const PlotScript& plot, const std::string& csv, const std::string& image,
                   const std::string& title) {
    fs::path target(image);
    fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".partial.png");
    int status = runProgram({plot.python, plot.script, csv, temporary.string(), "--title", title}, false);
    std::error_code ignored;
    if (status != 0) {
        fs::remove(temporary, ignored);
        throw std::runtime_error("--plot: " + plot.script + " failed (exit status " + std::to_string(status) + ")");
    }
    fs::rename(temporary, target);
}

}  // namespace dovetail
