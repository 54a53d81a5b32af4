// For parsers that read a file: the fuzzer's bytes written to one scratch file per process.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

inline std::string writeFuzzFile(const std::string& bytes, const char* name) {
    static const std::string path =
        (std::filesystem::temp_directory_path() / ("exoguard_fuzz_" + std::to_string(::getpid()) + "_" + name)).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    return path;
}
