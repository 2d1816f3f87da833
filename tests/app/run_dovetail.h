#pragma once
// Runs the dovetail executable the tests were built with, as a user would.
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace dovetail::test {

struct CommandResult {
    int code;            // the exit status
    std::string output;  // stdout and stderr together
};

// `environment` goes before the command (e.g. "DOVETAIL_PYTHON=none").
inline CommandResult runDovetail(const std::string& arguments, const std::string& environment = "") {
    std::string command = environment + " " + std::string(DOVETAIL_BINARY) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string output;
    char buffer[512];
    while (fgets(buffer, sizeof(buffer), pipe)) output += buffer;
    int status = pclose(pipe);
    return {WEXITSTATUS(status), output};
}

}  // namespace dovetail::test
