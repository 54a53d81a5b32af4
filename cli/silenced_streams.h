// Output of the MPI ranks other than 0 in commands whose every rank computes the same report
// (`exoguard validate` under mpirun): rank 0 prints it once.
#pragma once

#include <iostream>
#include <streambuf>

namespace exoguard::cli {

/// While alive, std::cout and std::cerr write nowhere.
class SilencedStandardStreams {
public:
    SilencedStandardStreams() : m_out(std::cout.rdbuf(&m_null)), m_err(std::cerr.rdbuf(&m_null)) {}
    ~SilencedStandardStreams() {
        std::cout.rdbuf(m_out);
        std::cerr.rdbuf(m_err);
    }
    SilencedStandardStreams(const SilencedStandardStreams&) = delete;
    SilencedStandardStreams& operator=(const SilencedStandardStreams&) = delete;

private:
    struct NullBuffer : std::streambuf {
        int overflow(int c) override { return traits_type::not_eof(c); }
    };
    NullBuffer m_null;
    std::streambuf* m_out;
    std::streambuf* m_err;
};

}  // namespace exoguard::cli
