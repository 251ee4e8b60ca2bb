#pragma once
// Running the trackdyn executable from a test: stdout and stderr together, and the exit code.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace trackdyn::test {

struct RunResult {
    int code;
    std::string output;
};

// Runs `TRACKDYN_BINARY <args>` from the source folder (so that cases/... resolve); `env` is
// put before the command (e.g. "PATH=/x:\"$PATH\" ").
inline RunResult run_trackdyn(const std::string& args, const std::string& env = "") {
    const std::string cmd = std::string("cd '") + TRACKDYN_SOURCE_DIR + "' && " + env + "'" +
                            TRACKDYN_BINARY + "' " + args + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return {-1, "popen failed"};
    std::string out;
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    const int status = ::pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// A fresh, not yet existing path in the temporary folder.
inline std::filesystem::path temp_path(const std::string& name) {
    auto p = std::filesystem::temp_directory_path() /
             ("trackdyn_test_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(p);
    return p;
}

} // namespace trackdyn::test
