// For parsers that read a file: the fuzzer's bytes written to one scratch file per process.
#pragma once

#include <fstream>
#include <string>

#include <unistd.h>

inline std::string writeFuzzFile(const std::string& bytes, const char* name) {
    static const std::string path = "/tmp/exoguard_fuzz_" + std::to_string(::getpid()) + "_" + name;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    return path;
}
