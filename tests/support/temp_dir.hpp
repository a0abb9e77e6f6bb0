// A fresh, empty folder for one test, removed with everything in it when the test ends.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace facet::test {

struct TempDir {
    std::filesystem::path path;

    // The process id and a counter keep parallel test processes and successive tests apart.
    explicit TempDir(const std::string& purpose) {
        static std::atomic<int> counter{0};
        path = std::filesystem::temp_directory_path() /
               ("facet-" + purpose + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

} // namespace facet::test
