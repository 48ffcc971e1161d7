// Running the linework command from tests: exit status and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lwtest {

struct Run {
    int status = -1;
    std::string err;
};

// Runs `linework ARGS` with stderr captured into a file; stdout discarded.
inline Run linework(const std::string& args, const std::filesystem::path& dir) {
    const std::filesystem::path errf = dir / "stderr.txt";
    const std::string cmd = std::string(LW_CLI) + " " + args + " >/dev/null 2>" + errf.string();
    const int raw = std::system(cmd.c_str());
    Run r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(errf);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    return r;
}

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A fresh empty directory for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() / ("linework-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

}  // namespace lwtest
