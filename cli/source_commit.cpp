#include "cli/source_commit.h"

#include <cstdio>

#include "config/data_paths.h"

namespace exoguard::cli {

std::string sourceCommit() {
    const std::string cmd = "git -C '" + dataRoot() + "' rev-parse HEAD 2>/dev/null";
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[128];
        while (fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out.empty() ? "unknown" : out;
}

}  // namespace exoguard::cli
